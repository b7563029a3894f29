#pragma once
/// @file
/// Meshes as files describe them, before the face-based Mesh is built: the element form (cells
/// by node lists: gmsh, CGNS, VTK, Plot3D) and the face form (faces with their two cells:
/// Fluent). Readers fill one of these; Mesh::from_elements / Mesh::from_faces build the mesh.

#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "flapsim/cfd/mesh/cell_type.hpp"

namespace flapsim::cfd::mesh {

using Index = std::int32_t;  ///< cell, face and node index (32-bit: lean storage, METIS' idx_t)
using Vec3 = Eigen::Vector3d;

/// Cells by node lists, and the boundary faces the file names (each in a patch). Boundary faces of
/// the cells that no patch lists go to the patch "unassigned". 2D blocks lie in z = 0.
struct ElementBlock {
  std::string name;
  int dimension = 3;
  std::vector<Vec3> points;
  std::vector<CellType> cell_types;
  std::vector<Index> cell_node_offsets{0};  ///< CSR offsets into cell_nodes, size n_cells + 1
  std::vector<Index> cell_nodes;
  std::vector<Index> boundary_face_offsets{0};  ///< CSR offsets into boundary_face_nodes
  std::vector<Index> boundary_face_nodes;
  std::vector<Index> boundary_face_patch;  ///< index into patch_names, one per boundary face
  std::vector<std::string> patch_names;
  /// Patch of the boundary faces no listed face names (e.g. the wall left by keep_cells).
  std::string default_patch = "unassigned";

  Index n_cells() const { return static_cast<Index>(cell_types.size()); }
  Index n_boundary_faces() const { return static_cast<Index>(boundary_face_patch.size()); }
  void add_cell(CellType type, std::span<const Index> nodes);
  void add_boundary_face(Index patch, std::span<const Index> nodes);
  /// Index of the patch with this name, appended if new.
  Index patch_index(const std::string& patch_name);
};

/// Keeps the cells for which keep(cell) is true (points are kept; unused ones are harmless).
/// The faces the removed cells leave exposed go to `exposed_patch` (carving a body out of a
/// block: a box with a plate-shaped hole is a body-fitted wing block).
void keep_cells(ElementBlock& block, const std::function<bool(Index)>& keep,
                const std::string& exposed_patch);

/// Renames the patches `from` to `to` (merging them): e.g. the six sides of a structured
/// block into one overset outer boundary.
void rename_patches(ElementBlock& block, const std::vector<std::string>& from, const std::string& to);

/// Merges points closer than `tolerance` (the periodic seam of an O-grid, the interfaces of
/// point-matched multi-block files); boundary faces that become interior are then ignored by
/// Mesh::from_elements.
/// Returns the number of points merged away.
Index merge_coincident_points(ElementBlock& block, double tolerance);

/// Faces by node lists with the cells on either side (cell1 = -1 on the boundary). Face
/// orientation may be either way: the mesh orients faces from the geometry.
struct FaceBlock {
  std::string name;
  int dimension = 3;
  std::vector<Vec3> points;
  Index n_cells = 0;
  std::vector<CellType> cell_types;  ///< optional (empty: polygon/polyhedron from the faces)
  std::vector<Index> face_offsets{0};
  std::vector<Index> face_nodes;
  std::vector<Index> face_cell0;
  std::vector<Index> face_cell1;
  std::vector<Index> face_patch;  ///< -1 for interior faces, else index into patch_names
  std::vector<std::string> patch_names;

  Index n_faces() const { return static_cast<Index>(face_cell0.size()); }
  void add_face(std::span<const Index> nodes, Index cell0, Index cell1, Index patch);
  Index patch_index(const std::string& patch_name);
};

}  // namespace flapsim::cfd::mesh
