#pragma once
/// @file
/// Body-fitted 3D block around a thin rectangular plate wing (the overset tests' wing block):
/// a box minus the plate (OpenCASCADE boolean cut through gmsh), meshed with tetrahedra, finer
/// at the plate.

#include "flapsim/cfd/mesh/element_block.hpp"

namespace flapsim::cfd::generate {

/// Plate of chord (x) x thickness (y) x span (z) centred at `centre`, inside the box
/// [box_lo, box_hi]. Cell count scales with (box size / far_size)^3 and (plate area /
/// wall_size^2): wall_size = 0.15, far_size = 0.6 on the defaults gives a few thousand tets.
struct PlateWingParams {
  mesh::Vec3 centre = mesh::Vec3::Zero();
  double chord = 1.0;
  double span = 2.0;
  double thickness = 0.04;
  mesh::Vec3 box_lo{-1.5, -1.0, -1.75};
  mesh::Vec3 box_hi{1.5, 1.0, 1.75};
  double wall_size = 0.1;  ///< target edge length on the plate
  double far_size = 0.4;   ///< target edge length on the box
};

/// Tets filling box minus plate; patches "wall" (plate surface) and "outer" (box surface).
/// Throws ConfigError naming the parameter for non-positive sizes or a plate that does not lie
/// strictly inside the box; IoError if gmsh fails to mesh.
mesh::ElementBlock plate_wing(const PlateWingParams& params);

}  // namespace flapsim::cfd::generate
