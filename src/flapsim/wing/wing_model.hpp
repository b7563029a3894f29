#pragma once
/// @file
/// Immutable parameters of the single-wing passive-pitching model (Chapter 2).

#include <optional>
#include <string>

#include "flapsim/aero/blade_elements.hpp"
#include "flapsim/aero/planform.hpp"
#include "flapsim/aero/qs_wing.hpp"
#include "flapsim/control/profile.hpp"

namespace flapsim::wing {

/// Mass properties about the wing rotation point, in wing axes [kg m^2]; Jxy is the tensor entry
/// -∫xy dm (positive for a right wing whose CoM lies behind the pitch axis, spec §0.4).
struct WingInertia {
  double Jx = 0, Jy = 0, Jz = 0, Jxy = 0;
  std::optional<double> mass;  ///< needed only for the inertial (reaction) force
  double x_c = 0, y_c = 0;     ///< CoM in wing axes [m] (x_c < 0: behind the pitch axis)
};

/// Pitch-limit surrogate of the hinge shoulders, Sec. 1.8 of the spec.
struct HingeLimit {
  enum class Kind {
    kNone,
    kGeometric,  ///< Eq. (2.22): rate scaled to zero across a band beyond theta_limit
    kStiffness,  ///< Eq. (2.23): extra spring k_c and damper c_c beyond theta_limit
  };
  Kind kind = Kind::kNone;
  double theta_limit = 0;  ///< [rad]
  double band = 0.01;      ///< Δθ_limit of the geometric limiter [rad] (Sec. 2.3.5)
  double k_c = 0;          ///< [N m/rad] (may be negative: wing deformation)
  double c_c = 0;          ///< [N m s/rad]
};

/// Flexure hinge as a linear torsional spring, Eq. (2.2).
struct Hinge {
  double stiffness = 0;  ///< k_h [N m/rad]
  HingeLimit limit;
};

/// How the aerodynamic loads are modelled.
enum class AeroModel { kNone, kQs };

/// How the added-mass pitch moment enters the pitching equation.
enum class AddedInertia {
  kImplicit,  ///< Eq. (2.25): J_add moved to the left-hand side (stable in water)
  kLagged,    ///< Eq. (2.7) with the θ̈ of the previous step in the added-mass term (Sec. 2.3.6)
};

/// Everything that defines one single-wing model; built once per run, then read-only.
struct WingModel {
  aero::Planform planform;
  aero::BladeElements elements;
  AeroModel aero = AeroModel::kQs;
  aero::QsModel qs;
  AddedInertia added_inertia = AddedInertia::kImplicit;
  WingInertia inertia;
  Hinge hinge;
  control::Profile flap{control::Sinusoid{}};
  std::optional<control::Profile> pitch;  ///< set: active mode, both angles prescribed (Sec. 2.3.3)

  /// J_add of Eq. (2.24) for this planform and fluid (0 without aerodynamics).
  double added_inertia_value() const {
    return aero == AeroModel::kQs ? aero::added_pitch_inertia(elements, qs) : 0.0;
  }
};

}  // namespace flapsim::wing
