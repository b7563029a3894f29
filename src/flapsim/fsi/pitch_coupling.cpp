#include "flapsim/fsi/pitch_coupling.hpp"

#include <cmath>

#include <fmt/format.h>

#include "flapsim/core/error.hpp"
#include "flapsim/core/stopwatch.hpp"

namespace flapsim::fsi {

// The pitch ODE in the form integrate::extrapolated_rk4_step takes: load(t_n, y_n) is the flow's
// moment at the start of the step, derivative() the pitch equation for a given moment.
struct PitchCoupling::Rk4System {
  using State = std::array<double, 2>;
  using Load = double;
  const PitchingBody& body;
  double moment_now;
  Load load(double, const State&) const { return moment_now; }
  State derivative(double t, const State& y, Load moment) const {
    return {y[1], body.pitch_acceleration(t, PitchState{y[0], y[1]}, moment)};
  }
};

PitchCoupling::PitchCoupling(const PitchingBody& body, CouplingSettings settings, cfd::FlowSimulation& sim,
                             int wing_block, std::vector<std::string> wing_parts, PitchState initial)
    : body_(body), settings_(settings), sim_(sim), block_(wing_block), parts_(std::move(wing_parts)) {
  if (!(body.pitch_inertia() > 0.0)) throw ConfigError("pitching body: the pitch inertia must be positive");
  if (settings_.extrapolation_samples < 1 || settings_.extrapolation_order < 0)
    throw ConfigError("coupling: extrapolation needs samples >= 1 and order >= 0");
  history_.order = settings_.extrapolation_order;
  history_.samples = settings_.extrapolation_samples;
  current_.time = sim.time();
  current_.state = initial;
  if (const auto p = body.prescribed_pitch(current_.time)) current_.state = {p->value, p->rate};
  measure(current_, hinge_loads(current_.time));
}

// Loads on the body at its current placement, moments about its hinge point.
cfd::Loads PitchCoupling::hinge_loads(double t) const { return sim_.loads(parts_, body_.moment_point(t)); }

void PitchCoupling::measure(CoupledStep& s, const cfd::Loads& l) const {
  s.moment_fluid = body_.hinge_moment(s.time, s.state.theta, l.moment);
  s.moment_0 = l.moment;
  s.force_fluid = l.total();
  const auto p = body_.prescribed_pitch(s.time);
  s.theta_ddot = p ? p->accel : body_.pitch_acceleration(s.time, s.state, s.moment_fluid);
}

PitchState PitchCoupling::implicit_step(double t_new, double dt, double moment) const {
  // BDF2: v' = (3 x' - 4 x + x_) / 2dt for both θ and θ̇ (implicit Euler: v' = (x' - x) / dt);
  // the pitch equation at t_new is solved for θ' by the secant method (it is linear in θ' but
  // for the hinge-acceleration term's R(θ')).
  const PitchState& y = current_.state;
  const bool bdf2 = has_previous_ && sim_.flow_case().model.discretisation.time == cfd::fvm::TimeScheme::bdf2;
  const auto rate = [&](double x_new, double x, double x_old) {
    return bdf2 ? (3.0 * x_new - 4.0 * x + x_old) / (2.0 * dt) : (x_new - x) / dt;
  };
  const auto residual = [&](double th) {
    const double thd = rate(th, y.theta, previous_.theta);
    const double thdd = rate(thd, y.theta_dot, previous_.theta_dot);
    return thdd - body_.pitch_acceleration(t_new, PitchState{th, thd}, moment);
  };
  double x0 = y.theta + dt * y.theta_dot, x1 = x0 + 1e-6 + 1e-6 * std::abs(x0);
  double f0 = residual(x0), f1 = residual(x1);
  for (int it = 0; it < 50 && f1 != 0.0 && f1 != f0; ++it) {
    const double x2 = x1 - f1 * (x1 - x0) / (f1 - f0);
    x0 = x1, f0 = f1;
    x1 = x2, f1 = residual(x1);
    if (std::abs(x1 - x0) <= 1e-15 * (1.0 + std::abs(x1))) break;
  }
  return {x1, rate(x1, y.theta, previous_.theta)};
}

CoupledStep PitchCoupling::step(double dt) {
  const auto wall0 = SteadyClock::now();
  const double t = current_.time, t_new = t + dt;
  CoupledStep next;
  next.time = t_new;
  double flow_seconds = 0.0;
  cfd::Loads loads;  // on the body at t_new, after the (last) flow step
  auto advance_flow = [&](double theta) {
    const cfd::BlockPose pose{block_, body_.pose(t_new, theta)};
    next.flow = sim_.advance(t_new, std::span<const cfd::BlockPose>(&pose, 1));
    flow_seconds += next.flow.flow_seconds;
    loads = hinge_loads(t_new);
  };
  auto check = [&](double theta, const char* what) {
    if (!std::isfinite(theta) || std::abs(theta) > settings_.divergence_angle) {
      // Both usual causes, with the last flow step's convergence to tell them apart: once the
      // motion is violent no flow step converges, so it cannot decide alone.
      const cfd::fvm::IterationReport& f = current_.flow.flow;
      throw SimulationError(fmt::format(
          "coupled pitch diverged at t = {:.6g} s: theta = {:.4g} rad ({}; |theta| limit {} rad); the last flow step "
          "{} (continuity residual {:.3g} after {} outer iterations). A fluid added inertia larger than the "
          "structure's makes the staggered scheme unstable (Sec. 2.3.6): use coupling.scheme: strong; flow steps that "
          "do not converge give wrong hinge moments: raise flow.solver.outer_iterations",
          t_new, theta, what, settings_.divergence_angle, f.converged ? "converged" : "did not converge",
          f.continuity_residual, f.outer_iterations));
    }
  };

  if (const auto p = body_.prescribed_pitch(t_new)) {  // active mode: the flow only reports
    next.state = {p->value, p->rate};
    advance_flow(p->value);
  } else {
    // Predictor: RK4 with the moment extrapolated from the samples up to t_n (Eq. 3.43).
    Rk4System sys{body_, current_.moment_fluid};
    Rk4System::State y{current_.state.theta, current_.state.theta_dot};
    integrate::extrapolated_rk4_step(sys, t, y, dt, history_);
    next.state = {y[0], y[1]};
    body_.project(next.state);
    check(next.state.theta, "predictor");
    if (settings_.scheme == CouplingScheme::staggered) {
      advance_flow(next.state.theta);
    } else {
      const cfd::FlowSimulation::Snapshot start = sim_.save();
      double theta_flow = next.state.theta, r_prev = 0.0, omega = settings_.initial_relaxation;
      bool converged = false;
      for (int k = 0; k < settings_.max_subiterations; ++k) {
        if (k > 0) sim_.restore(start);
        advance_flow(theta_flow);
        next.subiterations = k + 1;
        PitchState s = implicit_step(t_new, dt, body_.hinge_moment(t_new, theta_flow, loads.moment));
        body_.project(s);
        check(s.theta, fmt::format("sub-iteration {}", k + 1).c_str());
        const double r = s.theta - theta_flow;
        next.state = s;
        next.residual = std::abs(r);
        if (std::abs(r) <= settings_.tolerance) {
          converged = true;
          break;
        }
        // Aitken's Δ² update of the relaxation factor (scalar interface).
        if (k > 0 && r != r_prev) omega = -omega * r_prev / (r - r_prev);
        theta_flow += omega * r;
        r_prev = r;
      }
      if (!converged)
        throw SimulationError(fmt::format(
            "coupling sub-iterations did not converge at t = {:.6g} s: |theta_structure - theta_flow| = {:.3g} rad "
            "after {} sub-iterations (tolerance {:.3g} rad); raise coupling.max_subiterations or reduce the time step",
            t_new, next.residual, next.subiterations, settings_.tolerance));
      next.state.theta = theta_flow;  // the pitch the flow was computed with (within the tolerance)
    }
  }
  measure(next, loads);
  previous_ = current_.state;
  has_previous_ = true;
  current_ = next;
  const double wall = seconds_since(wall0);
  current_.flow.flow_seconds = flow_seconds;
  current_.coupling_seconds = wall - flow_seconds;
  return current_;
}

PitchCoupling::Restart PitchCoupling::restart_data() const {
  Restart r;
  r.time = current_.time;
  r.state = current_.state;
  r.previous = previous_;
  r.has_previous = has_previous_;
  r.history_t.assign(history_.t.begin(), history_.t.end());
  r.history_moment.assign(history_.loads.begin(), history_.loads.end());
  return r;
}

void PitchCoupling::resume(const Restart& r) {
  if (r.time != sim_.time())
    throw ConfigError(fmt::format("coupling resumed at t = {} s with the flow at t = {} s", r.time, sim_.time()));
  if (r.history_t.size() != r.history_moment.size())
    throw ConfigError("coupling restart data: moment samples and their times differ in number");
  current_ = CoupledStep{};
  current_.time = r.time;
  current_.state = r.state;
  measure(current_, hinge_loads(current_.time));
  previous_ = r.previous;
  has_previous_ = r.has_previous;
  history_.clear();
  for (std::size_t i = 0; i < r.history_t.size(); ++i) history_.push(r.history_t[i], r.history_moment[i]);
}

}  // namespace flapsim::fsi
