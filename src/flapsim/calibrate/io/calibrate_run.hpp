#pragma once
/// @file
/// Runs a calibration case into a run directory: reads the histories, fits, and writes the fitted
/// preset (preset.yaml, which cases name like a built-in preset), the data with the start and
/// fitted QS loads per history (fit_<history>.csv) and summary.json with each coefficient's value
/// and standard error, their correlations and the residuals per channel.

#include <nlohmann/json.hpp>
#include <string>

#include "flapsim/calibrate/calibration_case.hpp"

namespace flapsim::calibrate::io {

/// Runs `c` into `dir` and returns the summary it wrote. On an error (unreadable history, a fit
/// that cannot be done) a summary with status "failed" and the message is written before the
/// error propagates.
nlohmann::json run_calibration(const CalibrationCase& c, const std::string& dir);

}  // namespace flapsim::calibrate::io
