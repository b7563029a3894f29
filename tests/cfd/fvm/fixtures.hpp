#pragma once
// Meshes, models and field metrics shared by the flow-solver tests.
#include <cmath>
#include <functional>
#include <map>
#include <numbers>
#include <random>
#include <string>

#include <memory>

#include "flapsim/cfd/fvm/analytic.hpp"
#include "flapsim/cfd/fvm/flow_solver.hpp"
#include "flapsim/cfd/mesh/mesh.hpp"
#include "flapsim/cfd/mesh/mesh_union.hpp"
#include "flapsim/cfd/mesh/structured.hpp"
#include "flapsim/cfd/overset/assembly.hpp"

namespace flapsim::cfd::fvm::testing {

using mesh::Mesh;

/// nx x ny quads on [x0, x1] x [y0, y1] (patches imin, imax, jmin, jmax), with the interior nodes
/// moved by `perturb` (a fraction of the cell size, random, reproducible) for non-orthogonal
/// meshes.
inline Mesh rectangle(int nx, int ny, double x0, double y0, double x1, double y1,
                      double perturb = 0.0, unsigned seed = 7) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> r(-1.0, 1.0);
  const double hx = (x1 - x0) / nx, hy = (y1 - y0) / ny;
  auto block = mesh::structured_block("box", nx + 1, ny + 1, 1, [&](int i, int j, int) {
    Vec3 x(x0 + i * hx, y0 + j * hy, 0.0);
    if (perturb > 0.0 && i > 0 && i < nx && j > 0 && j < ny) {
      x.x() += perturb * hx * r(rng);
      x.y() += perturb * hy * r(rng);
    }
    return x;
  });
  return Mesh::from_elements(block);
}

/// Conditions by patch name (every patch of the mesh must be named).
inline BoundaryConditions conditions(const Mesh& m, const std::map<std::string, BoundaryCondition>& by_name) {
  BoundaryConditions out;
  for (const auto& p : m.patches()) {
    auto it = by_name.find(p.name);
    out.push_back(it == by_name.end() ? BoundaryCondition{} : it->second);
  }
  return out;
}

inline BoundaryCondition wall(VelocityFunction v = {}) { return {BcType::wall, std::move(v), 0.0, "wall"}; }
inline BoundaryCondition inlet(VelocityFunction v) {
  return {BcType::velocity_inlet, std::move(v), 0.0, "inlet"};
}
inline BoundaryCondition outlet(double p = 0.0) { return {BcType::pressure_outlet, {}, p, "outlet"}; }
inline BoundaryCondition uniform_inlet(const Vec3& u) {
  return inlet([u](const Vec3&, double) { return u; });
}

/// Taylor-Green vortices `tg` on n x n cells of [0, pi]^2 with the exact velocity on the boundary,
/// advanced under `model` (its fluid and boundaries set here) from the exact start to `end` in
/// steps of dt: the velocity per cell.
inline std::vector<Vec3> taylor_green_velocity(const analytic::TaylorGreen& tg, int n, FlowModel model, double dt,
                                               double end) {
  const Mesh m = rectangle(n, n, 0.0, 0.0, std::numbers::pi, std::numbers::pi);
  model.fluid = {tg.density, tg.viscosity};
  const BoundaryCondition exact = inlet([tg](const Vec3& x, double t) { return tg.velocity(x, t); });
  model.boundaries = conditions(m, {{"imin", exact}, {"imax", exact}, {"jmin", exact}, {"jmax", exact}});
  FlowSolver solver(m, model);
  FlowState s = solver.initial_state([&](const Vec3& x) { return tg.velocity(x, 0.0); },
                                     [&](const Vec3& x) { return tg.pressure(x, 0.0); });
  const int steps = static_cast<int>(std::lround(end / dt));
  for (int k = 0; k < steps; ++k) solver.advance(s, dt);
  return s.velocity;
}

