#include "flapsim/cfd/linear/agglomeration.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace flapsim::cfd::linear {

namespace {

constexpr std::uint8_t kHidden = 0, kRegular = 1, kInterpolation = 2;
constexpr double kNeighbourThreshold = 1e-12;  // Eq. (4.15), relative to |a_ii| (see the header)

// Coarsens rows [first, last) of one block; appends coarse rows to `out`.
class BlockAgglomerator {
 public:
  BlockAgglomerator(const CsrMatrix& a, const std::vector<std::uint8_t>& status, int group_size,
                    Agglomerates& out)
      : a_(a), status_(status), group_size_(group_size), out_(out) {}

  void run(int first, int last) {
    first_ = first;
    last_ = last;
    const int start = out_.n_coarse;
    for (int i = first; i < last; ++i)  // step 1
      if (status_[i] == kRegular && out_.coarse_of[i] < 0) place_regular(i);
    for (int i = first; i < last; ++i) {  // step 2
      if (status_[i] != kRegular || out_.coarse_of[i] < 0) continue;
      for_each_neighbour(i, [&](int j) {
        if (status_[j] == kInterpolation && out_.coarse_of[j] < 0) add(j, out_.coarse_of[i]);
      });
    }
    bool hidden = false;
    for (int i = first; i < last; ++i) {  // step 3a
      if (status_[i] == kHidden) {
        hidden = true;
      } else if (out_.coarse_of[i] < 0) {
        // What is left groups with its unassigned neighbours (on coarse levels the flagged rows
        // carry their regular members' couplings; singletons there stalled the coarsening in 3D).
        const int group = open_group();
        add(i, group);
        for_each_neighbour(i, [&](int j) {
          if (out_.coarse_of[j] < 0 && size_[group] < group_size_) add(j, group);
        });
      }
    }
    if (hidden) {  // step 3b
      const int group = open_group();
      flag_[group] = kHidden;
      for (int i = first; i < last; ++i)
        if (status_[i] == kHidden) out_.coarse_of[i] = group;
    }
    for (int c = start; c < out_.n_coarse; ++c) out_.coarse.status.push_back(flag_[c]);
  }

 private:
  template <class F>
  void for_each_neighbour(int i, F&& f) const {
    const int* col = a_.innerIndexPtr();
    const double* val = a_.valuePtr();
    double diagonal = 0.0;
    for (int k = a_.outerIndexPtr()[i]; k < a_.outerIndexPtr()[i + 1]; ++k)
      if (col[k] == i) diagonal = std::abs(val[k]);
    for (int k = a_.outerIndexPtr()[i]; k < a_.outerIndexPtr()[i + 1]; ++k) {
      const int j = col[k];
      if (j == i || j < first_ || j >= last_ || status_[j] == kHidden) continue;
      if (std::abs(val[k]) > kNeighbourThreshold * diagonal) f(j);
    }
  }

  int open_group() {
    size_.push_back(0);
    flag_.push_back(kRegular);
    return out_.n_coarse++;
  }

  void add(int i, int group) {
    out_.coarse_of[i] = group;
    ++size_[group];
    if (status_[i] == kInterpolation) flag_[group] = kInterpolation;
  }

  void place_regular(int i) {
    // (a) the smallest non-full agglomerate among the neighbours.
    int best = -1, smallest = -1;
    for_each_neighbour(i, [&](int j) {
      const int g = out_.coarse_of[j];
      if (g < 0) return;
      const int n = size_[g];
      if (smallest < 0 || n < smallest) {
        smallest = n;
        best = g;
      }
    });
    if (best >= 0 && smallest < group_size_) {
      add(i, best);
      return;
    }
    // (b) a new agglomerate from i and its unassigned neighbours.
    bool any_free = false;
    for_each_neighbour(i, [&](int j) { any_free = any_free || out_.coarse_of[j] < 0; });
    if (!any_free && best >= 0) {  // the author's code: join the smallest full neighbour
      add(i, best);
      return;
    }
    const int group = open_group();
    add(i, group);
    for_each_neighbour(i, [&](int j) {
      if (out_.coarse_of[j] >= 0) return;
      if (size_[group] < group_size_ || status_[j] == kInterpolation) add(j, group);
    });
  }

  const CsrMatrix& a_;
  const std::vector<std::uint8_t>& status_;
  const int group_size_;
  Agglomerates& out_;
  int first_ = 0, last_ = 0;
  std::vector<int> size_;           // members per coarse row
  std::vector<std::uint8_t> flag_;  // status per coarse row
};

}  // namespace

Agglomerates agglomerate(const CsrMatrix& a, const RowStructure& rows, int group_size) {
  const int n = static_cast<int>(a.rows());
  if (a.cols() != n) throw std::invalid_argument("agglomerate: the matrix is not square");
  if (!rows.status.empty() && static_cast<int>(rows.status.size()) != n)
    throw std::invalid_argument(
        fmt::format("agglomerate: {} row states for {} rows", rows.status.size(), n));
  std::vector<int> blocks = rows.block_start;
  if (blocks.empty()) blocks = {0, n};
  if (blocks.front() != 0 || blocks.back() != n)
    throw std::invalid_argument(fmt::format("agglomerate: blocks cover rows {} to {} of {}",
                                            blocks.front(), blocks.back(), n));
  const std::vector<std::uint8_t> status =
      rows.status.empty() ? std::vector<std::uint8_t>(static_cast<std::size_t>(n), kRegular) : rows.status;
  Agglomerates out;
  out.coarse_of.assign(static_cast<std::size_t>(n), -1);
  out.coarse.block_start.push_back(0);
  BlockAgglomerator agglomerator(a, status, group_size, out);
  for (std::size_t b = 0; b + 1 < blocks.size(); ++b) {
    if (blocks[b + 1] < blocks[b]) throw std::invalid_argument("agglomerate: blocks out of order");
    agglomerator.run(blocks[b], blocks[b + 1]);
    out.coarse.block_start.push_back(out.n_coarse);
  }
  return out;
}

}  // namespace flapsim::cfd::linear
