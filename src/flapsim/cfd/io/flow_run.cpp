#include "flapsim/cfd/io/flow_run.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <numbers>

#include <fmt/format.h>

#include "flapsim/cfd/flow_simulation.hpp"
#include "flapsim/cfd/fvm/forces.hpp"
#include "flapsim/cfd/io/flow_checkpoint.hpp"
#include "flapsim/cfd/io/flow_fields.hpp"
#include "flapsim/cfd/parallel/communicator.hpp"
#include "flapsim/core/error.hpp"
#include "flapsim/core/process_memory.hpp"
#include "flapsim/core/stopwatch.hpp"
#include "flapsim/io/csv_recorder.hpp"
#include "flapsim/io/interrupt.hpp"

namespace flapsim::cfd::io {

namespace fs = std::filesystem;
using mesh::Vec3;
using Clock = std::chrono::steady_clock;

namespace {

constexpr const char* kCheckpoint = "checkpoint.h5";

// A CSV file of the run: created with its header, or (restart) cut back to the length it had at
// the checkpoint and continued.
std::ofstream open_csv(const fs::path& p, const std::string& header, long resume_bytes) {
  std::ofstream out;
  if (resume_bytes < 0) {
    out.open(p);
    out << header;
  } else {
    flapsim::io::cut_back_to_checkpoint(p.string(), resume_bytes, header);
    out.open(p, std::ios::app);
  }
  if (!out) throw IoError(fmt::format("{}: cannot write", p.string()));
  out.precision(10);
  return out;
}

std::string residual_header(bool steady) {
  return std::string(steady ? "iteration" : "step") +
         ",time[s],outer_iterations,momentum_x[1],momentum_y[1],momentum_z[1],continuity[1],"
         "divergence_rms[1/s],momentum_linear_iterations,pressure_linear_iterations,"
         "motion_assembly_time[s],flow_time[s]\n";
}

// The partition of a parallel run for summary.json: its ranks, the cells and work of each, the
// halo it implies and how the run is parallel.
nlohmann::json parallel_summary(const parallel::PartitionQuality& q) {
  nlohmann::json j;
  j["ranks"] = q.cells.size();
  j["cells_per_rank"] = q.cells;
  j["work_per_rank"] = q.work;
  j["halo_cells_per_rank"] = q.halo_cells;
  j["halo_share"] = q.halo_share;
  j["cut_faces"] = q.cut_faces;
  j["work_imbalance"] = q.work_imbalance;
  j["partitioner"] = "METIS k-way, cell graph of the union with the overset stencils";
  j["decomposition"] = "replicated fields and assembly; linear solves distributed (hypre ParCSR)";
  return j;
}

/// One flow run into its directory: the simulation, its files and the run's tallies.
class FlowRun {
 public:
  FlowRun(FlowCase c, const fs::path& dir, bool restart);
  nlohmann::json run(const FlowProgress& progress);

 private:
  nlohmann::json run_steady(const FlowProgress& progress);
  nlohmann::json run_unsteady(const FlowProgress& progress);
  std::string force_header() const;
  void record_forces();
  void write_residual(long index, const fvm::IterationReport& r);
  void output(long index) { fields_.write(index, sim_.steady() ? static_cast<double>(index) : sim_.state().time); }
  nlohmann::json finish(const std::string& status, const fvm::IterationReport& r);
  void write_checkpoint(long step);
  long resume(const CheckpointReader& in);  ///< the step the checkpoint was written at

