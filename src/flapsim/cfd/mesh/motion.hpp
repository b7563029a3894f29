#pragma once
/// @file
/// Block motion: rigid placement (prescribed or set by the dynamics tier), prescribed
/// deformation, and the face swept volumes of the geometric conservation law (Eq. 4.5).

#include <functional>
#include <span>
#include <vector>

#include "flapsim/cfd/mesh/mesh.hpp"

namespace flapsim::cfd::mesh {

using Mat3 = Eigen::Matrix3d;

/// Rigid placement of a block: x = pivot + translation + R (x_ref - pivot), x_ref the node's
/// position in the block's reference (as-read) configuration.
struct RigidPose {
  Vec3 translation = Vec3::Zero();
  Mat3 rotation = Mat3::Identity();
  Vec3 pivot = Vec3::Zero();
  Vec3 apply(const Vec3& x_ref) const { return pivot + translation + rotation * (x_ref - pivot); }
  /// Reference position of a current point (the inverse map).
  Vec3 inverse(const Vec3& x) const {
    return pivot + rotation.transpose() * (x - pivot - translation);
  }
};

/// offset + amplitude sin(2 pi frequency t + phase) + rate t: the profiles of the Chapter 4
/// cases (moving cylinder, translating and pitching ellipse).
struct Harmonic {
  double offset = 0.0;
  double amplitude = 0.0;
  double frequency = 0.0;  ///< [Hz]
  double phase = 0.0;      ///< [rad]
  double rate = 0.0;       ///< linear drift per second
  double value(double t) const;
};

/// Prescribed rigid motion: translation per axis and a rotation angle about a fixed axis through
/// the pivot.
struct PrescribedRigidMotion {
  Harmonic translation[3];
  Harmonic angle;               ///< [rad]
  Vec3 axis = Vec3::UnitZ();    ///< rotation axis (unit), through `pivot` in the reference frame
  Vec3 pivot = Vec3::Zero();
  RigidPose pose(double t) const;
  bool is_static() const;
};

/// Prescribed deformation: displacement of a reference node at time t (applied before the
/// rigid placement).
using Deformation = std::function<Vec3(const Vec3& x_ref, double t)>;

/// Node positions of a block: rigid placement of the deformed reference nodes.
std::vector<Vec3> moved_points(std::span<const Vec3> reference, const RigidPose& pose,
                               const Deformation& deformation = {}, double t = 0.0);

/// Volume swept by every face as the nodes move linearly from `old_points` to `new_points`,
/// positive when the face moves along its area vector (out of its owner). Uses the same triangle
/// fans as the cell volumes, so for every cell sum(sign * swept) = V_new - V_old to round-off
/// (the discrete geometric conservation law, spec/cfd.md §3.3).
std::vector<double> face_swept_volumes(const Mesh& mesh, std::span<const Vec3> old_points,
                                       std::span<const Vec3> new_points);

}  // namespace flapsim::cfd::mesh
