#pragma once
/// @file
/// The wing tier's passive wing (Sec. 2.2, Eq. 2.7) as a body in a 3D flow: the flap φ(t) is
/// prescribed, the pitch θ about the hinge is driven by the fluid's moment about the root, which
/// replaces the QS loads and the QS added inertia (the flow holds both).
///
/// Frames: F0 the flow case's frame; F_w the wing tier's wing axes (x_w toward the leading edge,
/// y_w along the pitch axis, z_w = x_w × y_w). As meshed (φ = θ = 0), x_w lies along the stroke
/// axis and y_w along the hinge axis; R_0w = R(e_s, φ) R(e_h, θ) B with B = [e_s e_h e_s×e_h],
/// which is the wing tier's R_0w = A_x(φ) A_y(θ) when F0 is the wing axes as meshed (the default,
/// and the axes of the generated wing block).
#include "flapsim/cfd/block_motion.hpp"
#include "flapsim/fsi/pitching_body.hpp"
#include "flapsim/wing/pitch_dynamics.hpp"
#include "flapsim/wing/wing_model.hpp"

namespace flapsim::fsi {

using Mat3 = cfd::mesh::Mat3;

/// Where the wing sits in the flow case, as meshed.
struct WingPlacement {
  Vec3 root = Vec3::Zero();          ///< the rotation point (wing root on the pitch axis) [m]
  Vec3 stroke_axis = Vec3::UnitX();  ///< unit; the flap rotates about it
  Vec3 hinge_axis = Vec3::UnitY();   ///< unit, normal to stroke_axis; the pitch axis
};

/// A wing of the wing tier pitching in the flow.
class WingBody final : public PitchingBody {
 public:
  /// `model` is the wing tier's model; its aerodynamic model is not used here (the flow's loads
  /// replace it). Throws ConfigError for axes that are not unit and normal.
  WingBody(const wing::WingModel& model, const WingPlacement& placement);
  WingBody(const WingBody&) = delete;  // dynamics_ refers to model_
  WingBody& operator=(const WingBody&) = delete;

  cfd::mesh::RigidPose pose(double t, double theta) const override;
  Vec3 moment_point(double) const override { return placement_.root; }
  /// M · y_w: the moment about the pitch axis through the root.
  double hinge_moment(double t, double theta, const Vec3& moment_0) const override;
  /// Eq. (2.7) with the fluid's moment about the pitch axis in place of τ_ae,y.
  double pitch_acceleration(double t, const PitchState& y, double hinge_moment) const override;
  std::optional<control::AngleSample> prescribed_pitch(double t) const override;
  double pitch_inertia() const override { return model_.inertia.Jy; }
  /// The geometric hinge limiter of Eq. (2.22), as the wing tier applies it after each step.
  void project(PitchState& y) const override;

  /// R_0w at (t, θ): wing-axis components to F0.
  Mat3 wing_axes(double t, double theta) const;
  /// The wing tier's model without aerodynamics (what the pitch equation uses).
  const wing::WingModel& model() const { return model_; }
  const wing::PitchDynamics& dynamics() const { return dynamics_; }
  const WingPlacement& placement() const { return placement_; }

 private:
  wing::WingModel model_;
  WingPlacement placement_;
  cfd::FlappingMotion motion_;  // the block's stroke and hinge axes about the root, φ(t)
  Mat3 axes_0_;                 // B: wing axes as meshed
  wing::PitchDynamics dynamics_;
};

/// The fluid's loads in wing-tier terms at (t, θ): lift f·e_x0 (along the stroke axis), drag
/// f·e_zs (e_zs = R(e_s, φ) z_w as meshed: the stroke-plane direction normal to the span), the
/// normal force f·z_w and the moment about the root in F_w.
struct WingFluidLoads {
  double lift = 0.0, drag = 0.0, normal = 0.0;  ///< [N]
  Vec3 moment_w = Vec3::Zero();                 ///< [N*m]
};
WingFluidLoads wing_fluid_loads(const WingBody& body, double t, double theta, const Vec3& force_0,
                                const Vec3& moment_0);

}  // namespace flapsim::fsi