/// A background ("bg") and one child block ("child"), joined into one mesh, with the overset
/// grid that assembles them and the solver.
struct OversetRun {
  std::unique_ptr<overset::OversetGrid> grid;
  mesh::MeshUnion join;
  std::unique_ptr<FlowSolver> solver;
  FlowState state;
  overset::Assembly assembly;
  std::vector<Vec3> reference;  ///< the child's reference nodes

  void assemble() {
    grid->assemble({}, assembly);
    solver->set_overset(make_overset_coupling(assembly, join.cell_offsets), state);
  }
  /// Indices of all immersed faces (an immersed child's whole surface).
  std::vector<std::size_t> all_immersed() const {
    std::vector<std::size_t> i(solver->immersed_faces().size());
    for (std::size_t k = 0; k < i.size(); ++k) i[k] = k;
    return i;
  }
};

/// transition > 0: the child is a body-fitted overset block, its patch "outer" the overset
/// boundary ("wall", if it has one, seeds the cut); transition == 0: the child is an immersed
/// solid (its own patches get walls, never used). `bcs` by union patch name ("bg/...").
inline std::unique_ptr<OversetRun> make_overset_run(Mesh background, Mesh child, double transition,
                                                    FlowModel model,
                                                    std::map<std::string, BoundaryCondition> bcs,
                                                    const Vec3& initial) {
  auto r = std::make_unique<OversetRun>();
  background.set_name("bg");
  child.set_name("child");
  r->reference = child.points();
  overset::BlockSpec spec;
  spec.parent = 0;
  spec.cut.outer_patch = "outer";
  if (transition > 0.0) {
    spec.cut.wall_patch = child.find_patch("wall") >= 0 ? "wall" : "";
    spec.cut.transition_width = transition;
    bcs["child/outer"] = {BcType::overset, {}, 0.0, "overset"};
  } else {
    spec.immersed = true;
    for (const auto& p : child.patches()) bcs["child/" + p.name] = {BcType::wall, {}, 0.0, "immersed"};
  }
  const Mesh* blocks[] = {&background, &child};
  r->join = mesh::mesh_union(blocks);
  r->grid = std::make_unique<overset::OversetGrid>(std::vector<Mesh>{background, child},
                                                   std::vector<overset::BlockSpec>{{}, spec});
  model.boundaries = conditions(r->join.mesh, bcs);
  r->solver = std::make_unique<FlowSolver>(r->join.mesh, model);
  r->state = r->solver->initial_state(initial, 0.0);
  r->assemble();
  return r;
}

/// Linear solves to tight tolerances: the tests measure the discretisation, not the linear
/// solvers.
inline void tight_linear_solvers(FlowModel& model) {
  model.coupling.momentum_solver.relative_tolerance = 1e-8;
  model.coupling.pressure_solver.relative_tolerance = 1e-8;
  model.coupling.momentum_solver.max_iterations = 300;
  model.coupling.pressure_solver.max_iterations = 300;
}

/// High-frequency content of a cell field: ||p - mean of face neighbours|| / ||p - mean||
/// (about h^2-small for a smooth field, O(1) for a checkerboard).
inline double checkerboard(const Mesh& m, const std::vector<double>& p) {
  const mesh::Index nc = m.n_cells();
  double mean = 0.0;
  for (double v : p) mean += v;
  mean /= static_cast<double>(nc);
  double num = 0.0, den = 0.0;
  for (mesh::Index c = 0; c < nc; ++c) {
    double s = 0.0;
    int n = 0;
    for (mesh::Index nb : m.cell_neighbours(c))
      if (nb >= 0) {
        s += p[nb];
        ++n;
      }
    if (n < static_cast<int>(m.cell_neighbours(c).size())) continue;  // interior cells only
    const double d = p[c] - s / n;
    num += d * d;
    den += (p[c] - mean) * (p[c] - mean);
  }
  return den > 0.0 ? std::sqrt(num / den) : 0.0;
}

}  // namespace flapsim::cfd::fvm::testing
