#include "flapsim/cfd/mesh/element_block.hpp"

#include <algorithm>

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
