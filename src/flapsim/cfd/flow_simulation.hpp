#pragma once
/// @file
/// A flow computation that can be stepped from outside (spec/cfd.md §4-§7; ARCHITECTURE.md §6):
/// the blocks of a flow case joined into one mesh, their overset assembly, the flow solver and
/// its state. A client advances it to a new time with the poses of the blocks it drives (the
/// others follow their prescribed motion), reads the loads on any set of patches about any point,
/// and saves / restores the whole state (coupling sub-iterations, restarts). `flapsim cfd`
/// (cfd/io/flow_run) and the fluid-structure coupling (fsi/) are its clients; it writes no file.
///
/// Frames: everything is in the inertial frame F0 of the case's coordinates unless a name says
/// otherwise (`R_b0` maps F0 coordinates to a body frame Fb).
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "flapsim/cfd/flow_case.hpp"
#include "flapsim/cfd/fvm/flow_solver.hpp"
#include "flapsim/cfd/mesh/mesh_union.hpp"
#include "flapsim/cfd/parallel/partition.hpp"

namespace flapsim::cfd {

/// Fluid loads on a body: force [N] (2D: per unit depth [N/m]), split into pressure and viscous
/// parts, and the moment about a stated point [N*m] (2D: [N]).
using Loads = fvm::PatchForces;

/// The same loads in another frame: `R_b0` maps F0 coordinates to the target frame's.
Loads express_in(const Loads& loads_0, const mesh::Mat3& R_b0);

/// Pose of one block for a step, set by the client (the dynamics) instead of its prescribed
/// motion. Rigid only: a driven block may not also deform.
struct BlockPose {
  int block = -1;
  mesh::RigidPose pose;
};

/// Timing and residuals of one advance().
struct StepReport {
  fvm::IterationReport flow;
  double motion_assembly_seconds = 0.0;  ///< moving the grids and the overset assembly
  double flow_seconds = 0.0;             ///< the flow solver's step
};

class FlowSimulation {
 public:
  /// Everything that changes as the simulation runs: the flow state, the solver's memory between
  /// steps, the block placements, the overset assembly and the immersed-face velocities.
  struct Snapshot;

  /// Builds the blocks, their union, the overset grid (several blocks) and the solver, places
  /// the blocks at the case's start time and assembles them. `driven`: names of blocks whose pose
  /// the client sets at every advance() (ConfigError for an unknown name, a static background of
  /// an overset case, or a deforming block); `initial`: their poses at the start time (identity,
  /// the block as meshed, for those not listed). The case's meshes move into the simulation
  /// (pass a copy to keep them): it holds one copy of each.
  explicit FlowSimulation(FlowCase c, const std::vector<std::string>& driven = {},
                          std::span<const BlockPose> initial = {});
  ~FlowSimulation();
  FlowSimulation(const FlowSimulation&) = delete;
  FlowSimulation& operator=(const FlowSimulation&) = delete;

  const FlowCase& flow_case() const { return case_; }
  const mesh::Mesh& mesh() const;   ///< the union of the blocks
  const mesh::MeshUnion& blocks_union() const;
  const mesh::Mesh& block_mesh(int b) const;
  int n_blocks() const { return static_cast<int>(case_.blocks.size()); }
  /// Index of a block by name (ConfigError listing the blocks if there is none).
  int find_block(const std::string& name) const;
  const fvm::FlowSolver& solver() const;
  const fvm::FlowState& state() const { return state_; }
  double time() const { return state_.time; }
  bool steady() const;
  /// Whether any block moves (prescribed motion, deformation or driven by the client).
  bool moving() const { return moving_; }
  const mesh::RigidPose& pose(int block) const { return poses_[static_cast<std::size_t>(block)]; }
  const std::vector<int>& immersed_blocks() const { return immersed_blocks_; }
  /// The immersed block each immersed face belongs to (solver().immersed_faces() order).
  const std::vector<int>& immersed_owner() const { return immersed_owner_; }
  /// Fringe cells of the current assembly whose host cell is itself a fringe cell (0 without
  /// overset): an overlap thinner than the cells, where receivers interpolate from receivers.
  long chained_donors() const;
  /// The partition of the cells among the ranks of a parallel run (`mpirun -np N`: the linear
  /// solves distributed, parallel/partition.hpp); null on one rank.
  const parallel::PartitionQuality* partition() const;
  /// Bytes of the meshes, the overset grid and the assembly (without the solver's).
  std::size_t mesh_memory_bytes() const;

