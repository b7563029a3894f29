#include "flapsim/fsi/io/fsi_run.hpp"

#include "flapsim/fsi/section_qs.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>

#include <fmt/format.h>

#include "flapsim/cfd/fvm/forces.hpp"
#include "flapsim/cfd/io/flow_fields.hpp"
#include "flapsim/core/error.hpp"
#include "flapsim/core/stopwatch.hpp"
#include "flapsim/io/csv_recorder.hpp"
#include "flapsim/io/run_directory.hpp"

namespace flapsim::fsi::io {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {


// Trapezoidal mean of y over the samples with t >= t0.
double window_mean(const std::vector<double>& t, const std::vector<double>& y, double t0) {
  double area = 0.0, span = 0.0;
  for (std::size_t i = 1; i < t.size(); ++i) {
    if (t[i - 1] < t0 - 1e-12 * std::abs(t0)) continue;
    const double h = t[i] - t[i - 1];
    area += 0.5 * h * (y[i] + y[i - 1]);
    span += h;
  }
  return span > 0.0 ? area / span : NAN;
}

const std::vector<std::string> kColumns = {
    "t[s]", "phi[rad]", "phi_dot[rad/s]", "x_hinge[m]", "y_hinge[m]", "theta[rad]", "theta_dot[rad/s]",
    "theta_ddot[rad/s^2]", "lift[N/m]", "drag[N/m]", "force_x[N/m]", "force_y[N/m]", "tau_hinge[N*m/m]",
    "tau_actuator[N*m/m]", "hinge_force_x[N/m]", "hinge_force_y[N/m]", "drive_force[N/m]", "power[W/m]",
    "subiterations[1]", "coupling_residual[rad]"};
const std::vector<std::string> kQsColumns = {"qs_lift[N/m]", "qs_drag[N/m]", "qs_tau_hinge[N*m/m]", "qs_alpha[rad]"};

// What the cycle averages need of every recorded step.
struct SectionHistory {
  std::vector<double> t, lift, drag, power, theta, moment;
  std::vector<double> qs_lift, qs_drag, qs_moment;  // with `qs:` only
};

std::pair<double, double> lift_drag(const Vec3& force, const Vec3& e_stroke, double phi_rate) {
  const LiftDragAxes a = lift_drag_axes(e_stroke, phi_rate);
  return {force.dot(a.lift), force.dot(a.drag)};
}

// The CSV files of a coupled run and the history of what they hold.
class SectionRecorder {
 public:
  SectionRecorder(const std::string& dir, const FsiCase& c)
      : c_(c),
        series_(dir + "/timeseries.csv", columns(c)),
        forces_(dir + "/forces.csv", force_columns(c)),
        residuals_(dir + "/residuals.csv",
                   {"step[1]", "time[s]", "subiterations[1]", "outer_iterations[1]", "momentum_x[1]",
                    "momentum_y[1]", "continuity[1]", "divergence_rms[1/s]", "pressure_linear_iterations[1]",
                    "flow_time[s]", "coupling_time[s]"}) {}

  void record(const CoupledStep& s, const cfd::FlowSimulation& sim) {
    const SectionModel& m = c_.section;
    const HingeMotion h = hinge_motion(m, s.time);
    const control::AngleSample phi = m.stroke_radius > 0.0 ? m.flap.evaluate(s.time) : control::AngleSample{};
    const auto [lift, drag] = lift_drag(s.force_fluid, m.stroke_direction, phi.rate);
    const Vec3 fh = hinge_force(m, s.time, s.state, s.theta_ddot, s.force_fluid);
    const double power = fh.dot(h.velocity);
    const double actuator = pitch_actuator_moment(m, s.time, s.state, s.theta_ddot, s.moment_fluid);
    row_ = {s.time, phi.value, phi.rate, h.position.x(), h.position.y(), s.state.theta, s.state.theta_dot,
            s.theta_ddot, lift, drag, s.force_fluid.x(), s.force_fluid.y(), s.moment_fluid, actuator, fh.x(), fh.y(),
            fh.dot(m.stroke_direction), power, static_cast<double>(s.subiterations), s.residual};
    if (c_.qs) {
      // The QS loads along this run's own motion (its θ, θ̇ and θ̈), side by side.
      const SectionQsLoads q = section_qs_loads(*c_.qs, m, s.time, s.state, s.theta_ddot);
      const auto [q_lift, q_drag] = lift_drag(q.force_0, m.stroke_direction, phi.rate);
      row_.insert(row_.end(), {q_lift, q_drag, q.moment_hinge, q.alpha});
      h_.qs_lift.push_back(q_lift);
      h_.qs_drag.push_back(q_drag);
      h_.qs_moment.push_back(q.moment_hinge);
    }
    series_.write(row_);
    row_ = {s.time};
    for (const auto& p : c_.wing_parts) {
      const cfd::Loads l = sim.loads(p, h.position);
      row_.insert(row_.end(), {l.pressure.x(), l.pressure.y(), l.viscous.x(), l.viscous.y(), l.moment.z()});
    }
    forces_.write(row_);
    h_.t.push_back(s.time);
    h_.lift.push_back(lift);
    h_.drag.push_back(drag);
    h_.power.push_back(power);
    h_.theta.push_back(s.state.theta);
    h_.moment.push_back(s.moment_fluid);
  }

