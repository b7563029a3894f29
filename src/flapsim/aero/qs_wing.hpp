#pragma once
/// @file
/// Quasi-steady blade-element loads on a rigid flat wing, Eqs. (2.12)–(2.21).
///
/// Pure functions: the wing's rigid motion in, normal force and moments about the root out.
/// Frames: all vectors in wing axes F_w (x toward the LE, y along the pitch axis, z normal).
/// The span runs along +y (a right wing, σ = +1 in spec §0.3); a left wing will need σ.

#include <Eigen/Dense>
#include <array>
#include <limits>

#include "flapsim/aero/blade_elements.hpp"
#include "flapsim/aero/qs_coefficients.hpp"

namespace flapsim::aero {

using Vec3 = Eigen::Vector3d;

/// Rigid motion of the wing frame, in wing-frame coordinates.
struct WingMotion {
  Vec3 omega_w = Vec3::Zero();      ///< angular velocity
  Vec3 omega_dot_w = Vec3::Zero();  ///< its time derivative (components in F_w)
  Vec3 v_root_w = Vec3::Zero();     ///< velocity of the root point relative to the still fluid
  Vec3 a_root_w = Vec3::Zero();     ///< acceleration of the root point
  /// Rate in the rotational-damping term (2.13c); NaN: ω_y. In free flight the spec keeps the
  /// pitch rate relative to the body there (§2.11), while (2.13b) uses ω_y.
  double damping_rate = std::numeric_limits<double>::quiet_NaN();
};

/// The same motion seen in the mirror y -> -y (M = diag(1, -1, 1)): a left wing evaluated as the
/// right wing the blade elements describe. Vectors map as M v, pseudovectors (ω, ω̇) as -M ω.
WingMotion mirrored(const WingMotion& w);

/// The four QS components of Eq. (2.12).
enum Component { kTrans = 0, kRot1 = 1, kRot2 = 2, kAdd = 3 };
inline constexpr int kComponents = 4;
inline constexpr std::array<const char*, kComponents> kComponentNames = {"trans", "rot1", "rot2",
                                                                         "add"};

/// QS loads, per component and summed.
struct QsLoads {
  std::array<double, kComponents> force{};     ///< signed normal force along e_z [N]
  /// Moment about the root point, F_w [N m]. (Eigen vectors are not zeroed by {}, hence the list.)
  std::array<Vec3, kComponents> moment_w{Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
  double alpha = 0;  ///< angle of attack at the strip nearest r2 (uniform in hover) [rad]

  double force_total() const { return force[0] + force[1] + force[2] + force[3]; }
  Vec3 moment_total() const { return moment_w[0] + moment_w[1] + moment_w[2] + moment_w[3]; }
};

/// Linear combinations of loads (for load extrapolation, Eq. 3.43); alpha is combined too.
inline QsLoads operator+(QsLoads a, const QsLoads& b) {
  for (int k = 0; k < kComponents; ++k) {
    a.force[k] += b.force[k];
    a.moment_w[k] += b.moment_w[k];
  }
  a.alpha += b.alpha;
  return a;
}
inline QsLoads operator*(double s, QsLoads a) {
  for (int k = 0; k < kComponents; ++k) {
    a.force[k] *= s;
    a.moment_w[k] *= s;
  }
  a.alpha *= s;
  return a;
}

/// Fluid density and coefficients: the immutable part of the QS model.
struct QsModel {
  QsCoefficients coefficients;
  double density = 0;  ///< [kg/m^3]
};

/// Lift and drag coefficients of Eqs. (2.16b), (2.17) at angle of attack alpha in [0, pi].
struct LiftDrag {
  double CL = 0, CD = 0;
};
LiftDrag lift_drag_coefficients(const QsCoefficients& c, double cos_a, double sin_a);

/// Centre of pressure from the LE over chord, Eqs. (2.20)/(2.21), of a fixed law.
double centre_of_pressure(CopModel model, double alpha);
/// The same for the law of `c`, including the fitted linear law (CopModel::kLinear).
double centre_of_pressure(const QsCoefficients& c, double alpha);

/// Loads by summing every blade element (the general form: any root motion, Eq. 2.14 with the
/// incident velocity of the pitch-axis point of each strip).
QsLoads qs_loads_elementwise(const BladeElements& e, const QsModel& m, const WingMotion& w);

/// Same loads when the root is at rest relative to the fluid: the incidence direction is then
/// common to all strips, so each component is a coefficient times a precomputed span sum.
/// Equal to qs_loads_elementwise to round-off; O(1) in the element count.
QsLoads qs_loads_uniform(const BladeElements& e, const QsModel& m, const WingMotion& w);

/// Dispatches to the uniform form when v_root_w is zero, else to the element-wise form.
QsLoads qs_loads(const BladeElements& e, const QsModel& m, const WingMotion& w);

/// Added pitch inertia of the QS added-mass term [kg m^2]: C_add π/4 ρ Σ c² x_d² dr (spec §1.9,
/// Eq. 2.24): the coefficient of θ̈ in the added-mass pitching moment.
double added_pitch_inertia(const BladeElements& e, const QsModel& m);

}  // namespace flapsim::aero

namespace flapsim::aero {

/// Change of the QS loads when the wing's angular acceleration changes by d_omega_dot_w and the
/// root acceleration by d_a_root_w: only the added-mass term (2.13d) depends on them, linearly.
/// Lets a solver evaluate the loads once without the unknown θ̈ and add its part afterwards.
/// Loads of a mirrored wing mapped back: forces are vectors (M f), moments pseudovectors (-M τ).
QsLoads mirrored(const QsLoads& L);

QsLoads qs_added_mass_increment(const BladeElements& e, const QsModel& m, const Vec3& d_omega_dot_w,
                                const Vec3& d_a_root_w = Vec3::Zero());

}  // namespace flapsim::aero
