#pragma once
/// @file
/// One coarsening step of the overset-aware agglomeration multigrid (dissertation Sec. 4.2.2,
/// Table 4.4; spec/cfd.md §6): cells are grouped with their matrix neighbours into agglomerates of
/// about `group_size`, block by block, with the rules that keep overset structure intact.
#include "flapsim/cfd/linear/linear_solver.hpp"

namespace flapsim::cfd::linear {

/// The agglomerates of one level: which coarse row each fine row goes to, and what the coarse
/// rows are (their status and blocks, for the next coarsening).
struct Agglomerates {
  std::vector<int> coarse_of;  ///< per fine row: its coarse row
  int n_coarse = 0;
  RowStructure coarse;         ///< status (0 hidden group, 1 regular, 2 holds interpolation cells), blocks
};

/// Table 4.4, applied to each block of `rows` in turn (coarse rows are numbered block after block):
/// 1. rows in order; a regular cell (a) joins the smallest non-full agglomerate among its
///    neighbours, or else (b) seeds a new one and adds its unassigned neighbours until it is full,
///    interpolation neighbours even beyond that; (c) an agglomerate holding an interpolation cell is
///    flagged as one;
/// 2. an interpolation cell still unassigned joins the agglomerate of a regular neighbour;
/// 3. (a) what is left becomes an agglomerate with its unassigned neighbours (Table 4.4: of its
///    own; on coarse levels, where agglomerates flagged as interpolation carry the couplings of
///    their regular members, singletons stalled the coarsening of 3D overset systems at a ratio of
///    1.3); (b) all hidden cells of the block become one coarse cell (the dissertation's option 2:
///    row maps keep their meaning every step).
/// Interpolation cells never seed (they can only be absorbed) and nothing is agglomerated across
/// blocks. A seed whose neighbours all belong to full agglomerates joins the smallest of them (the
/// author's code does so; Table 4.4's step 3a would leave it alone, a worse coarsening).
/// Neighbours are the off-diagonal entries of a regular row within its block with
/// |a_ij| > 1e-12 |a_ii| (Eq. 4.15 with the threshold relative to the diagonal: the absolute 1e-12
/// of the author's code is the size of a pressure coefficient of a 3D cell of 0.1 mm).
/// Throws std::invalid_argument when `rows` does not fit the matrix.
Agglomerates agglomerate(const CsrMatrix& a, const RowStructure& rows, int group_size);

}  // namespace flapsim::cfd::linear
