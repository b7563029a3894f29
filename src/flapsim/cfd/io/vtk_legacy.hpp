#pragma once
/// @file
/// Legacy VTK files (.vtk), DATASET UNSTRUCTURED_GRID: reader to the element form, ASCII writer
/// of a mesh with cell fields.

#include <filesystem>
#include <span>

#include "flapsim/cfd/io/cell_field.hpp"
#include "flapsim/cfd/mesh/element_block.hpp"
#include "flapsim/cfd/mesh/mesh.hpp"

namespace flapsim::cfd::io {

/// Reads an ASCII or BINARY (big-endian) legacy VTK unstructured grid, file versions 2.0 to 5.1
/// (classic CELLS lists and the OFFSETS/CONNECTIVITY form). Linear cells only: triangle, quad,
/// pixel, polygon, tetra, hexahedron, voxel, wedge, pyramid; the highest cell dimension is the
/// mesh's; lower-dimension cells (lines in 2D, triangles/quads/polygons in 3D) are boundary
/// faces, in the patch "patch_<id>" when CELL_DATA has an integer array "patch" (or else
/// "gmsh:physical"), otherwise in "vtk_boundary". Point and other cell data are skipped.
/// Throws IoError naming the file and the line (ASCII) or byte offset (binary) for malformed or
/// truncated files, other datasets, polyhedra and higher-order cells.
mesh::ElementBlock read_vtk_legacy(const std::filesystem::path& file);

/// Writes the mesh and its cell fields as an ASCII legacy VTK file (version 3.0; polyhedra as
/// VTK_POLYHEDRON face streams in CELLS). Fields go to CELL_DATA as one FIELD block. Throws
/// IoError for a field of the wrong size, a field name with white space, or an unwritable file.
void write_vtk_legacy(const std::filesystem::path& file, const mesh::Mesh& mesh,
                      std::span<const CellField> fields = {});

}  // namespace flapsim::cfd::io
