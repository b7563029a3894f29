#include "flapsim/mav/body_presets.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "flapsim/core/constants.hpp"
#include "flapsim/core/error.hpp"

namespace flapsim::mav {
namespace {

using constants::pi;
constexpr double mm = 1e-3, uNm = 1e-6;

// Table 3.1: θ_c = θ_0 sin Δθ_t with θ_0 = 0.995; the phase column read as 2π f Δt_φ
// (spec/cases.md §2, reconstructed). The calibration frequency and Δθ_t are in `source`.
BodyQsPreset table_3_1(const char* name, const char* conditions, double r_c_mm, double phase,
                       double theta_c) {
  return {name, fmt::format("Table 3.1 (MAV I, body fixed, wings active, {})", conditions),
          3 * mm, 1.0, 1.0, BodyAero::InducedFlow{r_c_mm * mm, 1.8, theta_c, phase}};
}

const std::vector<BodyQsPreset>& body_sets() {
  static const std::vector<BodyQsPreset> sets = {
      table_3_1("P6", "50 Hz, pitch amplitude 0.5 pi", 1.13, 0.25 * pi, 0.995),
      table_3_1("P7", "100 Hz, pitch amplitude 0.5 pi", 1.25, 0.25 * pi, 0.995),
      table_3_1("P8", "50 Hz, pitch amplitude pi", 1.13, 0.0, 0.0),
      table_3_1("P9", "100 Hz, pitch amplitude pi", 1.25, 0.0, 0.0),
      table_3_1("P10", "100 Hz, pitch amplitude 0.75 pi", 1.25, 0.15 * pi, 0.704),
      {"P12", "Table 3.3 (MAV II under water; no induced flow, Sec. 3.8.4)", 1.6 * mm, 2.0, 2.5,
       std::nullopt},
  };
  return sets;
}

const std::vector<CorrectionPreset>& correction_sets() {
  static const std::vector<CorrectionPreset> sets = {
      {"P13", "Table 3.4 (MAV II under water)", 1.3, 0.63,
       wing::HingeLimit{wing::HingeLimit::Kind::kStiffness, 0.55, 0.01, 10 * uNm, 0.01 * uNm},
       1.0},
  };
  return sets;
}

template <class T>
std::vector<std::string> names_of(const std::vector<T>& sets) {
  std::vector<std::string> n;
  for (const auto& s : sets) n.push_back(s.name);
  return n;
}

template <class T>
const T& find(const std::vector<T>& sets, const std::string& name, const char* what) {
  for (const auto& s : sets)
    if (s.name == name) return s;
  throw ConfigError(fmt::format("unknown {} '{}' (known: {})", what, name,
                                fmt::join(names_of(sets), ", ")));
}

}  // namespace

const BodyQsPreset& body_qs_preset(const std::string& name) {
  return find(body_sets(), name, "body QS set");
}
std::vector<std::string> body_qs_preset_names() { return names_of(body_sets()); }

const CorrectionPreset& correction_preset(const std::string& name) {
  return find(correction_sets(), name, "correction set");
}
std::vector<std::string> correction_preset_names() { return names_of(correction_sets()); }

}  // namespace flapsim::mav
