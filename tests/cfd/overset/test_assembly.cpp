// Overset assembly: no orphans, every fringe cell interpolated, linear stencils exact for linear
// fields, for one and two moving bodies and for nested layers, over many steps of motion.
#include <gtest/gtest.h>

#include <map>

#include "fixtures.hpp"
#include "flapsim/cfd/generate/disc.hpp"
#include "flapsim/core/error.hpp"

using namespace flapsim::cfd;
using overset::CellStatus;

namespace {

double linear_field(const mesh::Vec3& x) { return 1.5 - 2.0 * x.x() + 0.7 * x.y() + 0.3 * x.z(); }

// Invariants of a good assembly.
void expect_consistent(const overset::OversetGrid& grid, const overset::Assembly& a, bool linear) {
  EXPECT_TRUE(a.orphans.empty());
  std::size_t n_fringe = 0;
  for (int b = 0; b < grid.n_blocks(); ++b) n_fringe += static_cast<std::size_t>(a.counts[static_cast<std::size_t>(b)].fringe);
  ASSERT_EQ(a.stencils.size(), n_fringe);
  for (std::size_t s = 0; s < a.stencils.size(); ++s) {
    const int rb = a.stencils.receiver_block[s], db = a.stencils.donor_block[s];
    const mesh::Index rc = a.stencils.receiver_cell[s];
    EXPECT_EQ(a.status[static_cast<std::size_t>(rb)][static_cast<std::size_t>(rc)], CellStatus::fringe);
    EXPECT_NE(rb, db);
    double sum = 0.0, value = 0.0;
    for (mesh::Index k = a.stencils.offsets[s]; k < a.stencils.offsets[s + 1]; ++k) {
      const mesh::Index d = a.stencils.donor_cells[static_cast<std::size_t>(k)];
      EXPECT_NE(a.status[static_cast<std::size_t>(db)][static_cast<std::size_t>(d)], CellStatus::hidden);
      const double w = a.stencils.weights[static_cast<std::size_t>(k)];
      sum += w;
      value += w * linear_field(grid.mesh(db).cell_centroid(d));
      if (!linear) {
        EXPECT_GT(w, 0.0);
      }
    }
    EXPECT_NEAR(sum, 1.0, 1e-12);
    if (linear) {
      EXPECT_NEAR(value, linear_field(grid.mesh(rb).cell_centroid(rc)), 1e-11);
    }
  }
  // Hidden cells never touch active cells of their own block: fringe cells separate them.
  for (int b = 0; b < grid.n_blocks(); ++b) {
    const auto& m = grid.mesh(b);
    const auto& st = a.status[static_cast<std::size_t>(b)];
    for (mesh::Index f = 0; f < m.n_internal_faces(); ++f) {
      const auto s0 = st[static_cast<std::size_t>(m.face_owner(f))], s1 = st[static_cast<std::size_t>(m.face_neighbour(f))];
      EXPECT_FALSE((s0 == CellStatus::hidden && s1 == CellStatus::active) ||
                   (s1 == CellStatus::hidden && s0 == CellStatus::active));
    }
  }
}

}  // namespace

TEST(Assembly, CircleInABoxHasNoOrphansAndLinearStencilsAreExact) {
  std::vector<mesh::Mesh> meshes;
  meshes.push_back(fixtures::box_2d("background", 1.0, 80));
  meshes.push_back(fixtures::o_grid(0.15, 0.5, 96, 24));
  overset::OversetGrid grid(std::move(meshes), {overset::BlockSpec{}, fixtures::child_of(0, 0.08)});
  const auto a = grid.assemble({});
  expect_consistent(grid, a, true);
  EXPECT_GT(a.counts[0].hidden, 0);
  EXPECT_GT(a.counts[0].fringe, 0);
  EXPECT_EQ(a.counts[1].fringe, 96);  // the outermost ring
  EXPECT_EQ(a.linear_fallbacks, 0);
  overset::AssemblyOptions idw;
  idw.scheme = overset::InterpolationScheme::inverse_distance;
  expect_consistent(grid, grid.assemble(idw), false);
}

