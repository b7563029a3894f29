#pragma once
/// @file
/// Calibration case files (`flapsim calibrate CASE.yaml`): the start coefficients, the
/// coefficients to fit and the force histories to fit them to, and how those histories are read
/// from run directories (`flapsim wing`, `flapsim fsi`) or measured CSV files. Layout in
/// docs/user-guide.md ("Calibrating the QS model").

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "flapsim/aero/qs_coefficients.hpp"
#include "flapsim/calibrate/qs_fit.hpp"
#include "flapsim/calibrate/qs_history.hpp"
#include "flapsim/config/node.hpp"

namespace flapsim::calibrate {

/// Where one history comes from.
struct HistorySource {
  std::string name;       ///< the key under `histories:` (or the run directory's name)
  std::string where;      ///< "file:line: histories.NAME", for messages
  std::string run;        ///< a run directory of flapsim wing or flapsim fsi, or
  std::string data;       ///< a CSV of kinematics and loads (wing tier columns) ...
  std::string wing_case;  ///< ... with the wing case giving planform and fluid
  std::vector<std::string> channels;  ///< empty: the run kind's defaults present in the data
  std::optional<double> from, to;     ///< time window [s]; default: the run's averaging window
};

/// A parsed, validated calibration case.
struct CalibrationCase {
  std::string file;
  std::string name;
  std::map<std::string, std::string> overrides;
  config::Resolved resolved;
  aero::QsPreset start;  ///< start coefficients; its hinge data go into the written preset
  FitSettings settings;
  std::vector<HistorySource> sources;
  std::string preset_name;  ///< name of the fitted preset
};

/// Loads a case; `extra_runs` (run directories given on the command line) are appended to its
/// histories. Errors are ConfigError naming the file, line and key.
CalibrationCase load_calibration_case(const std::string& file, const std::map<std::string, std::string>& overrides,
                                      const std::vector<std::string>& extra_runs = {});

/// Reads one history. Errors name the file (and line, column) and the reason: a missing column,
/// a non-finite value, too few samples in the window, a run that did not finish.
QsHistory read_history(const HistorySource& source);

}  // namespace flapsim::calibrate
