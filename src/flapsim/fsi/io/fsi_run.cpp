#include "flapsim/fsi/io/fsi_run.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>

#include <fmt/format.h>

#include "flapsim/cfd/io/flow_fields.hpp"
#include "flapsim/core/error.hpp"
#include "flapsim/core/stopwatch.hpp"
#include "flapsim/fsi/io/fsi_recorder.hpp"
#include "flapsim/io/run_directory.hpp"

namespace flapsim::fsi::io {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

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
  // Building the body, the flow (meshes, assembly, the first loads) can fail too: the summary
  // says so.
  std::unique_ptr<PitchingBody> body;
  const WingBody* wing_body = nullptr;
  std::unique_ptr<cfd::FlowSimulation> sim_ptr;
  std::unique_ptr<PitchCoupling> coupling_ptr;
  try {
    if (c.wing) {
      auto w = std::make_unique<WingBody>(c.wing->model, c.placement);
      wing_body = w.get();
      body = std::move(w);
    } else {
      body = std::make_unique<SectionBody>(c.section);
    }
    PitchState init = c.initial;
    if (const auto p = body->prescribed_pitch(t0)) init = {p->value, p->rate};
    const int block = c.wing_block_index;
    const cfd::BlockPose initial_pose{block, body->pose(t0, init.theta)};
    sim_ptr = std::make_unique<cfd::FlowSimulation>(c.flow, std::vector<std::string>{c.wing_block},
                                                    std::span<const cfd::BlockPose>(&initial_pose, 1));
    coupling_ptr = std::make_unique<PitchCoupling>(*body, c.coupling, *sim_ptr, block, c.wing_parts, init);
  } catch (const Error& e) {
    flapsim::io::write_summary(dir, summary_of("failed", e.what()));
    throw;
  }
  cfd::FlowSimulation& sim = *sim_ptr;
  PitchCoupling& coupling = *coupling_ptr;

  const std::unique_ptr<FsiRecorder> recorder_ptr =
      wing_body ? make_wing_recorder(dir, c, *wing_body) : make_section_recorder(dir, c);
  FsiRecorder& recorder = *recorder_ptr;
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
    nlohmann::json& r = s["results"] = recorder.results();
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
