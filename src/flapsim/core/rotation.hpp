#pragma once
/// @file
/// Elementary passive rotations and the skew matrix (spec/dynamics.md §0.2).
/// Passive: e_b = R e_a, so b-coordinates of a vector are R times its a-coordinates.

#include <Eigen/Dense>
#include <cmath>

namespace flapsim {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

/// R_x(γ) = [1 0 0; 0 c s; 0 -s c].
inline Mat3 rot_x(double g) {
  const double c = std::cos(g), s = std::sin(g);
  Mat3 R;
  R << 1, 0, 0, 0, c, s, 0, -s, c;
  return R;
}
/// R_y(γ) = [c 0 -s; 0 1 0; s 0 c].
inline Mat3 rot_y(double g) {
  const double c = std::cos(g), s = std::sin(g);
  Mat3 R;
  R << c, 0, -s, 0, 1, 0, s, 0, c;
  return R;
}
/// R_z(γ) = [c s 0; -s c 0; 0 0 1].
inline Mat3 rot_z(double g) {
  const double c = std::cos(g), s = std::sin(g);
  Mat3 R;
  R << c, s, 0, -s, c, 0, 0, 0, 1;
  return R;
}
/// Skew matrix ã with ã b = a × b, Eq. (A.2).
inline Mat3 skew(const Vec3& a) {
  Mat3 S;
  S << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return S;
}

}  // namespace flapsim
