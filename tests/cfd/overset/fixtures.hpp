#pragma once
// Small overset configurations built from structured blocks (no generator or file needed):
// 2D box + O-grid around a circle, nested blocks, and a 3D box + plate-wing block.
#include <cmath>

#include "flapsim/cfd/mesh/structured.hpp"
#include "flapsim/cfd/overset/assembly.hpp"

namespace fixtures {

using namespace flapsim::cfd;
using mesh::ElementBlock;
using mesh::Mesh;
using mesh::Vec3;

inline Mesh box_2d(const std::string& name, double half, int n, Vec3 centre = Vec3::Zero()) {
  auto b = mesh::structured_block(name, n + 1, n + 1, 1, [&](int i, int j, int) {
    return Vec3(centre.x() - half + 2.0 * half * i / n, centre.y() - half + 2.0 * half * j / n, 0.0);
  });
  mesh::rename_patches(b, {"imin", "imax", "jmin", "jmax"}, "outer");
  return Mesh::from_elements(b);
}

/// O-grid between radius r (patch "wall") and R ("outer"), geometric radial spacing.
inline Mesh o_grid(double r, double big_r, int n_around, int n_radial, Vec3 centre = Vec3::Zero()) {
  auto b = mesh::structured_block("ring", n_around + 1, n_radial + 1, 1, [&](int i, int j, int) {
    const double a = 2.0 * M_PI * (i % n_around) / n_around;
    const double rad = r * std::pow(big_r / r, static_cast<double>(j) / n_radial);
    return Vec3(centre.x() + rad * std::cos(a), centre.y() + rad * std::sin(a), 0.0);
  });
  mesh::merge_coincident_points(b, 1e-12);
  mesh::rename_patches(b, {"jmin"}, "wall");
  mesh::rename_patches(b, {"jmax"}, "outer");
  return Mesh::from_elements(b);
}

/// 3D box [-half, half]^3 of n^3 hexes.
inline Mesh box_3d(const std::string& name, double half, int n) {
  auto b = mesh::structured_block(name, n + 1, n + 1, n + 1, [&](int i, int j, int k) {
    return Vec3(-half + 2.0 * half * i / n, -half + 2.0 * half * j / n, -half + 2.0 * half * k / n);
  });
  mesh::rename_patches(b, {"imin", "imax", "jmin", "jmax", "kmin", "kmax"}, "outer");
  return Mesh::from_elements(b);
}

/// Body-fitted wing block: a box of n^3 hexes, half-size `half`, with the cells of a thin
/// plate (|x| < chord/2, |y| < t/2, |z| < span/2) removed; patches "outer" and "wall".
inline Mesh plate_block(double half, int n, double chord, double t, double span) {
  const Vec3 body(chord / 2, t / 2, span / 2);
  return Mesh::from_elements(mesh::carved_box_block("wing", Vec3::Constant(-half), Vec3::Constant(half),
                                                    {n, n, n}, -body, body));
}

inline overset::BlockSpec child_of(int parent, double d0, std::string wall = "wall") {
  overset::BlockSpec s;
  s.parent = parent;
  s.cut.transition_width = d0;
  s.cut.wall_patch = std::move(wall);
  return s;
}

}  // namespace fixtures
