#pragma once
/// @file
/// Overset grid assembly (spec/cfd.md §2, §5): hole cutting of every block's parent, the fringe
/// (interpolation) layers, donor search and interpolation stencils, with diagnostics.
///
/// Topologies of Fig. 4.7 (a) and (b): block 0 is the background; every other block lies wholly
/// inside its parent (an earlier block) and cuts only its parent. Several blocks may share a
/// parent (several bodies in one background) and blocks may nest (body in a transition block
/// in the background, the vehicle topology of Sec. 3.5). Model/Data split: OversetGrid holds the
/// blocks and their motion; assemble() returns an Assembly, the state of one time level.

#include <cstdint>
#include <string>
#include <vector>

#include "flapsim/cfd/mesh/motion.hpp"
#include "flapsim/cfd/overset/cell_status.hpp"
#include "flapsim/cfd/overset/donor_search.hpp"
#include "flapsim/cfd/overset/hole_cutting.hpp"
#include "flapsim/cfd/overset/stencil.hpp"

namespace flapsim::cfd::overset {

/// How one block takes part in the assembly.
struct BlockSpec {
  int parent = -1;        ///< block it lies in and cuts (-1: the background, block 0 only)
  CutSpec cut;            ///< outer/wall patches and transition width d0
  int fringe_layers = 1;  ///< interpolation layers on each side of an interface
  /// A discretised solid region (spec/cfd.md, unified framework (c); Fig. 4.19 d): it hides
  /// the parent cells whose centroids it contains, makes no fringe layers and carries no flow
  /// (all its own cells are hidden). The flow solver treats the faces between the hole and the
  /// parent's active cells as walls (an immersed boundary). Needs no transition width.
  bool immersed = false;
};

struct AssemblyOptions {
  HoleCutMethod method = HoleCutMethod::search;
  InterpolationScheme scheme = InterpolationScheme::linear;
  bool allow_orphans = false;  ///< report fringe cells without donors instead of failing
};

/// A fringe cell without a valid donor.
struct Orphan {
  int block = -1;
  Index cell = -1;
  Vec3 location = Vec3::Zero();
  std::string reason;
};

/// Donors and weights of every fringe cell (CSR over receivers).
struct Stencils {
  std::vector<int> receiver_block;
  std::vector<Index> receiver_cell;
  std::vector<int> donor_block;
  std::vector<Index> offsets{0};
  std::vector<Index> donor_cells;
  std::vector<double> weights;
  std::size_t size() const { return receiver_cell.size(); }
};

struct StatusCounts {
  Index hidden = 0, active = 0, fringe = 0;
};

/// Wall-clock seconds of the assembly's phases (donors: host search and stencil weights, done
/// together so that each host's data are read once).
struct AssemblyTimings {
  double cut = 0.0, fringe = 0.0, donors = 0.0, total = 0.0;
};

/// Result of one assembly.
struct Assembly {
  std::vector<std::vector<CellStatus>> status;  ///< per block, per cell
  std::vector<std::vector<std::int8_t>> donor_block;  ///< per block, per cell: donor block or -1
  Stencils stencils;
  std::vector<Orphan> orphans;
  std::vector<StatusCounts> counts;
  long chained_donors = 0;     ///< fringe cells whose host is itself a fringe cell (implicit chain)
  long linear_fallbacks = 0;   ///< stencils too small or flat for the linear scheme
  long cut_points = 0;         ///< pushed b_out points (search method)
  SearchStats search;
  AssemblyTimings timings;
  std::size_t memory_bytes() const;
};

/// Blocks of an overset case and their motion. The meshes move with set_pose / deform; the
/// assembly keeps last step's hosts to warm-start the next one.
class OversetGrid {
 public:
  /// Takes the meshes (block 0 the background) and their specs. Throws ConfigError for a parent
  /// that is not an earlier block, and MeshError for blocks of different dimension.
  OversetGrid(std::vector<Mesh> meshes, std::vector<BlockSpec> specs);
  OversetGrid(const OversetGrid&) = delete;
  OversetGrid& operator=(const OversetGrid&) = delete;

  int n_blocks() const { return static_cast<int>(meshes_.size()); }
  const Mesh& mesh(int b) const { return meshes_[static_cast<std::size_t>(b)]; }
  const BlockSpec& spec(int b) const { return specs_[static_cast<std::size_t>(b)]; }
  const std::vector<Vec3>& reference_points(int b) const { return reference_[static_cast<std::size_t>(b)]; }

  /// Places block b rigidly (relative to its as-read reference configuration; after deform()
  /// this places the undeformed reference again).
  void set_pose(int b, const mesh::RigidPose& pose);
  /// Gives block b new node positions (a prescribed deformation, placement included: e.g.
  /// mesh::moved_points(reference_points(b), pose, deformation, t)).
  void deform(int b, std::vector<Vec3> points);

  /// Assembles all blocks. Throws MeshError for a failed cut, and for orphans unless
  /// options.allow_orphans (then they are listed in the result).
  Assembly assemble(const AssemblyOptions& options);
  /// Same, reusing the storage of `data` (the time-stepping form: no per-step allocation of
  /// per-cell arrays).
  void assemble(const AssemblyOptions& options, Assembly& data);

  /// A rigidly placed block's mapped geometry (Mesh::move_points_rigidly), whose round-off
  /// depends on the placements before: what a snapshot or restart file keeps to continue
  /// exactly. Empty for a deformed block (its geometry follows from its points).
  struct RigidPlacement {
    mesh::RigidPose pose;
    std::vector<Vec3> face_centroids, face_area_vectors, cell_centroids;
  };
  RigidPlacement rigid_placement(int b) const;
  /// Places block b as `placed` says, to the last bit (MeshError for arrays of another mesh);
  /// an empty one (a deformed block) leaves the block to deform().
  void restore_rigid_placement(int b, const RigidPlacement& placed);

  /// Drops last step's hosts: the next assembly starts cold (as at the first time step).
  void forget_history();
  /// Bytes held by the meshes, their reference points and the warm-start data.
  std::size_t memory_bytes() const;

 private:
  std::vector<Mesh> meshes_;
  std::vector<BlockSpec> specs_;
  std::vector<std::vector<Vec3>> reference_;
  std::vector<mesh::RigidPose> poses_;  ///< current placement of each block
  std::vector<char> deformed_;          ///< block's geometry comes from deform(), not a pose
  std::vector<CellLocator> locators_;
  std::vector<std::vector<Index>> previous_point_hosts_;  ///< per block: its cut's point hosts
  std::vector<std::vector<Index>> previous_host_;         ///< per block, per cell: last host
  std::vector<std::vector<Index>> hint_;  ///< per block, per cell: walk start (scratch, kept -1)
  std::vector<std::vector<char>> queued_;  ///< per block, per cell: scratch of the donor BFS, kept 0
  std::vector<std::vector<Index>> fringe_;  ///< scratch: fringe cells per block
  std::vector<std::pair<Index, Index>> queue_;  ///< scratch: donor BFS queue
};

/// Cells of each status in one block.
StatusCounts count_status(const std::vector<CellStatus>& status);

}  // namespace flapsim::cfd::overset
