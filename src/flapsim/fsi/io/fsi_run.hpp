#pragma once
/// @file
/// The run directory of `flapsim fsi`: timeseries.csv (the section's motion, the fluid's loads,
/// hinge and drive, coupling sub-iterations), forces.csv (the fluid force and hinge moment split
/// into pressure and viscous parts), residuals.csv (the flow per step), the flow fields as
/// <block>.pvd series, summary.json with the cycle averages, and case.yaml. Written as the run
/// goes: a failed run (divergence, coupling that stops converging) leaves everything computed
/// before it, the last fields and a `failed` summary. With `checkpoint: {every: N}` the run writes
/// a restart file `checkpoint.h5` (flow, structure and recorders) every N steps, and on SIGINT or
/// SIGTERM; a restarted run continues from it and its files equal the uninterrupted run's.
#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include "flapsim/fsi/fsi_case.hpp"

namespace flapsim::fsi::io {

/// One line of progress (step, time, cycle, pitch, sub-iterations, residuals, time left).
using FsiProgress = std::function<void(const std::string& line)>;

/// Runs the case into `dir` and returns the summary; rethrows a failure after writing it
/// (InterruptedError after SIGINT or SIGTERM, a restart file written). `restart`: continue the
/// run in `dir` from its checkpoint.h5 (the same case; a later end time may be set). The flow
/// case's meshes move into the run.
nlohmann::json run_fsi_case(FsiCase c, const std::string& dir, const FsiProgress& progress = {},
                            bool restart = false);

}  // namespace flapsim::fsi::io
