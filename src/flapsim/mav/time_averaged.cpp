#include "flapsim/mav/time_averaged.hpp"

#include <fmt/format.h>

#include <Eigen/LU>
#include <cmath>

#include "flapsim/core/error.hpp"
#include "flapsim/integrate/schemes.hpp"
#include "flapsim/mav/massless_wing.hpp"

namespace flapsim::mav {

using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;

FrozenBodyWings::FrozenBodyWings(const FlightModel& model, const FlapCommander& cmd,
                                 const FullState& body, const Vec10& qdd_body, WingUpdate update)
    : model_(model), cmd_(cmd), body_(body), qdd_body_(qdd_body), update_(update) {}

FullState FrozenBodyWings::full_state(double t, const State& w) const {
  FullState s = body_;
  for (int i = 0; i < 2; ++i) {
    s.q[pitch_index(i)] = w[i];
    s.qd[pitch_index(i)] = w[2 + i];
  }
  set_flaps(cmd_, t, s);
  return s;
}

FrozenBodyWings::Load FrozenBodyWings::load(double t, const State& w) const {
  const FullState s = full_state(t, w);
  return loads(t, s, kinematics(model_.vehicle, s.q, s.qd, s.chart));
}

FrozenBodyWings::Load FrozenBodyWings::loads(double t, const FullState& s, const Kinematics& k,
                                             bool report_rows) const {
  // Ground contact depends on the body pose alone: the outer step applies it at every stage.
  return flight_loads(model_.vehicle, model_.aero, k, s.qd, {&model_.flap, std::nullopt},
                      t, report_rows);
}

Vec10 FrozenBodyWings::accelerations(const FullState& s, const Kinematics& k, const Load& L) const {
  Vec10 qdd = Vec10::Zero();
  Vec10 correction = Vec10::Zero();
  if (update_ == WingUpdate::kModel3) correction = single_wing_correction(model_.vehicle, s, k);  // (3.40)
  else qdd.head<6>() = qdd_body_.head<6>();  // (3.39): body accelerations from the last step
  qdd[kPhi1] = s.phi_ddot[0];
  qdd[kPhi2] = s.phi_ddot[1];
  for (int i = 0; i < 2; ++i) {
    const int r = pitch_index(i);
    const WingRow row = wing_equation_row(model_, s, k, L, i);
    qdd[r] = -(row.h + correction[r] + row.M.dot(qdd)) / row.M[r];  // qdd[r] is still 0 here
  }
  return qdd;
}

Vec10 FrozenBodyWings::accelerations(double t, const State& w, const Load& L) const {
  const FullState s = full_state(t, w);
  return accelerations(s, kinematics(model_.vehicle, s.q, s.qd, s.chart), L);
}

std::pair<FrozenBodyWings::Load, Vec10> FrozenBodyWings::evaluate(double t, const State& w, bool report_rows,
                                                                  double* drive_power) const {
  const FullState s = full_state(t, w);
  const Kinematics k = kinematics(model_.vehicle, s.q, s.qd, s.chart);
  Load L = loads(t, s, k, report_rows);
  const Vec10 qdd = accelerations(s, k, L);
  if (drive_power) {
    *drive_power = 0.0;
    for (int i = 0; i < 2; ++i) {
      const WingRow row = wing_equation_row(model_, s, k, L, i, WingCoordinate::flap);
      *drive_power += (row.M.dot(qdd) + row.h) * s.qd[flap_index(i)];  // τ_i φ̇_i, (3.26)
    }
  }
  return {std::move(L), qdd};
}

FrozenBodyWings::State FrozenBodyWings::derivative(double t, const State& w, const Load& L) const {
  const Vec10 qdd = accelerations(t, w, L);
  return {w[2], w[3], qdd[kTheta1], qdd[kTheta2]};
}

AveragedLoads inner_loop(const FrozenBodyWings& wings, double t0, double span, int steps,
                         integrate::Scheme scheme, FrozenBodyWings::State& w) {
  const double h = span / steps;
  AveragedLoads avg;
  const auto add = [&](double t, const FlightLoads& L, double weight) {
    const FullState s = wings.full_state(t, w);
    const Mat3& R_b = s.chart.R_b;
    Vec3 f = L.loads.f_body_0, m = L.loads.tau_body_b;
    for (int i = 0; i < 2; ++i) {
      const Mat3 R_i = wing_attitude(wings.model().vehicle.wings[i], s.q[flap_index(i)],
                                     s.q[pitch_index(i)]);  // (A.1b)
      f += L.loads.f_wing_0[i];
      // (3.41): the root force's moment about the CoM and the root moment, both in F_b.
      m += wings.model().vehicle.wings[i].root_b.cross(R_b * L.loads.f_wing_0[i]) + R_i.transpose() * L.loads.tau_wing_i[i];
    }
    avg.force_0 += weight * f;
    avg.moment_b += weight * m;
    avg.added_mass += weight * L.added_mass.topLeftCorner<6, 6>();
    avg.loads = avg.loads + weight * L;
  };
  // The loads with the added-mass force of the wings' own accelerations (φ̈, θ̈): the body's
  // part, ⟨M_a⟩ q̈_b, stays on the left-hand side of the outer equations.
  const auto with_wing_qdd = [](FlightLoads L, Vec10 qdd) {
    qdd.head<6>().setZero();
    L.loads = L.total(qdd);
    return L;
  };
  for (int j = 0; j < steps; ++j) {
    const double t = t0 + j * h;
    double power = 0.0;
    const auto [L, qdd] = wings.evaluate(t, w, true, &power);
    add(t, with_wing_qdd(L, qdd), j == 0 ? 0.5 : 1.0);  // trapezoidal rule
    avg.drive_power += (j == 0 ? 0.5 : 1.0) * power;
    // The step is written out (rather than integrate::rk4_step) to reuse the first stage's load
    // and accelerations, which the average needs anyway.
    using W = FrozenBodyWings::State;
    const W k1 = {w[2], w[3], qdd[kTheta1], qdd[kTheta2]};
    const auto axpy = [&](const W& k, double c) {
      W r;
      for (int a = 0; a < 4; ++a) r[a] = w[a] + c * k[a];
      return r;
    };
    if (scheme == integrate::Scheme::kModifiedEuler) {  // Eq. (2.11): load frozen at t_n
      const W k2 = wings.derivative(t + h, axpy(k1, h), L);
      for (int a = 0; a < 4; ++a) w[a] += 0.5 * h * (k1[a] + k2[a]);
    } else {  // classic RK4, load re-evaluated at each stage
      const auto f = [&](double ts, const W& ws) {
        const Vec10 a = wings.evaluate(ts, ws, false).second;
        return W{ws[2], ws[3], a[kTheta1], a[kTheta2]};
      };
      const W k2 = f(t + 0.5 * h, axpy(k1, 0.5 * h));
      const W k3 = f(t + 0.5 * h, axpy(k2, 0.5 * h));
      const W k4 = f(t + h, axpy(k3, h));
      for (int a = 0; a < 4; ++a) w[a] += h / 6 * (k1[a] + 2 * k2[a] + 2 * k3[a] + k4[a]);
    }
    for (double v : w)
      if (!std::isfinite(v))
        throw SimulationError(fmt::format("the wing pitch became non-finite at t = {:.6g} s "
                                          "(inner loop of the time-averaged model)", t + h));
  }
  double power_end = 0.0;
  const auto [L_end, qdd_end] = wings.evaluate(t0 + span, w, true, &power_end);
  add(t0 + span, with_wing_qdd(L_end, qdd_end), 0.5);
  avg.drive_power += 0.5 * power_end;
  const double s = 1.0 / steps;
  avg.drive_power *= s;
  avg.force_0 *= s;
  avg.moment_b *= s;
  avg.added_mass *= s;
  avg.loads = s * avg.loads;
  return avg;
}

Vec6 averaged_body_accelerations(const FlightModel& fm, const FullState& s, const AveragedLoads& avg) {
  const MavModel& m = fm.vehicle;
  const BodyChart& c = s.chart;
  const Vec3 omega = c.G * s.qd.segment<3>(kPhiB);
  const Mat3& J = m.body.inertia;
  Mat6 M = avg.added_mass;  // (3.38a) with the averaged added mass (3.54)
  M.topLeftCorner<3, 3>() += m.body.mass * Mat3::Identity();
  M.bottomRightCorner<3, 3>() += c.G.transpose() * J * c.G;
  Vec3 f = avg.force_0, tau = avg.moment_b;
  if (fm.ground) {
    const auto [fg, tg] = ground_loads(*fm.ground, s.q.head<3>(), c.R_b);
    f += fg;
    tau += tg;
  }
  Vec6 h;  // (3.38b,c), (3.41)
  h.head<3>() = m.body.mass * m.gravity * Vec3::UnitX() - f;
  h.tail<3>() = c.G.transpose() * (J * c.G_dot_rate + omega.cross(J * omega) - tau);
  return M.partialPivLu().solve(-h);
}

namespace {

// The outer step's body equations with the averages held: state [r_b, ρ, ṙ_b, ρ̇].
struct AveragedBody {
  using State = std::array<double, 12>;
  const FlightModel& model;
  const FlightDynamics& dyn;  // for the chart (Euler set in use) and the flaps
  const FlightDynamics::State& frame;  // the 16-entry state whose body part is replaced
  const AveragedLoads& avg;
  State rhs(double t, const State& y) const {
    FlightDynamics::State full = frame;
    for (int a = 0; a < 6; ++a) {
      full[a] = y[a];
      full[8 + a] = y[6 + a];
    }
    const Vec6 acc = averaged_body_accelerations(model, dyn.full_state(t, full), avg);
    State d;
    for (int a = 0; a < 6; ++a) {
      d[a] = y[6 + a];
      d[6 + a] = acc[a];
    }
    return d;
  }
};

}  // namespace

void simulate_time_averaged(const FlightModel& model, const Vec10& q0, const Vec10& qd0,
                            double t_end, const std::function<void(const FlightSample&)>& sink,
                            const integrate::ProgressFn& progress) {
  const TimeAveraging& ta = model.averaging;
  const double f = flap_frequency(model);
  if (!(f > 0)) throw SimulationError("the time-averaged model needs a periodic flapping profile");
  if (ta.outer_periods < 1 || ta.inner_steps < 1)
    throw SimulationError("the time-averaged model needs at least one period and one inner step");
  const double dt_out = ta.outer_periods / f;
  const long n_out = static_cast<long>(std::floor(t_end / dt_out + 1e-9));
  if (n_out < 1)
    throw SimulationError(fmt::format("time.end = {:g} s is shorter than one outer step ({:g} s)",
                                      t_end, dt_out));
  FlightDynamics dyn(model);  // keeps the Euler set in use and the controller
  FlightDynamics::State y = initial_state(q0, qd0);
  Vec10 qdd_body = Vec10::Zero();
  for (long n = 0;; ++n) {
    const double t = static_cast<double>(n) * dt_out;
    const FullState body = dyn.full_state(t, y);
    const FrozenBodyWings wings(model, dyn.commander(), body, qdd_body, ta.wing_update);
    const FrozenBodyWings::State w0 = {y[6], y[7], y[14], y[15]};
    FrozenBodyWings::State w = w0;
    const AveragedLoads avg = inner_loop(wings, t, dt_out, ta.inner_steps, ta.inner_scheme, w);
    const Vec6 acc = averaged_body_accelerations(model, body, avg);
    if (sink) {
      FlightSample s;
      s.t = t;
      const FullState fs = wings.full_state(t, w0);
      const Kinematics k = kinematics(model.vehicle, fs.q, fs.qd, fs.chart);
      const FlightLoads L0 = wings.load(t, w0);
      s.qdd = wings.accelerations(t, w0, L0);  // wing pitch: instantaneous at t
      s.qdd.head<6>() = acc;                     // body: the averaged model's
      Mat10 M;
      Vec10 h;
      total_equations(model, fs, k, L0, Vec10::Zero(), M, h);
      for (int i = 0; i < 2; ++i) s.drive_torque[i] = M.row(flap_index(i)).dot(s.qdd) + h[flap_index(i)];
      s.q = fs.q;
      s.qd = fs.qd;
      set_output_attitude(s, k.R_b, k.omega_b);
      s.kinetic = kinetic_energy(model.vehicle, k, fs.qd);
      s.potential = potential_energy(model.vehicle, k, fs.q);
      s.momenta = momenta(model.vehicle, k, fs.q, fs.qd);
      s.loads = avg.loads;
      s.total = avg.loads.loads;  // period averages (their q̈ part is in ⟨M_a⟩)
      s.mean_drive_power = avg.drive_power;
      const auto& ctrl = dyn.commander().controller();
      for (int i = 0; i < 2; ++i) {
        s.amplitude[i] = ctrl ? ctrl->amplitude(i) : 0.0;
        s.bias[i] = ctrl ? ctrl->bias(i) : 0.0;
      }
      sink(s);
    }
    if (n == n_out) break;
    AveragedBody sys{model, dyn, y, avg};
    AveragedBody::State yb;
    for (int a = 0; a < 6; ++a) yb[a] = y[a], yb[6 + a] = y[8 + a];
    integrate::rk4_step(sys, t, yb, dt_out);
    for (int a = 0; a < 6; ++a) y[a] = yb[a], y[8 + a] = yb[6 + a];
    y[6] = w[0], y[7] = w[1], y[14] = w[2], y[15] = w[3];  // the inner loop seeds the next one
    for (double v : y)
      if (!std::isfinite(v))
        throw SimulationError(fmt::format("the solution became non-finite at t = {:.6g} s", t + dt_out));
    dyn.after_step(t + dt_out, y);  // Euler-set switching, controller sampling
    // Model 2's body accelerations for the next inner loop, in the chart now in use.
    qdd_body.head<6>() = averaged_body_accelerations(model, dyn.full_state(t + dt_out, y), avg);
    if (progress) progress(t + dt_out);
  }
}

}  // namespace flapsim::mav
