#pragma once
/// @file
/// The closed surface of a thin wing of constant thickness t with rounded edges, from the wing
/// tier's planform (aero::Planform: one definition of the wing for QS and CFD). The solid is the
/// planform P thickened by a ball of radius a = t/2 (the Minkowski sum P + B_a): flat faces at
/// z = +-a over P and a half-round edge of radius a around P's outline, with spherical wedges at
/// corners of the outline. Every point carries that surface's exact outward normal, so moving the
/// points a distance d along their normals gives the exact offset surface P + B_(a+d): prism
/// layers grown along them cannot cross each other on a convex planform.
///
/// Wing axes (those of the QS tier, spec/dynamics.md §0.4): x toward the leading edge (x = -xi),
/// y along the pitch axis (span station r), z normal to the wing; the root station is y = r_0.

#include <array>
#include <vector>

#include "flapsim/aero/planform.hpp"
#include "flapsim/cfd/mesh/element_block.hpp"

namespace flapsim::cfd::generate {

/// Resolution of the wing surface.
struct WingSurfaceParams {
  double thickness = 0.0;   ///< t [m]; the edge radius is t/2
  double size = 0.0;        ///< target edge length on the flat faces and along the outline [m]
  int edge_segments = 8;    ///< segments over the half-round edge (180 degrees)
  double max_turn = 0.17453292519943295;  ///< largest outline turn between vertices (10 deg)
};

/// Closed surface with exact outward normals: triangles on the flat faces (gmsh's), quads on the
/// rounded edge (long along the outline, short around the edge: split into triangles they would
/// make the cells grown on them badly non-orthogonal), triangles where a corner's fan meets its
/// pole. Faces are counter-clockwise seen from outside. The outline figures are those of the
/// discretised polygon.
struct WingSurface {
  std::vector<mesh::Vec3> points;
  std::vector<mesh::Vec3> normals;  ///< unit, outward, one per point
  std::vector<std::array<mesh::Index, 3>> triangles;
  std::vector<std::array<mesh::Index, 4>> quads;
  double planform_area = 0.0;   ///< area S of the outline polygon [m^2]
  double outline_length = 0.0;  ///< perimeter L of the outline polygon [m]
  /// Smallest radius of curvature at a concave outline vertex [m] (infinity when the planform is
  /// convex): layers thicker than this would fold.
  double concave_radius = 0.0;
};

/// Builds the surface; the flat faces are triangulated by gmsh. Throws ConfigError naming the
/// parameter for a non-positive thickness or size, a size not smaller than the span, or fewer
/// than 2 edge segments; IoError if gmsh fails.
WingSurface wing_surface(const aero::Planform& planform, const WingSurfaceParams& params);

/// Exact area of P + B_a for a convex planform of area S and perimeter L (Steiner's formula):
/// 2 S + pi L a + 4 pi a^2.
double rounded_wing_area(double planform_area, double outline_length, double half_thickness);
/// Exact volume of P + B_a for a convex planform: 2 a S + (pi/2) a^2 L + (4/3) pi a^3.
double rounded_wing_volume(double planform_area, double outline_length, double half_thickness);

}  // namespace flapsim::cfd::generate
