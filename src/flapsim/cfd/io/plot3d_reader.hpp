#pragma once
/// @file
/// Reader of Plot3D grid files (.xyz, .p3d, .g): structured blocks as hex or quad element blocks.

#include <filesystem>
#include <vector>

#include "flapsim/cfd/mesh/element_block.hpp"

namespace flapsim::cfd::io {

/// Reads a Plot3D grid file, one ElementBlock per grid block (structured_block, named
/// "<file stem>:<b>" with b from 0, patches imin..kmax). Supported:
///  - formatted (ASCII): multi-block (first line: the block count) or single-block (no count);
///    3D (ni nj nk per block, then all x, all y, all z of the block) or 2D (ni nj, then x, y);
///  - unformatted Fortran sequential records (4-byte record markers, either byte order):
///    int32 dimensions, float64 or float32 coordinates, an optional int32 iblank (ignored).
/// 2D/3D detection, formatted: the integers of the first dimension line are counted; that line
/// holds either all blocks' dimensions (2 * nblocks or 3 * nblocks integers) or one block's (2
/// or 3). Unformatted: the length of the dimension record (8 or 12 bytes per block). A 3D file
/// with nk = 1 gives quads. Not supported: formatted iblank, whole-file (non-record) binary.
/// Throws IoError naming the file and line (formatted) or byte offset (unformatted).
std::vector<mesh::ElementBlock> read_plot3d(const std::filesystem::path& file);

}  // namespace flapsim::cfd::io
