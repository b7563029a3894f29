#pragma once
/// @file
/// 2D O-grids (body-fitted quads around a circle or an ellipse, for the overset tests), generated
/// through gmsh's built-in kernel: four transfinite, recombined quarter surfaces with
/// geometrically growing radial spacing.

#include "flapsim/cfd/mesh/element_block.hpp"

namespace flapsim::cfd::generate {

/// O-grid around a circle. Patches "wall" (the circle) and "outer" (the overset outer boundary).
struct OGridParams {
  mesh::Vec3 centre = mesh::Vec3::Zero();  ///< z must be 0
  double radius = 0.05;                    ///< wall circle
  double outer_radius = 0.25;
  int n_around = 64;   ///< cells around (a multiple of 4, at least 8)
  int n_radial = 24;   ///< cells from wall to outer boundary (at least 2)
  double growth = 1.05;  ///< ratio of consecutive radial cell sizes, wall outwards
};

/// O-grid around an ellipse with semi-axes a (along the rotated x axis) and b. The outer boundary
/// is a circle of radius outer_radius, or (outer_ellipse) the ellipse with semi-axes
/// outer_radius and outer_radius * b / a.
struct EllipseOGridParams {
  mesh::Vec3 centre = mesh::Vec3::Zero();
  double semi_axis_a = 0.05;
  double semi_axis_b = 0.01;
  double angle = 0.0;  ///< rotation of the a axis from x, radians (counter-clockwise)
  double outer_radius = 0.25;
  bool outer_ellipse = false;
  int n_around = 64;
  int n_radial = 24;
  double growth = 1.05;
};

/// Quads around the circle; node rings at uniform angles. Throws ConfigError naming the
/// parameter for non-positive sizes, outer_radius <= radius, bad counts or growth <= 0.
mesh::ElementBlock o_grid(const OGridParams& params);

/// Quads around the ellipse (nodes evenly spaced along each quarter arc, gmsh's transfinite
/// rule). Throws ConfigError naming the
/// parameter as o_grid does, also if the outer boundary does not enclose the ellipse.
mesh::ElementBlock ellipse_o_grid(const EllipseOGridParams& params);

}  // namespace flapsim::cfd::generate
