#pragma once
/// @file
/// A FlowSimulation's restart data (FlowSimulation::Restart) in a checkpoint file, under a group
/// name ("flow"): the fields with their history levels, the solver's memory between steps, the
/// block placements and the immersed-face velocities, each array by its own name.
#include <string>

#include "flapsim/cfd/flow_simulation.hpp"
#include "flapsim/cfd/io/checkpoint_file.hpp"

namespace flapsim::cfd::io {

void write_restart(CheckpointWriter& out, const std::string& group, const FlowSimulation::Restart& r);
/// IoError naming the file and entry for a missing or malformed entry.
FlowSimulation::Restart read_restart(const CheckpointReader& in, const std::string& group);

}  // namespace flapsim::cfd::io
