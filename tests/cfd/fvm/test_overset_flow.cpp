// Flow on overset grids (src/flapsim/cfd/fvm/ with the overset coupling): agreement with a
// single block on the same problem, free-stream preservation on a moving overset block, and the
// interface smoothness of the loose pressure coupling (Eq. 4.21) against the strong one (4.11).
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cmath>
#include <memory>
#include <numbers>

#include "fixtures.hpp"
#include "flapsim/cfd/generate/o_grid.hpp"
#include "flapsim/cfd/overset/cell_status.hpp"
#include "flapsim/cfd/mesh/mesh_union.hpp"
#include "flapsim/cfd/mesh/motion.hpp"
#include "flapsim/cfd/mesh/renumbering.hpp"

// gmsh 4.8 leaks on some paths (see tests/cfd/io/test_gmsh.cpp).
extern "C" const char* __lsan_default_suppressions() { return "leak:libgmsh.so\n"; }

namespace {

using namespace flapsim::cfd;
using namespace flapsim::cfd::fvm;
using namespace flapsim::cfd::fvm::testing;
using mesh::Index;

// Structured rectangle whose four sides form one patch "outer".
Mesh patch_block(int n, double half, double angle, const Vec3& centre) {
  const Eigen::Matrix3d r = Eigen::AngleAxisd(angle, Vec3::UnitZ()).toRotationMatrix();
  auto block = mesh::structured_block("child", n + 1, n + 1, 1, [&](int i, int j, int) {
    return Vec3(centre + r * Vec3(-half + 2.0 * half * i / n, -half + 2.0 * half * j / n, 0.0));
  });
  mesh::rename_patches(block, block.patch_names, "outer");
  return Mesh::from_elements(block);
}

FlowModel cavity_model(bool loose) {
  FlowModel model;
  model.fluid = {1.0, 0.01};  // Re = 100 with a unit lid speed
  model.discretisation.time = TimeScheme::steady;
  model.coupling.max_outer_iterations = 4000;
  model.coupling.tolerance = 1e-7;
  model.coupling.loose_overset_coupling = loose;
  tight_linear_solvers(model);
  return model;
}

double overset_cavity_difference(bool loose) {
  const auto lid = [](const Vec3&, double) { return Vec3(1.0, 0.0, 0.0); };
  // Single block.
  const Mesh single = rectangle(40, 40, 0.0, 0.0, 1.0, 1.0);
  FlowModel m1 = cavity_model(loose);
  m1.boundaries = conditions(single, {{"jmax", wall(lid)}});
  FlowSolver s1(single, m1);
  FlowState st1 = s1.initial_state(Vec3::Zero(), 0.0);
  EXPECT_TRUE(s1.solve_steady(st1).converged);
  // The same background with a finer patch, rotated, over its middle.
  auto o = make_overset_run(rectangle(40, 40, 0.0, 0.0, 1.0, 1.0), patch_block(30, 0.2, 0.3, Vec3(0.5, 0.55, 0)),
                        0.08, cavity_model(loose), {{"bg/jmax", wall(lid)}}, Vec3::Zero());
  const IterationReport r = o->solver->solve_steady(o->state);
  EXPECT_TRUE(r.converged) << r.outer_iterations;
  EXPECT_GT(o->assembly.counts[0].hidden, 0);
  // Compare on the background's active cells (same cells as the single block).
  double worst = 0.0;
  for (Index c = 0; c < single.n_cells(); ++c) {
    if (!o->solver->overset().active(c)) continue;
    worst = std::max(worst, (o->state.velocity[c] - st1.velocity[c]).norm());
  }
  return worst;
}

TEST(OversetFlow, CavityWithAnOversetPatchAgreesWithTheSingleBlockStrongCoupling) {
  const double d = overset_cavity_difference(false);
  RecordProperty("max_velocity_difference", std::to_string(d));
  std::cout << "strong coupling: max |u_overset - u_single| = " << d << " lid speeds\n";
  EXPECT_LT(d, 0.0025);  // lid speeds (0.0017 measured); the patch is finer: the mesh error
}

TEST(OversetFlow, CavityWithAnOversetPatchAgreesWithTheSingleBlockLooseCoupling) {
  const double d = overset_cavity_difference(true);
  RecordProperty("max_velocity_difference", std::to_string(d));
  std::cout << "loose coupling: max |u_overset - u_single| = " << d << " lid speeds\n";
  EXPECT_LT(d, 0.0025);  // 0.0017 measured
}

// The pressure-correction matrices of the overset cavity (hidden hole, fringe rows into the other
// block) at a refinement: the mean BiCGStab iterations per pressure solve with the agglomeration
// multigrid over the first 20 outer iterations (issue 14: counts that do not grow with the mesh).
double overset_pressure_iterations(int n, linear::Preconditioner preconditioner) {
  const auto lid = [](const Vec3&, double) { return Vec3(1.0, 0.0, 0.0); };
  FlowModel model = cavity_model(false);
  model.coupling.max_outer_iterations = 20;
  model.coupling.pressure_solver.preconditioner = preconditioner;
  model.coupling.pressure_solver.setup_reuse = 1;
  auto o = make_overset_run(rectangle(n, n, 0.0, 0.0, 1.0, 1.0), patch_block(3 * n / 4, 0.2, 0.3, Vec3(0.5, 0.55, 0)),
                            0.08, model, {{"bg/jmax", wall(lid)}}, Vec3::Zero());
  double sum = 0.0;
  int count = 0;
  o->solver->solve_steady(o->state, [&](const IterationReport& r) {
    sum += r.pressure_iterations;
    ++count;
  });
  return sum / count;
}

TEST(OversetFlow, AgglomerationMultigridIterationsDoNotGrowWithTheOversetMesh) {
  std::vector<double> mg, ilu;
  for (int n : {40, 80, 160}) {
    mg.push_back(overset_pressure_iterations(n, linear::Preconditioner::multigrid));
    if (n < 160) ilu.push_back(overset_pressure_iterations(n, linear::Preconditioner::ilu0));
    std::cout << n << "^2 background: mean pressure iterations, multigrid " << mg.back()
              << (n < 160 ? fmt::format(", ILU(0) {}", ilu.back()) : std::string()) << "\n";
  }
  RecordProperty("multigrid_iterations", fmt::format("{} {} {}", mg[0], mg[1], mg[2]));
  // 14.8, 16.6, 20.0 measured over 16x the cells, where ILU(0)'s went 76, 169 (300, its limit,
  // on 160^2); without the row scaling of the interpolation rows (multigrid.hpp) it was 22, 29, 83
  // (over 40 outer iterations).
  EXPECT_LT(mg[2], 1.5 * mg[0]);
  EXPECT_GT(ilu[1], 1.8 * ilu[0]);
}

// Uniform flow through a background with a block moving and turning inside it.
double overset_free_stream_error(bool loose) {
  const Vec3 u_inf(0.2, 0.05, 0.0);
  FlowModel model;
  model.fluid = {1.0, 1e-3};
  model.discretisation.time = TimeScheme::bdf2;
  model.coupling.max_outer_iterations = 5;
  model.coupling.first_step_outer_iterations = 5;
  model.coupling.loose_overset_coupling = loose;
  tight_linear_solvers(model);
  auto o = make_overset_run(rectangle(40, 24, 0.0, 0.0, 2.0, 1.2), patch_block(16, 0.25, 0.0, Vec3(0.8, 0.6, 0)),
                        0.05, model,
                        {{"bg/imin", uniform_inlet(u_inf)}, {"bg/jmin", uniform_inlet(u_inf)},
                         {"bg/jmax", uniform_inlet(u_inf)}, {"bg/imax", outlet()}},
                        u_inf);
  const double dt = 0.1;
  double worst = 0.0;
  mesh::Mesh& um = o->join.mesh;
  const Index p0 = o->join.point_offsets[1];
  for (int step = 1; step <= 10; ++step) {
    const double t = step * dt;
    mesh::RigidPose pose;
    pose.pivot = Vec3(0.8, 0.6, 0);
    pose.translation = Vec3(0.3 * t, 0.05 * std::sin(3 * t), 0);
    pose.rotation = Eigen::AngleAxisd(0.4 * t, Vec3::UnitZ()).toRotationMatrix();
    o->grid->set_pose(1, pose);
    std::vector<Vec3> pts = um.points();
    for (std::size_t i = 0; i < o->reference.size(); ++i) pts[p0 + i] = pose.apply(o->reference[i]);
    const GridMotion motion = move_mesh(um, pts, dt);
    o->assemble();
    o->solver->advance(o->state, dt, &motion);
    for (Index c = 0; c < um.n_cells(); ++c) {
      if (o->solver->overset().hidden(c)) continue;
      worst = std::max(worst, (o->state.velocity[c] - u_inf).norm());
      worst = std::max(worst, std::abs(o->state.pressure[c]));
    }
  }
  return worst;
}

TEST(OversetFlow, UniformFlowStaysUniformAroundAMovingTurningBlockStrongCoupling) {
  EXPECT_LT(overset_free_stream_error(false), 1e-9);
}

TEST(OversetFlow, UniformFlowStaysUniformAroundAMovingTurningBlockLooseCoupling) {
  EXPECT_LT(overset_free_stream_error(true), 1e-9);
}

}  // namespace

