#include "flapsim/wing/pitch_dynamics.hpp"

#include <cmath>

namespace flapsim::wing {

aero::WingMotion wing_motion(const control::AngleSample& phi, double theta, double theta_dot,
                             double theta_ddot) {
  return wing_motion(phi, std::cos(theta), std::sin(theta), theta_dot, theta_ddot);
}

aero::WingMotion wing_motion(const control::AngleSample& phi, double c, double s,
                             double theta_dot, double theta_ddot) {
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

double strain_energy(const Hinge& hinge, double theta) {
  double e = 0.5 * hinge.stiffness * theta * theta;
  const HingeLimit& lim = hinge.limit;
  if (lim.kind == HingeLimit::Kind::kStiffness && std::abs(theta) > lim.theta_limit) {
    const double excess = std::abs(theta) - lim.theta_limit;
    e += 0.5 * lim.k_c * excess * excess;
  }
  return e;
}

double kinetic_energy(const WingInertia& J, double phi_dot, double theta, double theta_dot) {
  const double c = std::cos(theta), s = std::sin(theta);
  const double wx = phi_dot * c, wy = theta_dot, wz = phi_dot * s;
  // Eq. (2.5): ½ωᵀJω with J_xz = J_yz = 0 about the root.
  return 0.5 * (J.Jx * wx * wx + J.Jy * wy * wy + J.Jz * wz * wz) + J.Jxy * wx * wy;
}

PitchDynamics::PitchDynamics(const WingModel& model) : model_(model) {
  if (model.aero == AeroModel::kQs && model.added_inertia == AddedInertia::kImplicit) {
    j_add_implicit_ = model.added_inertia_value();
    dtau_dthdd_ = aero::qs_added_mass_increment(model.elements, model.qs, {0, 1, 0}).moment_w[aero::kAdd];
  }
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
  return pitch_accel(phi, std::cos(y[0]), std::sin(y[0]), y[0], y[1], load.moment_total().y());
}

double PitchDynamics::pitch_accel(const control::AngleSample& phi, double c, double s, double th,
                                  double thd, double tau_ae_y) const {
  const WingInertia& J = model_.inertia;
  const double tau_hinge = -model_.hinge.stiffness * th - limit_torque(model_.hinge.limit, th, thd);
  // Eq. (2.7) / (2.25): (J_y + J_add) θ̈ = τ_ae,y/add + τ_hinge - J_xy cos θ φ̈ + ½(J_z - J_x) φ̇² sin 2θ
  // (J_z - J_x = J_y for a thin plate, which is the printed form).
  return (tau_ae_y + tau_hinge - J.Jxy * c * phi.accel + (J.Jz - J.Jx) * phi.rate * phi.rate * s * c) /
         (J.Jy + j_add_implicit_);
}

double PitchDynamics::drive_torque(const control::AngleSample& phi, double c, double s,
                                   double thd, double th_dd, const aero::Vec3& tau_ae) const {
  const WingInertia& J = model_.inertia;
  // Eq. (2.8): τ_drv = (J_x cos²θ + J_z sin²θ) φ̈ + (J_z - J_x) φ̇ θ̇ sin 2θ
  //                   + J_xy (θ̈ cos θ - θ̇² sin θ) - τ_ae·e_x0,  e_x0 = [cos θ, 0, sin θ] in F_w.
  return (J.Jx * c * c + J.Jz * s * s) * phi.accel + (J.Jz - J.Jx) * phi.rate * thd * 2 * s * c +
         J.Jxy * (th_dd * c - thd * thd * s) - (tau_ae.x() * c + tau_ae.z() * s);
}

PitchDynamics::Load PitchDynamics::full_load(Load L, double theta_ddot) const {
  if (model_.aero == AeroModel::kQs && model_.added_inertia == AddedInertia::kImplicit) {
    const Load d = aero::qs_added_mass_increment(model_.elements, model_.qs, {0, theta_ddot, 0});
    L.force[aero::kAdd] += d.force[aero::kAdd];
    L.moment_w[aero::kAdd] += d.moment_w[aero::kAdd];
  }
  return L;
}

double PitchDynamics::drive_torque(const control::AngleSample& phi, const State& y,
                                   double theta_ddot, const Load& full) const {
  return drive_torque(phi, std::cos(y[0]), std::sin(y[0]), y[1], theta_ddot, full.moment_total());
}

PitchDynamics::State PitchDynamics::derivative(const control::AngleSample& phi, double c,
                                               double s, const State& y, const Load& load) const {
  const aero::Vec3 tau = load.moment_total();
  const double th_dd = pitch_accel(phi, c, s, y[0], y[1], tau.y());
  // The drive torque needs the full loads: add the θ̈ part of the added-mass term to the load
  // (exact, since that term is linear in θ̈; zero in the lagged form, whose load includes it).
  const aero::Vec3 tau_full = tau + th_dd * dtau_dthdd_;
  return {y[1], th_dd, drive_torque(phi, c, s, y[1], th_dd, tau_full) * phi.rate};
}

PitchDynamics::State PitchDynamics::derivative(double t, const State& y, const Load& load) const {
  return derivative(model_.flap.evaluate(t), std::cos(y[0]), std::sin(y[0]), y, load);
}

PitchDynamics::State PitchDynamics::rhs(double t, const State& y) const {
  const auto phi = model_.flap.evaluate(t);
  const double c = std::cos(y[0]), s = std::sin(y[0]);
  Load L;
  if (model_.aero == AeroModel::kQs) {
    const double th_dd = model_.added_inertia == AddedInertia::kLagged ? theta_ddot_lag_ : 0.0;
    L = aero::qs_loads(model_.elements, model_.qs, wing_motion(phi, c, s, y[1], th_dd));
  }
  return derivative(phi, c, s, y, L);
}

void PitchDynamics::after_step(double t, State& y) {
  const HingeLimit& lim = model_.hinge.limit;
  if (lim.kind == HingeLimit::Kind::kGeometric && y[0] * y[1] > 0) y[1] *= limiter_scale(lim, y[0]);
  if (model_.added_inertia == AddedInertia::kLagged) theta_ddot_lag_ = theta_ddot(t, y, load(t, y));
}

}  // namespace flapsim::wing
