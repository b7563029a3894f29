#pragma once
/// @file
/// Structured (i, j[, k]) blocks as unstructured quads or hexes: Plot3D blocks, Cartesian
/// backgrounds and the large benchmark blocks. Written by hand because it is index arithmetic
/// (no library is needed to number the cells of a logically rectangular block).

#include <functional>

#include "flapsim/cfd/mesh/element_block.hpp"

namespace flapsim::cfd::mesh {

/// Block of ni x nj (2D, nk == 1) or ni x nj x nk (3D) points, point (i, j, k) at
/// points[i + ni * (j + nj * k)]. Cells are quads or hexes; the boundary faces go to the patches
/// imin, imax, jmin, jmax (and kmin, kmax in 3D). Throws MeshError for fewer than 2 points along
/// an index or a point count that does not match.
ElementBlock structured_block(std::string name, int ni, int nj, int nk, std::vector<Vec3> points);

/// Same, with point (i, j, k) = position(i, j, k).
ElementBlock structured_block(std::string name, int ni, int nj, int nk,
                              const std::function<Vec3(int, int, int)>& position);

}  // namespace flapsim::cfd::mesh