TEST(Assembly, TwoMovingBodiesStayConsistentOverManySteps) {
  std::vector<mesh::Mesh> meshes;
  meshes.push_back(fixtures::box_2d("background", 1.0, 100));
  meshes.push_back(fixtures::o_grid(0.08, 0.25, 64, 16, mesh::Vec3(-0.4, 0.0, 0)));
  meshes.push_back(fixtures::o_grid(0.08, 0.25, 64, 16, mesh::Vec3(0.4, 0.0, 0)));
  overset::OversetGrid grid(std::move(meshes), {overset::BlockSpec{}, fixtures::child_of(0, 0.04),
                                                fixtures::child_of(0, 0.04)});
  mesh::PrescribedRigidMotion left, right;
  left.translation[1] = {0.0, 0.3, 0.5, 0.0, 0.0};
  left.angle = {0.0, 1.0, 0.5, 0.0, 0.0};
  left.pivot = mesh::Vec3(-0.4, 0.0, 0);
  right.translation[0] = {0.0, 0.0, 0.0, 0.0, -0.05};
  right.angle = {0.0, 0.0, 0.0, 0.0, -2.0};
  right.pivot = mesh::Vec3(0.45, 0.05, 0);  // rotates about an off-centre point
  long cold_steps = 0, warm_steps = 0;
  for (int step = 0; step <= 30; ++step) {
    const double t = 0.05 * step;
    grid.set_pose(1, left.pose(t));
    grid.set_pose(2, right.pose(t));
    const auto a = grid.assemble({});
    expect_consistent(grid, a, true);
    (step == 0 ? cold_steps : warm_steps) += a.search.steps / std::max(1L, a.search.walks);
  }
  // Warm starts from last step's hosts make the average walk shorter than the first (cold) one.
  EXPECT_LT(warm_steps / 30.0, static_cast<double>(cold_steps));
}

TEST(Assembly, NestedLayersLikeTheVehicleTopology) {
  std::vector<mesh::Mesh> meshes;
  meshes.push_back(fixtures::box_2d("background", 1.0, 50));
  meshes.push_back(fixtures::box_2d("transition", 0.45, 60));  // no wall: a "solid" block seed
  meshes.push_back(fixtures::o_grid(0.08, 0.25, 80, 20, mesh::Vec3(0.02, 0.01, 0)));
  overset::OversetGrid grid(std::move(meshes), {overset::BlockSpec{}, fixtures::child_of(0, 0.08, ""),
                                                fixtures::child_of(1, 0.03)});
  const auto a = grid.assemble({});
  expect_consistent(grid, a, true);
  // The transition block is cut by the body and cuts the background.
  EXPECT_GT(a.counts[1].hidden, 0);
  EXPECT_GT(a.counts[0].hidden, 0);
  mesh::PrescribedRigidMotion m;
  m.angle = {0.0, 0.5, 1.0, 0.0, 0.0};
  m.translation[0] = {0.0, 0.1, 1.0, 0.0, 0.0};
  for (double t : {0.1, 0.2, 0.3}) {
    grid.set_pose(2, m.pose(t));
    expect_consistent(grid, grid.assemble({}), true);
  }
}

TEST(Assembly, PlateWingIn3DHasNoOrphans) {
  std::vector<mesh::Mesh> meshes;
  meshes.push_back(fixtures::box_3d("background", 1.0, 30));
  meshes.push_back(fixtures::plate_block(0.5, 24, 0.5, 0.08, 0.5));
  overset::OversetGrid grid(std::move(meshes), {overset::BlockSpec{}, fixtures::child_of(0, 0.1)});
  mesh::PrescribedRigidMotion pitch;
  pitch.angle = {0.0, 0.6, 1.0, 0.0, 0.0};
  pitch.axis = mesh::Vec3::UnitZ();
  for (double t : {0.0, 0.1, 0.2}) {
    grid.set_pose(1, pitch.pose(t));
    const auto a = grid.assemble({});
    expect_consistent(grid, a, true);
    EXPECT_GT(a.counts[0].hidden, 0);
  }
}

