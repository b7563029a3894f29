#pragma once
/// @file
/// gmsh .msh files (format 2.2 and 4.x, ASCII and binary) through the gmsh API: reading into an
/// ElementBlock and writing a block or a Mesh.

#include <filesystem>
#include <string>

#include "flapsim/cfd/mesh/element_block.hpp"
#include "flapsim/cfd/mesh/mesh.hpp"

namespace flapsim::cfd::io {

class GmshSession;

/// Reads a .msh file. The block's dimension is the highest element dimension in the file; its
/// cells are the elements of that dimension (linear triangles, quads, tets, hexes, prisms,
/// pyramids) and its boundary faces the elements of one dimension lower that belong to a
/// physical group, in a patch named after the group ("physical_<tag>" if unnamed). Node tags are
/// renumbered 0, 1, ... over the nodes the cells use; 2D meshes must lie in a plane z = const
/// and are moved to z = 0. Throws IoError (naming the file) for a missing, unreadable,
/// truncated or malformed file, second-order or unsupported elements, or a file without 2D/3D
/// elements. Only the .msh extension is accepted (gmsh would run a .geo file as a script).
mesh::ElementBlock read_gmsh(const std::filesystem::path& path);

/// Format of a written .msh file.
struct GmshWriteOptions {
  double version = 4.1;  ///< 4.1 or 2.2
  bool binary = false;
};

/// Writes the cells of `block` (one physical group "cells") and its boundary faces (one physical
/// group per patch, named after it) as a .msh file. Throws IoError if the file cannot be written
/// or a cell is a polygon or polyhedron (not representable in .msh).
void write_gmsh(const std::filesystem::path& path, const mesh::ElementBlock& block,
                const GmshWriteOptions& options = {});

/// Writes a face-based mesh: its cells, and each patch's boundary faces as a physical group.
void write_gmsh(const std::filesystem::path& path, const mesh::Mesh& mesh,
                const GmshWriteOptions& options = {});

namespace detail {
/// Element block of gmsh's current model (as read_gmsh describes), for the mesh generators.
/// Requires an open session; errors go through `session.fail`.
mesh::ElementBlock element_block_from_gmsh_model(const GmshSession& session, std::string name);
}  // namespace detail

}  // namespace flapsim::cfd::io
