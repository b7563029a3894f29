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

  std::vector<std::string> columns = kColumns;
  if (c.qs)
    for (const char* col : {"qs_lift[N/m]", "qs_drag[N/m]", "qs_tau_hinge[N*m/m]", "qs_alpha[rad]"}) columns.push_back(col);
  flapsim::io::CsvRecorder series(dir + "/timeseries.csv", columns);
  std::vector<std::string> force_columns = {"t[s]"};
  for (const auto& p : c.wing_parts)
  {
    for (const char* q : {"pressure_fx[N/m]", "pressure_fy[N/m]", "viscous_fx[N/m]", "viscous_fy[N/m]", "mz_hinge[N*m/m]"})
      force_columns.push_back(fmt::format("{}_{}", p, q));
  }
  flapsim::io::CsvRecorder forces(dir + "/forces.csv", force_columns);
  flapsim::io::CsvRecorder residuals(
      dir + "/residuals.csv",
      {"step[1]", "time[s]", "subiterations[1]", "outer_iterations[1]", "momentum_x[1]", "momentum_y[1]",
       "continuity[1]", "divergence_rms[1/s]", "pressure_linear_iterations[1]", "flow_time[s]", "coupling_time[s]"});
  cfd::io::FlowFieldWriter fields(dir, sim);

  std::vector<double> t_hist, lift_hist, drag_hist, power_hist, theta_hist, theta_rel;
  std::vector<double> qs_lift_hist, qs_drag_hist, qs_moment_hist, moment_hist;
  std::vector<double> row;
  auto record = [&](const CoupledStep& s) {
    const HingeMotion h = hinge_motion(c.section, s.time);
    const control::AngleSample phi = c.section.stroke_radius > 0.0 ? c.section.flap.evaluate(s.time) : control::AngleSample{};
    const Vec3 e = c.section.stroke_direction;
    const Vec3 e_lift(-e.y(), e.x(), 0.0);  // the stroke direction turned +90 deg
    const double lift = s.force_fluid.dot(e_lift);
    // Drag opposes the stroke velocity (zero at rest).
    const double drag = phi.rate == 0.0 ? 0.0 : -s.force_fluid.dot(e) * (phi.rate > 0.0 ? 1.0 : -1.0);
    const Vec3 fh = hinge_force(c.section, s.time, s.state, s.theta_ddot, s.force_fluid);
    const double power = fh.dot(h.velocity);
    const double actuator = pitch_actuator_moment(c.section, s.time, s.state, s.theta_ddot, s.moment_fluid);
    row = {s.time, phi.value, phi.rate, h.position.x(), h.position.y(), s.state.theta, s.state.theta_dot, s.theta_ddot,
           lift, drag, s.force_fluid.x(), s.force_fluid.y(), s.moment_fluid, actuator, fh.x(), fh.y(), fh.dot(e),
           power, static_cast<double>(s.subiterations), s.residual};
    if (c.qs) {
      // The QS loads along this run's own motion (its θ, θ̇ and θ̈), side by side.
      const SectionQsLoads q = section_qs_loads(*c.qs, c.section, s.time, s.state, s.theta_ddot);
      const double q_lift = q.force_0.dot(e_lift);
      const double q_drag = phi.rate == 0.0 ? 0.0 : -q.force_0.dot(e) * (phi.rate > 0.0 ? 1.0 : -1.0);
      row.insert(row.end(), {q_lift, q_drag, q.moment_hinge, q.alpha});
      qs_lift_hist.push_back(q_lift);
      qs_drag_hist.push_back(q_drag);
      qs_moment_hist.push_back(q.moment_hinge);
      moment_hist.push_back(s.moment_fluid);
    }
    series.write(row);
    row = {s.time};
    for (const auto& p : c.wing_parts) {
      const cfd::Loads l = sim.loads(p, h.position);
      row.insert(row.end(), {l.pressure.x(), l.pressure.y(), l.viscous.x(), l.viscous.y(), l.moment.z()});
    }
    forces.write(row);
    t_hist.push_back(s.time);
    lift_hist.push_back(lift);
    drag_hist.push_back(drag);
    power_hist.push_back(power);
    theta_hist.push_back(s.state.theta);
    theta_rel.push_back(s.state.theta - c.section.rest_angle);
  };

  const long n_steps = std::lround((c.end_time - t0) / c.time_step);
  const double period = c.frequency > 0.0 ? 1.0 / c.frequency : 0.0;
  long step = 0;
  double flow_total = 0.0, coupling_total = 0.0;
  long subiterations_total = 0;
  auto write_residual = [&](const CoupledStep& s) {
    const auto& r = s.flow.flow;
    residuals.write({static_cast<double>(step), s.time, static_cast<double>(s.subiterations),
                     static_cast<double>(r.outer_iterations), r.momentum_residual[0], r.momentum_residual[1],
                     r.continuity_residual, r.divergence_rms, static_cast<double>(r.pressure_iterations),
                     s.flow.flow_seconds, s.coupling_seconds});
  };
  auto results = [&]() {
    nlohmann::json j;
    j["steps"] = step;
    j["time[s]"] = coupling.current().time;
    j["subiterations_mean"] = step > 0 ? static_cast<double>(subiterations_total) / static_cast<double>(step) : 0.0;
    j["time_flow_s"] = flow_total;
    j["time_coupling_s"] = coupling_total;
    if (flow_total + coupling_total > 0.0) j["coupling_fraction"] = coupling_total / (flow_total + coupling_total);
    j["cells"] = sim.mesh().n_cells();
    // Cycle averages over whole cycles after skip_cycles.
    if (period > 0.0) {
      const double t_end = coupling.current().time;
      const double cycles = std::floor((t_end - t0) / period + 1e-9) - c.skip_cycles;
      if (cycles >= 1.0) {
        const double w0 = t_end - cycles * period;
        j["averaging_window[s]"] = {w0, t_end};
        j["averaged_cycles"] = cycles;
        j["mean_lift[N/m]"] = window_mean(t_hist, lift_hist, w0);
        j["mean_drag[N/m]"] = window_mean(t_hist, drag_hist, w0);
        j["mean_power[W/m]"] = window_mean(t_hist, power_hist, w0);
        double lo = INFINITY, hi = -INFINITY;
        for (std::size_t i = 0; i < t_hist.size(); ++i)
          if (t_hist[i] >= w0 - 1e-12) lo = std::min(lo, theta_hist[i]), hi = std::max(hi, theta_hist[i]);
        j["pitch_amplitude[rad]"] = 0.5 * (hi - lo);
        j["pitch_mean[rad]"] = 0.5 * (hi + lo);
        if (c.qs) {
          // QS along the same motion, and how far it is from the flow (QS - CFD).
          const double ql = window_mean(t_hist, qs_lift_hist, w0), qd = window_mean(t_hist, qs_drag_hist, w0);
          j["qs_mean_lift[N/m]"] = ql;
          j["qs_mean_drag[N/m]"] = qd;
          j["qs_minus_cfd_mean_lift[%]"] = 100.0 * (ql / j["mean_lift[N/m]"].get<double>() - 1.0);
          j["qs_minus_cfd_mean_drag[%]"] = 100.0 * (qd / j["mean_drag[N/m]"].get<double>() - 1.0);
          double m_rms = 0.0, d_rms = 0.0;
          long n = 0;
          for (std::size_t i = 0; i < t_hist.size(); ++i)
            if (t_hist[i] >= w0 - 1e-12) {
              m_rms += moment_hist[i] * moment_hist[i];
              d_rms += (qs_moment_hist[i] - moment_hist[i]) * (qs_moment_hist[i] - moment_hist[i]);
              ++n;
            }
          if (n > 0 && m_rms > 0.0) j["qs_hinge_moment_rms_difference[%]"] = 100.0 * std::sqrt(d_rms / m_rms);
        }
      }
    }
    // The pitch's own oscillation (free decay): from its zero crossings about the rest angle.
    const double f = cfd::fvm::dominant_frequency(t_hist, theta_rel);
    if (f > 0.0) j["pitch_frequency[Hz]"] = f;
    return j;
  };
  auto finish = [&](const std::string& status, const std::string& message) {
    nlohmann::json s = summary_of(status, message);
    s["results"] = results();
    flapsim::io::write_summary(dir, s);
    return s;
  };

  fields.write(0, t0);
  record(coupling.current());
  try {
    for (step = 1; step <= n_steps; ++step) {
      const CoupledStep& s = coupling.step(c.time_step);
      flow_total += s.flow.flow_seconds;
      coupling_total += s.coupling_seconds;
      subiterations_total += s.subiterations;
      record(s);
      write_residual(s);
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
    series.flush();
    forces.flush();
    residuals.flush();
    try {
      fields.write(step + 1, sim.time());  // the last fields (finite: the solver keeps the last finite iterate)
    } catch (const Error&) {
    }
    finish("failed", e.what());
    throw;
  }
  series.flush();
  forces.flush();
  residuals.flush();
  return finish("ok", "");
}

}  // namespace flapsim::fsi::io