TEST(Assembly, OrphansAreReportedWithLocationOrRefused) {
  std::vector<mesh::Mesh> meshes;
  meshes.push_back(fixtures::box_2d("background", 1.0, 20));  // coarse: overlap too thin
  meshes.push_back(fixtures::o_grid(0.27, 0.3, 64, 3));  // a thin ring: the fringe falls in the body
  auto spec = fixtures::child_of(0, 0.02);
  overset::OversetGrid grid(std::move(meshes), {overset::BlockSpec{}, spec});
  try {
    (void)grid.assemble({});
    FAIL() << "expected orphans";
  } catch (const flapsim::MeshError& e) {
    EXPECT_NE(std::string(e.what()).find("orphan"), std::string::npos) << e.what();
  }
  overset::AssemblyOptions allow;
  allow.allow_orphans = true;
  const auto a = grid.assemble(allow);
  ASSERT_FALSE(a.orphans.empty());
  EXPECT_FALSE(a.orphans.front().reason.empty());
  EXPECT_LT(a.orphans.front().location.norm(), 1.0);
}

TEST(Assembly, BadTopologyIsAConfigError) {
  std::vector<mesh::Mesh> meshes;
  meshes.push_back(fixtures::box_2d("background", 1.0, 10));
  meshes.push_back(fixtures::o_grid(0.15, 0.3, 16, 4));
  EXPECT_THROW(overset::OversetGrid(std::move(meshes), {overset::BlockSpec{}, fixtures::child_of(1, 0.1)}),
               flapsim::ConfigError);
}

TEST(Assembly, WarmStartedAssemblyEqualsAColdOne) {
  std::vector<mesh::Mesh> meshes;
  meshes.push_back(fixtures::box_2d("background", 1.0, 90));
  meshes.push_back(fixtures::o_grid(0.1, 0.35, 72, 18));
  overset::OversetGrid grid(std::move(meshes), {overset::BlockSpec{}, fixtures::child_of(0, 0.05)});
  mesh::PrescribedRigidMotion m;
  m.translation[0] = {0.0, 0.0, 0.0, 0.0, 0.13};
  m.angle = {0.0, 0.0, 0.0, 0.0, 0.7};
  overset::Assembly warm, cold;
  for (int step = 0; step < 6; ++step) {
    grid.set_pose(1, m.pose(0.1 * step));
    grid.assemble({}, warm);
  }
  grid.forget_history();
  grid.assemble({}, cold);
  EXPECT_EQ(warm.status, cold.status);
  EXPECT_EQ(warm.stencils.receiver_cell.size(), cold.stencils.receiver_cell.size());
  // Same receivers with the same donors and weights (order may differ: compare per receiver).
  auto by_receiver = [](const overset::Assembly& a) {
    std::map<std::pair<int, mesh::Index>, std::vector<std::pair<mesh::Index, double>>> s;
    for (std::size_t r = 0; r < a.stencils.size(); ++r)
      for (mesh::Index k = a.stencils.offsets[r]; k < a.stencils.offsets[r + 1]; ++k)
        s[{a.stencils.receiver_block[r], a.stencils.receiver_cell[r]}].emplace_back(
            a.stencils.donor_cells[static_cast<std::size_t>(k)], a.stencils.weights[static_cast<std::size_t>(k)]);
    return s;
  };
  const auto sw = by_receiver(warm), sc = by_receiver(cold);
  ASSERT_EQ(sw.size(), sc.size());
  for (const auto& [key, donors] : sw) {
    ASSERT_TRUE(sc.count(key));
    ASSERT_EQ(donors.size(), sc.at(key).size());
    for (std::size_t k = 0; k < donors.size(); ++k) {
      EXPECT_EQ(donors[k].first, sc.at(key)[k].first);
      EXPECT_NEAR(donors[k].second, sc.at(key)[k].second, 1e-12);
    }
  }
}

