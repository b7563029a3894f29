#pragma once
/// @file
/// Body-fitted 3D block around a thin flapping wing, from the wing tier's planform: the rounded
/// thin-wing surface (generate/wing_surface), prism layers on it (generate/prism_layers), and
/// gmsh's tetrahedra from the top layer out to a box `margin` beyond the wing, which an overset
/// background surrounds. The rounded edge's quads grow hexahedra, capped by pyramids where the
/// tetrahedra begin. Coordinates are the wing axes of wing_surface.hpp (x toward the LE,
/// y along the pitch axis from the root, z normal); the pitch axis is the y axis.

#include "flapsim/aero/planform.hpp"
#include "flapsim/cfd/mesh/element_block.hpp"

namespace flapsim::cfd::generate {

/// Geometry and resolution. Zero for first_layer, margin or far_size picks the default named.
struct WingBlockParams {
  double thickness = 0.0;        ///< wing thickness t [m] (edge radius t/2)
  double cells_per_chord = 20;   ///< surface cells per mean chord: edge length c_mean / this
  int edge_segments = 8;         ///< segments over the half-round edge
  int layers = 8;                ///< prism layers
  double growth = 1.2;           ///< ratio of consecutive layer heights
  double first_layer = 0.0;      ///< [m]; default: the last layer half the surface edge length
  double margin = 0.0;           ///< box beyond the wing [m]; default: one mean chord
  double far_size = 0.0;         ///< tetrahedron edge length at the box [m]; default: 4 edges
  /// Box sides as patches xmin ... zmax (a wing in a box, on its own) instead of one "outer"
  /// (the overset boundary of a block in a background).
  bool side_patches = false;
};

/// What the block was built with (the defaults resolved), for summaries and tests.
struct WingBlockInfo {
  double surface_size = 0, first_layer = 0, layer_thickness = 0, margin = 0, far_size = 0;
  double planform_area = 0, outline_length = 0;  ///< of the discretised outline
  mesh::Vec3 box_lo = mesh::Vec3::Zero(), box_hi = mesh::Vec3::Zero();
  int prisms = 0, hexahedra = 0, pyramids = 0, tetrahedra = 0;
};

/// Prisms, hexahedra, pyramids and tetrahedra; patches "wall" (the wing surface) and "outer" (the
/// box; or its sides, see side_patches). Throws
/// ConfigError naming the parameter for non-physical values or a margin too small for the
/// layers, MeshError if layers fold, IoError if gmsh fails.
mesh::ElementBlock wing_block(const aero::Planform& planform, const WingBlockParams& params,
                              WingBlockInfo* info = nullptr);

}  // namespace flapsim::cfd::generate
