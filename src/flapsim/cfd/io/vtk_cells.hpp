#pragma once
/// @file
/// Internal: the VTK cell model shared by the legacy (.vtk) and XML (.vtu) readers and writers.
/// Readers collect the file's arrays in VtkCells and build the ElementBlock from them here, so
/// both formats treat cell types, boundary faces and patches the same way. Not public.

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "flapsim/cfd/io/cell_field.hpp"
#include "flapsim/cfd/mesh/element_block.hpp"
#include "flapsim/cfd/mesh/mesh.hpp"

namespace flapsim::cfd::io::detail {

/// The arrays of a VTK unstructured grid as read (0-based point ids).
struct VtkCells {
  std::vector<mesh::Vec3> points;
  std::vector<std::int64_t> offsets{0};  ///< CSR offsets into connectivity, size n_cells + 1
  std::vector<std::int64_t> connectivity;
  std::vector<std::int64_t> types;        ///< VTK cell type per cell
  std::vector<long> cell_lines;           ///< optional: line of each cell in the file (ASCII)
  std::vector<std::int64_t> patch_ids;    ///< optional: per cell, from CELL_DATA "patch"
};

/// Builds the block: cells of the highest dimension become cells; in a 3D mesh triangles,
/// quads, pixels and polygons become boundary faces, in a 2D mesh lines do; vertices (and lines
/// in 3D) are dropped. Boundary faces go to "patch_<id>" when patch_ids is given, else to
/// "vtk_boundary". Throws IoError (naming `file`, and the line where cell_lines has it) for
/// unsupported cell types, wrong point counts and point ids out of range.
mesh::ElementBlock element_block_from_vtk(VtkCells cells, std::string name,
                                          const std::filesystem::path& file);

/// The VTK cell arrays of a mesh. Polyhedra are written with VTK's face stream
/// (faces: n_faces, then n_points and point ids per face, faces oriented out of the cell;
/// faceoffsets: end of each cell's stream, -1 for other cells).
struct VtkCellArrays {
  std::vector<std::int64_t> connectivity;
  std::vector<std::int64_t> offsets;  ///< end offset of each cell (VTK XML convention)
  std::vector<std::uint8_t> types;
  std::vector<std::int64_t> faces;
  std::vector<std::int64_t> faceoffsets;
  bool has_polyhedra = false;
};
VtkCellArrays vtk_cell_arrays(const mesh::Mesh& mesh);

/// Name of a VTK cell type for messages ("VTK_HEXAHEDRON").
std::string vtk_type_name(std::int64_t type);

}  // namespace flapsim::cfd::io::detail