TEST(Assembly, DeformedThenPlacedBlockGetsConsistentGeometry) {
  std::vector<mesh::Mesh> meshes;
  meshes.push_back(fixtures::box_2d("background", 1.0, 60));
  meshes.push_back(fixtures::o_grid(0.1, 0.35, 64, 16));
  overset::OversetGrid grid(std::move(meshes), {overset::BlockSpec{}, fixtures::child_of(0, 0.05)});
  const mesh::Deformation squeeze = [](const mesh::Vec3& x, double t) {
    return mesh::Vec3(0.1 * t * x.x(), -0.05 * t * x.y(), 0.0);
  };
  grid.deform(1, mesh::moved_points(grid.reference_points(1), mesh::RigidPose{}, squeeze, 1.0));
  expect_consistent(grid, grid.assemble({}), true);
  EXPECT_THROW(grid.deform(1, {}), flapsim::MeshError);  // wrong count: nothing changes
  mesh::RigidPose pose;
  pose.translation = mesh::Vec3(0.2, -0.1, 0.0);
  grid.set_pose(1, pose);
  const mesh::Mesh fresh = fixtures::o_grid(0.1, 0.35, 64, 16, pose.translation);
  for (mesh::Index c = 0; c < fresh.n_cells(); ++c)
    ASSERT_LT((grid.mesh(1).cell_centroid(c) - fresh.cell_centroid(c)).norm(), 1e-12);
  expect_consistent(grid, grid.assemble({}), true);
}

namespace {

// Ray casting against the solid's boundary edges (independent of the walk and the cut).
bool inside_boundary(const mesh::Mesh& solid, const mesh::Vec3& x) {
  const auto& patch = solid.patches()[static_cast<std::size_t>(solid.find_patch("outer"))];
  bool in = false;
  for (mesh::Index f = patch.start; f < patch.start + patch.size; ++f) {
    const auto nodes = solid.face_nodes(f);
    const mesh::Vec3& a = solid.points()[nodes[0]];
    const mesh::Vec3& b = solid.points()[nodes[1]];
    if ((a.y() > x.y()) != (b.y() > x.y()) &&
        x.x() < a.x() + (x.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y()))
      in = !in;
  }
  return in;
}

}  // namespace

TEST(Assembly, ImmersedSolidHidesExactlyTheCellsWithTheirCentroidInsideAndMakesNoFringe) {
  generate::DiscParams dp;
  dp.centre = mesh::Vec3(0.03, -0.05, 0.0);
  dp.radius = 0.37;
  dp.n_around = 64;
  const mesh::Mesh solid = mesh::Mesh::from_elements(generate::disc(dp));
  overset::BlockSpec spec;
  spec.parent = 0;
  spec.immersed = true;
  for (auto method : {overset::HoleCutMethod::search, overset::HoleCutMethod::distance}) {
    std::vector<mesh::Mesh> meshes{fixtures::box_2d("background", 1.0, 60), solid};
    meshes[1].set_name("disc");
    overset::OversetGrid grid(std::move(meshes), {overset::BlockSpec{}, spec});
    overset::AssemblyOptions options;
    options.method = method;
    for (int step = 0; step < 3; ++step) {
      mesh::RigidPose pose;
      pose.pivot = dp.centre;
      pose.translation = mesh::Vec3(0.11 * step, 0.07 * step, 0.0);
      pose.rotation = Eigen::AngleAxisd(0.3 * step, mesh::Vec3::UnitZ()).toRotationMatrix();
      grid.set_pose(1, pose);
      const auto a = grid.assemble(options);
      SCOPED_TRACE(overset::hole_cut_method_name(method) + " step " + std::to_string(step));
      const auto& bg = grid.mesh(0);
      long expected = 0, wrong = 0;
      for (mesh::Index c = 0; c < bg.n_cells(); ++c) {
        const bool in = inside_boundary(grid.mesh(1), bg.cell_centroid(c));
        expected += in;
        wrong += in != (a.status[0][static_cast<std::size_t>(c)] == CellStatus::hidden);
      }
      EXPECT_GT(expected, 300);
      EXPECT_EQ(wrong, 0);
      EXPECT_EQ(a.counts[0].fringe, 0);
      EXPECT_EQ(a.counts[0].hidden, expected);
      EXPECT_EQ(a.counts[1].hidden, grid.mesh(1).n_cells());
      EXPECT_EQ(a.stencils.size(), 0u);
    }
  }
}
