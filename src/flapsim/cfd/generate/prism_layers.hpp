#pragma once
/// @file
/// Prism layers grown from a closed surface of triangles and quads along its point normals: the
/// near-wall cells of a body-fitted block (wall-normal faces, thin cells at the wall, growing
/// outward), as the field's meshers build them; triangles grow prisms, quads hexahedra. Written here because the surfaces are built
/// here with exact normals (generate/wing_surface) and the extrusion along them is a few lines;
/// gmsh's extrudeBoundaryLayer averages the normals of the surface mesh instead.

#include <array>
#include <vector>

#include "flapsim/cfd/mesh/element_block.hpp"

namespace flapsim::cfd::generate {

/// Distances of the layer surfaces from the wall: 0, h, h(1+g), ..., `count` layers.
std::vector<double> geometric_layer_heights(double first, double growth, int count);

/// Points of layer l (0 = the wall) at indices l * points_per_layer + i; prisms (hexahedra) list
/// the wall triangle's (quad's) nodes then the same nodes one layer out (gmsh's and VTK's order),
/// layer by layer.
struct PrismLayers {
  std::vector<mesh::Vec3> points;
  std::vector<std::array<mesh::Index, 6>> prisms;
  std::vector<std::array<mesh::Index, 8>> hexahedra;
  mesh::Index points_per_layer = 0;
  int layers = 0;
};

/// Moves each surface point along its unit normal by each height. Faces must face the way the
/// normals point. Throws MeshError naming the layer and the position where a cell would fold (a
/// layer's face turning against the wall's, as when layers grow thicker than a concave radius of
/// the surface).
PrismLayers extrude_prism_layers(const std::vector<mesh::Vec3>& points,
                                 const std::vector<mesh::Vec3>& normals,
                                 const std::vector<std::array<mesh::Index, 3>>& triangles,
                                 const std::vector<std::array<mesh::Index, 4>>& quads,
                                 const std::vector<double>& heights);

}  // namespace flapsim::cfd::generate
