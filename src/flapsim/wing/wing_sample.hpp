#pragma once
/// @file
/// One output sample of a single-wing run and its named, unit-tagged columns.

#include <optional>
#include <string>
#include <vector>

#include "flapsim/aero/qs_wing.hpp"
#include "flapsim/control/profile.hpp"
#include "flapsim/wing/wing_model.hpp"

namespace flapsim::wing {

/// Everything reported at one output time (SI).
struct WingSample {
  double t = 0;
  control::AngleSample phi, theta;
  aero::QsLoads loads;          ///< full QS loads (θ̈ included), wing axes
  double lift = 0, drag = 0;    ///< f·e_x0 and f·e_zs of the summed aerodynamic force
  std::array<double, aero::kComponents> lift_component{};
  double tau_hinge = 0;         ///< elastic + limit torque on the wing about the hinge
  double tau_drive = 0;         ///< flap driving torque, Eq. (2.8)
  double tau_pitch_drive = 0;   ///< pitch actuator torque (active mode only)
  double power = 0;             ///< actuator power τ_drive φ̇ + τ_pitch_drive θ̇
  double energy = 0;            ///< kinetic + hinge strain energy
  double work_drive = 0;        ///< ∫ power dt since t0
  std::optional<double> lift_inertial, drag_inertial;  ///< -m a_c, when the wing mass is known
};

/// Column names "name[unit]" of the samples of `model`, in output order.
std::vector<std::string> sample_columns(const WingModel& model);
/// Values of `s` in the order of sample_columns(model).
void sample_values(const WingModel& model, const WingSample& s, std::vector<double>& out);

/// Inertial (reaction) force of the wing on its root, -m a_c, as [lift, drag] components.
std::array<double, 2> inertial_force(const WingInertia& J, const control::AngleSample& phi,
                                     const control::AngleSample& theta);

}  // namespace flapsim::wing
