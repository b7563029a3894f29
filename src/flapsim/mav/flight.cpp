#include "flapsim/mav/flight.hpp"

#include "flapsim/wing/pitch_dynamics.hpp"

namespace flapsim::mav {
namespace {

constexpr std::array<int, 8> kReduced = {kXb, kYb, kZb, kPhiB, kThetaB, kPsiB, kTheta1, kTheta2};

}  // namespace

FlightDynamics::FlightDynamics(const FlightModel& model) : model_(model) {}

FullState FlightDynamics::full_state(double t, const State& y) const {
  FullState s;
  s.q.setZero();
  s.qd.setZero();
  for (int a = 0; a < 8; ++a) {
    s.q[kReduced[a]] = y[a];
    s.qd[kReduced[a]] = y[8 + a];
  }
  const control::AngleSample phi = model_.flap.evaluate(t);
  for (int i = 0; i < 2; ++i) {
    const double sigma = i == 0 ? -1.0 : 1.0;  // φ_1 = -φ̂, φ_2 = +φ̂ (spec §0.3)
    s.q[flap_index(i)] = sigma * phi.value;
    s.qd[flap_index(i)] = sigma * phi.rate;
    s.phi_ddot[i] = sigma * phi.accel;
  }
  return s;
}

FlightDynamics::Load FlightDynamics::load(double t, const State& y) const {
  const FullState s = full_state(t, y);
  const Kinematics k = kinematics(model_.vehicle, s.q, s.qd);
  return flight_loads(model_.vehicle, model_.aero, k, s.qd,
                      {&model_.flap, model_.flap.frequency()}, t);
}

PrescribedFlapAccel FlightDynamics::accelerations(double t, const State& y, const Load& L) const {
  const FullState s = full_state(t, y);
  const MavModel& m = model_.vehicle;
  const Kinematics k = kinematics(m, s.q, s.qd);
  Vec10 h = velocity_forces(m, k) + potential_forces(m, k, s.q) - generalized_forces(k, L.loads);
  for (int i = 0; i < 2; ++i)  // (3.59): extra bending torque on the restoring side of rows 8, 10
    h[pitch_index(i)] += wing::limit_torque(model_.bending, s.q[pitch_index(i)], s.qd[pitch_index(i)]);
  Mat10 M = mass_matrix(m, k);
  if (model_.coupling == AddedMassCoupling::kStrong) M += L.added_mass;  // (3.54)
  else h += L.added_mass * qdd_lag_;  // explicit: p_a = -M_a q̈_(n-1)
  return solve_prescribed_flaps(M, h, s.phi_ddot);
}

FlightDynamics::State FlightDynamics::derivative(double t, const State& y, const Load& L) const {
  const PrescribedFlapAccel acc = accelerations(t, y, L);
  State d;
  for (int a = 0; a < 8; ++a) {
    d[a] = y[8 + a];
    d[8 + a] = acc.qdd[kReduced[a]];
  }
  return d;
}

void FlightDynamics::after_step(double t, State& y) {
  if (model_.coupling == AddedMassCoupling::kLagged) qdd_lag_ = accelerations(t, y, load(t, y)).qdd;
}

FlightDynamics::State initial_state(const Vec10& q0, const Vec10& qd0) {
  FlightDynamics::State y{};
  for (int a = 0; a < 8; ++a) {
    y[a] = q0[kReduced[a]];
    y[8 + a] = qd0[kReduced[a]];
  }
  return y;
}

void simulate_flight(const FlightModel& model, const Vec10& q0, const Vec10& qd0, double t_end,
                     const integrate::StepSettings& steps,
                     const std::function<void(const FlightSample&)>& sink,
                     const integrate::ProgressFn& progress) {
  FlightDynamics dyn(model);
  const auto observe = [&](double t, const FlightDynamics::State& y) {
    FlightSample s;
    s.t = t;
    const FullState f = dyn.full_state(t, y);
    s.q = f.q;
    s.qd = f.qd;
    s.loads = dyn.load(t, y);
    const PrescribedFlapAccel acc = dyn.accelerations(t, y, s.loads);
    s.qdd = acc.qdd;
    s.drive_torque = acc.drive_torque;
    s.total = s.loads.total(s.qdd);
    const Kinematics k = kinematics(model.vehicle, s.q, s.qd);
    s.kinetic = kinetic_energy(model.vehicle, k, s.qd);
    s.potential = potential_energy(model.vehicle, k, s.q);
    if (sink) sink(s);
  };
  integrate::run(dyn, initial_state(q0, qd0), 0.0, t_end, steps, observe, progress);
}

}  // namespace flapsim::mav
