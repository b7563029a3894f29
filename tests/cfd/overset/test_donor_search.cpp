// Host search: the neighbour walk (with its tree fallback) finds the same host as testing every
// cell, for random points inside, near and outside the boundary, and through holes.
#include <gtest/gtest.h>

#include <random>

#include "fixtures.hpp"
#include "flapsim/cfd/overset/donor_search.hpp"

using namespace flapsim::cfd;
using overset::CellLocator;

namespace {

// Distorted 2D grid (convex quads, non-orthogonal).
mesh::Mesh distorted_grid() {
  return mesh::Mesh::from_elements(mesh::structured_block("d", 31, 25, 1, [](int i, int j, int) {
    const double x = i / 30.0, y = j / 24.0;
    return mesh::Vec3(x + 0.03 * std::sin(6.0 * y), y + 0.03 * std::sin(5.0 * x), 0.0);
  }));
}

void expect_agrees_with_brute_force(const mesh::Mesh& m, const std::vector<mesh::Vec3>& points,
                                    overset::SearchStats* stats) {
  const CellLocator locator(m);
  std::mt19937 rng(11);
  std::uniform_int_distribution<mesh::Index> any(0, m.n_cells() - 1);
  int found = 0;
  for (const auto& x : points) {
    const mesh::Index ref = overset::brute_force_host(m, x);
    const mesh::Index got = locator.locate(x, any(rng), stats);
    ASSERT_EQ(got >= 0, ref >= 0) << "point (" << x.transpose() << ")";
    if (got >= 0) {
      ++found;
      // On a shared face both cells contain the point: either answer is right. The walk decides
      // containment to 1e-6 of the cell size (float planes).
      EXPECT_TRUE(overset::cell_contains(m, got, x, 1e-5)) << "point (" << x.transpose() << ")";
    }
  }
  EXPECT_GT(found, 0);
}

}  // namespace

TEST(DonorSearch, WalkEqualsBruteForceOnRandomPointsIncludingNearAndOutsideTheBoundary) {
  const mesh::Mesh m = distorted_grid();
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-0.1, 1.1);  // some points outside
  std::vector<mesh::Vec3> pts;
  for (int k = 0; k < 400; ++k) pts.emplace_back(u(rng), u(rng), 0.0);
  // Points within 1e-9 of boundary faces and exactly on interior faces and nodes.
  for (mesh::Index f = 0; f < m.n_faces(); f += 7) {
    const mesh::Vec3 n = m.face_area_vector(f).normalized();
    pts.push_back(m.face_centroid(f) - 1e-9 * n);
    pts.push_back(m.face_centroid(f));
  }
  for (mesh::Index v = 0; v < m.n_points(); v += 13) pts.push_back(m.points()[static_cast<std::size_t>(v)]);
  overset::SearchStats stats;
  expect_agrees_with_brute_force(m, pts, &stats);
  EXPECT_GT(stats.walks, 0);
}

TEST(DonorSearch, TreeFallbackFindsHostsBehindAHoleIn3D) {
  // The plate's hole blocks straight walks from one side to the other.
  const mesh::Mesh m = fixtures::plate_block(1.0, 12, 1.2, 0.4, 1.2);
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-1.05, 1.05);
  std::vector<mesh::Vec3> pts;
  for (int k = 0; k < 300; ++k) pts.emplace_back(u(rng), u(rng), u(rng));
  for (int k = 0; k < 50; ++k) pts.emplace_back(0.5 * u(rng), 0.1 * u(rng), 0.5 * u(rng));  // in the hole
  overset::SearchStats stats;
  expect_agrees_with_brute_force(m, pts, &stats);
  EXPECT_GT(stats.tree_queries, 0);
  // Start below the plate, target above it: the walk is blocked and the tree answers.
  const CellLocator locator(m);
  const mesh::Vec3 above(0.0, 0.6, 0.0), below(0.0, -0.6, 0.0);
  const mesh::Index start = overset::brute_force_host(m, below);
  EXPECT_EQ(locator.walk(above, start), -1);
  const mesh::Index host = locator.locate(above, start);
  ASSERT_GE(host, 0);
  EXPECT_TRUE(overset::cell_contains(m, host, above, 1e-5));
}

TEST(DonorSearch, RigidlyMovedBlockIsSearchedThroughItsPose) {
  overset::OversetGrid grid({fixtures::plate_block(1.0, 8, 1.2, 0.4, 1.2)}, {overset::BlockSpec{}});
  mesh::PrescribedRigidMotion motion;
  motion.angle = {0.0, 0.7, 1.0, 0.0, 0.0};
  motion.axis = mesh::Vec3(0.3, 0.2, 1.0).normalized();
  motion.translation[0] = {0.4, 0.0, 0.0, 0.0, 0.0};
  const mesh::Mesh& m = grid.mesh(0);
  CellLocator locator(m);
  (void)locator.locate(mesh::Vec3(0.0, 0.6, 0.0), 0);  // builds the tree in the reference pose
  for (double t : {0.1, 0.25}) {
    const auto pose = motion.pose(t);
    grid.set_pose(0, pose);
    locator.moved(pose, false);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int k = 0; k < 100; ++k) {
      const mesh::Vec3 x = pose.apply(mesh::Vec3(u(rng), u(rng), u(rng)));
      const mesh::Index ref = overset::brute_force_host(m, x);
      const mesh::Index got = locator.locate(x, 0);
      ASSERT_EQ(got >= 0, ref >= 0);
      if (got >= 0) {
        EXPECT_TRUE(overset::cell_contains(m, got, x, 1e-5));
      }
    }
  }
}
