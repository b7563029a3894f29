// Breadth-first renumbering (Table 4.1): a permutation, level by level from the seed, and a
// narrower matrix than a random numbering.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "flapsim/cfd/mesh/renumbering.hpp"
#include "flapsim/cfd/mesh/structured.hpp"

using namespace flapsim::cfd::mesh;

namespace {
Mesh grid(int n) {
  return Mesh::from_elements(structured_block("g", n + 1, n + 1, 1, [](int i, int j, int) {
    return Vec3(i, j, 0.0);
  }));
}
}  // namespace

TEST(Renumbering, BreadthFirstFromACornerNarrowsARandomNumbering) {
  const int n = 40;
  Mesh m = grid(n);
  std::vector<Index> shuffle(static_cast<std::size_t>(m.n_cells()));
  std::iota(shuffle.begin(), shuffle.end(), 0);
  std::shuffle(shuffle.begin(), shuffle.end(), std::mt19937(7));
  m.renumber_cells(shuffle);
  const Index random_band = matrix_bandwidth(m);
  const Index seed = nearest_cell(m, Vec3(0.5, 0.5, 0.0));
  const auto order = breadth_first_order(m, seed);
  // A permutation with the seed first.
  auto sorted = order;
  std::sort(sorted.begin(), sorted.end());
  for (Index i = 0; i < m.n_cells(); ++i) ASSERT_EQ(sorted[static_cast<std::size_t>(i)], i);
  EXPECT_EQ(order[static_cast<std::size_t>(seed)], 0);
  m.renumber_cells(order);
  const Index bfs_band = matrix_bandwidth(m);
  // From a corner of an n x n grid the fronts are diagonals of at most n cells, and neighbours
  // lie in adjacent fronts: bandwidth below 2n.
  EXPECT_LT(bfs_band, 2 * n);
  EXPECT_GT(random_band, 10 * bfs_band);
  // Level structure: the centroid-to-seed "Manhattan" level never decreases with the new index.
  int previous = 0;
  for (Index c = 0; c < m.n_cells(); ++c) {
    const Vec3& x = m.cell_centroid(c);
    const int level = static_cast<int>(std::lround(x.x() - 0.5 + x.y() - 0.5));
    EXPECT_GE(level, previous);
    previous = level;
  }
}

TEST(Renumbering, DisconnectedPartsAreAllNumbered) {
  ElementBlock b = structured_block("a", 3, 3, 1, [](int i, int j, int) { return Vec3(i, j, 0); });
  const Index offset = static_cast<Index>(b.points.size());
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 2; ++i) b.points.emplace_back(10 + i, j, 0);
  const Index q[4] = {offset, offset + 1, offset + 3, offset + 2};
  b.add_cell(CellType::quad, q);
  const Mesh m = Mesh::from_elements(b);
  const auto order = breadth_first_order(m, 0);
  auto sorted = order;
  std::sort(sorted.begin(), sorted.end());
  for (Index i = 0; i < m.n_cells(); ++i) EXPECT_EQ(sorted[static_cast<std::size_t>(i)], i);
  EXPECT_EQ(order.back(), m.n_cells() - 1);  // the isolated cell is reached last
}

TEST(Renumbering, PatchesKeepTheirNamesAndFacesAfterRenumbering) {
  // An O-grid: merging its seam leaves empty patches (imin, imax) ahead of wall and outer.
  ElementBlock b = structured_block("ring", 33, 6, 1, [](int i, int j, int) {
    const double a = 2.0 * M_PI * (i % 32) / 32.0, r = 1.0 + 0.2 * j;
    return Vec3(r * std::cos(a), r * std::sin(a), 0.0);
  });
  merge_coincident_points(b, 1e-12);
  rename_patches(b, {"jmin"}, "wall");
  rename_patches(b, {"jmax"}, "outer");
  Mesh m = Mesh::from_elements(b);
  ASSERT_EQ(m.patches()[static_cast<std::size_t>(m.find_patch("imin"))].size, 0);
  const auto wall = m.patches()[static_cast<std::size_t>(m.find_patch("wall"))];
  for (Index f = wall.start; f < wall.start + wall.size; ++f) EXPECT_EQ(m.face_patch(f), m.find_patch("wall"));
  m.renumber_cells(breadth_first_order(m, 40));
  for (const char* name : {"wall", "outer"}) {
    const auto p = m.patches()[static_cast<std::size_t>(m.find_patch(name))];
    EXPECT_EQ(p.size, 32) << name;
    for (Index f = p.start; f < p.start + p.size; ++f) {
      const double r = m.face_centroid(f).norm();
      EXPECT_NEAR(r, std::string(name) == "wall" ? std::cos(M_PI / 32) : 2.0 * std::cos(M_PI / 32), 1e-12);
    }
  }
}