  void residual(long step, const CoupledStep& s) {
    const auto& r = s.flow.flow;
    residuals_.write({static_cast<double>(step), s.time, static_cast<double>(s.subiterations),
                      static_cast<double>(r.outer_iterations), r.momentum_residual[0], r.momentum_residual[1],
                      r.continuity_residual, r.divergence_rms, static_cast<double>(r.pressure_iterations),
                      s.flow.flow_seconds, s.coupling_seconds});
  }

  void flush() {
    series_.flush();
    forces_.flush();
    residuals_.flush();
  }
  const SectionHistory& history() const { return h_; }

 private:
  static std::vector<std::string> columns(const FsiCase& c) {
    std::vector<std::string> cols = kColumns;
    if (c.qs) cols.insert(cols.end(), kQsColumns.begin(), kQsColumns.end());
    return cols;
  }
  static std::vector<std::string> force_columns(const FsiCase& c) {
    std::vector<std::string> cols = {"t[s]"};
    for (const auto& p : c.wing_parts)
      for (const char* q : {"pressure_fx[N/m]", "pressure_fy[N/m]", "viscous_fx[N/m]", "viscous_fy[N/m]", "mz_hinge[N*m/m]"})
        cols.push_back(fmt::format("{}_{}", p, q));
    return cols;
  }

