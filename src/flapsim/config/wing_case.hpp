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

}  // namespace flapsim::config
