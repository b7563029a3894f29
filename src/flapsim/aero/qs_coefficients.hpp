#pragma once
/// @file
/// Calibration set of the quasi-steady wing model (Eqs. 2.16–2.21) and the named presets P1–P5
/// of the dissertation's Tables 2.3 and 2.4.

#include <optional>
#include <string>
#include <vector>

namespace flapsim::aero {

/// Centre-of-pressure law of the translational force, x_cp/c from the LE.
enum class CopModel {
  kQuarterChord,  ///< 0.25
  kClassic,       ///< Eq. (2.20): 0.82|α|/π + 0.05
  kRevised,       ///< Eq. (2.21): 0.4|α|/π + 0.25
  kLinear,        ///< cop_offset + cop_slope |α|/π: the form of (2.20)/(2.21) with fitted constants
};

/// Form of the rotational-circulation force.
enum class RotationalForm {
  kStandard,  ///< Eq. (2.13b)
  kSin2Alpha, ///< Eq. (2.13b) × sin 2α: the corrected form of the underwater case (spec §1.7)
};

/// Dimensionless QS coefficients.
struct QsCoefficients {
  double CL1 = 1.35, CL2 = 0, CL3 = 0;  ///< Eq. (2.17); CL2 = CL3 = 0 gives the classic (2.16a)
  double CD_max = 2.38, CD0 = 0.29;     ///< Eq. (2.16b)
  double C_rot = 2.5;                   ///< rotational circulation, Eq. (2.13b)
  double C_rd = 2.0;                    ///< rotational damping, Eq. (2.13c)
  double C_add = 1.75;                  ///< added mass, Eq. (2.13d)
  double C_nc = 0.9;                    ///< normal-moment correction, Eq. (2.19a)
  double x_rot = 0.5;                   ///< x_rot,1/c, application point of the rotational force
  CopModel cop = CopModel::kRevised;
  double cop_offset = 0.25, cop_slope = 0.4;  ///< of CopModel::kLinear only (defaults: Eq. 2.21)
  RotationalForm rotational = RotationalForm::kStandard;
};

/// A named preset with the hinge data some tables attach to it.
struct QsPreset {
  std::string name;
  QsCoefficients coefficients;
  std::optional<double> hinge_stiffness;  ///< [N m/rad], Tables 2.4 and 3.2
  std::optional<double> le_offset;        ///< d_h [m], Tables 2.4 and 3.2 ("l_h")
  std::string source;
};

/// Looks a preset up by name ("P1".."P5", "P11"); throws ConfigError listing the known names.
const QsPreset& qs_preset(const std::string& name);
/// All preset names, in table order.
std::vector<std::string> qs_preset_names();

std::string to_string(CopModel m);
std::string to_string(RotationalForm f);

}  // namespace flapsim::aero
