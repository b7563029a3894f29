#pragma once
/// @file
/// Flow case files (`flapsim cfd CASE.yaml`): the fluid, the time span, the solver settings, the
/// block with its boundary conditions, initial fields, output and force reporting. Layout in
/// docs/user-guide.md ("Flow cases").
#include <map>
#include <string>
#include <vector>

#include "flapsim/cfd/fvm/flow_model.hpp"
#include "flapsim/cfd/overset_case.hpp"

namespace flapsim::cfd {

/// A point where the pressure is reported every step.
struct Probe {
  std::string name;
  mesh::Vec3 position = mesh::Vec3::Zero();
};

/// Force reporting: patches ("block/patch", or "patch" if only one block has it), moment point
/// and the reference values of the coefficients.
struct ForceSettings {
  std::vector<std::string> patches;
  mesh::Vec3 moment_point = mesh::Vec3::Zero();
  double reference_velocity = 0.0;  ///< 0: no coefficients
  double reference_length = 1.0;    ///< 2D: length (per unit depth); 3D: area
  mesh::Vec3 drag_direction = mesh::Vec3::UnitX();
  mesh::Vec3 lift_direction = mesh::Vec3::UnitY();
};

/// A parsed flow case.
struct FlowCase {
  std::string file;
  std::string name;
  std::map<std::string, std::string> overrides;
  config::Resolved resolved;
  std::vector<OversetBlockInput> blocks;  ///< the background first (mesh, role, motion)
  std::vector<fvm::BoundaryConditions> block_boundaries;  ///< per block, per patch
  overset::AssemblyOptions assembly;  ///< for more than one block
  fvm::FlowModel model;  ///< model.boundaries is filled for the union of the blocks by the run
  double start_time = 0.0;  ///< [s]
  double end_time = 0.0;
  double time_step = 0.0;   ///< 0 for a steady case
  mesh::Vec3 initial_velocity = mesh::Vec3::Zero();
  double initial_pressure = 0.0;
  int output_every = 0;     ///< steps (iterations for steady cases) between field files; 0: last only
  int checkpoint_every = 0; ///< steps between restart files (unsteady runs); 0: none
  ForceSettings forces;
  std::vector<Probe> probes;
};

/// A copy of `c` that takes its blocks' meshes, which `c` no longer holds (every other setting
/// stays): for a client that hands the flow to a FlowSimulation and keeps reading the case,
/// without a second copy of the meshes.
FlowCase take_meshes(FlowCase& c);

/// Loads and validates a flow case; unknown keys, bad values, unreadable meshes, patches without
/// a condition and conditions for unknown patches are ConfigError / IoError / MeshError naming
/// the file, line and key.
FlowCase load_flow_case(const std::string& file,
                        const std::map<std::string, std::string>& overrides);

}  // namespace flapsim::cfd
