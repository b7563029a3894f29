#pragma once
/// @file
/// Immutable parameters of the whole vehicle: body plus two wings (Chapter 3, Appendix B).
///
/// Conventions (spec/dynamics.md §0.3, §2.1): F0 inertial with x0 up; F_b body frame at the body
/// CoM, x_b toward the head, y_b to the right; wing-root frames parallel to F_b; wing frame F_i at
/// the wing CoM, y_i along the hinge pointing right, x_i toward the LE. Wing 1 is the left wing.
/// All SI.

#include <array>
#include <string>

#include "flapsim/core/rotation.hpp"

namespace flapsim::mav {

/// The body: a rigid body with its CoM at the origin of F_b.
struct BodyParams {
  double mass = 0;           ///< [kg]
  Mat3 inertia = Mat3::Zero();  ///< about the CoM, in F_b [kg m^2] (tensor entries)
  double length = 0;            ///< l_b: overall length along x_b [m] (Table A.3)
  double head_to_com = 0;       ///< l_c: head to CoM [m] (Table A.3; spec: ambiguous, adopted)
};

/// One wing: rigid, hinged at its root to the body.
struct WingParams {
  double mass = 0;                 ///< [kg]
  Mat3 inertia = Mat3::Zero();     ///< about the wing CoM, in F_i [kg m^2]
  Vec3 root_b = Vec3::Zero();      ///< r_r,i: root position in F_b, from the body CoM [m]
  Vec3 com_i = Vec3::Zero();       ///< r_c,i: wing CoM relative to the root, in F_i [m]
  double hinge_stiffness = 0;      ///< k_h [N m/rad]
};

/// Body, wings and gravity.
struct MavModel {
  std::string name;
  BodyParams body;
  std::array<WingParams, 2> wings;  ///< [0] = wing 1 (left), [1] = wing 2 (right)
  double gravity = 9.81;            ///< [m/s^2], along -x0 (spec/cases.md §0)
};

/// Throws ConfigError if a mass is not positive, an inertia matrix is not symmetric positive
/// definite or violates the triangle inequality, or a hinge stiffness is negative.
void validate(const MavModel& m);

/// The vehicles of Appendix B with the hinge stiffness of Table 2.4 (MAV I) / Table 3.2 (MAV II).
MavModel mav_preset(const std::string& name);

}  // namespace flapsim::mav
