#include "flapsim/fsi/io/fsi_run.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>

#include <fmt/format.h>

#include "flapsim/cfd/io/flow_checkpoint.hpp"
#include "flapsim/cfd/io/flow_fields.hpp"
#include "flapsim/core/error.hpp"
#include "flapsim/core/stopwatch.hpp"
#include "flapsim/fsi/io/fsi_recorder.hpp"
#include "flapsim/io/interrupt.hpp"
#include "flapsim/io/run_directory.hpp"

namespace flapsim::fsi::io {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

constexpr const char* kCheckpoint = "checkpoint.h5";

struct Tallies {
  double flow_total = 0.0, coupling_total = 0.0, wall = 0.0;
  long subiterations_total = 0, steps_not_converged = 0;
};

void write_checkpoint(const fs::path& file, const FsiCase& c, long step, cfd::FlowSimulation& sim,
                      const PitchCoupling& coupling, FsiRecorder& recorder, const cfd::io::FlowFieldWriter& fields,
                      const Tallies& t) {
  cfd::io::CheckpointWriter out(file);
  cfd::io::write_restart(out, "flow", sim.restart_data());
  const PitchCoupling::Restart r = coupling.restart_data();
  const double structure[6] = {r.time, r.state.theta, r.state.theta_dot, r.previous.theta, r.previous.theta_dot,
                               r.has_previous ? 1.0 : 0.0};
  out.put("structure/state", std::span<const double>(structure, 6));
  out.put("structure/history_t", r.history_t);
  out.put("structure/history_moment", r.history_moment);
  recorder.save(out);
  cfd::io::write_run_identity(out, c.name, c.time_step, fields);
  const std::int64_t counters[3] = {step, t.subiterations_total, t.steps_not_converged};
  out.put("run/counters", std::span<const std::int64_t>(counters, 3));
  const double seconds[3] = {t.flow_total, t.coupling_total, t.wall};
  out.put("run/seconds", std::span<const double>(seconds, 3));
  out.commit();
}

// "step 10/30  t = ... s  cycle 0.08  pitch ... deg  sub-it 1  outer 12  continuity ...  left 3 s"
// (no cycle where `cycle` < 0: no flapping frequency).
std::string progress_line(long step, long n_steps, const CoupledStep& s, double cycle, double left) {
  return fmt::format("step {:6d}/{}  t = {:.6g} s{}  pitch {:8.3f} deg  sub-it {:2d}  outer {:3d}  "
                     "continuity {:.2e}  left {:.0f} s",
                     step, n_steps, s.time, cycle >= 0.0 ? fmt::format("  cycle {:.2f}", cycle) : std::string(),
                     s.state.theta * 180.0 / M_PI, s.subiterations, s.flow.flow.outer_iterations,
                     s.flow.flow.continuity_residual, left);
}

// The run's side of a restart (after resume_run_identity): the flow and the structure back at the
// checkpoint, the tallies; returns the step it was written at.
long resume(const cfd::io::CheckpointReader& in, cfd::FlowSimulation& sim, PitchCoupling& coupling, Tallies& t) {
  sim.resume(cfd::io::read_restart(in, "flow"));
  const auto s = in.doubles("structure/state");
  const auto counters = in.integers("run/counters");
  const auto seconds = in.doubles("run/seconds");
  if (s.size() != 6 || counters.size() != 3 || seconds.size() != 3)
    throw IoError(fmt::format("{}: the run's tallies are malformed", in.path().string()));
  PitchCoupling::Restart r;
  r.time = s[0];
  r.state = {s[1], s[2]};
  r.previous = {s[3], s[4]};
  r.has_previous = s[5] != 0.0;
  r.history_t = in.doubles("structure/history_t");
  r.history_moment = in.doubles("structure/history_moment");
  coupling.resume(r);
  t.subiterations_total = counters[1];
  t.steps_not_converged = counters[2];
  t.flow_total = seconds[0];
  t.coupling_total = seconds[1];
  t.wall = seconds[2];
  return counters[0];
}

}  // namespace

