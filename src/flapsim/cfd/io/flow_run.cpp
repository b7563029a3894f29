#include "flapsim/cfd/io/flow_run.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <memory>

#include <fmt/format.h>

#include "flapsim/cfd/flow_simulation.hpp"
#include "flapsim/cfd/fvm/forces.hpp"
#include "flapsim/cfd/io/flow_fields.hpp"
#include "flapsim/cfd/mesh/mesh_union.hpp"
#include "flapsim/cfd/mesh/motion.hpp"
#include "flapsim/core/error.hpp"
#include "flapsim/core/stopwatch.hpp"

namespace flapsim::cfd::io {

namespace fs = std::filesystem;
using mesh::Index;
using mesh::Vec3;
using Clock = std::chrono::steady_clock;

namespace {


std::ofstream open_csv(const fs::path& p) {
  std::ofstream out(p);
  if (!out) throw IoError(fmt::format("{}: cannot write", p.string()));
  out.precision(10);
  return out;
}

}  // namespace

nlohmann::json run_flow_case(FlowCase& c, const std::string& dir_name, const FlowProgress& progress) {
  const fs::path dir(dir_name);
  std::error_code ec;
  fs::create_directories(dir / "fields", ec);
  if (ec) throw IoError(fmt::format("{}: cannot create the run directory: {}", dir_name, ec.message()));
  const auto wall_start = Clock::now();
  FlowSimulation sim(c);
  const bool steady = sim.steady();
  const std::size_t n_blocks = c.blocks.size();
  const mesh::Mesh& m = sim.mesh();
  const fvm::FlowSolver& solver = sim.solver();
  const fvm::FlowState& state = sim.state();
  const fvm::FlowModel& model = sim.flow_case().model;
  const auto& immersed_blocks = sim.immersed_blocks();

  nlohmann::json summary;
  summary["case"] = c.file;
  summary["name"] = c.name;
  summary["cells"] = m.n_cells();
  summary["dimension"] = m.dimension();
  summary["mode"] = steady ? "steady" : "unsteady";
  summary["linear_solvers"] = solver.linear_solver_names();
  summary["resolved"] = c.resolved.values;
  const std::size_t mesh_bytes = sim.mesh_memory_bytes();
  summary["memory_bytes_per_cell"] =
      static_cast<double>(solver.memory_bytes() + mesh_bytes) / static_cast<double>(m.n_cells());
  nlohmann::json bcs = nlohmann::json::object();
  for (std::size_t i = 0; i < m.patches().size(); ++i)
    if (m.patches()[i].size > 0) bcs[m.patches()[i].name] = model.boundaries[i].description;
  summary["boundaries"] = bcs;
  nlohmann::json block_list = nlohmann::json::array();
  for (std::size_t b = 0; b < n_blocks; ++b)
    block_list.push_back({{"name", c.blocks[b].name}, {"cells", sim.block_mesh(static_cast<int>(b)).n_cells()},
                          {"source", c.blocks[b].source}});
  summary["blocks"] = block_list;
  if (!immersed_blocks.empty()) summary["immersed_faces"] = solver.immersed_faces().size();

  auto residuals = open_csv(dir / "residuals.csv");
  residuals << (steady ? "iteration" : "step")
            << ",time[s],outer_iterations,momentum_x[1],momentum_y[1],momentum_z[1],continuity[1],"
               "divergence_rms[1/s],momentum_linear_iterations,pressure_linear_iterations,"
               "motion_assembly_time[s],flow_time[s]\n";
  auto forces = open_csv(dir / "forces.csv");
  const bool coefficients = c.forces.reference_velocity > 0.0;
  forces << "time[s]";
  const char* unit_f = m.dimension() == 2 ? "N/m" : "N";
  const char* unit_m = m.dimension() == 2 ? "N" : "N*m";
  for (const auto& name : c.forces.patches) {
    for (const char* part : {"pressure", "viscous", "total"})
      for (const char* ax : {"x", "y", "z"}) forces << fmt::format(",{}_{}_f{}[{}]", name, part, ax, unit_f);
    for (const char* ax : {"x", "y", "z"}) forces << fmt::format(",{}_m{}[{}]", name, ax, unit_m);
    if (coefficients) forces << fmt::format(",{}_cd[1],{}_cl[1]", name, name);
  }
  std::vector<Vec3> probe_points;
  for (const auto& p : c.probes) {
    forces << fmt::format(",{}_p[Pa]", p.name);
    probe_points.push_back(p.position);
  }
  forces << "\n";

  std::vector<double> times, lift;
  nlohmann::json last_forces = nlohmann::json::object();
  auto record_forces = [&]() {
    forces << state.time;
    for (std::size_t k = 0; k < c.forces.patches.size(); ++k) {
      const Loads pf = sim.loads(c.forces.patches[k], c.forces.moment_point);
      for (const Vec3& v : {pf.pressure, pf.viscous, pf.total()}) forces << "," << v.x() << "," << v.y() << "," << v.z();
      forces << "," << pf.moment.x() << "," << pf.moment.y() << "," << pf.moment.z();
      nlohmann::json j;
      j["force"] = {pf.total().x(), pf.total().y(), pf.total().z()};
      j["pressure_force"] = {pf.pressure.x(), pf.pressure.y(), pf.pressure.z()};
      j["viscous_force"] = {pf.viscous.x(), pf.viscous.y(), pf.viscous.z()};
      j["moment"] = {pf.moment.x(), pf.moment.y(), pf.moment.z()};
      if (coefficients) {
        const double cd = fvm::force_coefficient(pf.total().dot(c.forces.drag_direction), c.model.fluid.density,
                                                 c.forces.reference_velocity, c.forces.reference_length);
        const double cl = fvm::force_coefficient(pf.total().dot(c.forces.lift_direction), c.model.fluid.density,
                                                 c.forces.reference_velocity, c.forces.reference_length);
        forces << "," << cd << "," << cl;
        j["cd"] = cd;
        j["cl"] = cl;
        if (k == 0) {
          times.push_back(state.time);
          lift.push_back(cl);
        }
      }
      last_forces[c.forces.patches[k]] = j;
    }
    if (!c.probes.empty()) {
      nlohmann::json probes = nlohmann::json::object();
      const std::vector<double> p = sim.pressure_at(probe_points);
      for (std::size_t i = 0; i < c.probes.size(); ++i) {
        forces << "," << p[i];
        probes[c.probes[i].name] = p[i];
      }
      summary["probes"] = probes;
    }
    forces << "\n";
    forces.flush();
  };
  double assembly_seconds = 0.0, flow_seconds = 0.0;
  long linear_misses = 0;
  // Time steps whose outer iterations stopped at the cap before the tolerance: their fields carry
  // an iteration error that no time-step refinement removes (docs/theory/fvm.md, time order).
  long steps_not_converged = 0;
  auto write_residual = [&](long index, const fvm::IterationReport& r) {
    linear_misses += r.linear_not_converged;
    residuals << index << "," << state.time << "," << r.outer_iterations << "," << r.momentum_residual[0]
              << "," << r.momentum_residual[1] << "," << r.momentum_residual[2] << ","
              << r.continuity_residual << "," << r.divergence_rms << "," << r.momentum_iterations
              << "," << r.pressure_iterations << "," << assembly_seconds << "," << flow_seconds << "\n";
  };
  FlowFieldWriter fields(dir, sim);
  long max_chained_donors = sim.chained_donors();  // over the run's assemblies
  auto output = [&](long index) {
    // Steady runs are series in iterations: ParaView would stack datasets of equal time.
    fields.write(index, steady ? static_cast<double>(index) : state.time);
  };
  auto finish_summary = [&](const std::string& status, const fvm::IterationReport& r) {
    summary["status"] = status;
    summary["time"] = state.time;
    summary["steps"] = state.step;
    summary["outer_iterations_last"] = r.outer_iterations;
    summary["residuals"] = {{"momentum_x", r.momentum_residual[0]}, {"momentum_y", r.momentum_residual[1]},
                            {"momentum_z", r.momentum_residual[2]}, {"continuity", r.continuity_residual},
                            {"divergence_rms", r.divergence_rms}};
    summary["converged"] = r.converged;
    summary["forces"] = last_forces;
    summary["field_files"] = fields.written();
    // Linear solves that missed their tolerance in the last outer iteration of a step (steady:
    // of every iteration); a few are harmless, many mean a badly conditioned system.
    summary["linear_solves_not_converged"] = linear_misses;
    const fvm::FvGeometry& geometry = sim.solver().geometry();
    summary["mesh_quality"] = {
        {"worst_non_orthogonality_deg", geometry.worst_non_orthogonality * 180.0 / std::numbers::pi},
        {"skewness_limited_faces", geometry.skewness_limited_faces},
        {"chained_donors", max_chained_donors}};
    if (!steady) summary["steps_not_converged"] = steps_not_converged;
    // A Strouhal number only for a lift that oscillates (amplitude above 1 % of the mean |c_D|
    // and 1e-6), not for round-off.
    double cl_lo = INFINITY, cl_hi = -INFINITY;
    for (double v : lift) cl_lo = std::min(cl_lo, v), cl_hi = std::max(cl_hi, v);
    double cd_mean = 0.0;
    if (last_forces.size() > 0 && last_forces.begin()->contains("cd")) cd_mean = std::abs((*last_forces.begin())["cd"].get<double>());
    const bool oscillates = lift.size() > 2 && 0.5 * (cl_hi - cl_lo) > std::max(1e-6, 0.01 * cd_mean);
    if (!steady && oscillates && c.forces.reference_velocity > 0.0) {
      const double f = fvm::dominant_frequency(times, lift);
      if (f > 0.0) {
        summary["lift_frequency_hz"] = f;
        summary["strouhal"] = f * c.forces.reference_length / c.forces.reference_velocity;
      }
    }
    summary["wall_time_s"] = seconds_since(wall_start);
    std::ofstream out(dir / "summary.json");
    out << summary.dump(2) << "\n";
    if (!out) throw IoError(fmt::format("{}: cannot write summary.json", dir_name));
  };

  output(0);
  fvm::IterationReport report;
  double total_assembly = 0.0, total_flow = 0.0;
  long it = 0;  // steady iterations done
  try {
    if (steady) {
      const auto t0 = Clock::now();
      report = sim.solve_steady([&](const fvm::IterationReport& r) {
        ++it;
        flow_seconds = seconds_since(t0);
        write_residual(it, r);
        if (c.output_every > 0 && it % c.output_every == 0) output(it);
        if (progress && (it % 50 == 0 || r.converged))
          progress(fmt::format("iteration {:6d}  momentum {:.3e} {:.3e}  continuity {:.3e}", it,
                               r.momentum_residual[0], r.momentum_residual[1], r.continuity_residual));
      });
      total_flow = seconds_since(t0);
      residuals.flush();
      record_forces();
      output(it);
    } else {
      const long n_steps = std::lround((c.end_time - c.start_time) / c.time_step);
      record_forces();
      for (long step = 1; step <= n_steps; ++step) {
        const double t_new = c.start_time + static_cast<double>(step) * c.time_step;
        const StepReport sr = sim.advance(t_new, c.time_step);
        report = sr.flow;
        if (!report.converged) ++steps_not_converged;
        max_chained_donors = std::max(max_chained_donors, sim.chained_donors());
        assembly_seconds = sr.motion_assembly_seconds;
        flow_seconds = sr.flow_seconds;
        total_assembly += assembly_seconds;
        total_flow += flow_seconds;
        write_residual(step, report);
        residuals.flush();
        record_forces();
        if ((c.output_every > 0 && step % c.output_every == 0) || step == n_steps) output(step);
        if (progress)
          progress(fmt::format("step {:6d}  t = {:.6g} s  outer {:3d}  momentum {:.3e} {:.3e}  continuity {:.3e}",
                               step, state.time, report.outer_iterations, report.momentum_residual[0],
                               report.momentum_residual[1], report.continuity_residual));
      }
    }
  } catch (const Error& e) {
    // Divergence, a refused motion or a failed assembly: the fields of the last step that
    // finished (the simulation is left there) and a failed summary.
    residuals.flush();
    output(steady ? it : state.step);
    summary["error"] = e.what();
    finish_summary("failed", report);
    throw;
  }
  summary["time_motion_assembly_s"] = total_assembly;
  summary["time_flow_s"] = total_flow;
  if (total_assembly + total_flow > 0.0)
    summary["motion_assembly_fraction"] = total_assembly / (total_assembly + total_flow);
  finish_summary("ok", report);
  return summary;
}

}  // namespace flapsim::cfd::io
