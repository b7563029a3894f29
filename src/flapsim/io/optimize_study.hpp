#pragma once
/// @file
/// A design-optimisation study (`flapsim optimize`, docs/user-guide.md "Design optimisation"):
/// which wing or vehicle case, which of its numeric keys vary within which bounds, which summary
/// value is the objective (optionally per another, e.g. lift per power), which other summary
/// values are bounded, and the derivative-free NLopt algorithm that searches.
///
///   kind: optimize
///   case: ../wing/mav1_passive_p4.yaml
///   set: {time.cycles: 4, averaging.skip_cycles: 2}      # fixed overrides of the case
///   variables:
///     hinge.stiffness: {min: 0.5 uN*m/rad, max: 5 uN*m/rad, start: 1.5 uN*m/rad}
///   objective: {maximize: mean_lift[N], per: mean_power[W]}
///   constraints:
///     mean_lift[mg]: {min: 40 mg}
///   algorithm: cobyla                                    # nelder-mead | cobyla | bobyqa
///   max_evaluations: 40

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "flapsim/config/node.hpp"

namespace flapsim::io {

/// One varied case key, in SI (the unit of the key in the case's schema).
struct OptimizeVariable {
  std::string key;
  std::string unit;  ///< SI unit of the key, "" if dimensionless
  double min = 0, max = 0, start = 0;
};

/// Bounds on a summary value, in the unit its name carries (`mean_power[W]`: watts).
struct OptimizeConstraint {
  std::string value;
  std::optional<double> min, max;
};

/// Which NLopt algorithm searches (all derivative-free, local).
enum class OptimizeAlgorithm { kNelderMead, kCobyla, kBobyqa };

/// A parsed, validated study.
struct OptimizeStudy {
  std::string file, name;
  std::string case_file;                     ///< resolved against the study's folder
  std::map<std::string, std::string> fixed;  ///< the case overrides of `set:` (and --set case.KEY)
  std::vector<OptimizeVariable> variables;
  std::string objective;                     ///< a summary value
  std::string per;                           ///< optional divisor (another summary value)
  bool maximize = true;
  std::vector<OptimizeConstraint> constraints;
  OptimizeAlgorithm algorithm = OptimizeAlgorithm::kCobyla;
  std::string algorithm_name;
  int max_evaluations = 50;
  double x_tolerance = 1e-4;  ///< on the variables scaled to [0, 1] by their bounds
  double f_tolerance = 1e-6;  ///< relative, on the objective
  double initial_step = 0.1;  ///< of each variable's range
  /// A point is feasible if each constraint holds to this share of its bound (NLopt's
  /// constraint tolerance as well: COBYLA approaches an active bound from either side).
  double constraint_tolerance = 1e-3;
  config::Resolved resolved;
};

/// Reads a study file with `--set` overrides of its keys (`case.KEY=VALUE` reaches the case,
/// like `set:`); errors name the file, line and key. The case itself is loaded at the start
/// point to find the variables' units and to fail on bad keys before any run.
OptimizeStudy load_optimize_study(const std::string& file,
                                  const std::map<std::string, std::string>& overrides = {});

}  // namespace flapsim::io
