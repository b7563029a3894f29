#pragma once
/// @file
/// Cartesian background boxes (quads/hexes, or triangles/tets), generated through gmsh's
/// built-in kernel (transfinite lines and surfaces, recombined; 3D by extrusion in layers).

#include "flapsim/cfd/mesh/element_block.hpp"

namespace flapsim::cfd::generate {

/// Rectangle [x0, x1] x [y0, y1] with nx x ny quads (simplex: each quad split into 2
/// triangles). Patches left, right, bottom, top. Throws ConfigError for x1 <= x0, y1 <= y0 or a
/// count below 1.
mesh::ElementBlock box_2d(double x0, double y0, double x1, double y1, int nx, int ny,
                          bool simplex = false);

/// Box [lo, hi] with nx x ny x nz hexes (simplex: tets, each hex split into 6). Patches xmin,
/// xmax, ymin, ymax, zmin, zmax. Throws ConfigError for an empty box or a count below 1.
mesh::ElementBlock box_3d(const mesh::Vec3& lo, const mesh::Vec3& hi, int nx, int ny, int nz,
                          bool simplex = false);

}  // namespace flapsim::cfd::generate
