#pragma once
/// @file
/// Which rows of the flow's linear systems (its cells) each rank owns, and the global row
/// numbering that makes every rank's rows one contiguous range, as hypre's IJ interface wants
/// (the dissertation's global indexing, Fig. 4.5): rank r owns the global rows
/// [row_start()[r], row_start()[r + 1]), which are its cells in ascending cell order.
#include <span>
#include <vector>

#include <Eigen/Core>

namespace flapsim::cfd::parallel {

class RowDistribution {
 public:
  /// `part[c]`: the rank that owns cell c (0 .. ranks - 1); `rank`: this process's. Throws
  /// Error for a part out of range or a rank that owns no cell.
  RowDistribution(std::span<const int> part, int ranks, int rank);

  int ranks() const { return static_cast<int>(counts_.size()); }
  int rank() const { return rank_; }
  int n_cells() const { return static_cast<int>(global_of_cell_.size()); }
  /// This rank's cells, ascending; their global rows are row_start()[rank()] + i.
  std::span<const int> owned_cells() const;
  /// Cells per rank, and each rank's first global row (size ranks() + 1).
  const std::vector<int>& counts() const { return counts_; }
  const std::vector<int>& row_start() const { return row_start_; }
  /// The global row of each cell, and the cell of each global row.
  const std::vector<int>& global_of_cell() const { return global_of_cell_; }
  const std::vector<int>& cell_of_global() const { return cell_of_global_; }
  /// The rank that owns each cell.
  int owner(int cell) const { return part_[static_cast<std::size_t>(cell)]; }

  /// Every rank's values of its own cells (`mine`, in owned_cells() order) into `x` (cell
  /// order, size n_cells()), on every rank: the exchange that keeps replicated fields equal.
  void gather(std::span<const double> mine, Eigen::VectorXd& x) const;
  /// In place: `values` holds `components` doubles per cell (cell order); every rank's values of
  /// its own cells replace the others' on every rank (the exchange after a computation that is
  /// exact in a rank's own cells only).
  void gather_cells(std::span<double> values, int components) const;

 private:
  int rank_;
  std::vector<int> part_, counts_, row_start_, global_of_cell_, cell_of_global_;
  mutable std::vector<double> buffer_, mine_;  // the gathered values in global-row order, this rank's
  mutable std::vector<int> scaled_counts_;
};

}  // namespace flapsim::cfd::parallel
