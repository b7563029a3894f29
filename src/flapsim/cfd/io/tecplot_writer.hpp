#pragma once
/// @file
/// Writer of ASCII Tecplot finite-element zones (.dat) with cell-centred fields.

#include <filesystem>
#include <span>

#include "flapsim/cfd/io/cell_field.hpp"
#include "flapsim/cfd/mesh/mesh.hpp"

namespace flapsim::cfd::io {

/// Writes one zone, DATAPACKING=BLOCK: FEQUADRILATERAL in 2D (triangles as quads with the last
/// node repeated), FEBRICK in 3D (tetra, prism and pyramid as degenerate bricks), the fields
/// CELLCENTERED (a field of k > 1 components becomes k variables, name_x/_y/_z for k = 3, else
/// name_0 ...). Throws IoError for polygon/polyhedron cells ("write .vtu"), a field of the
/// wrong size, or an unwritable file.
void write_tecplot(const std::filesystem::path& file, const mesh::Mesh& mesh,
                   std::span<const CellField> fields = {});

}  // namespace flapsim::cfd::io
