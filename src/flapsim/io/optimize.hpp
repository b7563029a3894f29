#pragma once
/// @file
/// Runs a design-optimisation study (io/optimize_study.hpp) with NLopt: each evaluation is one
/// wing or vehicle run with its own run directory under DIR/evaluations/, logged as a row of
/// DIR/optimize.csv as it finishes; DIR/summary.json holds the best point. NLopt (libnlopt-dev)
/// supplies the search (Nelder–Mead, COBYLA, BOBYQA); flapsim supplies the scaling of each
/// variable to [0, 1] by its bounds, the objective and constraints from the runs' summaries,
/// and the bookkeeping.

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "flapsim/io/optimize_study.hpp"

namespace flapsim::io {

/// One evaluated point.
struct OptimizeEvaluation {
  std::vector<double> x;                  ///< the variables, SI
  std::map<std::string, double> results;  ///< the run's summary results
  double objective = 0;                   ///< the objective as defined (not negated)
  bool feasible = true;                   ///< every constraint met (to 1e-9 relative)
  std::string status = "ok";              ///< "ok" or "failed" (the run or its case)
  std::string message;
};

/// The outcome: every evaluation in order, the best feasible one (index, or -1 if none), and
/// NLopt's stopping reason.
struct OptimizeResult {
  std::vector<OptimizeEvaluation> evaluations;
  int best = -1;
  std::string stop_reason;
};

/// Runs the study into `dir` (created). `progress(evaluation)` is called after each run. A
/// failed run is logged and counts as a point worse than any other (and infeasible); the study
/// goes on. Throws ConfigError if the objective or a constraint names no summary value of the
/// first run (listing those there are), IoError if `dir` cannot be written.
OptimizeResult run_optimization(const OptimizeStudy& study, const std::string& dir,
                                const std::function<void(const OptimizeEvaluation&, int)>& progress = {});

}  // namespace flapsim::io
