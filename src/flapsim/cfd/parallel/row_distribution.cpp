#include "flapsim/cfd/parallel/row_distribution.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "flapsim/cfd/parallel/communicator.hpp"
#include "flapsim/core/error.hpp"

namespace flapsim::cfd::parallel {

RowDistribution::RowDistribution(std::span<const int> part, int ranks, int rank)
    : rank_(rank), part_(part.begin(), part.end()), counts_(static_cast<std::size_t>(ranks), 0) {
  if (ranks < 1 || rank < 0 || rank >= ranks)
    throw Error(fmt::format("row distribution: rank {} of {}", rank, ranks));
  for (int p : part_) {
    if (p < 0 || p >= ranks) throw Error(fmt::format("row distribution: a cell on rank {} of {}", p, ranks));
    ++counts_[static_cast<std::size_t>(p)];
  }
  for (int r = 0; r < ranks; ++r)
    if (counts_[static_cast<std::size_t>(r)] == 0)
      throw Error(fmt::format("row distribution: rank {} of {} owns no cell", r, ranks));
  row_start_.assign(static_cast<std::size_t>(ranks) + 1, 0);
  for (int r = 0; r < ranks; ++r)
    row_start_[static_cast<std::size_t>(r) + 1] = row_start_[static_cast<std::size_t>(r)] + counts_[static_cast<std::size_t>(r)];
  global_of_cell_.resize(part_.size());
  cell_of_global_.resize(part_.size());
  std::vector<int> next(row_start_.begin(), row_start_.end() - 1);
  for (std::size_t c = 0; c < part_.size(); ++c) {
    const int g = next[static_cast<std::size_t>(part_[c])]++;
    global_of_cell_[c] = g;
    cell_of_global_[static_cast<std::size_t>(g)] = static_cast<int>(c);
  }
}

std::span<const int> RowDistribution::owned_cells() const {
  const auto r = static_cast<std::size_t>(rank_);
  return {cell_of_global_.data() + row_start_[r], static_cast<std::size_t>(counts_[r])};
}

void RowDistribution::gather(std::span<const double> mine, Eigen::VectorXd& x) const {
  buffer_.resize(part_.size());
  all_gather(mine, counts_, buffer_);
  x.resize(n_cells());
  for (std::size_t g = 0; g < buffer_.size(); ++g) x[cell_of_global_[g]] = buffer_[g];
}

void RowDistribution::gather_cells(std::span<double> values, int components) const {
  const auto k = static_cast<std::size_t>(components);
  if (values.size() != part_.size() * k)
    throw Error(fmt::format("gather_cells: {} values for {} cells of {} components", values.size(), part_.size(), k));
  if (ranks() == 1) return;
  const auto owned = owned_cells();
  mine_.resize(owned.size() * k);
  for (std::size_t i = 0; i < owned.size(); ++i)
    std::copy_n(values.data() + static_cast<std::size_t>(owned[i]) * k, k, mine_.data() + i * k);
  scaled_counts_.resize(counts_.size());
  for (std::size_t r = 0; r < counts_.size(); ++r) scaled_counts_[r] = counts_[r] * components;
  buffer_.resize(values.size());
  all_gather(mine_, scaled_counts_, buffer_);
  for (std::size_t g = 0; g < part_.size(); ++g)
    std::copy_n(buffer_.data() + g * k, k, values.data() + static_cast<std::size_t>(cell_of_global_[g]) * k);
}

}  // namespace flapsim::cfd::parallel
