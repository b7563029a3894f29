#pragma once
/// @file
/// Coupled case files (`flapsim fsi CASE.yaml`): a pitching body — a 2D wing section (structure,
/// hinge, flapping profile of the wing tier) or the wing tier's 3D wing (a wing case file, placed
/// in the flow) — a flow case it moves in, the coupling scheme and the time span. Layout in
/// docs/user-guide.md ("Coupled cases").
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "flapsim/cfd/flow_case.hpp"
#include "flapsim/config/wing_case.hpp"
#include "flapsim/fsi/pitching_section.hpp"
#include "flapsim/fsi/pitching_wing.hpp"
#include "flapsim/fsi/pitch_coupling.hpp"
#include "flapsim/fsi/section_qs.hpp"

namespace flapsim::fsi {

/// A parsed, validated coupled case.
struct FsiCase {
  std::string file;
  std::string name;
  std::map<std::string, std::string> overrides;
  config::Resolved resolved;
  SectionModel section;            ///< 2D (`section:`); unused with `wing`
  /// 3D (`wing:`): the wing tier's case (its model, QS set and initial pitch) and placement.
  std::optional<config::WingCase> wing;
  WingPlacement placement;
  PitchState initial;
  CouplingSettings coupling;
  cfd::FlowCase flow;              ///< the flow case (its time step and end from this case)
  std::string wing_block;          ///< the body's block of the flow case
  int wing_block_index = -1;       ///< its index in flow.blocks
  std::vector<std::string> wing_parts;  ///< its patches (union names) carrying the loads
  double time_step = 0.0;          ///< [s]
  double end_time = 0.0;           ///< [s]
  double frequency = 0.0;          ///< of the flapping profile [Hz] (0: none), for cycle averages
  double skip_cycles = 1.0;        ///< cycles left out of the averages
  int output_every = 0;            ///< steps between field files; 0: the last only
  int checkpoint_every = 0;        ///< steps between restart files; 0: none
  /// QS loads evaluated along the run's own motion, side by side with the flow's (`qs:`).
  std::optional<SectionQs> qs;
};

/// Loads a case; `--set` keys under `flow.` other than `flow.case`, `flow.block` and
/// `flow.patches` are passed to the flow case (`flow.solver.outer_iterations=8`), and keys
/// under `wing.` other than `wing.case` and the placement keys to the wing case
/// (`wing.hinge.stiffness=2uN*m/rad`). Errors are ConfigError / IoError / MeshError naming the
/// file, line and key.
FsiCase load_fsi_case(const std::string& file, const std::map<std::string, std::string>& overrides);

}  // namespace flapsim::fsi
