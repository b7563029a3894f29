#pragma once
/// @file
/// QS presets by name or by file: the built-in sets of Tables 2.3, 2.4 and 3.2, or a preset file
/// written by `flapsim calibrate`, which wing, vehicle and coupled cases name the same way.
///
/// A preset file is YAML:
///   kind: qs-preset
///   name: P4-cfd
///   source: "flapsim calibrate: ..."
///   coefficients: {CL1: ..., CL2: ..., ..., centre_of_pressure: revised, rotational_force: standard}
///   hinge_stiffness: 1.5e-06   # [N*m/rad], optional
///   le_offset: 0.0008          # [m], optional

#include <string>

#include "flapsim/aero/qs_coefficients.hpp"
#include "flapsim/config/node.hpp"

namespace flapsim::config {

/// The preset `n[key]` names: a built-in name (P1..P5, P11) or a preset file (ending in .yaml or
/// .yml, relative to `base_dir`). Throws ConfigError naming the case's file, line and key.
aero::QsPreset parse_qs_preset(const Node& n, const std::string& key, const std::string& base_dir);

/// Reads a preset file; errors name the file, line and key.
aero::QsPreset read_qs_preset_file(const std::string& file);

/// Writes `p` so that read_qs_preset_file gives it back exactly (shortest round-trip decimals),
/// after the comment lines of `header`. Writes a temporary file and renames it. Throws IoError.
void write_qs_preset_file(const std::string& file, const aero::QsPreset& p, const std::string& header);

}  // namespace flapsim::config
