#pragma once
/// @file
/// The run directory of `flapsim cfd`: fields as .vtu with a .pvd series for ParaView
/// (velocity, pressure, vorticity), residuals.csv (every step or steady iteration), forces.csv
/// (per force patch: pressure and viscous force, moment, coefficients; probe pressures) and
/// summary.json. Written as the run goes: a run that fails (divergence) leaves everything computed
/// before it, the last finite fields, and a summary saying what failed. An unsteady run writes a
/// restart file `checkpoint.h5` every `checkpoint.every` steps and when SIGINT or SIGTERM stop
/// it; a restarted run continues from it, and its files equal the uninterrupted run's.
#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include "flapsim/cfd/flow_case.hpp"

namespace flapsim::cfd::io {

/// One line of progress (step or iteration, time, residuals) for the command line.
using FlowProgress = std::function<void(const std::string& line)>;

/// How a run starts.
struct FlowRunOptions {
  /// Continue the run in `dir` from its checkpoint.h5 (the same case; its end time may be
  /// later). IoError without a checkpoint, ConfigError for one of another case or time step.
  bool restart = false;
};

/// Runs the case into `dir` and returns the summary. Rethrows the error of a failed run after
/// writing the summary and the last finite fields; InterruptedError after a SIGINT or SIGTERM
/// (a restart file and an "interrupted" summary written). The case's meshes move into the run.
nlohmann::json run_flow_case(FlowCase c, const std::string& dir, const FlowProgress& progress = {},
                             const FlowRunOptions& options = {});

}  // namespace flapsim::cfd::io
