// Hole cutting: the hidden cells are those deeper than d0 inside the child's outer boundary, up
// to one cell layer, and the distance-based, box-pruned and search-based methods agree.
#include <gtest/gtest.h>

#include <set>

#include "fixtures.hpp"
#include "flapsim/core/error.hpp"

using namespace flapsim::cfd;
using overset::HoleCutMethod;

namespace {

// Every hidden cell is deeper than d0 - h, every cell deeper than d0 + h is hidden.
void expect_depth_band(const mesh::Mesh& parent, const mesh::Mesh& child, const overset::CutSpec& spec,
                       const std::vector<mesh::Index>& hidden, double h) {
  const mesh::Index outer = child.find_patch(spec.outer_patch);
  const std::set<mesh::Index> is_hidden(hidden.begin(), hidden.end());
  int deep = 0;
  for (mesh::Index c = 0; c < parent.n_cells(); ++c) {
    const double depth = overset::depth_inside(child, outer, parent.cell_centroid(c));
    if (is_hidden.count(c)) {
      EXPECT_GT(depth, spec.transition_width - h) << "cell " << c;
    } else if (depth > spec.transition_width + h) {
      ADD_FAILURE() << "cell " << c << " at depth " << depth << " is not hidden";
    }
    if (depth > spec.transition_width + h) ++deep;
  }
  EXPECT_GT(deep, 0);
}

void expect_methods_agree(const mesh::Mesh& parent, const mesh::Mesh& child, const overset::CutSpec& spec,
                          double h) {
  const overset::CellLocator locator(parent);
  const auto distance = overset::cut_hole(HoleCutMethod::distance, parent, locator, child, spec);
  const auto pruned = overset::cut_hole(HoleCutMethod::box_pruned, parent, locator, child, spec);
  const auto search = overset::cut_hole(HoleCutMethod::search, parent, locator, child, spec);
  EXPECT_EQ(distance.hidden, pruned.hidden);  // pruning must not change the answer
  for (const auto* r : {&distance, &search}) expect_depth_band(parent, child, spec, r->hidden, h);
  // Search vs distance: cells that differ lie within one cell of the ghost boundary b_h.
  std::vector<mesh::Index> diff;
  std::set_symmetric_difference(distance.hidden.begin(), distance.hidden.end(), search.hidden.begin(),
                                search.hidden.end(), std::back_inserter(diff));
  const mesh::Index outer = child.find_patch(spec.outer_patch);
  for (mesh::Index c : diff)
    EXPECT_NEAR(overset::depth_inside(child, outer, parent.cell_centroid(c)), spec.transition_width, h);
  EXPECT_LT(diff.size(), search.hidden.size() / 4 + 1);
}

}  // namespace

TEST(HoleCutting, CircleInA2DBoxAllThreeMethodsAgreeWithTheDepthCriterion) {
  const auto parent = fixtures::box_2d("background", 1.0, 80);
  const auto child = fixtures::o_grid(0.15, 0.5, 96, 20, mesh::Vec3(0.07, -0.04, 0));
  overset::CutSpec spec;
  spec.wall_patch = "wall";
  spec.transition_width = 0.06;
  expect_methods_agree(parent, child, spec, 2.0 * std::sqrt(2.0) / 80.0);
}

TEST(HoleCutting, PlateWingInA3DBoxAllThreeMethodsAgree) {
  const auto parent = fixtures::box_3d("background", 1.0, 24);
  const auto child = fixtures::plate_block(0.55, 22, 0.5, 0.1, 0.5);
  overset::CutSpec spec;
  spec.wall_patch = "wall";
  spec.transition_width = 0.1;
  expect_methods_agree(parent, child, spec, std::sqrt(3.0) * 2.0 / 24.0);
}

TEST(HoleCutting, CoarseOuterBoundaryNeedsAuxiliaryPoints) {
  // b_out with 12 faces around a circle in a fine background: centroids alone leave gaps in the
  // red layer and the fill leaks; automatic auxiliary points close it.
  const auto parent = fixtures::box_2d("background", 1.0, 100);
  const auto child = fixtures::o_grid(0.2, 0.6, 12, 6);
  const overset::CellLocator locator(parent);
  overset::CutSpec spec;
  spec.wall_patch = "wall";
  spec.transition_width = 0.1;
  spec.auxiliary_points = 0;
  try {
    (void)overset::cut_hole(HoleCutMethod::search, parent, locator, child, spec);
    FAIL() << "expected a leak";
  } catch (const flapsim::MeshError& e) {
    EXPECT_NE(std::string(e.what()).find("leaked"), std::string::npos) << e.what();
  }
  spec.auxiliary_points = -1;
  const auto r = overset::cut_hole(HoleCutMethod::search, parent, locator, child, spec);
  EXPECT_GT(r.points, 12);
  expect_depth_band(parent, child, spec, r.hidden, 2.0 * 0.6 * std::sin(M_PI / 12) + 0.03);
}

TEST(HoleCutting, ABlockReachingOutsideItsParentIsAClearError) {
  const auto parent = fixtures::box_2d("background", 1.0, 40);
  const auto child = fixtures::o_grid(0.15, 0.5, 48, 10, mesh::Vec3(0.8, 0.0, 0));
  const overset::CellLocator locator(parent);
  overset::CutSpec spec;
  spec.wall_patch = "wall";
  spec.transition_width = 0.05;
  try {
    (void)overset::cut_hole(HoleCutMethod::search, parent, locator, child, spec);
    FAIL() << "expected MeshError";
  } catch (const flapsim::MeshError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("ring"), std::string::npos) << what;
    EXPECT_NE(what.find("outside"), std::string::npos) << what;
  }
  spec.transition_width = 0.4;  // b_h inside the wall: no seed
  const auto inside = fixtures::o_grid(0.15, 0.5, 48, 10);
  EXPECT_THROW((void)overset::cut_hole(HoleCutMethod::search, parent, locator, inside, spec),
               flapsim::MeshError);
  spec.outer_patch = "nonexistent";
  EXPECT_THROW((void)overset::cut_hole(HoleCutMethod::search, parent, locator, inside, spec),
               flapsim::MeshError);
}

TEST(HoleCutting, MethodsStillAgreeForABlockMovedAndRotatedThroughManySteps) {
  overset::OversetGrid grid({fixtures::box_2d("background", 1.0, 60), fixtures::o_grid(0.12, 0.4, 80, 16)},
                            {overset::BlockSpec{}, fixtures::child_of(0, 0.05)});
  mesh::PrescribedRigidMotion motion;
  motion.translation[0] = {0.0, 0.3, 0.4, 0.0, 0.0};
  motion.translation[1] = {0.0, 0.2, 0.7, 1.0, 0.0};
  motion.angle = {0.0, 0.0, 0.0, 0.0, 3.0};  // spins about an off-centre pivot
  motion.pivot = mesh::Vec3(0.03, -0.02, 0.0);
  overset::CutSpec spec;
  spec.wall_patch = "wall";
  spec.transition_width = 0.05;
  for (int step = 0; step < 12; ++step) {
    grid.set_pose(1, motion.pose(0.11 * step));
    expect_methods_agree(grid.mesh(0), grid.mesh(1), spec, 2.0 * std::sqrt(2.0) / 60.0);
  }
}
