#include "flapsim/wing/pitch_dynamics.hpp"

#include <cmath>

namespace flapsim::wing {

aero::WingMotion wing_motion(const control::AngleSample& phi, double theta, double theta_dot,
                             double theta_ddot) {
  const double c = std::cos(theta), s = std::sin(theta);
  aero::WingMotion m;
  m.omega_w = {phi.rate * c, theta_dot, phi.rate * s};  // Eq. (2.4)
  m.omega_dot_w = {phi.accel * c - phi.rate * theta_dot * s, theta_ddot,
                   phi.accel * s + phi.rate * theta_dot * c};
  return m;
}

double limit_torque(const HingeLimit& limit, double theta, double theta_dot) {
  if (limit.kind != HingeLimit::Kind::kStiffness) return 0.0;
  // Eq. (2.23): odd spring beyond ±θ_limit plus a damper acting only there.
  if (theta > limit.theta_limit) return limit.k_c * (theta - limit.theta_limit) + limit.c_c * theta_dot;
  if (theta < -limit.theta_limit) return limit.k_c * (theta + limit.theta_limit) + limit.c_c * theta_dot;
  return 0.0;
}

double limiter_scale(const HingeLimit& limit, double theta) {
  const double excess = std::abs(theta) - limit.theta_limit;
  if (excess <= 0) return 1.0;
  if (excess >= limit.band) return 0.0;
  return 1.0 - excess / limit.band;  // Eq. (2.22), linear ramp (spec §1.8)
}

double kinetic_energy(const WingInertia& J, double phi_dot, double theta, double theta_dot) {
  const double c = std::cos(theta), s = std::sin(theta);
  const double wx = phi_dot * c, wy = theta_dot, wz = phi_dot * s;
  // Eq. (2.5): ½ωᵀJω with J_xz = J_yz = 0 about the root.
  return 0.5 * (J.Jx * wx * wx + J.Jy * wy * wy + J.Jz * wz * wz) + J.Jxy * wx * wy;
}

PitchDynamics::PitchDynamics(const WingModel& model) : model_(model) {
  if (model.added_inertia == AddedInertia::kImplicit) j_add_implicit_ = model.added_inertia_value();
}

PitchDynamics::Load PitchDynamics::load(double t, const State& y) const {
  if (model_.aero == AeroModel::kNone) return {};
  const auto phi = model_.flap.evaluate(t);
  const double th_dd = model_.added_inertia == AddedInertia::kLagged ? theta_ddot_lag_ : 0.0;
  return aero::qs_loads(model_.elements, model_.qs, wing_motion(phi, y[0], y[1], th_dd));
}

double PitchDynamics::theta_ddot(double t, const State& y, const Load& load) const {
  return theta_ddot(model_.flap.evaluate(t), y, load);
}

double PitchDynamics::theta_ddot(const control::AngleSample& phi, const State& y,
                                 const Load& load) const {
  const WingInertia& J = model_.inertia;
  const double th = y[0], thd = y[1];
  const double tau_hinge = -model_.hinge.stiffness * th - limit_torque(model_.hinge.limit, th, thd);
  const double tau_ae_y = load.moment_total().y();
  // Eq. (2.7) / (2.25): (J_y + J_add) θ̈ = τ_ae,y/add + τ_hinge - J_xy cos θ φ̈ + ½(J_z - J_x) φ̇² sin 2θ
  // (J_z - J_x = J_y for a thin plate, which is the printed form).
  const double rhs = tau_ae_y + tau_hinge - J.Jxy * std::cos(th) * phi.accel +
                     0.5 * (J.Jz - J.Jx) * phi.rate * phi.rate * std::sin(2 * th);
  return rhs / (J.Jy + j_add_implicit_);
}

PitchDynamics::Load PitchDynamics::full_load(double t, const State& y, double theta_ddot) const {
  Load L = load(t, y);
  if (model_.aero == AeroModel::kQs && model_.added_inertia == AddedInertia::kImplicit) {
    const Load d = aero::qs_added_mass_increment(model_.elements, model_.qs, {0, theta_ddot, 0});
    L.force[aero::kAdd] += d.force[aero::kAdd];
    L.moment_w[aero::kAdd] += d.moment_w[aero::kAdd];
  }
  return L;
}

double PitchDynamics::drive_torque(const control::AngleSample& phi, const State& y,
                                   double theta_ddot, const Load& full) const {
  const WingInertia& J = model_.inertia;
  const double th = y[0], thd = y[1];
  const double c = std::cos(th), s = std::sin(th);
  const aero::Vec3 tau = full.moment_total();
  const double tau_ae_x0 = tau.x() * c + tau.z() * s;  // τ_ae · e_x0
  // Eq. (2.8): τ_drv = (J_x cos²θ + J_z sin²θ) φ̈ + (J_z - J_x) φ̇ θ̇ sin 2θ + J_xy(θ̈ cos θ - θ̇² sin θ) - τ_ae,x0
  return (J.Jx * c * c + J.Jz * s * s) * phi.accel + (J.Jz - J.Jx) * phi.rate * thd * std::sin(2 * th) +
         J.Jxy * (theta_ddot * c - thd * thd * s) - tau_ae_x0;
}

PitchDynamics::State PitchDynamics::derivative(double t, const State& y, const Load& load) const {
  const auto phi = model_.flap.evaluate(t);
  const double th_dd = theta_ddot(phi, y, load);
  // The drive torque needs the full loads: add the θ̈ part of the added-mass term to the frozen
  // load (exact, since that term is linear in θ̈).
  Load full = load;
  if (model_.aero == AeroModel::kQs && model_.added_inertia == AddedInertia::kImplicit) {
    const Load d = aero::qs_added_mass_increment(model_.elements, model_.qs, {0, th_dd, 0});
    full.moment_w[aero::kAdd] += d.moment_w[aero::kAdd];
  }
  return {y[1], th_dd, drive_torque(phi, y, th_dd, full) * phi.rate};
}

void PitchDynamics::after_step(double t, State& y) {
  const HingeLimit& lim = model_.hinge.limit;
  if (lim.kind == HingeLimit::Kind::kGeometric && y[0] * y[1] > 0) y[1] *= limiter_scale(lim, y[0]);
  if (model_.added_inertia == AddedInertia::kLagged) theta_ddot_lag_ = theta_ddot(t, y, load(t, y));
}

}  // namespace flapsim::wing
