#pragma once
/// @file
/// Cell shapes of the unstructured mesh and their local faces. Node orderings follow VTK's
/// linear cells (the convention of every reader here; gmsh's linear cells are the same order).
/// Face orientation is not taken from these tables: the mesh orients every face geometrically,
/// so a reader that delivers a mirrored node order (Fluent, some CGNS writers) still gives
/// outward normals.

#include <cstdint>
#include <span>
#include <string_view>

namespace flapsim::cfd::mesh {

/// Shape of a cell. 2D meshes use triangle, quad and polygon; 3D meshes the rest.
enum class CellType : std::uint8_t {
  triangle,
  quad,
  polygon,  ///< 2D cell given by its boundary edges (face-based files)
  tetra,
  hexa,
  prism,    ///< wedge: triangle 0-1-2 and triangle 3-4-5, edges 0-3, 1-4, 2-5
  pyramid,  ///< quad base 0-1-2-3, apex 4
  polyhedron,  ///< 3D cell given by its faces (face-based files)
};

/// Spatial dimension of a cell type (2 or 3).
constexpr int cell_dimension(CellType t) {
  return (t == CellType::triangle || t == CellType::quad || t == CellType::polygon) ? 2 : 3;
}

/// Number of nodes of a fixed-shape cell type; 0 for polygon and polyhedron.
int cell_node_count(CellType t);

/// Lower-case name used in messages and `mesh info` ("hexa", "prism", ...).
std::string_view cell_type_name(CellType t);

/// VTK cell type id (VTK_TRIANGLE = 5, ..., VTK_POLYHEDRON = 42).
int vtk_cell_type(CellType t);

/// Local faces of a fixed-shape cell: for 3D cells polygons of local node indices, for 2D cells
/// the edges. Returns the number of faces and writes each face's local nodes into `faces`
/// (at most 6 faces of at most 4 nodes, unused entries -1).
int local_faces(CellType t, std::int8_t (&faces)[6][4]);

}  // namespace flapsim::cfd::mesh