nlohmann::json run_fsi_case(FsiCase c, const std::string& dir, const FsiProgress& progress, bool restart) {
  const auto wall_start = Clock::now();
  const fs::path checkpoint = fs::path(dir) / kCheckpoint;
  if (restart && !fs::exists(checkpoint))
    throw IoError(fmt::format("{}: no {} to restart from", dir, kCheckpoint));
  flapsim::io::prepare_run_directory(dir, c.file);
  std::error_code ec;
  fs::create_directories(fs::path(dir) / "fields", ec);
  if (ec) throw IoError(fmt::format("{}: cannot create the fields folder: {}", dir, ec.message()));
  Tallies tallies;
  auto summary_of = [&](const std::string& status, const std::string& message) {
    return flapsim::io::summary_head("fsi", status, message, c.file, c.overrides, c.resolved.values, c.name,
                                     c.resolved.units, tallies.wall + seconds_since(wall_start));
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
    sim_ptr = std::make_unique<cfd::FlowSimulation>(cfd::take_meshes(c.flow), std::vector<std::string>{c.wing_block},
                                                    std::span<const cfd::BlockPose>(&initial_pose, 1));
    coupling_ptr = std::make_unique<PitchCoupling>(*body, c.coupling, *sim_ptr, block, c.wing_parts, init);
  } catch (const Error& e) {
    flapsim::io::write_summary(dir, summary_of("failed", e.what()));
    throw;
  }
  cfd::FlowSimulation& sim = *sim_ptr;
  PitchCoupling& coupling = *coupling_ptr;

  cfd::io::FlowFieldWriter fields(dir, sim);
  std::unique_ptr<cfd::io::CheckpointReader> in;
  if (restart) {
    in = std::make_unique<cfd::io::CheckpointReader>(checkpoint);
    cfd::io::resume_run_identity(*in, c.name, c.time_step, fields);  // before the recorders cut their files back
  }
  const std::unique_ptr<FsiRecorder> recorder_ptr =
      wing_body ? make_wing_recorder(dir, c, *wing_body, in.get()) : make_section_recorder(dir, c, in.get());
  FsiRecorder& recorder = *recorder_ptr;
  const long n_steps = std::lround((c.end_time - t0) / c.time_step);
  const double period = c.frequency > 0.0 ? 1.0 / c.frequency : 0.0;
  long step = 0, start_step = 0;
  if (in) {
    start_step = resume(*in, sim, coupling, tallies);
    in.reset();
    if (start_step > n_steps)
      throw ConfigError(fmt::format("{}: the checkpoint is at step {}, past the case's end ({} steps)", c.file,
                                    start_step, n_steps));
  }
  auto finish = [&](const std::string& status, const std::string& message) {
    recorder.flush();
    nlohmann::json s = summary_of(status, message);
    nlohmann::json& r = s["results"] = recorder.results();
    r["steps"] = step;
    r["time[s]"] = coupling.current().time;
    const Tallies& t = tallies;
    r["steps_not_converged"] = t.steps_not_converged;  // outer iterations stopped at the cap
    r["subiterations_mean"] = step > 0 ? static_cast<double>(t.subiterations_total) / static_cast<double>(step) : 0.0;
    r["time_flow_s"] = t.flow_total;
    r["time_coupling_s"] = t.coupling_total;
    if (t.flow_total + t.coupling_total > 0.0)
      r["coupling_fraction"] = t.coupling_total / (t.flow_total + t.coupling_total);
    r["cells"] = sim.mesh().n_cells();
    if (start_step > 0) r["restarted_at_step"] = start_step;
    flapsim::io::write_summary(dir, s);
    return s;
  };

  if (start_step == 0) {
    fields.write(0, t0);
    recorder.record(coupling.current(), sim);
  }
  const flapsim::io::InterruptGuard interrupts;
  auto save = [&](long at) {
    Tallies t = tallies;
    t.wall += seconds_since(wall_start);
    write_checkpoint(checkpoint, c, at, sim, coupling, recorder, fields, t);
  };
  try {
    for (step = start_step + 1; step <= n_steps; ++step) {
      const CoupledStep& s = coupling.step(c.time_step);
      tallies.flow_total += s.flow.flow_seconds;
      tallies.coupling_total += s.coupling_seconds;
      tallies.subiterations_total += s.subiterations;
      if (!s.flow.flow.converged) ++tallies.steps_not_converged;
      recorder.record(s, sim);
      recorder.residual(step, s);
      if ((c.output_every > 0 && step % c.output_every == 0) || step == n_steps) fields.write(step, s.time);
      if (c.checkpoint_every > 0 && step % c.checkpoint_every == 0) save(step);
      if (progress) {
        const double left = seconds_since(wall_start) / static_cast<double>(step - start_step) *
                            static_cast<double>(n_steps - step);
        progress(progress_line(step, n_steps, s, period > 0.0 ? (s.time - t0) / period : -1.0, left));
      }
      if (const int sig = flapsim::io::interrupt_signal(); sig != 0 && step < n_steps) {
        if (c.checkpoint_every == 0 || step % c.checkpoint_every != 0) save(step);
        if (!(c.output_every > 0 && step % c.output_every == 0)) fields.write(step, s.time);
        const std::string message = flapsim::io::stopped_message(sig, step, s.time, checkpoint.string(), dir);
        finish("interrupted", message);
        throw InterruptedError(message);
      }
    }
    --step;
  } catch (const InterruptedError&) {
    throw;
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
