#pragma once
/// @file
/// A rigid 2D wing section that translates along its stroke with a prescribed flapping profile and
/// pitches about a torsional-spring hinge (the 2D counterpart of the passive wing of Sec. 2.2,
/// Eq. 2.7): the structure of the section-level fluid-structure coupling. Everything per unit
/// span; plane x-y, pitch θ counter-clockwise about +z, θ = 0 the section as meshed.
///
/// Frames: F0 the flow's inertial frame; F_s the section frame, F0 rotated by θ about the hinge.
/// Lagrange's equation for θ with the hinge at r(t) and the centre of mass at r + R(θ) s:
///   I_h θ̈ + c θ̇ + k (θ - θ_rest) = M_fluid - m r̈ · (ẑ × R(θ) s)
/// (the last term: the inertial pitch moment of the accelerating hinge, as in Eq. 2.7).
#include <array>
#include <optional>

#include "flapsim/cfd/mesh/motion.hpp"
#include "flapsim/control/profile.hpp"
#include "flapsim/fsi/pitching_body.hpp"

namespace flapsim::fsi {

/// Immutable parameters of a pitching section (per unit span).
struct SectionModel {
  double mass = 0.0;        ///< m [kg/m]
  double inertia = 0.0;     ///< I_h about the hinge [kg*m^2/m = kg*m]
  Vec3 com_offset_0 = Vec3::Zero();  ///< s: hinge to centre of mass, as meshed (θ = 0) [m]
  double stiffness = 0.0;   ///< k [N*m/rad per m = N/rad]
  double damping = 0.0;     ///< c [N*s/rad]
  double rest_angle = 0.0;  ///< θ_rest [rad]
  Vec3 hinge_0 = Vec3::Zero();  ///< hinge position as meshed [m]
  /// Stroke: the hinge moves along e_stroke by stroke_radius * φ(t), the arc length of the span
  /// station the section stands for (radius 0: no stroke).
  Vec3 stroke_direction = Vec3::UnitX();
  double stroke_radius = 0.0;  ///< [m]
  control::Profile flap{control::Sinusoid{}};  ///< φ(t) [rad], the wing tier's profile types
  std::optional<control::Profile> pitch;       ///< set: pitch prescribed (active mode)
};

/// Hinge position, velocity and acceleration at t [m, m/s, m/s^2].
struct HingeMotion {
  Vec3 position = Vec3::Zero();
  Vec3 velocity = Vec3::Zero();
  Vec3 acceleration = Vec3::Zero();
};
HingeMotion hinge_motion(const SectionModel& model, double t);

/// Placement of the section's flow block for pitch θ at time t (rotation about the hinge).
cfd::mesh::RigidPose section_pose(const SectionModel& model, double t, double theta);

/// θ̈ for a fluid moment M_fluid about the hinge [N*m/m] (the equation of the file comment).
double pitch_acceleration(const SectionModel& model, double t, const PitchState& y, double moment_fluid);

/// Force the hinge must apply to the section [N/m]: m p̈_com - F_fluid.
Vec3 hinge_force(const SectionModel& model, double t, const PitchState& y, double theta_ddot,
                 const Vec3& force_fluid);

/// Moment the hinge actuator must add to hold a prescribed pitch [N*m/m] (0 if passive):
/// I_h θ̈ + m r̈ · (ẑ × R s) - M_fluid - (spring and damper).
double pitch_actuator_moment(const SectionModel& model, double t, const PitchState& y, double theta_ddot,
                             double moment_fluid);

/// The section as the coupling sees it (the moment about the hinge is its z component).
class SectionBody final : public PitchingBody {
 public:
  explicit SectionBody(const SectionModel& model) : model_(model) {}
  cfd::mesh::RigidPose pose(double t, double theta) const override { return section_pose(model_, t, theta); }
  Vec3 moment_point(double t) const override { return hinge_motion(model_, t).position; }
  double hinge_moment(double, double, const Vec3& moment_0) const override { return moment_0.z(); }
  double pitch_acceleration(double t, const PitchState& y, double moment) const override {
    return fsi::pitch_acceleration(model_, t, y, moment);
  }
  std::optional<control::AngleSample> prescribed_pitch(double t) const override {
    if (!model_.pitch) return std::nullopt;
    return model_.pitch->evaluate(t);
  }
  double pitch_inertia() const override { return model_.inertia; }

 private:
  const SectionModel& model_;
};

/// Potential-flow added moment of inertia of an ellipse with semi-axes a (chord/2) and b rotating
/// about a hinge on its major axis, `offset` from its centre [kg*m^2/m]:
/// π ρ (a² - b²)² / 8 + π ρ a² offset² (Lamb 1932, §72; the normal added mass π ρ a² moved to
/// the hinge).
double ellipse_added_inertia(double density, double a, double b, double offset);

}  // namespace flapsim::fsi
