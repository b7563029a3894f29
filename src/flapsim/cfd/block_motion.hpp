#pragma once
/// @file
/// Prescribed rigid motion of a flow or overset block: the harmonic translation and rotation of
/// the Chapter 4 cases, a flapping wing (stroke, deviation and pitch about its root and hinge,
/// Sec. 2.2), or a 2D wing section (stroke translation and pitch about its hinge). The angle
/// histories are the wing tier's profiles (control::Profile: sinusoid, Fourier, table).
///
/// Frames: F0 the case's coordinates; axes and points are given as meshed (reference
/// configuration). The block's pose maps reference points to F0: x = pivot + t + R (x_ref - pivot).
#include <optional>
#include <utility>
#include <variant>

#include "flapsim/cfd/mesh/motion.hpp"
#include "flapsim/control/profile.hpp"

namespace flapsim::cfd {

using mesh::Mat3;
using mesh::Vec3;

/// A 3D flapping wing: R = R(e_s, φ) R(e_d, ψ) R(e_h, θ) about the root, with e_s the stroke
/// axis, e_h the hinge (spanwise) axis as meshed and e_d = e_s × e_h the deviation axis
/// (wing kinematics of Sec. 2.2; ψ = 0 without deviation).
struct FlappingMotion {
  Vec3 root = Vec3::Zero();
  Vec3 stroke_axis = Vec3::UnitZ();  ///< unit
  Vec3 hinge_axis = Vec3::UnitX();   ///< unit, normal to stroke_axis
  control::Profile flap{control::Sinusoid{}};  ///< φ(t)
  std::optional<control::Profile> pitch;       ///< θ(t) (none: 0)
  std::optional<control::Profile> deviation;   ///< ψ(t) (none: 0)
};

/// A 2D wing section: the pivot (hinge) translates by radius φ(t) along e_stroke, the arc length
/// of the span station the section stands for, and the section pitches by θ(t) about z there.
struct PlungePitchMotion {
  Vec3 pivot = Vec3::Zero();
  Vec3 stroke_direction = Vec3::UnitX();  ///< unit, in the x-y plane
  double stroke_radius = 0.0;             ///< [m]
  control::Profile flap{control::Sinusoid{}};
  std::optional<control::Profile> pitch;
};

/// Pose of a flapping wing at the given angles [rad].
mesh::RigidPose flapping_pose(const FlappingMotion& m, double phi, double psi, double theta);
/// Pose of a 2D section whose pivot has moved by `translation`, pitched by θ about z.
mesh::RigidPose plunge_pitch_pose(const Vec3& pivot, const Vec3& translation, double theta);

/// Any prescribed rigid motion of a block.
class BlockMotion {
 public:
  using Kind = std::variant<mesh::PrescribedRigidMotion, FlappingMotion, PlungePitchMotion>;
  BlockMotion() = default;  ///< at rest
  // Implicit from each kind of motion (a block's motion is any one of them).
  BlockMotion(mesh::PrescribedRigidMotion m) : kind_(std::move(m)) {}  // NOLINT
  BlockMotion(FlappingMotion m) : kind_(std::move(m)) {}               // NOLINT
  BlockMotion(PlungePitchMotion m) : kind_(std::move(m)) {}            // NOLINT
  mesh::RigidPose pose(double t) const;
  bool is_static() const;
  /// Angular velocity and acceleration of the block [rad/s, rad/s^2], F0 components.
  Vec3 angular_velocity(double t) const;
  Vec3 angular_acceleration(double t) const;
  const Kind& kind() const { return kind_; }
  /// The harmonic motion, or null for the other kinds.
  const mesh::PrescribedRigidMotion* harmonic() const { return std::get_if<mesh::PrescribedRigidMotion>(&kind_); }

 private:
  std::pair<Vec3, Vec3> rates(double t) const;
  Kind kind_;
};

}  // namespace flapsim::cfd
