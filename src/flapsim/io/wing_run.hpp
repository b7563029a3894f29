#pragma once
/// @file
/// Runs a single-wing case into a run directory (the edge where simulation meets files).

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "flapsim/config/wing_case.hpp"
#include "flapsim/wing/simulate.hpp"

namespace flapsim::io {

/// summary.json content: version, the resolved case, status, wall time and (if any) results.
nlohmann::json wing_summary(const config::WingCase& wc, const wing::WingResults* results,
                            const std::string& status, const std::string& message,
                            double wall_seconds);

/// Results of a run as one flat JSON object (keys "mean_lift[N]", ...), plus the window.
nlohmann::json results_json(const wing::WingResults& r);

/// Simulates `wc`, streaming timeseries.csv into `dir` and writing summary.json and case.yaml.
/// On a diverging run the samples before the failure and a summary with status "failed" are
/// on disk before the SimulationError propagates.
wing::WingResults run_wing_case(const config::WingCase& wc, const std::string& dir,
                                const integrate::ProgressFn& progress = {});

}  // namespace flapsim::io
