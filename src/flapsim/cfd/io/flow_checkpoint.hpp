#pragma once
/// @file
/// A FlowSimulation's restart data (FlowSimulation::Restart) in a checkpoint file, under a group
/// name ("flow"): the fields with their history levels, the solver's memory between steps, the
/// block placements and the immersed-face velocities, each array by its own name.
#include <string>

#include "flapsim/cfd/flow_simulation.hpp"
#include "flapsim/cfd/io/checkpoint_file.hpp"
#include "flapsim/cfd/io/flow_fields.hpp"

namespace flapsim::cfd::io {

void write_restart(CheckpointWriter& out, const std::string& group, const FlowSimulation::Restart& r);
/// IoError naming the file and entry for a missing or malformed entry.
FlowSimulation::Restart read_restart(const CheckpointReader& in, const std::string& group);

/// What a run's checkpoint says about the run (flapsim cfd and fsi alike), under "run/": the
/// case's name and time step, and the field files written so far.
void write_run_identity(CheckpointWriter& out, const std::string& case_name, double time_step,
                        const FlowFieldWriter& fields);
/// Checks the case's name and time step against the checkpoint's (ConfigError naming the file
/// and the difference: a restart keeps both) and re-enters the field series into `fields`.
void resume_run_identity(const CheckpointReader& in, const std::string& case_name, double time_step,
                         FlowFieldWriter& fields);

}  // namespace flapsim::cfd::io
