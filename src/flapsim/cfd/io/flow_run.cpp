#include "flapsim/cfd/io/flow_run.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>

#include <fmt/format.h>

#include "flapsim/cfd/fvm/flow_solver.hpp"
#include "flapsim/cfd/fvm/forces.hpp"
#include "flapsim/cfd/io/vtu.hpp"
#include "flapsim/cfd/mesh/mesh_union.hpp"
#include "flapsim/cfd/mesh/motion.hpp"
#include "flapsim/core/error.hpp"

namespace flapsim::cfd::io {

namespace fs = std::filesystem;
using mesh::Index;
using mesh::Vec3;
using Clock = std::chrono::steady_clock;

namespace {

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

std::ofstream open_csv(const fs::path& p) {
  std::ofstream out(p);
  if (!out) throw IoError(fmt::format("{}: cannot write", p.string()));
  out.precision(10);
  return out;
}

// The blocks of a run: their meshes (for output), the union the solver works on, and the
// overset grid that assembles them (more than one block).
struct Blocks {
  std::vector<mesh::Mesh> meshes;
  std::vector<std::vector<Vec3>> reference;
  mesh::MeshUnion join;
  std::unique_ptr<overset::OversetGrid> grid;
  overset::Assembly assembly;
};

bool block_moves(const OversetBlockInput& b) {
  return !b.motion.is_static() || static_cast<bool>(b.deformation);
}

// Places every block at time t (the union's points follow).
std::vector<Vec3> place_blocks(FlowCase& c, Blocks& bl, double t) {
  std::vector<Vec3> all;
  for (std::size_t b = 0; b < bl.meshes.size(); ++b) {
    const auto& in = c.blocks[b];
    if (block_moves(in)) {
      std::vector<Vec3> pts = mesh::moved_points(bl.reference[b], in.motion.pose(t), in.deformation, t);
      bl.meshes[b].move_points(pts);
      if (bl.grid) {
        if (in.deformation) bl.grid->deform(static_cast<int>(b), std::move(pts));
        else bl.grid->set_pose(static_cast<int>(b), in.motion.pose(t));
      }
    }
    all.insert(all.end(), bl.meshes[b].points().begin(), bl.meshes[b].points().end());
  }
  return all;
}

}  // namespace

nlohmann::json run_flow_case(FlowCase& c, const std::string& dir_name, const FlowProgress& progress) {
  const fs::path dir(dir_name);
  std::error_code ec;
  fs::create_directories(dir / "fields", ec);
  if (ec) throw IoError(fmt::format("{}: cannot create the run directory: {}", dir_name, ec.message()));
  const auto wall_start = Clock::now();
  const bool steady = c.model.discretisation.time == fvm::TimeScheme::steady;
  const std::size_t n_blocks = c.blocks.size();
  const bool overset_run = n_blocks > 1;
  bool moving = false;
  for (const auto& b : c.blocks) moving = moving || block_moves(b);
  if (steady && moving) throw ConfigError(fmt::format("{}: a steady case cannot have moving blocks", c.file));

  // Blocks, their union and the overset grid.
  Blocks bl;
  for (auto& b : c.blocks) {
    bl.reference.push_back(b.mesh.points());
    bl.meshes.push_back(b.mesh);
  }
  if (overset_run) {
    std::vector<mesh::Mesh> copies = bl.meshes;
    std::vector<overset::BlockSpec> specs;
    for (const auto& b : c.blocks) specs.push_back(b.spec);
    bl.grid = std::make_unique<overset::OversetGrid>(std::move(copies), std::move(specs));
  }
  place_blocks(c, bl, c.start_time);
  {
    std::vector<const mesh::Mesh*> ptrs;
    for (const auto& m : bl.meshes) ptrs.push_back(&m);
    bl.join = mesh::mesh_union(ptrs);
  }
  mesh::Mesh& m = bl.join.mesh;
  fvm::FlowModel model = c.model;
  // Conditions of the union's patches ("block/patch"), looked up by name.
  model.boundaries.assign(m.patches().size(), fvm::BoundaryCondition{});
  for (std::size_t b = 0; b < n_blocks; ++b) {
    const auto& patches = bl.meshes[b].patches();
    for (std::size_t i = 0; i < patches.size(); ++i) {
      const Index u = m.find_patch(mesh::union_patch_name(c.blocks[b].name, patches[i].name));
      if (u < 0) {
        if (patches[i].size == 0) continue;
        throw MeshError(fmt::format("{}: patch '{}' of block '{}' is missing from the joined mesh",
                                    c.file, patches[i].name, c.blocks[b].name));
      }
      model.boundaries[static_cast<std::size_t>(u)] = c.block_boundaries[b][i];
    }
  }

  fvm::FlowSolver solver(m, model);
  fvm::FlowState state = solver.initial_state(c.initial_velocity, c.initial_pressure, c.start_time);
  // Immersed solids: which solid each immersed face belongs to (the one whose bounding box holds
  // the hidden cell's centroid; the nearest solid cell where boxes overlap), and its velocity
  // there from the rigid placements at the step's two times.
  std::vector<int> immersed_blocks;
  for (std::size_t b = 0; b < n_blocks; ++b)
    if (c.blocks[b].spec.immersed) immersed_blocks.push_back(static_cast<int>(b));
  std::vector<int> immersed_owner;
  auto update_immersed = [&](double t_old, double t_new) {
    const auto& faces = solver.immersed_faces();
    immersed_owner.assign(faces.size(), -1);
    if (immersed_blocks.empty()) return;
    std::vector<std::pair<Vec3, Vec3>> boxes;
    for (int b : immersed_blocks) {
      Vec3 lo = Vec3::Constant(INFINITY), hi = -lo;
      for (const Vec3& x : bl.meshes[static_cast<std::size_t>(b)].points()) lo = lo.cwiseMin(x), hi = hi.cwiseMax(x);
      const Vec3 pad = Vec3::Constant(1e-9 * (hi - lo).norm());
      boxes.emplace_back(lo - pad, hi + pad);
    }
    std::vector<Vec3> velocity(faces.size(), Vec3::Zero());
    for (std::size_t i = 0; i < faces.size(); ++i) {
      const Vec3& x = m.cell_centroid(faces[i].hidden);
      int owner = -1, inside = 0;
      for (std::size_t k = 0; k < boxes.size(); ++k)
        if ((x.array() >= boxes[k].first.array()).all() && (x.array() <= boxes[k].second.array()).all()) {
          owner = immersed_blocks[k];
          ++inside;
        }
      if (inside != 1) {
        double best = INFINITY;
        for (int b : immersed_blocks) {
          const Index off = bl.join.cell_offsets[static_cast<std::size_t>(b)];
          for (Index cell = 0; cell < bl.meshes[static_cast<std::size_t>(b)].n_cells(); ++cell) {
            const double d = (m.cell_centroid(off + cell) - x).squaredNorm();
            if (d < best) best = d, owner = b;
          }
        }
      }
      immersed_owner[i] = owner;
      const auto& motion = c.blocks[static_cast<std::size_t>(owner)].motion;
      if (!motion.is_static() && t_new > t_old) {
        const Vec3& xf = m.face_centroid(faces[i].face);
        velocity[i] = (xf - motion.pose(t_old).apply(motion.pose(t_new).inverse(xf))) / (t_new - t_old);
      }
    }
    solver.set_immersed_velocity(std::move(velocity));
  };
  double assembly_seconds = 0.0;
  auto assemble = [&](double t_old, double t_new) {
    if (!overset_run) return;
    const auto t0 = Clock::now();
    bl.grid->assemble(c.assembly, bl.assembly);
    solver.set_overset(fvm::make_overset_coupling(bl.assembly, bl.join.cell_offsets), state);
    update_immersed(t_old, t_new);
    assembly_seconds = seconds_since(t0);
  };
  assemble(c.start_time, c.start_time);

  nlohmann::json summary;
  summary["case"] = c.file;
  summary["name"] = c.name;
  summary["cells"] = m.n_cells();
  summary["dimension"] = m.dimension();
  summary["mode"] = steady ? "steady" : "unsteady";
  summary["linear_solvers"] = solver.linear_solver_names();
  summary["resolved"] = c.resolved.values;
  std::size_t mesh_bytes = m.memory_bytes();
  for (const auto& bm : bl.meshes) mesh_bytes += bm.memory_bytes();
  if (bl.grid) mesh_bytes += bl.grid->memory_bytes() + bl.assembly.memory_bytes();
  summary["memory_bytes_per_cell"] =
      static_cast<double>(solver.memory_bytes() + mesh_bytes) / static_cast<double>(m.n_cells());
  nlohmann::json bcs = nlohmann::json::object();
  for (std::size_t i = 0; i < m.patches().size(); ++i)
    if (m.patches()[i].size > 0) bcs[m.patches()[i].name] = model.boundaries[i].description;
  summary["boundaries"] = bcs;
  nlohmann::json block_list = nlohmann::json::array();
  for (std::size_t b = 0; b < n_blocks; ++b)
    block_list.push_back({{"name", c.blocks[b].name}, {"cells", bl.meshes[b].n_cells()},
                          {"source", c.blocks[b].source}});
  summary["blocks"] = block_list;
  if (!immersed_blocks.empty()) summary["immersed_faces"] = solver.immersed_faces().size();

  std::vector<PvdWriter> pvd;
  for (const auto& b : c.blocks) pvd.emplace_back(dir / fmt::format("{}.pvd", b.name));
  auto residuals = open_csv(dir / "residuals.csv");
  residuals << (steady ? "iteration" : "step")
            << ",time[s],outer_iterations,momentum_x[1],momentum_y[1],momentum_z[1],continuity[1],"
               "divergence_rms[1/s],momentum_linear_iterations,pressure_linear_iterations,"
               "motion_assembly_time[s],flow_time[s]\n";
  auto forces = open_csv(dir / "forces.csv");
  std::vector<Index> force_patches;
  std::vector<int> force_solid;  // per force patch: the immersed block it belongs to, or -1
  const bool coefficients = c.forces.reference_velocity > 0.0;
  forces << "time[s]";
  const char* unit_f = m.dimension() == 2 ? "N/m" : "N";
  const char* unit_m = m.dimension() == 2 ? "N" : "N*m";
  for (const auto& name : c.forces.patches) {
    force_patches.push_back(m.find_patch(name));
    force_solid.push_back(-1);
    for (int b : immersed_blocks)
      if (name.rfind(c.blocks[static_cast<std::size_t>(b)].name + "/", 0) == 0) force_solid.back() = b;
    for (const char* part : {"pressure", "viscous", "total"})
      for (const char* ax : {"x", "y", "z"}) forces << fmt::format(",{}_{}_f{}[{}]", name, part, ax, unit_f);
    for (const char* ax : {"x", "y", "z"}) forces << fmt::format(",{}_m{}[{}]", name, ax, unit_m);
    if (coefficients) forces << fmt::format(",{}_cd[1],{}_cl[1]", name, name);
  }
  for (const auto& p : c.probes) forces << fmt::format(",{}_p[Pa]", p.name);
  forces << "\n";

  std::vector<double> times, lift;
  nlohmann::json last_forces = nlohmann::json::object();
  auto record_forces = [&]() {
    forces << state.time;
    for (std::size_t k = 0; k < force_patches.size(); ++k) {
      fvm::PatchForces pf;
      if (force_solid[k] >= 0) {
        // An immersed solid: the force through the faces of the hole it cuts.
        std::vector<std::size_t> faces;
        for (std::size_t i = 0; i < immersed_owner.size(); ++i)
          if (immersed_owner[i] == force_solid[k]) faces.push_back(i);
        pf = solver.immersed_forces(state, faces, c.forces.moment_point);
      } else {
        pf = fvm::patch_forces(m, solver.geometry(), c.model.fluid, state, force_patches[k],
                               c.forces.moment_point);
      }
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
      // Linear reconstruction from the nearest computed (not hidden) cell.
      const auto grad_p = solver.pressure_gradient(state);
      nlohmann::json probes = nlohmann::json::object();
      const auto& cp = solver.overset();
      for (const auto& probe : c.probes) {
        Index best = -1;
        double d_best = INFINITY;
        for (Index cell = 0; cell < m.n_cells(); ++cell) {
          if (!cp.empty() && cp.hidden(cell)) continue;
          const double d = (m.cell_centroid(cell) - probe.position).squaredNorm();
          if (d < d_best) d_best = d, best = cell;
        }
        const double p = state.pressure[best] + grad_p[best].dot(probe.position - m.cell_centroid(best));
        forces << "," << p;
        probes[probe.name] = p;
      }
      summary["probes"] = probes;
    }
    forces << "\n";
    forces.flush();
  };
  double flow_seconds = 0.0;
  long linear_misses = 0;
  auto write_residual = [&](long index, const fvm::IterationReport& r) {
    linear_misses += r.linear_not_converged;
    residuals << index << "," << state.time << "," << r.outer_iterations << "," << r.momentum_residual[0]
              << "," << r.momentum_residual[1] << "," << r.momentum_residual[2] << ","
              << r.continuity_residual << "," << r.divergence_rms << "," << r.momentum_iterations
              << "," << r.pressure_iterations << "," << assembly_seconds << "," << flow_seconds << "\n";
  };
  long written = 0;
  auto output = [&](long index) {
    const auto grad = solver.velocity_gradient(state);
    const auto& cp = solver.overset();
    for (std::size_t b = 0; b < n_blocks; ++b) {
      const mesh::Mesh& bm = bl.meshes[b];
      const Index off = bl.join.cell_offsets[b];
      CellField u{"velocity", 3, {}}, p{"pressure", 1, {}}, w{"vorticity", 3, {}}, st{"status", 1, {}};
      for (Index cell = 0; cell < bm.n_cells(); ++cell) {
        const Index g = off + cell;
        for (int k = 0; k < 3; ++k) u.values.push_back(state.velocity[g][k]);
        p.values.push_back(state.pressure[g]);
        const auto& gr = grad[g];  // row k: grad u_k
        w.values.push_back(gr(2, 1) - gr(1, 2));
        w.values.push_back(gr(0, 2) - gr(2, 0));
        w.values.push_back(gr(1, 0) - gr(0, 1));
        st.values.push_back(cp.empty() ? 1.0 : static_cast<double>(cp.status[g]));
      }
      const std::string name = fmt::format("fields/{}_{:06d}.vtu", c.blocks[b].name, index);
      const CellField fields[] = {u, p, w, st};
      write_vtu(dir / name, bm, fields);
      // Steady runs are series in iterations: ParaView would stack datasets of equal time.
      pvd[b].add(steady ? static_cast<double>(index) : state.time, name);
    }
    ++written;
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
    summary["field_files"] = written;
    // Linear solves that missed their tolerance in the last outer iteration of a step (steady:
    // of every iteration); a few are harmless, many mean a badly conditioned system.
    summary["linear_solves_not_converged"] = linear_misses;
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
      report = solver.solve_steady(state, [&](const fvm::IterationReport& r) {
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
        fvm::GridMotion motion;
        assembly_seconds = 0.0;
        if (moving) {
          const auto t0 = Clock::now();
          motion = fvm::move_mesh(m, place_blocks(c, bl, t_new), c.time_step);
          const double move_seconds = seconds_since(t0);
          assemble(t_new - c.time_step, t_new);
          assembly_seconds += move_seconds;
        }
        const auto t1 = Clock::now();
        report = solver.advance(state, c.time_step, moving ? &motion : nullptr);
        flow_seconds = seconds_since(t1);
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
  } catch (const SimulationError& e) {
    residuals.flush();
    output(steady ? it : state.step);  // the last finite fields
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
