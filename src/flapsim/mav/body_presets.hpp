#pragma once
/// @file
/// The named QS sets of the vehicle tier beyond the wing's (spec/cases.md §2): the body and
/// wing-induced-flow sets P6-P10 (Table 3.1, MAV I, calibrated with the body fixed and both wings
/// active) and P12 (Table 3.3, MAV II under water), and the model corrections P13 (Table 3.4).

#include <string>
#include <vector>

#include "flapsim/mav/flight_aero.hpp"
#include "flapsim/wing/wing_model.hpp"

namespace flapsim::mav {

/// A body set: the Morison coefficients, the equivalent diameter and the induced flow.
struct BodyQsPreset {
  std::string name;
  std::string source;           ///< table and calibration conditions
  double diameter = 0;          ///< d_e [m]
  double C_d = 1.0, C_a = 1.0;  ///< C_b,d, C_b,a
  std::optional<BodyAero::InducedFlow> induced;  ///< none: no induced flow (P12, under water)
};

/// The corrections of Table 3.4: lumped root-motion factors (3.49), the pitch limit (3.59) and
/// the leg stiffness (3.60).
struct CorrectionPreset {
  std::string name;
  std::string source;
  double alpha_v = 1.0, alpha_a = 1.0;
  wing::HingeLimit hinge_limit;  ///< stiffness form
  double leg_stiffness = 0;      ///< k_leg [N/m]
};

/// Looks a body set up by name (P6..P10, P12); throws ConfigError listing the known names.
const BodyQsPreset& body_qs_preset(const std::string& name);
std::vector<std::string> body_qs_preset_names();

/// Looks a correction set up by name (P13); throws ConfigError listing the known names.
const CorrectionPreset& correction_preset(const std::string& name);
std::vector<std::string> correction_preset_names();

}  // namespace flapsim::mav
