#pragma once
/// @file
/// Immutable parameters of the whole vehicle: body plus two wings (Chapter 3, Appendix B).
///
/// Conventions (spec/dynamics.md §0.3, §2.1): F0 inertial with x0 up; F_b body frame at the body
/// CoM, x_b toward the head, y_b to the right; wing-root frames parallel to F_b; wing frame F_i at
/// the wing CoM, y_i along the hinge pointing right, x_i toward the LE. Wing 1 is the left wing.
/// Wing-root frame F_r,i: parallel to F_b in the dissertation; here a constant rotation R_rb of
/// F_b (a tilted stroke plane or hinge), with the stroke rotation φ about x_r and the pitch θ
/// about the hinge y_i: R_i = R_y(θ) R_x(φ) R_rb (A.1b with zero deviation). All SI.

#include <array>
#include <string>
#include <vector>

#include "flapsim/aero/planform.hpp"
#include "flapsim/core/rotation.hpp"

namespace flapsim::mav {

/// The body: a rigid body with its CoM at the origin of F_b.
struct BodyParams {
  double mass = 0;           ///< [kg]
  Mat3 inertia = Mat3::Zero();  ///< about the CoM, in F_b [kg m^2] (tensor entries)
  double length = 0;            ///< l_b: overall length along x_b [m] (Table A.3)
  double head_to_com = 0;       ///< l_c: head to CoM [m] (Table A.3; spec: ambiguous, adopted)
  /// Diameter of the cylinder that stands for the body [m]: the Morison model's d_e (3.50),
  /// the displaced volume, and the check that the wing roots lie outside the body.
  double diameter = 0;
  std::vector<Vec3> legs_b;     ///< leg-tip positions in F_b from the CoM [m] (ground, 3.60)
};

/// One wing: rigid, hinged at its root to the body.
struct WingParams {
  double mass = 0;                 ///< [kg]
  Mat3 inertia = Mat3::Zero();     ///< about the wing CoM, in F_i [kg m^2]
  Vec3 root_b = Vec3::Zero();      ///< r_r,i: root position in F_b, from the body CoM [m]
  Vec3 com_i = Vec3::Zero();       ///< r_c,i: wing CoM relative to the root, in F_i [m]
  double hinge_stiffness = 0;      ///< k_h [N m/rad]
  /// F_b -> F_r: rows x_r (the stroke axis), y_r (the hinge at φ = 0, pointing right), z_r, in
  /// F_b. The identity (root frame parallel to F_b) is the dissertation's vehicle.
  Mat3 R_rb = Mat3::Identity();
  /// The wing's shape, span outward from the root (the QS tier's planform: one definition for
  /// the inertia checks and the blade elements). Empty (span 0) where a test builds a model
  /// without one.
  aero::Planform planform;
};

/// The other side's wing: the mirror image across the body's x_b-z_b plane, M = diag(1, -1, 1)
/// applied to the root, the CoM and (as M J M) the inertia and the root frame (spec §0.3).
WingParams mirrored(const WingParams& w);

/// Body, wings and gravity.
struct MavModel {
  std::string name;
  BodyParams body;
  std::array<WingParams, 2> wings;  ///< [0] = wing 1 (left), [1] = wing 2 (right)
  double gravity = 9.81;            ///< [m/s^2], along -x0 (spec/cases.md §0)
};

/// Physical consistency of a vehicle. Throws ConfigError whose message starts with the part at
/// fault ("body", "wings.left", "wings.right") if a mass is not positive, an inertia matrix is not
/// symmetric positive definite or violates the triangle inequality, a hinge stiffness is
/// negative, a wing's CoM lies outside its planform, a root lies inside the body's cylinder or
/// on the wrong side (wing 1 at y_b < 0), a root frame is not a rotation, or gravity is negative.
void validate(const MavModel& m);

/// Inertia tensor about the CoM from the one about a point at `com` from the CoM's frame origin
/// (parallel-axis theorem, J_o = J_c + m (|c|² I - c cᵀ)).
Mat3 inertia_about_com(const Mat3& J_about_point, double mass, const Vec3& com_from_point);

/// The root frame R_rb (F_b -> F_r) of a wing on the right side from its stroke axis and its hinge
/// axis at φ = 0 (pointing outboard), both in F_b; `left` for a wing on the left, whose hinge
/// points outboard to -y_b while y_r points right. The hinge is made exactly perpendicular to the
/// stroke axis (Gram-Schmidt). Throws ConfigError for a zero axis or axes further than 1 mrad from
/// perpendicular.
Mat3 root_frame(const Vec3& stroke_axis_b, const Vec3& hinge_axis_b, bool left);

}  // namespace flapsim::mav
