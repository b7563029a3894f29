#pragma once
/// @file
/// A filled disc of triangles (gmsh's frontal Delaunay mesher): the discretised solid region of
/// an immersed boundary cut out of a background by hole cutting (spec/cfd.md, unified framework
/// (c); Fig. 4.1 e, Fig. 4.19 d).

#include "flapsim/cfd/mesh/element_block.hpp"

namespace flapsim::cfd::generate {

/// Disc in the plane z = 0. One boundary patch, "outer" (the circle).
struct DiscParams {
  mesh::Vec3 centre = mesh::Vec3::Zero();  ///< z must be 0
  double radius = 0.1;
  int n_around = 64;  ///< boundary edges (a multiple of 4, at least 8); the interior follows
};

/// Triangles filling the disc, with n_around edges on the circle. Throws ConfigError naming the
/// parameter for a non-positive radius, a centre off z = 0 or a bad count.
mesh::ElementBlock disc(const DiscParams& params);

}  // namespace flapsim::cfd::generate
