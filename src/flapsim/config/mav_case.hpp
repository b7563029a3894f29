#pragma once
/// @file
/// The whole-vehicle case file (YAML): schema, units, defaults and validation
/// (docs/user-guide.md, "Vehicle cases").

#include <map>
#include <string>
#include <vector>

#include "flapsim/config/node.hpp"
#include "flapsim/integrate/driver.hpp"
#include "flapsim/mav/flight.hpp"

namespace flapsim::config {

/// A parsed, validated vehicle case.
struct MavCase {
  std::string name;
  std::string file;
  std::map<std::string, std::string> overrides;
  mav::FlightModel model;
  mav::Vec10 q0 = mav::Vec10::Zero(), qd0 = mav::Vec10::Zero();  ///< flap entries unused
  double t_end = 0;
  integrate::StepSettings steps;
  Resolved resolved;
  std::vector<std::string> warnings;
};

/// Reads `file` with the `--set` overrides; throws ConfigError naming file:line and key.
MavCase load_mav_case(const std::string& file,
                      const std::map<std::string, std::string>& overrides = {});

}  // namespace flapsim::config