namespace {

// Pressure roughness at the overset interface: over the active cells next to a fringe cell,
// the largest |p_c - mean of its computed neighbours|, relative to the pressure range.
double interface_spike(const OversetRun& o) {
  const Mesh& m = o.join.mesh;
  const auto& cp = o.solver->overset();
  const auto& p = o.state.pressure;
  double lo = INFINITY, hi = -INFINITY, worst = 0.0;
  for (Index c = 0; c < m.n_cells(); ++c)
    if (!cp.hidden(c)) lo = std::min(lo, p[c]), hi = std::max(hi, p[c]);
  for (Index c = 0; c < m.n_cells(); ++c) {
    if (!cp.active(c)) continue;
    bool near = false;
    double s = 0.0;
    int n = 0;
    for (Index nb : m.cell_neighbours(c)) {
      if (nb < 0 || cp.hidden(nb)) continue;
      near = near || cp.fringe(nb);
      s += p[nb];
      ++n;
    }
    if (near && n > 0) worst = std::max(worst, std::abs(p[c] - s / n));
  }
  return worst / (hi - lo);
}

double cylinder_spike(bool loose, double dt) {
  generate::OGridParams og;
  og.centre = Vec3(0.0, 0.0, 0.0);
  og.radius = 0.05;
  og.outer_radius = 0.2;
  og.n_around = 64;
  og.n_radial = 16;
  og.growth = 1.08;
  FlowModel model;  // Fluent's default air (spec/cfd.md §8)
  model.discretisation.time = TimeScheme::euler;
  model.coupling.loose_overset_coupling = loose;
  model.coupling.max_outer_iterations = 20;
  model.coupling.first_step_outer_iterations = 100;
  model.coupling.tolerance = 1e-8;
  tight_linear_solvers(model);
  const Vec3 u_in(0.01, 0.0, 0.0);
  auto o = make_overset_run(rectangle(48, 32, -0.6, -0.4, 0.9, 0.4), Mesh::from_elements(generate::o_grid(og)), 0.06,
                        model,
                        {{"bg/imin", uniform_inlet(u_in)}, {"bg/imax", outlet()},
                         {"bg/jmin", {BcType::symmetry, {}, 0.0, ""}}, {"bg/jmax", {BcType::symmetry, {}, 0.0, ""}},
                         {"child/wall", wall()}},
                        u_in);
  for (int k = 0; k < 3; ++k) o->solver->advance(o->state, dt, nullptr);
  return interface_spike(*o);
}

TEST(OversetFlow, BothPressureCouplingsKeepTheInterfaceFreeOfSpikesAtSmallTimeSteps) {
  // Fig. 4.14: cylinder on overset grids at dt = 0.1 ms. The dissertation saw spikes with the
  // strong coupling (4.11) that the loose one (4.21) removed; here the strong coupling
  // re-interpolates the fringe pressure after every correction and shows none, and the loose
  // coupling's fringe pressure (its own continuity equation) is a little rougher. Both are
  // bounded; the figures go to docs/theory/fvm.md.
  const double strong = cylinder_spike(false, 1e-4);
  const double loose = cylinder_spike(true, 1e-4);
  RecordProperty("spike_strong", std::to_string(strong));
  RecordProperty("spike_loose", std::to_string(loose));
  std::cout << "interface pressure spike (share of the pressure range): strong " << strong << ", loose " << loose << "\n";
  EXPECT_LT(strong, 0.005);
  EXPECT_LT(loose, 0.01);
}

}  // namespace
