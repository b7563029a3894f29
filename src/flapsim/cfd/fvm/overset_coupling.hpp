#pragma once
/// @file
/// The overset coupling of the flow solver over a union mesh (mesh::MeshUnion): the status of
/// every cell and the interpolation stencils of the fringe cells, from one overset assembly.
/// Fringe rows are Eq. (4.9) for momentum and (4.11) (strong) or (4.21) (loose) for the
/// pressure correction; hidden rows are identities (spec/cfd.md §4, §6 P1).
#include <cstdint>
#include <span>
#include <vector>

#include "flapsim/cfd/mesh/element_block.hpp"
#include "flapsim/cfd/overset/assembly.hpp"

namespace flapsim::cfd::fvm {

/// Status codes as overset::CellStatus: 0 hidden, 1 active, 2 fringe.
struct OversetCoupling {
  std::vector<std::uint8_t> status;  ///< per union cell
  std::vector<mesh::Index> offsets;  ///< per union cell (size n + 1): its stencil's range
  std::vector<mesh::Index> donors;   ///< union cell indices
  std::vector<double> weights;
  /// Block b's cells are union cells [block_offsets[b], block_offsets[b + 1]) (for the
  /// agglomeration multigrid, which coarsens each block apart).
  std::vector<mesh::Index> block_offsets;
  bool empty() const { return status.empty(); }
  bool hidden(mesh::Index c) const { return status[c] == 0; }
  bool fringe(mesh::Index c) const { return status[c] == 2; }
  bool active(mesh::Index c) const { return status[c] == 1; }
};

/// The coupling of an assembly; block b's cell c is union cell cell_offsets[b] + c.
OversetCoupling make_overset_coupling(const overset::Assembly& assembly,
                                      std::span<const mesh::Index> cell_offsets);

}  // namespace flapsim::cfd::fvm
