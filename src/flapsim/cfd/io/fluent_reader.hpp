#pragma once
/// @file
/// Reader of ANSYS Fluent ASCII mesh files (.msh, 2D and 3D), the face form of a mesh.

#include <filesystem>

#include "flapsim/cfd/mesh/element_block.hpp"

namespace flapsim::cfd::io {

/// Reads a Fluent ASCII .msh file: sections 0 (comment), 1 (header), 2 (dimension), 10 (nodes),
/// 12 (cells, fixed or mixed element types), 13 (faces: linear, triangular, quadrilateral,
/// polygonal or mixed) and 39/45 (zone names); other ASCII sections (periodic shadows, face and
/// cell trees) are skipped. Boundary faces (c1 = 0) go to the patch named by their face zone
/// ("zone_<id>" when the file names none); faces with two cells are interior (face_patch -1).
/// cell_types is filled when section 12 gives every cell a definite type, else left empty.
/// Throws IoError naming the file and line for malformed or truncated input, and for binary
/// sections (20xx, 30xx), which are not supported.
mesh::FaceBlock read_fluent_msh(const std::filesystem::path& file);

}  // namespace flapsim::cfd::io
