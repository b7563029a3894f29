#pragma once
/// @file
/// The run directory of ARCHITECTURE.md §4: timeseries.csv, summary.json and case.yaml.

#include <nlohmann/json.hpp>
#include <map>
#include <string>

namespace flapsim::io {

/// Creates `dir` (and parents) and copies the case file into it as case.yaml.
/// Throws IoError if either fails.
void prepare_run_directory(const std::string& dir, const std::string& case_file);

/// Writes `summary` to dir/summary.json atomically (temporary file, then rename).
void write_summary(const std::string& dir, const nlohmann::json& summary);

/// The common head of every summary.json: version, kind, status and message, the case file, its
/// --set overrides, the resolved case (SI) with its name, the units of its keys, the wall time.
nlohmann::json summary_head(const std::string& kind, const std::string& status,
                            const std::string& message, const std::string& case_file,
                            const std::map<std::string, std::string>& overrides,
                            const nlohmann::json& resolved, const std::string& name,
                            const std::map<std::string, std::string>& units, double wall_seconds);

/// The flapsim version string (from CMake's project version).
std::string version();

}  // namespace flapsim::io
