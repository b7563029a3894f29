#pragma once
/// @file
/// Structured (i, j[, k]) blocks as unstructured quads or hexes: Plot3D blocks, Cartesian
/// backgrounds and the large benchmark blocks. Written by hand because it is index arithmetic
/// (no library is needed to number the cells of a logically rectangular block).

#include <array>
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

namespace flapsim::cfd::mesh {

/// Hexahedral body-fitted block without a mesh generator: the box [lo, hi] of n cells per
/// axis (patch "outer", the overset outer boundary) with the cells whose centres fall inside
/// the box [body_lo, body_hi] removed (their exposed faces form patch "wall"). A thin plate wing
/// of the Chapter 4 cases, resolved to the staircase of the block's cells.
ElementBlock carved_box_block(std::string name, const Vec3& lo, const Vec3& hi,
                              const std::array<int, 3>& n, const Vec3& body_lo,
                              const Vec3& body_hi);

}  // namespace flapsim::cfd::mesh