  fs::path dir_;
  // Whether this rank writes the files (rank 0 of a parallel run; the others compute the same
  // fields and write nothing).
  bool writer_ = parallel::is_writer();
  Clock::time_point wall_start_ = Clock::now();
  double wall_before_ = 0.0;  ///< wall time of the run before its restart
  FlowSimulation sim_;
  const FlowCase& c_ = sim_.flow_case();  // the case, its meshes moved into the simulation
  FlowFieldWriter fields_;
  nlohmann::json summary_;
  std::ofstream residuals_, forces_;
  bool coefficients_;
  std::vector<Vec3> probe_points_;
  long start_step_ = 0;
  // Tallies over the run (kept in the restart file).
  std::vector<double> times_, lift_;
  nlohmann::json last_forces_ = nlohmann::json::object();
  double assembly_seconds_ = 0.0, flow_seconds_ = 0.0, total_assembly_ = 0.0, total_flow_ = 0.0;
  long linear_misses_ = 0;
  // Time steps whose outer iterations stopped at the cap before the tolerance: their fields carry
  // an iteration error that no time-step refinement removes (docs/theory/fvm.md, time order).
  long steps_not_converged_ = 0;
  long max_chained_donors_ = 0;  // over the run's assemblies
};

FlowRun::FlowRun(FlowCase case_in, const fs::path& dir, bool restart)
    : dir_(dir), sim_(std::move(case_in)), fields_(dir, sim_, writer_), coefficients_(c_.forces.reference_velocity > 0.0) {
  const FlowCase& c = c_;
  const mesh::Mesh& m = sim_.mesh();
  const fvm::FlowSolver& solver = sim_.solver();
  summary_["case"] = c.file;
  summary_["name"] = c.name;
  summary_["cells"] = m.n_cells();
  summary_["dimension"] = m.dimension();
  summary_["mode"] = sim_.steady() ? "steady" : "unsteady";
  summary_["linear_solvers"] = solver.linear_solver_names();
  summary_["resolved"] = c.resolved.values;
  summary_["memory_bytes_per_cell"] =
      static_cast<double>(solver.memory_bytes() + sim_.mesh_memory_bytes()) / static_cast<double>(m.n_cells());
  nlohmann::json bcs = nlohmann::json::object();
  for (std::size_t i = 0; i < m.patches().size(); ++i)
    if (m.patches()[i].size > 0) bcs[m.patches()[i].name] = sim_.flow_case().model.boundaries[i].description;
  summary_["boundaries"] = bcs;
  nlohmann::json block_list = nlohmann::json::array();
  for (std::size_t b = 0; b < c.blocks.size(); ++b)
    block_list.push_back({{"name", c.blocks[b].name}, {"cells", sim_.block_mesh(static_cast<int>(b)).n_cells()},
                          {"source", c.blocks[b].source}});
  summary_["blocks"] = block_list;
  if (!sim_.immersed_blocks().empty()) summary_["immersed_faces"] = solver.immersed_faces().size();
  for (const auto& p : c.probes) probe_points_.push_back(p.position);
  max_chained_donors_ = sim_.chained_donors();
  if (const parallel::PartitionQuality* q = sim_.partition()) summary_["parallel"] = parallel_summary(*q);
  if (!restart) {
    if (writer_) {
      residuals_ = open_csv(dir_ / "residuals.csv", residual_header(sim_.steady()), -1);
      forces_ = open_csv(dir_ / "forces.csv", force_header(), -1);
    }
    return;
  }
  if (sim_.steady()) throw ConfigError(fmt::format("{}: a steady run cannot be restarted", c.file));
  const CheckpointReader in(dir_ / kCheckpoint);
  resume_run_identity(in, c_.name, c_.time_step, fields_);  // before any file is cut back
  if (writer_) {
    residuals_ = open_csv(dir_ / "residuals.csv", residual_header(false), std::lround(in.number("run/residuals_bytes")));
    forces_ = open_csv(dir_ / "forces.csv", force_header(), std::lround(in.number("run/forces_bytes")));
  }
  start_step_ = resume(in);
}

std::string FlowRun::force_header() const {
  const char* unit_f = sim_.mesh().dimension() == 2 ? "N/m" : "N";
  const char* unit_m = sim_.mesh().dimension() == 2 ? "N" : "N*m";
  std::string h = "time[s]";
  for (const auto& name : c_.forces.patches) {
    for (const char* part : {"pressure", "viscous", "total"})
      for (const char* ax : {"x", "y", "z"}) h += fmt::format(",{}_{}_f{}[{}]", name, part, ax, unit_f);
    for (const char* ax : {"x", "y", "z"}) h += fmt::format(",{}_m{}[{}]", name, ax, unit_m);
    if (coefficients_) h += fmt::format(",{}_cd[1],{}_cl[1]", name, name);
  }
  for (const auto& p : c_.probes) h += fmt::format(",{}_p[Pa]", p.name);
  return h + "\n";
}

void FlowRun::record_forces() {
  const fvm::FlowState& state = sim_.state();
  forces_ << state.time;
  for (std::size_t k = 0; k < c_.forces.patches.size(); ++k) {
    const Loads pf = sim_.loads(c_.forces.patches[k], c_.forces.moment_point);
    for (const Vec3& v : {pf.pressure, pf.viscous, pf.total()}) forces_ << "," << v.x() << "," << v.y() << "," << v.z();
    forces_ << "," << pf.moment.x() << "," << pf.moment.y() << "," << pf.moment.z();
    nlohmann::json j;
    j["force"] = {pf.total().x(), pf.total().y(), pf.total().z()};
    j["pressure_force"] = {pf.pressure.x(), pf.pressure.y(), pf.pressure.z()};
    j["viscous_force"] = {pf.viscous.x(), pf.viscous.y(), pf.viscous.z()};
    j["moment"] = {pf.moment.x(), pf.moment.y(), pf.moment.z()};
    if (coefficients_) {
      const double rho = c_.model.fluid.density, U = c_.forces.reference_velocity, L = c_.forces.reference_length;
      const double cd = fvm::force_coefficient(pf.total().dot(c_.forces.drag_direction), rho, U, L);
      const double cl = fvm::force_coefficient(pf.total().dot(c_.forces.lift_direction), rho, U, L);
      forces_ << "," << cd << "," << cl;
      j["cd"] = cd;
      j["cl"] = cl;
      if (k == 0) {
        times_.push_back(state.time);
        lift_.push_back(cl);
      }
    }
    last_forces_[c_.forces.patches[k]] = j;
  }
  if (!c_.probes.empty()) {
    nlohmann::json probes = nlohmann::json::object();
    const std::vector<double> p = sim_.pressure_at(probe_points_);
    for (std::size_t i = 0; i < c_.probes.size(); ++i) {
      forces_ << "," << p[i];
      probes[c_.probes[i].name] = p[i];
    }
    summary_["probes"] = probes;
  }
  forces_ << "\n";
  forces_.flush();
}

void FlowRun::write_residual(long index, const fvm::IterationReport& r) {
  linear_misses_ += r.linear_not_converged;
  residuals_ << index << "," << sim_.state().time << "," << r.outer_iterations << "," << r.momentum_residual[0]
             << "," << r.momentum_residual[1] << "," << r.momentum_residual[2] << "," << r.continuity_residual
             << "," << r.divergence_rms << "," << r.momentum_iterations << "," << r.pressure_iterations << ","
             << assembly_seconds_ << "," << flow_seconds_ << "\n";
}

nlohmann::json FlowRun::finish(const std::string& status, const fvm::IterationReport& r) {
  const fvm::FlowState& state = sim_.state();
  summary_["status"] = status;
  summary_["time"] = state.time;
  summary_["steps"] = state.step;
  summary_["outer_iterations_last"] = r.outer_iterations;
  summary_["residuals"] = {{"momentum_x", r.momentum_residual[0]}, {"momentum_y", r.momentum_residual[1]},
                           {"momentum_z", r.momentum_residual[2]}, {"continuity", r.continuity_residual},
                           {"divergence_rms", r.divergence_rms}};
  summary_["converged"] = r.converged;
  summary_["forces"] = last_forces_;
  summary_["field_files"] = fields_.written();
  // Linear solves that missed their tolerance in the last outer iteration of a step (steady:
  // of every iteration); a few are harmless, many mean a badly conditioned system.
  summary_["linear_solves_not_converged"] = linear_misses_;
  const fvm::FvGeometry& geometry = sim_.solver().geometry();
  summary_["mesh_quality"] = {
      {"worst_non_orthogonality_deg", geometry.worst_non_orthogonality * 180.0 / std::numbers::pi},
      {"skewness_limited_faces", geometry.skewness_limited_faces},
      {"chained_donors", max_chained_donors_}};
  if (!sim_.steady()) summary_["steps_not_converged"] = steps_not_converged_;
  if (start_step_ > 0) summary_["restarted_at_step"] = start_step_;
  // A Strouhal number only for a lift that oscillates (amplitude above 1 % of the mean |c_D|
  // and 1e-6), not for round-off.
  double cl_lo = INFINITY, cl_hi = -INFINITY;
  for (double v : lift_) cl_lo = std::min(cl_lo, v), cl_hi = std::max(cl_hi, v);
  double cd_mean = 0.0;
  if (last_forces_.size() > 0 && last_forces_.begin()->contains("cd"))
    cd_mean = std::abs((*last_forces_.begin())["cd"].get<double>());
  const bool oscillates = lift_.size() > 2 && 0.5 * (cl_hi - cl_lo) > std::max(1e-6, 0.01 * cd_mean);
  if (!sim_.steady() && oscillates && c_.forces.reference_velocity > 0.0) {
    const double f = fvm::dominant_frequency(times_, lift_);
    if (f > 0.0) {
      summary_["lift_frequency_hz"] = f;
      summary_["strouhal"] = f * c_.forces.reference_length / c_.forces.reference_velocity;
    }
  }
  summary_["wall_time_s"] = wall_before_ + seconds_since(wall_start_);
  summary_["time_linear_solve_s"] = sim_.solver().linear_solve_seconds();
  // All included (libraries, solver, meshes, output buffers); a parallel run: rank 0's.
  summary_["peak_resident_bytes"] = peak_resident_bytes();
  if (!writer_) return summary_;
  std::ofstream out(dir_ / "summary.json");
  out << summary_.dump(2) << "\n";
  if (!out) throw IoError(fmt::format("{}: cannot write summary.json", dir_.string()));
  return summary_;
}

// The restart file: the simulation's restart data, and what the run needs to go on writing its
// files as if it had not stopped (their lengths, the field series, the tallies).
void FlowRun::write_checkpoint(long step) {
  // On every rank: the restart data restart the linear solvers' reuse alike and gather the
  // face values (collective); rank 0 writes them.
  const FlowSimulation::Restart data = sim_.restart_data();
  if (!writer_) return;
  residuals_.flush();
  forces_.flush();
  CheckpointWriter out(dir_ / kCheckpoint);
  write_restart(out, "flow", data);
  write_run_identity(out, c_.name, c_.time_step, fields_);
  const std::int64_t counters[4] = {step, linear_misses_, steps_not_converged_, max_chained_donors_};
  out.put("run/counters", std::span<const std::int64_t>(counters, 4));
  out.put("run/residuals_bytes", static_cast<double>(residuals_.tellp()));
  out.put("run/forces_bytes", static_cast<double>(forces_.tellp()));
  const double seconds[3] = {total_assembly_, total_flow_, wall_before_ + seconds_since(wall_start_)};
  out.put("run/seconds", std::span<const double>(seconds, 3));
  out.put("run/lift_times", times_);
  out.put("run/lift", lift_);
  out.put_text("run/last_forces", last_forces_.dump());
  out.put_text("run/probes", summary_.contains("probes") ? summary_["probes"].dump() : "null");
  out.commit();
}

long FlowRun::resume(const CheckpointReader& in) {
  sim_.resume(read_restart(in, "flow"));
  const auto counters = in.integers("run/counters");
  const auto seconds = in.doubles("run/seconds");
  if (counters.size() != 4 || seconds.size() != 3)
    throw IoError(fmt::format("{}: the run's tallies are malformed", in.path().string()));
  linear_misses_ = counters[1];
  steps_not_converged_ = counters[2];
  max_chained_donors_ = counters[3];
  total_assembly_ = seconds[0];
  total_flow_ = seconds[1];
  wall_before_ = seconds[2];
  times_ = in.doubles("run/lift_times");
  lift_ = in.doubles("run/lift");
  last_forces_ = nlohmann::json::parse(in.text("run/last_forces"));
  if (const auto probes = nlohmann::json::parse(in.text("run/probes")); !probes.is_null()) summary_["probes"] = probes;
  return counters[0];
}

nlohmann::json FlowRun::run(const FlowProgress& progress) {
  return sim_.steady() ? run_steady(progress) : run_unsteady(progress);
}

nlohmann::json FlowRun::run_steady(const FlowProgress& progress) {
  output(0);
  fvm::IterationReport report;
  long it = 0;  // iterations done
  try {
    const auto t0 = Clock::now();
    report = sim_.solve_steady([&](const fvm::IterationReport& r) {
      ++it;
      flow_seconds_ = seconds_since(t0);
      write_residual(it, r);
      if (c_.output_every > 0 && it % c_.output_every == 0) output(it);
      if (progress && (it % 50 == 0 || r.converged))
        progress(fmt::format("iteration {:6d}  momentum {:.3e} {:.3e}  continuity {:.3e}", it,
                             r.momentum_residual[0], r.momentum_residual[1], r.continuity_residual));
    });
    total_flow_ = seconds_since(t0);
    residuals_.flush();
    record_forces();
    output(it);
  } catch (const Error& e) {
    // Divergence: the fields of the last iteration that finished and a failed summary.
    residuals_.flush();
    output(it);
    summary_["error"] = e.what();
    finish("failed", report);
    throw;
  }
  summary_["time_flow_s"] = total_flow_;
  return finish("ok", report);
}

nlohmann::json FlowRun::run_unsteady(const FlowProgress& progress) {
  const fvm::FlowState& state = sim_.state();
  const long n_steps = std::lround((c_.end_time - c_.start_time) / c_.time_step);
  if (start_step_ > n_steps)
    throw ConfigError(fmt::format("{}: the checkpoint is at step {}, past the case's end ({} steps)", c_.file,
                                  start_step_, n_steps));
  if (start_step_ == 0) {
    output(0);
    record_forces();
  }
  const flapsim::io::InterruptGuard interrupts;
  fvm::IterationReport report;
  try {
    for (long step = start_step_ + 1; step <= n_steps; ++step) {
      const double t_new = c_.start_time + static_cast<double>(step) * c_.time_step;
      const StepReport sr = sim_.advance(t_new, c_.time_step);
      report = sr.flow;
      if (!report.converged) ++steps_not_converged_;
      max_chained_donors_ = std::max(max_chained_donors_, sim_.chained_donors());
      assembly_seconds_ = sr.motion_assembly_seconds;
      flow_seconds_ = sr.flow_seconds;
      total_assembly_ += assembly_seconds_;
      total_flow_ += flow_seconds_;
      write_residual(step, report);
      residuals_.flush();
      record_forces();
      if ((c_.output_every > 0 && step % c_.output_every == 0) || step == n_steps) output(step);
      if (c_.checkpoint_every > 0 && step % c_.checkpoint_every == 0) write_checkpoint(step);
      if (progress)
        progress(fmt::format("step {:6d}  t = {:.6g} s  outer {:3d}  momentum {:.3e} {:.3e}  continuity {:.3e}",
                             step, state.time, report.outer_iterations, report.momentum_residual[0],
                             report.momentum_residual[1], report.continuity_residual));
      // Every rank stops at the same step (the signal may reach them at different ones).
      if (const int sig = static_cast<int>(parallel::all_max(flapsim::io::interrupt_signal())); sig != 0 &&
          step < n_steps) {
        if (c_.checkpoint_every == 0 || step % c_.checkpoint_every != 0) write_checkpoint(step);
        if (!(c_.output_every > 0 && step % c_.output_every == 0)) output(step);
        finish("interrupted", report);
        throw InterruptedError(
            flapsim::io::stopped_message(sig, step, state.time, (dir_ / kCheckpoint).string(), dir_.string()));
      }
    }
  } catch (const InterruptedError&) {
    throw;
  } catch (const Error& e) {
    // Divergence, a refused motion or a failed assembly: the fields of the last step that
    // finished (the simulation is left there) and a failed summary.
    residuals_.flush();
    output(state.step);
    summary_["error"] = e.what();
    finish("failed", report);
    throw;
  }
  summary_["time_motion_assembly_s"] = total_assembly_;
  summary_["time_flow_s"] = total_flow_;
  if (total_assembly_ + total_flow_ > 0.0)
    summary_["motion_assembly_fraction"] = total_assembly_ / (total_assembly_ + total_flow_);
  return finish("ok", report);
}

}  // namespace

nlohmann::json run_flow_case(FlowCase c, const std::string& dir_name, const FlowProgress& progress,
                             const FlowRunOptions& options) {
  const fs::path dir(dir_name);
  std::error_code ec;
  if (options.restart && !fs::exists(dir / kCheckpoint))
    throw IoError(fmt::format("{}: no {} to restart from", dir_name, kCheckpoint));
  fs::create_directories(dir / "fields", ec);
  if (ec) throw IoError(fmt::format("{}: cannot create the run directory: {}", dir_name, ec.message()));
  FlowRun run(std::move(c), dir, options.restart);
  return run.run(progress);
}

}  // namespace flapsim::cfd::io
