#include "flapsim/cfd/mesh/element_block.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cmath>
#include <unordered_map>

namespace flapsim::cfd::mesh {

void ElementBlock::add_cell(CellType type, std::span<const Index> nodes) {
  cell_types.push_back(type);
  cell_nodes.insert(cell_nodes.end(), nodes.begin(), nodes.end());
  cell_node_offsets.push_back(static_cast<Index>(cell_nodes.size()));
}

void ElementBlock::add_boundary_face(Index patch, std::span<const Index> nodes) {
  boundary_face_nodes.insert(boundary_face_nodes.end(), nodes.begin(), nodes.end());
  boundary_face_offsets.push_back(static_cast<Index>(boundary_face_nodes.size()));
  boundary_face_patch.push_back(patch);
}

namespace {
Index find_or_add(std::vector<std::string>& names, const std::string& name) {
  auto it = std::find(names.begin(), names.end(), name);
  if (it != names.end()) return static_cast<Index>(it - names.begin());
  names.push_back(name);
  return static_cast<Index>(names.size() - 1);
}
}  // namespace

Index ElementBlock::patch_index(const std::string& patch_name) {
  return find_or_add(patch_names, patch_name);
}

void FaceBlock::add_face(std::span<const Index> nodes, Index cell0, Index cell1, Index patch) {
  face_nodes.insert(face_nodes.end(), nodes.begin(), nodes.end());
  face_offsets.push_back(static_cast<Index>(face_nodes.size()));
  face_cell0.push_back(cell0);
  face_cell1.push_back(cell1);
  face_patch.push_back(patch);
}

Index FaceBlock::patch_index(const std::string& patch_name) {
  return find_or_add(patch_names, patch_name);
}

}  // namespace flapsim::cfd::mesh

namespace flapsim::cfd::mesh {

void keep_cells(ElementBlock& block, const std::function<bool(Index)>& keep,
                const std::string& exposed_patch) {
  ElementBlock out;
  out.name = block.name;
  out.dimension = block.dimension;
  out.points = std::move(block.points);
  for (Index c = 0; c < block.n_cells(); ++c) {
    if (!keep(c)) continue;
    out.add_cell(block.cell_types[static_cast<std::size_t>(c)],
                 std::span<const Index>(block.cell_nodes.data() + block.cell_node_offsets[c],
                                        static_cast<std::size_t>(block.cell_node_offsets[c + 1] -
                                                                 block.cell_node_offsets[c])));
  }
  out.boundary_face_offsets = std::move(block.boundary_face_offsets);
  out.boundary_face_nodes = std::move(block.boundary_face_nodes);
  out.boundary_face_patch = std::move(block.boundary_face_patch);
  out.patch_names = std::move(block.patch_names);
  out.default_patch = exposed_patch;
  block = std::move(out);
}

void rename_patches(ElementBlock& block, const std::vector<std::string>& from, const std::string& to) {
  std::vector<std::string> names;
  std::vector<Index> map(block.patch_names.size());
  for (std::size_t p = 0; p < block.patch_names.size(); ++p) {
    const bool renamed = std::find(from.begin(), from.end(), block.patch_names[p]) != from.end();
    map[p] = find_or_add(names, renamed ? to : block.patch_names[p]);
  }
  for (auto& p : block.boundary_face_patch) p = map[static_cast<std::size_t>(p)];
  block.patch_names = std::move(names);
}

Index merge_coincident_points(ElementBlock& block, double tolerance) {
  // Hash grid of cell size 2 tolerance: coincident points are in the same or adjacent cells.
  struct KeyHash {
    std::size_t operator()(const std::array<long long, 3>& k) const {
      // Unsigned arithmetic: the products wrap by design (signed overflow would be undefined).
      const auto u = [](long long v) { return static_cast<std::uint64_t>(v); };
      return static_cast<std::size_t>(u(k[0]) * 73856093ULL ^ u(k[1]) * 19349663ULL ^ u(k[2]) * 83492791ULL);
    }
  };
  const double h = 2.0 * tolerance;
  std::unordered_map<std::array<long long, 3>, std::vector<Index>, KeyHash> grid;
  std::vector<Index> target(block.points.size());
  Index merged = 0;
  for (std::size_t i = 0; i < block.points.size(); ++i) {
    const Vec3& x = block.points[i];
    const std::array<long long, 3> k{static_cast<long long>(std::floor(x.x() / h)),
                                     static_cast<long long>(std::floor(x.y() / h)),
                                     static_cast<long long>(std::floor(x.z() / h))};
    Index found = -1;
    for (long long dx = -1; dx <= 1 && found < 0; ++dx)
      for (long long dy = -1; dy <= 1 && found < 0; ++dy)
        for (long long dz = -1; dz <= 1 && found < 0; ++dz) {
          auto it = grid.find({k[0] + dx, k[1] + dy, k[2] + dz});
          if (it == grid.end()) continue;
          for (Index j : it->second)
            if ((block.points[static_cast<std::size_t>(j)] - x).norm() <= tolerance) {
              found = j;
              break;
            }
        }
    if (found >= 0) {
      target[i] = found;
      ++merged;
    } else {
      target[i] = static_cast<Index>(i);
      grid[k].push_back(static_cast<Index>(i));
    }
  }
  for (auto& v : block.cell_nodes) v = target[static_cast<std::size_t>(v)];
  for (auto& v : block.boundary_face_nodes) v = target[static_cast<std::size_t>(v)];
  return merged;
}

}  // namespace flapsim::cfd::mesh
