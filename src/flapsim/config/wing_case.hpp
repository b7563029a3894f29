#pragma once
/// @file
/// The single-wing case file (YAML): schema, units, defaults and validation. See
/// docs/user-guide.md for every key.

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "flapsim/config/node.hpp"
#include "flapsim/wing/simulate.hpp"
#include "flapsim/wing/wing_model.hpp"

namespace flapsim::config {

/// A parsed, validated single-wing case.
struct WingCase {
  std::string name;
  std::string file;
  std::map<std::string, std::string> overrides;  ///< the --set values applied to the file
  wing::WingModel model;
  wing::RunSettings run;
  Resolved resolved;                  ///< every parameter in SI after defaults and overrides
  std::vector<std::string> warnings;  ///< accepted but suspicious input
};

/// Reads `file`, applies the `--set` overrides and validates. Throws ConfigError naming
/// file:line (or the --set) and key for any unknown key, missing value or non-physical value.
WingCase load_wing_case(const std::string& file,
                        const std::map<std::string, std::string>& overrides = {});

/// Sections shared with the vehicle tier.
/// Profile (type: sinusoid | fourier | table).
control::Profile parse_profile(const Node& node, const std::string& base_dir);
/// Planform (shape: rectangle | semi-ellipse | ellipse | bio | table).
aero::Planform parse_planform(const Node& node, const std::string& base_dir,
                              std::optional<double> preset_le_offset);
/// QS coefficient overrides, CoP law and rotational form, applied on top of `c`.
void parse_coefficients(const Node& node, aero::QsCoefficients& c);

}  // namespace flapsim::config