  const FsiCase& c_;
  flapsim::io::CsvRecorder series_, forces_, residuals_;
  SectionHistory h_;
  std::vector<double> row_;
};

// Cycle averages over the whole cycles after skip_cycles, QS against CFD, and the pitch's own
// oscillation frequency (free decay: from its zero crossings about the rest angle).
nlohmann::json cycle_results(const FsiCase& c, const SectionHistory& h, double t0, double t_end) {
  nlohmann::json j = nlohmann::json::object();
  const double period = c.frequency > 0.0 ? 1.0 / c.frequency : 0.0;
  if (period > 0.0) {
    const double cycles = std::floor((t_end - t0) / period + 1e-9) - c.skip_cycles;
    if (cycles >= 1.0) {
      const double w0 = t_end - cycles * period;
      const auto in_window = [&](std::size_t i) { return h.t[i] >= w0 - 1e-12; };
      j["averaging_window[s]"] = {w0, t_end};
      j["averaged_cycles"] = cycles;
      const double lift = window_mean(h.t, h.lift, w0), drag = window_mean(h.t, h.drag, w0);
      j["mean_lift[N/m]"] = lift;
      j["mean_drag[N/m]"] = drag;
      j["mean_power[W/m]"] = window_mean(h.t, h.power, w0);
      double lo = INFINITY, hi = -INFINITY;
      for (std::size_t i = 0; i < h.t.size(); ++i)
        if (in_window(i)) lo = std::min(lo, h.theta[i]), hi = std::max(hi, h.theta[i]);
      j["pitch_amplitude[rad]"] = 0.5 * (hi - lo);
      j["pitch_mean[rad]"] = 0.5 * (hi + lo);
      if (c.qs) {
        const double ql = window_mean(h.t, h.qs_lift, w0), qd = window_mean(h.t, h.qs_drag, w0);
        j["qs_mean_lift[N/m]"] = ql;
        j["qs_mean_drag[N/m]"] = qd;
        j["qs_minus_cfd_mean_lift[%]"] = 100.0 * (ql / lift - 1.0);
        j["qs_minus_cfd_mean_drag[%]"] = 100.0 * (qd / drag - 1.0);
        double m2 = 0.0, d2 = 0.0;
        for (std::size_t i = 0; i < h.t.size(); ++i)
          if (in_window(i)) {
            m2 += h.moment[i] * h.moment[i];
            d2 += (h.qs_moment[i] - h.moment[i]) * (h.qs_moment[i] - h.moment[i]);
          }
        if (m2 > 0.0) j["qs_hinge_moment_rms_difference[%]"] = 100.0 * std::sqrt(d2 / m2);
      }
    }
  }
  std::vector<double> theta_rel(h.theta.size());
  for (std::size_t i = 0; i < h.theta.size(); ++i) theta_rel[i] = h.theta[i] - c.section.rest_angle;
  const double f = cfd::fvm::dominant_frequency(h.t, theta_rel);
  if (f > 0.0) j["pitch_frequency[Hz]"] = f;
  return j;
}

}  // namespace

nlohmann::json run_fsi_case(const FsiCase& c, const std::string& dir, const FsiProgress& progress) {
  const auto wall_start = Clock::now();
  flapsim::io::prepare_run_directory(dir, c.file);
  std::error_code ec;
  fs::create_directories(fs::path(dir) / "fields", ec);
  if (ec) throw IoError(fmt::format("{}: cannot create the fields folder: {}", dir, ec.message()));
  auto summary_of = [&](const std::string& status, const std::string& message) {
    return flapsim::io::summary_head("fsi", status, message, c.file, c.overrides, c.resolved.values, c.name,
                                     c.resolved.units, seconds_since(wall_start));
  };
  flapsim::io::write_summary(dir, summary_of("running", ""));

  const double t0 = c.flow.start_time;
  SectionState init = c.initial;
  if (c.section.pitch) init = {c.section.pitch->evaluate(t0).value, c.section.pitch->evaluate(t0).rate};
  int block = -1;
  for (std::size_t b = 0; b < c.flow.blocks.size(); ++b)
    if (c.flow.blocks[b].name == c.wing_block) block = static_cast<int>(b);
  const cfd::BlockPose initial_pose{block, section_pose(c.section, t0, init.theta)};
  // Building the flow (meshes, assembly, the first loads) can fail too: the summary says so.
  std::unique_ptr<cfd::FlowSimulation> sim_ptr;
  std::unique_ptr<SectionCoupling> coupling_ptr;
  try {
    sim_ptr = std::make_unique<cfd::FlowSimulation>(c.flow, std::vector<std::string>{c.wing_block},
                                                    std::span<const cfd::BlockPose>(&initial_pose, 1));
    coupling_ptr = std::make_unique<SectionCoupling>(c.section, c.coupling, *sim_ptr, block, c.wing_parts, init);
  } catch (const Error& e) {
    flapsim::io::write_summary(dir, summary_of("failed", e.what()));
    throw;
  }
  cfd::FlowSimulation& sim = *sim_ptr;
  SectionCoupling& coupling = *coupling_ptr;

  SectionRecorder recorder(dir, c);
  cfd::io::FlowFieldWriter fields(dir, sim);
  const long n_steps = std::lround((c.end_time - t0) / c.time_step);
  const double period = c.frequency > 0.0 ? 1.0 / c.frequency : 0.0;
  long step = 0;
  double flow_total = 0.0, coupling_total = 0.0;
  long subiterations_total = 0;
  long steps_not_converged = 0;
  auto finish = [&](const std::string& status, const std::string& message) {
    recorder.flush();
    nlohmann::json s = summary_of(status, message);
    nlohmann::json& r = s["results"] = cycle_results(c, recorder.history(), t0, coupling.current().time);
    r["steps"] = step;
    r["time[s]"] = coupling.current().time;
    r["steps_not_converged"] = steps_not_converged;  // outer iterations stopped at the cap
    r["subiterations_mean"] = step > 0 ? static_cast<double>(subiterations_total) / static_cast<double>(step) : 0.0;
    r["time_flow_s"] = flow_total;
    r["time_coupling_s"] = coupling_total;
    if (flow_total + coupling_total > 0.0) r["coupling_fraction"] = coupling_total / (flow_total + coupling_total);
    r["cells"] = sim.mesh().n_cells();
    flapsim::io::write_summary(dir, s);
    return s;
  };

  fields.write(0, t0);
  recorder.record(coupling.current(), sim);
  try {
    for (step = 1; step <= n_steps; ++step) {
      const CoupledStep& s = coupling.step(c.time_step);
      flow_total += s.flow.flow_seconds;
      coupling_total += s.coupling_seconds;
      subiterations_total += s.subiterations;
      if (!s.flow.flow.converged) ++steps_not_converged;
      recorder.record(s, sim);
      recorder.residual(step, s);
      if ((c.output_every > 0 && step % c.output_every == 0) || step == n_steps) fields.write(step, s.time);
      if (progress) {
        const double elapsed = seconds_since(wall_start);
        const double left = elapsed / static_cast<double>(step) * static_cast<double>(n_steps - step);
        progress(fmt::format("step {:6d}/{}  t = {:.6g} s{}  pitch {:8.3f} deg  sub-it {:2d}  outer {:3d}  "
                             "continuity {:.2e}  left {:.0f} s",
                             step, n_steps, s.time,
                             period > 0.0 ? fmt::format("  cycle {:.2f}", (s.time - t0) / period) : std::string(),
                             s.state.theta * 180.0 / M_PI, s.subiterations, s.flow.flow.outer_iterations,
                             s.flow.flow.continuity_residual, left));
      }
    }
    --step;
  } catch (const Error& e) {
    --step;
    try {
      fields.write(step + 1, sim.time());  // the last fields (finite: the solver keeps the last finite iterate)
    } catch (const Error&) {
    }
    finish("failed", e.what());
    throw;
  }
  return finish("ok", "");
}

}  // namespace flapsim::fsi::io
