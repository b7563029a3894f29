#pragma once
/// @file
/// The halo exchange of a parallel run: the values of the cells a rank reads but does not own
/// (its halo), sent by their owners, neighbour to neighbour (point-to-point messages, only to
/// the ranks that share a face or a stencil). A rank's local vector is laid out as
/// [its owned cells (RowDistribution::owned_cells() order) | its halo (halo_cells() order)].
#include <span>
#include <vector>

#include "flapsim/cfd/parallel/row_distribution.hpp"

namespace flapsim::cfd::parallel {

class HaloExchange {
 public:
  /// `halo`: the cells (cell numbers) this rank reads and does not own, any order, no
  /// duplicates. Collective: every rank of the distribution constructs its exchange at once
  /// (they tell each other what they need). Throws Error for a cell this rank owns.
  HaloExchange(const RowDistribution& rows, std::span<const int> halo);

  /// The halo's cells, grouped by owner (ascending ranks), ascending within each.
  const std::vector<int>& halo_cells() const { return halo_; }
  int n_halo() const { return static_cast<int>(halo_.size()); }
  /// Ranks this one receives from and sends to.
  int n_neighbours() const { return static_cast<int>(recv_ranks_.size() + send_ranks_.size()); }
  /// Values sent per exchange, this rank (for the partition report).
  long sent_values() const { return static_cast<long>(send_local_.size()); }

  /// Fills values[n_owned ..] (the halo part) from the owners' values[0 .. n_owned). Collective.
  void exchange(std::span<double> values) const;
  /// The same on a vector of all cells (cell order), where this rank's cells are the rows
  /// [first, first + n_owned) (a distribution numbered rank after rank): the halo cells' entries
  /// are filled from their owners. Collective.
  void exchange_rows(std::span<double> all, int first) const;

 private:
  int n_owned_ = 0;
  std::vector<int> halo_;
  std::vector<int> recv_ranks_, recv_start_;  // halo_[recv_start_[i] ..) comes from recv_ranks_[i]
  std::vector<int> send_ranks_, send_start_;  // send_local_[send_start_[i] ..) goes to send_ranks_[i]
  std::vector<int> send_local_;               // owned positions to send
  mutable std::vector<double> send_buffer_, recv_buffer_;
  /// Sends send_buffer_ and receives into `halo` (n_halo() values).
  void transfer(double* halo) const;
  mutable std::vector<void*> requests_;  // MPI_Request storage (an opaque pointer in Open MPI)
};

}  // namespace flapsim::cfd::parallel
