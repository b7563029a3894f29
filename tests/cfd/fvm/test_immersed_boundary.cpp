// Immersed boundaries from hole cutting (spec/cfd.md, unified framework (c); Fig. 4.19 d): a
// meshed solid cuts the background and the faces of the hole are no-slip walls. Proofs: an
// immersed wall on grid lines gives the body-fitted channel exactly; uniform flow stays uniform
// past a solid moving with it (the hole moves through the grid); the cavity cylinder's force and
// flow agree with the body-fitted overset grid of Fig. 4.19 (c).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "fixtures.hpp"
#include "flapsim/cfd/generate/disc.hpp"
#include "flapsim/cfd/generate/o_grid.hpp"
#include "flapsim/cfd/mesh/mesh_union.hpp"
#include "flapsim/cfd/mesh/motion.hpp"
#include "flapsim/cfd/overset/assembly.hpp"

namespace {

using namespace flapsim::cfd;
using namespace flapsim::cfd::fvm;
using namespace flapsim::cfd::fvm::testing;
using mesh::Index;

// A rectangle whose four sides are one patch "outer".
Mesh slab(double x0, double y0, double x1, double y1) {
  auto b = mesh::structured_block("slab", 5, 3, 1, [&](int i, int j, int) {
    return Vec3(x0 + (x1 - x0) * i / 4.0, y0 + (y1 - y0) * j / 2.0, 0.0);
  });
  mesh::rename_patches(b, b.patch_names, "outer");
  return Mesh::from_elements(b);
}

TEST(ImmersedBoundary, AnImmersedWallOnGridLinesGivesTheBodyFittedChannel) {
  // The top three rows of a 40 x 12 channel lie in the solid: the flow sees a channel of height
  // 0.3 m whose upper wall is the hole's edge, on the same cells as a 40 x 9 body-fitted channel.
  const double h = 0.3, u_max = 0.1;
  FlowModel model;
  model.fluid = {1.0, 0.01};
  model.discretisation.time = TimeScheme::steady;
  model.coupling.max_outer_iterations = 3000;
  model.coupling.tolerance = 1e-10;
  tight_linear_solvers(model);
  model.coupling.momentum_solver.relative_tolerance = 1e-10;
  model.coupling.pressure_solver.relative_tolerance = 1e-10;
  const auto profile = [=](const Vec3& x, double) {
    return x.y() < h ? parabolic_profile(u_max, x.y(), h, Vec3::UnitX()) : Vec3(Vec3::Zero());
  };
  auto ib = make_overset_run(rectangle(40, 12, 0.0, 0.0, 2.0, 0.4), slab(0.01, 0.3, 1.99, 0.39), 0.0, model,
                     {{"bg/imin", inlet(profile)}, {"bg/imax", outlet()}, {"bg/jmin", wall()},
                      {"bg/jmax", wall()}},
                     Vec3::Zero());
  ASSERT_EQ(ib->solver->immersed_faces().size(), 40u);
  EXPECT_TRUE(ib->solver->solve_steady(ib->state).converged);

  const Mesh fitted = rectangle(40, 9, 0.0, 0.0, 2.0, h);
  model.boundaries = conditions(fitted, {{"imin", inlet(profile)}, {"imax", outlet()}, {"jmin", wall()}, {"jmax", wall()}});
  FlowSolver solver(fitted, model);
  FlowState st = solver.initial_state(Vec3::Zero(), 0.0);
  EXPECT_TRUE(solver.solve_steady(st).converged);

  // Same cells in the same order (row by row, the fitted rows first).
  double du = 0.0, dp = 0.0, p_range = 0.0;
  for (Index c = 0; c < fitted.n_cells(); ++c) {
    ASSERT_TRUE(ib->solver->overset().active(c));
    ASSERT_LT((ib->join.mesh.cell_centroid(c) - fitted.cell_centroid(c)).norm(), 1e-12);
    du = std::max(du, (ib->state.velocity[c] - st.velocity[c]).norm());
    dp = std::max(dp, std::abs(ib->state.pressure[c] - st.pressure[c]));
    p_range = std::max(p_range, std::abs(st.pressure[c] - st.pressure[fitted.n_cells() - 1]));
  }
  EXPECT_LT(du, 1e-7 * u_max);
  EXPECT_LT(dp, 1e-6 * p_range);
  // The developed profile is Poiseuille's, and the wall shear on the solid is the fitted wall's.
  const Index last_column = 39;
  for (int j = 0; j < 9; ++j) {
    const Index c = j * 40 + last_column;
    const double y = fitted.cell_centroid(c).y();
    EXPECT_NEAR(ib->state.velocity[c].x(), parabolic_profile(u_max, y, h, Vec3::UnitX()).x(), 0.01 * u_max);
  }
  const PatchForces on_solid = ib->solver->immersed_forces(ib->state, ib->all_immersed(), Vec3::Zero());
  const PatchForces on_wall = patch_forces(fitted, solver.geometry(), model.fluid, st, fitted.find_patch("jmax"), Vec3::Zero());
  EXPECT_NEAR(on_solid.viscous.x(), on_wall.viscous.x(), 1e-6 * std::abs(on_wall.viscous.x()));
  EXPECT_NEAR(on_solid.pressure.y(), on_wall.pressure.y(), 1e-6 * std::abs(on_wall.pressure.y()));
  EXPECT_GT(on_solid.viscous.x(), 0.0);  // the flow drags the wall downstream
}

TEST(ImmersedBoundary, UniformFlowStaysUniformPastASolidMovingWithIt) {
  // The hole moves through the background: cells are covered and uncovered every step.
  const Vec3 u_inf(0.1, 0.02, 0.0);
  FlowModel model;
  model.fluid = {1.0, 1e-3};
  model.discretisation.time = TimeScheme::bdf2;
  model.coupling.max_outer_iterations = 5;
  model.coupling.first_step_outer_iterations = 5;
  tight_linear_solvers(model);
  generate::DiscParams dp;
  dp.centre = Vec3(0.6, 0.5, 0.0);
  dp.radius = 0.15;
  dp.n_around = 48;
  auto r = make_overset_run(rectangle(40, 20, 0.0, 0.0, 2.0, 1.0), Mesh::from_elements(generate::disc(dp)), 0.0, model,
                    {{"bg/imin", uniform_inlet(u_inf)}, {"bg/jmin", uniform_inlet(u_inf)},
                     {"bg/jmax", uniform_inlet(u_inf)}, {"bg/imax", outlet()}},
                    u_inf);
  mesh::Mesh& um = r->join.mesh;
  const Index p0 = r->join.point_offsets[1];
  const double dt = 0.5;  // the solid crosses a background cell in one step
  double worst = 0.0;
  long changed = 0;
  std::vector<std::uint8_t> before = r->solver->overset().status;
  for (int step = 1; step <= 8; ++step) {
    mesh::RigidPose pose;
    pose.translation = u_inf * (step * dt);
    r->grid->set_pose(1, pose);
    std::vector<Vec3> pts = um.points();
    for (std::size_t i = 0; i < r->reference.size(); ++i) pts[p0 + i] = pose.apply(r->reference[i]);
    const GridMotion motion = move_mesh(um, pts, dt);
    r->assemble();
    r->solver->set_immersed_velocity(std::vector<Vec3>(r->solver->immersed_faces().size(), u_inf));
    r->solver->advance(r->state, dt, &motion);
    const auto& now = r->solver->overset().status;
    for (std::size_t c = 0; c < now.size(); ++c) changed += now[c] != before[c];
    before = now;
    for (Index c = 0; c < um.n_cells(); ++c) {
      if (r->solver->overset().hidden(c)) continue;
      worst = std::max(worst, (r->state.velocity[c] - u_inf).norm());
      worst = std::max(worst, std::abs(r->state.pressure[c]));
    }
  }
  EXPECT_GT(changed, 40);
  EXPECT_LT(worst, 1e-9);
}

TEST(ImmersedBoundary, CavityCylinderAgreesWithTheBodyFittedOversetGrid) {
  // Fig. 4.19 (c) against (d) at Re = 100 (unit lid, nu = 0.01): a cylinder of diameter 0.2 at
  // the centre, body-fitted (O-grid to 0.5) or immersed (a meshed disc), on a 60 x 60 background.
  FlowModel model;
  model.fluid = {1.0, 0.01};
  model.discretisation.time = TimeScheme::steady;
  model.coupling.max_outer_iterations = 3000;
  model.coupling.tolerance = 1e-6;
  const auto lid = [](const Vec3&, double) { return Vec3(1.0, 0.0, 0.0); };
  const std::map<std::string, BoundaryCondition> bcs{{"bg/jmax", wall(lid)}};
  generate::OGridParams og;
  og.centre = Vec3(0.5, 0.5, 0.0);
  og.radius = 0.1;
  og.outer_radius = 0.25;
  og.n_around = 64;
  og.n_radial = 14;
  og.growth = 1.06;
  std::map<std::string, BoundaryCondition> fitted_bcs = bcs;
  fitted_bcs["child/wall"] = wall();
  auto fitted = make_overset_run(rectangle(60, 60, 0.0, 0.0, 1.0, 1.0), Mesh::from_elements(generate::o_grid(og)), 0.05,
                         model, fitted_bcs, Vec3::Zero());
  EXPECT_TRUE(fitted->solver->solve_steady(fitted->state).converged);
  generate::DiscParams dp;
  dp.centre = og.centre;
  dp.radius = og.radius;
  dp.n_around = 64;
  auto ib = make_overset_run(rectangle(60, 60, 0.0, 0.0, 1.0, 1.0), Mesh::from_elements(generate::disc(dp)), 0.0, model,
                     bcs, Vec3::Zero());
  EXPECT_TRUE(ib->solver->solve_steady(ib->state).converged);

  const Mesh& fm = fitted->join.mesh;
  const PatchForces f_fitted = patch_forces(fm, fitted->solver->geometry(), model.fluid, fitted->state,
                                            fm.find_patch("child/wall"), og.centre);
  const PatchForces f_ib = ib->solver->immersed_forces(ib->state, ib->all_immersed(), og.centre);
  const double rel = std::abs(f_ib.total().x() - f_fitted.total().x()) / std::abs(f_fitted.total().x());
  std::cout << "cavity cylinder drag: body-fitted " << f_fitted.total().x() << ", immersed "
            << f_ib.total().x() << " (" << 100 * rel << " %)\n";
  RecordProperty("drag_relative_difference", std::to_string(rel));
  EXPECT_LT(f_fitted.total().x(), 0.0);  // the primary vortex returns against the lid below its centre
  EXPECT_LT(rel, 0.15);
  // The flow away from the body (beyond the O-grid) agrees on the background's cells.
  double du = 0.0;
  for (Index c = 0; c < 3600; ++c) {
    if ((fm.cell_centroid(c) - og.centre).norm() < og.outer_radius + 0.05) continue;
    du = std::max(du, (ib->state.velocity[c] - fitted->state.velocity[c]).norm());
  }
  std::cout << "max |u_immersed - u_fitted| away from the body: " << du << " lid speeds\n";
  RecordProperty("velocity_difference", std::to_string(du));
  EXPECT_LT(du, 0.02);
}

}  // namespace
