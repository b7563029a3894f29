#pragma once
/// @file
/// What the fluid-structure coupling needs of a structure: a rigid body whose motion is
/// prescribed but for one pitch angle θ about a hinge, driven by the fluid's moment about that
/// hinge. The 2D section (fsi/pitching_section) and the wing tier's 3D wing (fsi/pitching_wing)
/// are the two; fsi/pitch_coupling runs either against a FlowSimulation.
///
/// Frames: F0 the flow case's inertial frame; all vectors below are F0 components.
#include <optional>

#include "flapsim/cfd/mesh/motion.hpp"
#include "flapsim/control/profile.hpp"

namespace flapsim::fsi {

using Vec3 = cfd::mesh::Vec3;

/// State of the pitch degree of freedom.
struct PitchState {
  double theta = 0.0;      ///< [rad]
  double theta_dot = 0.0;  ///< [rad/s]
};

/// A body with one passive (or prescribed) pitch degree of freedom. Implementations are
/// immutable: every function is pure in (t, state, loads).
class PitchingBody {
 public:
  virtual ~PitchingBody() = default;
  /// Placement of the body's flow block at time t and pitch θ.
  virtual cfd::mesh::RigidPose pose(double t, double theta) const = 0;
  /// The point about which the fluid's moment is taken (hinge, wing root) at t [m].
  virtual Vec3 moment_point(double t) const = 0;
  /// The fluid moment's component about the pitch axis at (t, θ), from the moment about
  /// moment_point(t) [N*m, or N*m/m for a section].
  virtual double hinge_moment(double t, double theta, const Vec3& moment_0) const = 0;
  /// θ̈ for a fluid moment about the pitch axis [rad/s^2].
  virtual double pitch_acceleration(double t, const PitchState& y, double hinge_moment) const = 0;
  /// The prescribed pitch at t (active mode), or none (passive).
  virtual std::optional<control::AngleSample> prescribed_pitch(double t) const = 0;
  /// The body's pitch inertia about its hinge without the fluid's [kg*m^2 or kg*m].
  virtual double pitch_inertia() const = 0;
  /// Projection after a structure step (a geometric hinge limiter); none by default.
  virtual void project(PitchState& /*y*/) const {}
};

}  // namespace flapsim::fsi