  /// One time step to t_new: the driven blocks move to the given poses (each driven block needs
  /// one), the others to their prescribed placement at t_new; the grids are reassembled and the
  /// flow advanced. Throws MeshError (a cell would invert, the simulation unchanged),
  /// ConfigError (a pose missing or for a block that is not driven) or SimulationError
  /// (divergence; the state then holds the last finite iterate).
  StepReport advance(double t_new, std::span<const BlockPose> poses = {});
  /// The same with the time scheme's step given: for a client that keeps its own clock
  /// (t_new = t_0 + n dt), whose t_new - time() differs from dt by round-off. ConfigError if
  /// they differ by more than 1e-9 dt.
  StepReport advance(double t_new, double dt, std::span<const BlockPose> poses = {});
  /// Steady SIMPLE iterations (a steady case only).
  fvm::IterationReport solve_steady(const std::function<void(const fvm::IterationReport&)>& progress = {});

  /// Loads on a body: the sum over its patches (union names "block/patch") or immersed blocks
  /// (by block name) of the fluid's force, and its moment about `point_0`.
  Loads loads(std::span<const std::string> body, const mesh::Vec3& point_0) const;
  /// Loads on one patch or immersed block.
  Loads loads(const std::string& part, const mesh::Vec3& point_0) const;
  /// Pressure at points: linear reconstruction from the nearest computed (not hidden) cell (one
  /// gradient evaluation for all of them).
  std::vector<double> pressure_at(std::span<const mesh::Vec3> x_0) const;

  /// The complete state; restore() returns the simulation to it exactly: the steps after a
  /// restore repeat those after the save to the last bit. (Saving restarts the linear solvers'
  /// preconditioner reuse, which cannot be copied, so that both continue alike.)
  Snapshot save();
  void restore(const Snapshot& s);

  /// What a restart file holds: the state from which the rest (geometry, overset assembly and
  /// coupling, immersed-face owners) is rebuilt exactly; cfd/io/checkpoint writes it.
  struct Restart;
  /// The restart data of the current state. Like save(), it restarts the linear solvers'
  /// preconditioner reuse, so that the run and a run resumed from this data continue alike.
  Restart restart_data();
  /// Returns a simulation built from the same case to the state of `r` (ConfigError if the
  /// data belong to other meshes): the blocks to their saved placement, the grids re-assembled,
  /// the fields and the solver's memory as saved. The steps after it repeat those after
  /// restart_data() to the last bit.
  void resume(const Restart& r);

 private:
  struct Impl;
  FlowCase case_;
  fvm::FlowState state_;
  std::vector<mesh::RigidPose> poses_;
  std::vector<bool> driven_;
  bool moving_ = false;
  std::vector<int> immersed_blocks_;
  std::vector<int> immersed_owner_;
  std::unique_ptr<Impl> impl_;

  void distribute(int ranks);
  bool placement(std::size_t b, double t, std::span<const BlockPose> given, mesh::RigidPose& pose) const;
  void place_blocks(double t, std::span<const BlockPose> poses, std::vector<mesh::Vec3>* union_points);
  void put_blocks(const std::vector<std::vector<mesh::Vec3>>& points, const std::vector<mesh::RigidPose>& poses,
                  const std::vector<overset::OversetGrid::RigidPlacement>& placements);
  /// The state as Restart holds it, the solver's geometry included (save) or not (restart files).
  Restart capture(bool with_geometry);
  void assemble(const std::vector<mesh::RigidPose>& old_poses, double dt);
  void update_immersed(const std::vector<mesh::RigidPose>& old_poses, double dt);
};

struct FlowSimulation::Restart {
  fvm::FlowState state;
  /// The solver's memory between steps; its geometry is rebuilt from the placement on resume.
  fvm::FlowSolver::Memory memory;
  std::vector<std::vector<mesh::Vec3>> block_points;
  std::vector<mesh::RigidPose> poses;
  std::vector<mesh::Vec3> immersed_velocity;
  /// The overset grid's rigidly placed geometry per block (empty without overset, and for a
  /// deformed block): its round-off depends on the placements before.
  std::vector<overset::OversetGrid::RigidPlacement> grid_placements;
};

/// A restart's data with what restore() would otherwise rebuild: the solver's geometry (in
/// `saved.memory`), the overset assembly and coupling.
struct FlowSimulation::Snapshot {
  Restart saved;
  overset::Assembly assembly;
  fvm::OversetCoupling coupling;
};

}  // namespace flapsim::cfd
