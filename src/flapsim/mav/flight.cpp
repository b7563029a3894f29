#include "flapsim/mav/flight.hpp"

#include <Eigen/Geometry>
#include <cmath>

#include "flapsim/core/constants.hpp"
#include "flapsim/core/error.hpp"
#include "flapsim/mav/massless_wing.hpp"
#include "flapsim/mav/time_averaged.hpp"
#include "flapsim/wing/pitch_dynamics.hpp"

namespace flapsim::mav {
namespace {

constexpr std::array<int, 8> kReduced = {kXb, kYb, kZb, kPhiB, kThetaB, kPsiB, kTheta1, kTheta2};
const double kSwitch = 1.0 / std::sqrt(2.0);  // |cos θ_b| below which the other set is used

}  // namespace

// Prescribed flap angles at t into q, q̇ (φ_1 = -φ̂_1, φ_2 = +φ̂_2, spec §0.3).
void set_flaps(const FlapCommander& cmd, double t, FullState& s) {
  // Both wings on one profile (symmetric flapping, no controller): evaluate it once.
  const std::optional<control::AngleSample> shared =
      cmd.shared() ? std::optional(cmd.command(0, t)) : std::nullopt;
  for (int i = 0; i < 2; ++i) {
    const control::AngleSample phi = shared ? *shared : cmd.command(i, t);
    const double sigma = i == 0 ? -1.0 : 1.0;
    s.q[flap_index(i)] = sigma * phi.value;
    s.qd[flap_index(i)] = sigma * phi.rate;
    s.phi_ddot[i] = sigma * phi.accel;
  }
}

void total_equations(const FlightModel& fm, const FullState& s, const Kinematics& k,
                     const FlightLoads& L, const Vec10& qdd_lag, Mat10& M, Vec10& h) {
  const MavModel& m = fm.vehicle;
  h = velocity_forces(m, k) + potential_forces(m, k, s.q) - generalized_forces(k, L.loads);
  for (int i = 0; i < 2; ++i)  // (3.59): extra bending torque on the restoring side of rows 8, 10
    h[pitch_index(i)] += wing::limit_torque(fm.bending, s.q[pitch_index(i)], s.qd[pitch_index(i)]);
  M = mass_matrix(m, k);
  if (fm.coupling == AddedMassCoupling::kStrong) M += L.added_mass;  // (3.54)
  else h += L.added_mass * qdd_lag;  // explicit: p_a = -M_a q̈_(n-1)
}

FlightLoads loads_at(const FlightModel& fm, const FullState& s, const Kinematics& k, double t,
                     bool report_rows) {
  FlightLoads L = flight_loads(fm.vehicle, fm.aero, k, s.qd, {&fm.flap, std::nullopt}, t,
                               report_rows);
  if (fm.ground) {
    const auto [f, tau] = ground_loads(*fm.ground, s.q.head<3>(), k.R_b);
    L.loads.f_body_0 += f;
    L.loads.tau_body_b += tau;
  }
  return L;
}

namespace {

// Quaternion (w, x, y, z) helpers: R_b = A(u)ᵀ with A the body-to-world rotation, and
// ω_b = 2 Ē(u) u̇ (3.36), Ē = rows 2-4 of E (3.37).
Eigen::Matrix<double, 3, 4> E_bar(const Eigen::Vector4d& u) {
  Eigen::Matrix<double, 3, 4> E;
  E << -u[1], u[0], u[3], -u[2], -u[2], -u[3], u[0], u[1], -u[3], u[2], -u[1], u[0];
  return E;
}
Mat3 quaternion_R_b(const Eigen::Vector4d& u) {
  return Eigen::Quaterniond(u[0], u[1], u[2], u[3]).normalized().toRotationMatrix().transpose();
}

}  // namespace

std::pair<Vec3, Vec3> ground_loads(const GroundContact& g, const Vec3& r_b, const Mat3& R_b) {
  Vec3 f = Vec3::Zero(), tau = Vec3::Zero();
  for (std::size_t j = 0; j < g.legs_b.size(); ++j) {
    const double x = r_b.x() + (R_b.transpose() * g.legs_b[j]).x();  // leg-tip height
    if (x >= g.ground[j]) continue;
    const Vec3 fj(-g.stiffness * (x - g.ground[j]), 0, 0);  // (3.60), upward
    f += fj;
    tau += g.legs_b[j].cross(R_b * fj);  // (r_leg - r_b) × f, in F_b
  }
  return {f, tau};
}

Vec3 euler_angles(const Mat3& R) {
  // R = R_x(φ) R_y(θ) R_z(ψ): R(0,2) = -sin θ, R(0,0:1) = cos θ [cos ψ, sin ψ],
  // R(1:2,2) = cos θ [sin φ, cos φ] (A.1a).
  const double th = std::atan2(-R(0, 2), std::hypot(R(0, 0), R(0, 1)));
  return {std::atan2(R(1, 2), R(2, 2)), th, std::atan2(R(0, 1), R(0, 0))};
}

Vec3 euler_rates(const Vec3& Th, const Vec3& omega_b) {
  Vec3 T = Th;
  const double c = std::cos(T[1]);
  if (std::abs(c) < 1e-9) T[1] = std::acos(std::copysign(1e-9, c));  // floor |cos θ_b|
  return body_rate_map(T[0], T[1]).inverse() * omega_b;
}

double flap_frequency(const FlightModel& m) {
  const double f1 = m.flap[0].frequency(), f2 = m.flap[1].frequency();
  if (!(f1 > 0) || !(f2 > 0)) return 0.0;
  if (std::abs(f1 - f2) <= 1e-12 * f1) return f1;
  for (int q = 1; q <= 64; ++q) {  // f1 / f2 = p / q: the motion repeats every p / f1 = q / f2
    const double p = f1 / f2 * q;
    if (std::abs(p - std::round(p)) < 1e-9 * p && std::round(p) <= 64) return f1 / std::round(p);
  }
  return 0.0;
}

FlapCommander::FlapCommander(const FlightModel& m) : profiles_(&m.flap) {
  if (m.controller) ctrl_.emplace(*m.controller);
  shared_ = !ctrl_ && control::identical(m.flap[0], m.flap[1]);
}

control::AngleSample FlapCommander::command(int wing, double t) const {
  return ctrl_ ? ctrl_->command(wing, t) : (*profiles_)[static_cast<std::size_t>(wing)].evaluate(t);
}

void FlapCommander::observe(double t, const Vec3& position, const Mat3& R_b, const Vec3& velocity,
                            const Vec3& omega_b) {
  if (!ctrl_) return;
  const Vec3 Th = euler_angles(R_b);
  control::Vec6 q, qd;
  q << position, Th;
  qd << velocity, euler_rates(Th, omega_b);
  ctrl_->update(t, q, qd);
}

FlightDynamics::FlightDynamics(const FlightModel& model)
    : model_(model), massless_(without_wing_inertia(model.vehicle)), commander_(model) {
  if (model.clamped && model.reduction != Reduction::kFull)
    throw Error("a clamped vehicle uses the full model's wing rows (dynamics.model: full)");
  if (model.reduction == Reduction::kMasslessWing && model.coupling == AddedMassCoupling::kLagged)
    throw Error("the massless-wing models need the strongly coupled added mass (3.54)");
  if (model.reduction == Reduction::kMasslessWing && model.attitude == Attitude::kQuaternion)
    throw Error("the massless-wing models use Euler or dual Euler angles, not quaternions");
}

FullState FlightDynamics::full_state(double t, const State& y) const {
  FullState s;
  s.q.setZero();
  s.qd.setZero();
  for (int a = 0; a < 8; ++a) {
    s.q[kReduced[a]] = y[a];
    s.qd[kReduced[a]] = y[8 + a];
  }
  set_flaps(commander_, t, s);
  const Vec3 Th = s.q.segment<3>(kPhiB), Thd = s.qd.segment<3>(kPhiB);
  s.chart = primed_ ? dual_euler_chart(Th, Thd) : euler_chart(Th, Thd);
  return s;
}

FlightDynamics::Load FlightDynamics::load(double t, const State& y) const {
  const FullState s = full_state(t, y);
  return loads_at(model_, s, kinematics(model_.vehicle, s.q, s.qd, s.chart), t);
}

PrescribedFlapAccel FlightDynamics::accelerations(double t, const State& y, const Load& L) const {
  const FullState s = full_state(t, y);
  return accelerations(s, kinematics(model_.vehicle, s.q, s.qd, s.chart), L);
}

PrescribedFlapAccel FlightDynamics::accelerations(const FullState& s, const Kinematics& k,
                                                  const Load& L) const {
  if (model_.reduction == Reduction::kMasslessWing)
    return massless_wing_accelerations(model_, massless_, s, k, L);
  Mat10 M;
  Vec10 h;
  total_equations(model_, s, k, L, qdd_lag_, M, h);
  return model_.clamped ? solve_clamped_body(M, h, s.phi_ddot) : solve_prescribed_flaps(M, h, s.phi_ddot);
}

FlightDynamics::State FlightDynamics::pack(const State& y, const Vec10& qdd) const {
  State d;
  for (int a = 0; a < 8; ++a) {
    d[a] = y[8 + a];
    d[8 + a] = qdd[kReduced[a]];
  }
  return d;
}

FlightDynamics::State FlightDynamics::derivative(double t, const State& y, const Load& L) const {
  return pack(y, accelerations(t, y, L).qdd);
}

FlightDynamics::State FlightDynamics::rhs(double t, const State& y) const {
  const FullState s = full_state(t, y);
  const Kinematics k = kinematics(model_.vehicle, s.q, s.qd, s.chart);
  return pack(y, accelerations(s, k, loads_at(model_, s, k, t, false)).qdd);
}

void FlightDynamics::after_step(double t, State& y) {
  if (model_.attitude == Attitude::kDualEuler && std::abs(std::cos(y[4])) < kSwitch) {
    // Switch sets (§2.8): the same R_b and ω_b in the other chart. The angles follow from R_b
    // (equivalent to Eqs. 3.31-3.34, checked in the tests), the rates from Θ̇ = T_b⁻¹ ω_b.
    const FullState s = full_state(t, y);
    const Mat3 R_b = s.chart.R_b;
    const Vec3 omega = s.chart.G * s.qd.segment<3>(kPhiB);
    const Mat3 R_chart = primed_ ? R_b : R_b * rot_y(constants::pi / 2).transpose();
    const Vec3 Th = euler_angles(R_chart);
    const Vec3 Thd = body_rate_map(Th[0], Th[1]).inverse() * omega;
    for (int a = 0; a < 3; ++a) {
      y[3 + a] = Th[a];
      y[11 + a] = Thd[a];
    }
    primed_ = !primed_;
    ++switches_;
  }
  if (model_.coupling == AddedMassCoupling::kLagged) qdd_lag_ = accelerations(t, y, load(t, y)).qdd;
  if (commander_.active()) {
    const FullState s = full_state(t, y);
    commander_.observe(t, s.q.head<3>(), s.chart.R_b, s.qd.head<3>(),
                       s.chart.G * s.qd.segment<3>(kPhiB));
  }
}

FlightDynamics::State initial_state(const Vec10& q0, const Vec10& qd0) {
  FlightDynamics::State y{};
  for (int a = 0; a < 8; ++a) {
    y[a] = q0[kReduced[a]];
    y[8 + a] = qd0[kReduced[a]];
  }
  return y;
}

// ---------------------------------------------------------------------------------------------
// Quaternion attitude

FullState QuaternionFlightDynamics::full_state(double t, const State& y) const {
  FullState s;
  s.q.setZero();
  s.qd.setZero();
  const Eigen::Vector4d u(y[3], y[4], y[5], y[6]), ud(y[12], y[13], y[14], y[15]);
  for (int a = 0; a < 3; ++a) {
    s.q[a] = y[a];
    s.qd[a] = y[9 + a];
  }
  s.qd.segment<3>(kPhiB) = 2 * E_bar(u) * ud;  // quasi-velocity ω_b (3.36)
  s.q[kTheta1] = y[7];
  s.q[kTheta2] = y[8];
  s.qd[kTheta1] = y[16];
  s.qd[kTheta2] = y[17];
  set_flaps(commander_, t, s);
  s.chart = body_rate_chart(quaternion_R_b(u));
  return s;
}

QuaternionFlightDynamics::Load QuaternionFlightDynamics::load(double t, const State& y) const {
  const FullState s = full_state(t, y);
  return loads_at(model_, s, kinematics(model_.vehicle, s.q, s.qd, s.chart), t);
}

PrescribedFlapAccel QuaternionFlightDynamics::accelerations(const FullState& s, const Kinematics& k,
                                                            const Load& L, const State& y) const {
  Mat10 M;
  Vec10 h;
  total_equations(model_, s, k, L, Vec10::Zero(), M, h);  // in quasi-velocities ν = P ṗ
  // p = [r_b, u, φ_1, θ_1, φ_2, θ_2]; ν = P ṗ with P = diag(I, 2Ē(u), I), Ṗ ṗ = 0 (Ē(u̇) u̇ = 0),
  // so M_p = Pᵀ M P and h_p = Pᵀ h. Constraints Φ = [uᵀu - 1, φ_i - φ_i(t)] (spec §2.8).
  const Eigen::Vector4d u(y[3], y[4], y[5], y[6]), ud(y[12], y[13], y[14], y[15]);
  Eigen::Matrix<double, 10, 11> P = Eigen::Matrix<double, 10, 11>::Zero();
  P.block<3, 3>(0, 0).setIdentity();
  P.block<3, 4>(3, 3) = 2 * E_bar(u);
  P.block<4, 4>(6, 7).setIdentity();
  Eigen::Matrix<double, 14, 14> K = Eigen::Matrix<double, 14, 14>::Zero();
  Eigen::Matrix<double, 14, 1> rhs = Eigen::Matrix<double, 14, 1>::Zero();
  K.block<11, 11>(0, 0) = P.transpose() * M * P;
  rhs.head<11>() = -P.transpose() * h;
  Eigen::Matrix<double, 3, 11> Phi = Eigen::Matrix<double, 3, 11>::Zero();
  Phi.block<1, 4>(0, 3) = 2 * u.transpose();
  Phi(1, 7) = 1;   // φ_1
  Phi(2, 9) = 1;   // φ_2
  K.block<11, 3>(0, 11) = -Phi.transpose();
  K.block<3, 11>(11, 0) = Phi;
  rhs[11] = -2 * ud.squaredNorm();
  rhs[12] = s.phi_ddot[0];
  rhs[13] = s.phi_ddot[1];
  const Eigen::Matrix<double, 14, 1> x = K.partialPivLu().solve(rhs);
  PrescribedFlapAccel out;
  out.qdd = P * x.head<11>();  // ν̇ (Ṗ ṗ = 0)
  out.drive_torque = {x[12], x[13]};
  return out;
}

QuaternionFlightDynamics::State QuaternionFlightDynamics::derivative(double t, const State& y,
                                                                     const Load& L) const {
  const FullState s = full_state(t, y);
  const Kinematics k = kinematics(model_.vehicle, s.q, s.qd, s.chart);
  const PrescribedFlapAccel acc = accelerations(s, k, L, y);
  // ü from ω̇ = 2 Ē(u) ü (Ē(u̇) u̇ = 0) and uᵀü = -u̇ᵀu̇: ü = ½ Ē(u)ᵀ ω̇ - (u̇ᵀu̇) u for unit u.
  const Eigen::Vector4d u(y[3], y[4], y[5], y[6]), ud(y[12], y[13], y[14], y[15]);
  const Eigen::Vector4d udd = 0.5 * E_bar(u).transpose() * acc.qdd.segment<3>(kPhiB) - ud.squaredNorm() * u;
  State d;
  for (int a = 0; a < 9; ++a) d[a] = y[9 + a];
  for (int a = 0; a < 3; ++a) d[9 + a] = acc.qdd[a];
  for (int a = 0; a < 4; ++a) d[12 + a] = udd[a];
  d[16] = acc.qdd[kTheta1];
  d[17] = acc.qdd[kTheta2];
  return d;
}

QuaternionFlightDynamics::State QuaternionFlightDynamics::rhs(double t, const State& y) const {
  return derivative(t, y, load(t, y));
}

void QuaternionFlightDynamics::after_step(double t, State& y) {
  Eigen::Vector4d u(y[3], y[4], y[5], y[6]), ud(y[12], y[13], y[14], y[15]);
  u.normalize();
  ud -= u.dot(ud) * u;
  for (int a = 0; a < 4; ++a) {
    y[3 + a] = u[a];
    y[12 + a] = ud[a];
  }
  if (commander_.active()) {
    const FullState s = full_state(t, y);
    commander_.observe(t, s.q.head<3>(), s.chart.R_b, s.qd.head<3>(), s.qd.segment<3>(kPhiB));
  }
}

// ---------------------------------------------------------------------------------------------

namespace {

// A sample in output coordinates: Euler angles of the first set and their rates.
template <class Dyn>
FlightSample make_sample(const Dyn& dyn, const FlightModel& model, double t,
                         const typename Dyn::State& y) {
  FlightSample s;
  s.t = t;
  const FullState f = dyn.full_state(t, y);
  const Kinematics k = kinematics(model.vehicle, f.q, f.qd, f.chart);
  s.loads = loads_at(model, f, k, t);
  PrescribedFlapAccel acc;
  if constexpr (std::is_same_v<Dyn, QuaternionFlightDynamics>) acc = dyn.accelerations(f, k, s.loads, y);
  else acc = dyn.accelerations(t, y, s.loads);
  s.drive_torque = acc.drive_torque;
  if (model.clamped) {  // τ_b from the attitude rows' generalized force Gᵀ τ_b
    s.clamp_force_0 = acc.body_reaction.head<3>();
    s.clamp_moment_b = k.T_b.transpose().partialPivLu().solve(Vec3(acc.body_reaction.tail<3>()));
  }
  s.omega_b = k.omega_b;
  s.kinetic = kinetic_energy(model.vehicle, k, f.qd);
  s.potential = potential_energy(model.vehicle, k, f.q);
  s.momenta = momenta(model.vehicle, k, f.q, f.qd);
  s.q = f.q;
  s.qd = f.qd;
  s.qdd = acc.qdd;
  set_output_attitude(s, k.R_b, k.omega_b);
  s.total = s.loads.total(acc.qdd);  // q̈ in the coordinates the loads' Jacobians use
  const auto& ctrl = dyn.commander().controller();
  for (int i = 0; i < 2; ++i) {
    s.amplitude[i] = ctrl ? ctrl->amplitude(i) : 0.0;
    s.bias[i] = ctrl ? ctrl->bias(i) : 0.0;
  }
  return s;
}

}  // namespace

void set_output_attitude(FlightSample& s, const Mat3& R_b, const Vec3& omega_b) {
  const Vec3 Th = euler_angles(R_b);
  s.q.segment<3>(kPhiB) = Th;
  s.qd.segment<3>(kPhiB) = euler_rates(Th, omega_b);
  s.omega_b = omega_b;
}

void simulate_flight(const FlightModel& model, const Vec10& q0, const Vec10& qd0, double t_end,
                     const integrate::StepSettings& steps,
                     const std::function<void(const FlightSample&)>& sink,
                     const integrate::ProgressFn& progress) {
  if (model.reduction == Reduction::kTimeAveraged) {
    simulate_time_averaged(model, q0, qd0, t_end, sink, progress);
    return;
  }
  if (model.attitude == Attitude::kQuaternion) {
    if (model.clamped) throw Error("a clamped vehicle uses Euler or dual Euler angles");
    QuaternionFlightDynamics dyn(model);
    const BodyChart c = euler_chart(q0.segment<3>(kPhiB), qd0.segment<3>(kPhiB));
    const Eigen::Quaterniond uq(c.R_b.transpose());
    const Eigen::Vector4d u(uq.w(), uq.x(), uq.y(), uq.z());
    const Eigen::Vector4d ud = 0.5 * E_bar(u).transpose() * (c.G * qd0.segment<3>(kPhiB));
    QuaternionFlightDynamics::State y{};
    for (int a = 0; a < 3; ++a) y[a] = q0[a], y[9 + a] = qd0[a];
    for (int a = 0; a < 4; ++a) y[3 + a] = u[a], y[12 + a] = ud[a];
    y[7] = q0[kTheta1], y[8] = q0[kTheta2], y[16] = qd0[kTheta1], y[17] = qd0[kTheta2];
    integrate::run(dyn, y, 0.0, t_end, steps,
                   [&](double t, const auto& s) { if (sink) sink(make_sample(dyn, model, t, s)); },
                   progress);
    return;
  }
  FlightDynamics dyn(model);
  integrate::run(dyn, initial_state(q0, qd0), 0.0, t_end, steps,
                 [&](double t, const auto& s) { if (sink) sink(make_sample(dyn, model, t, s)); },
                 progress);
}

}  // namespace flapsim::mav
