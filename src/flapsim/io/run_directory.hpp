#pragma once
/// @file
/// The run directory of ARCHITECTURE.md §4: timeseries.csv, summary.json and case.yaml.

#include <nlohmann/json.hpp>
#include <string>

namespace flapsim::io {

/// Creates `dir` (and parents) and copies the case file into it as case.yaml.
/// Throws IoError if either fails.
void prepare_run_directory(const std::string& dir, const std::string& case_file);

/// Writes `summary` to dir/summary.json atomically (temporary file, then rename).
void write_summary(const std::string& dir, const nlohmann::json& summary);

/// The flapsim version string (from CMake's project version).
std::string version();

}  // namespace flapsim::io
