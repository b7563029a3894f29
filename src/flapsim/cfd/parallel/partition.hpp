#pragma once
/// @file
/// Partitions of the cells of a (union) mesh among the ranks of a parallel run, with METIS
/// (spec/cfd.md §7, dissertation Sec. 4.1.3: METIS + MPI with global indexing). The graph is the
/// union of the blocks, not each block apart: a block cut alone would give every rank a share
/// of every block, so each rank would talk to every other across every overlap; one graph whose
/// edges include the overset stencils keeps a fringe cell with its donors where METIS can.
#include <span>
#include <vector>

#include "flapsim/cfd/fvm/overset_coupling.hpp"
#include "flapsim/cfd/mesh/mesh.hpp"

namespace flapsim::cfd::parallel {

/// part[c]: the rank (0 .. parts - 1) that owns cell c.
struct CellPartition {
  int parts = 1;
  std::vector<int> part;
};

/// What a partition costs: the balance of the work and the exchange it implies.
struct PartitionQuality {
  std::vector<long> cells;       ///< per part
  std::vector<long> work;        ///< per part, the sum of cell_work()
  std::vector<long> halo_cells;  ///< per part: other parts' cells that its cells' faces or stencils reach
  long cut_faces = 0;            ///< internal faces between two parts
  double work_imbalance = 1.0;   ///< largest part's work over the mean (1: perfect)
  double halo_share = 0.0;       ///< all halo cells over all cells
};

/// Work per cell, as the vertex weights of the partition: 1 for a hidden cell (an identity row
/// in every system), 1 + its faces (the non-zeros of its rows) for the others. Without a
/// coupling every cell counts as computed.
std::vector<int> cell_work(const mesh::Mesh& mesh, const fvm::OversetCoupling* coupling);

/// METIS k-way partition (METIS_PartGraphKway, fixed seed: the same partition on every rank and
/// every run) of the cell graph: the internal faces, and each fringe cell to its donors when a
/// coupling is given. `work`: one weight per cell (cell_work()); parts = 1 puts every cell on
/// rank 0 without METIS. Throws ConfigError for more parts than cells or parts below 1, Error if
/// METIS fails.
CellPartition partition_cells(const mesh::Mesh& mesh, const fvm::OversetCoupling* coupling,
                              std::span<const int> work, int parts);

/// The quality of a partition of the same graph.
PartitionQuality partition_quality(const mesh::Mesh& mesh, const fvm::OversetCoupling* coupling,
                                   std::span<const int> work, const CellPartition& partition);

}  // namespace flapsim::cfd::parallel
