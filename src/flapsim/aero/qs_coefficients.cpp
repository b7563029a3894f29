#include "flapsim/aero/qs_coefficients.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "flapsim/core/error.hpp"

namespace flapsim::aero {
namespace {

QsCoefficients make(double CL1, double CL2, double CL3, double CDmax, double CD0, double Crot,
                    double Crd, double Cadd, double Cnc, CopModel cop,
                    RotationalForm rot = RotationalForm::kStandard) {
  QsCoefficients c;
  c.CL1 = CL1; c.CL2 = CL2; c.CL3 = CL3; c.CD_max = CDmax; c.CD0 = CD0;
  c.C_rot = Crot; c.C_rd = Crd; c.C_add = Cadd; c.C_nc = Cnc; c.cop = cop; c.rotational = rot;
  return c;
}

const std::vector<QsPreset>& presets() {
  constexpr double uNm = 1e-6, mm = 1e-3;
  static const std::vector<QsPreset> table = {
      {"P1", make(1.35, 0.00, 0, 2.38, 0.29, 2.5, 2.0, 1.75, 0.9, CopModel::kRevised), {}, {},
       "Table 2.3 (active kinematics; classic CL of Eq. 2.16a)"},
      {"P2", make(1.17, 0.25, 0, 2.38, 0.29, 2.5, 2.0, 1.75, 0.9, CopModel::kRevised), {}, {},
       "Table 2.3 (active kinematics; revised CL of Eq. 2.17)"},
      {"P3", make(1.17, 0.25, 0, 2.38, 0.29, 2.5, 2.0, 1.75, 0.9, CopModel::kClassic), {}, {},
       "Table 2.3 (active kinematics; classic centre of pressure Eq. 2.20)"},
      {"P4", make(1.00, 0.85, 0, 3.40, 0.40, 1.0, 2.0, 1.0, 0.9, CopModel::kRevised),
       1.5 * uNm, 0.8 * mm, "Table 2.4 (passive wing)"},
      {"P5", make(0.85, 0.72, 0, 2.72, 0.32, 1.6, 2.0, 1.0, 0.9, CopModel::kRevised),
       1.5 * uNm, 0.8 * mm, "Table 2.4 (passive wing, larger C_rot)"},
      {"P11", make(0.9, 0.77, 0, 3.00, 0.0, 0.9, 2.0, 1.0, 0.9, CopModel::kRevised,
                   RotationalForm::kSin2Alpha),
       2.44 * uNm, 0.64 * mm, "Table 3.2 (MAV II wing under water; corrected rotational form)"},
  };
  return table;
}

}  // namespace

const QsPreset& qs_preset(const std::string& name) {
  for (const auto& p : presets())
    if (p.name == name) return p;
  throw ConfigError(fmt::format("unknown QS preset '{}' (known: {})", name,
                                fmt::join(qs_preset_names(), ", ")));
}

std::vector<std::string> qs_preset_names() {
  std::vector<std::string> names;
  for (const auto& p : presets()) names.push_back(p.name);
  return names;
}

std::string to_string(CopModel m) {
  switch (m) {
    case CopModel::kQuarterChord: return "quarter-chord";
    case CopModel::kClassic: return "classic";
    case CopModel::kRevised: return "revised";
    case CopModel::kLinear: return "linear";
  }
  return "?";
}

std::string to_string(RotationalForm f) {
  return f == RotationalForm::kStandard ? "standard" : "sin2alpha";
}

}  // namespace flapsim::aero
