#include "flapsim/cfd/mesh/renumbering.hpp"

#include <cstdlib>
#include <limits>

#include <fmt/format.h>

#include "flapsim/core/error.hpp"

namespace flapsim::cfd::mesh {

std::vector<Index> breadth_first_order(const Mesh& mesh, Index seed) {
  const Index n = mesh.n_cells();
  if (seed < 0 || seed >= n)
    throw MeshError(fmt::format("mesh '{}': renumbering seed {} is not a cell (0..{})",
                                mesh.name(), seed, n - 1));
  std::vector<Index> new_index(static_cast<std::size_t>(n), -1);
  // The queue is the new numbering itself: old_of[k] is the cell numbered k, so "the current
  // level in new-index order" is a contiguous range of it (Table 4.1 steps 2-4).
  std::vector<Index> old_of;
  old_of.reserve(static_cast<std::size_t>(n));
  Index next_unvisited = 0;
  auto start = [&](Index c) {
    new_index[static_cast<std::size_t>(c)] = static_cast<Index>(old_of.size());
    old_of.push_back(c);
  };
  start(seed);
  std::size_t head = 0;
  while (old_of.size() < static_cast<std::size_t>(n)) {
    if (head == old_of.size()) {
      while (new_index[static_cast<std::size_t>(next_unvisited)] >= 0) ++next_unvisited;
      start(next_unvisited);
    }
    const Index c = old_of[head++];
    for (Index nb : mesh.cell_neighbours(c))
      if (nb >= 0 && new_index[static_cast<std::size_t>(nb)] < 0) start(nb);
  }
  return new_index;
}

Index nearest_cell(const Mesh& mesh, const Vec3& point) {
  Index best = 0;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (Index c = 0; c < mesh.n_cells(); ++c) {
    const double d2 = (mesh.cell_centroid(c) - point).squaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      best = c;
    }
  }
  return best;
}

Index matrix_bandwidth(const Mesh& mesh) {
  Index b = 0;
  for (Index f = 0; f < mesh.n_internal_faces(); ++f)
    b = std::max(b, static_cast<Index>(std::abs(mesh.face_neighbour(f) - mesh.face_owner(f))));
  return b;
}

}  // namespace flapsim::cfd::mesh
