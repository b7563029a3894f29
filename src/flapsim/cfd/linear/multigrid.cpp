#include "flapsim/cfd/linear/multigrid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "flapsim/cfd/linear/agglomeration.hpp"
#include "flapsim/cfd/linear/solve_start.hpp"
#include "flapsim/cfd/parallel/communicator.hpp"

namespace flapsim::cfd::linear {

namespace {

// Coarsening that keeps more than this share of the rows has stalled (blocks already one or two
// coarse cells each): the level is the coarsest.
constexpr double kStalledCoarsening = 0.9;
// Above this many rows the coarsest level is not factorised densely but smoothed (a stalled
// coarsening can leave a large one).
constexpr int kLargestDirect = 400;
constexpr int kCoarsestSweeps = 20;

// The CSR pattern of the coarse operator P^T A P and, per fine entry, where it adds.
CsrMatrix coarse_pattern(const CsrMatrix& a, const std::vector<int>& coarse_of, int n_coarse,
                         std::vector<int>& galerkin) {
  const int n = static_cast<int>(a.rows());
  const int* start = a.outerIndexPtr();
  const int* col = a.innerIndexPtr();
  // Fine rows grouped by coarse row.
  std::vector<int> first(static_cast<std::size_t>(n_coarse) + 1, 0), members(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) ++first[coarse_of[i] + 1];
  for (int c = 0; c < n_coarse; ++c) first[c + 1] += first[c];
  {
    std::vector<int> next(first.begin(), first.end() - 1);
    for (int i = 0; i < n; ++i) members[next[coarse_of[i]]++] = i;
  }
  std::vector<int> row_start(static_cast<std::size_t>(n_coarse) + 1, 0), columns, marker(n_coarse, -1);
  columns.reserve(a.nonZeros());
  for (int c = 0; c < n_coarse; ++c) {
    const std::size_t begin = columns.size();
    for (int m = first[c]; m < first[c + 1]; ++m)
      for (int k = start[members[m]]; k < start[members[m] + 1]; ++k) {
        const int cc = coarse_of[col[k]];
        if (marker[cc] != c) {
          marker[cc] = c;
          columns.push_back(cc);
        }
      }
    std::sort(columns.begin() + static_cast<std::ptrdiff_t>(begin), columns.end());
    row_start[c + 1] = static_cast<int>(columns.size());
  }
  CsrMatrix coarse(n_coarse, n_coarse);
  coarse.resizeNonZeros(static_cast<Eigen::Index>(columns.size()));
  std::copy(row_start.begin(), row_start.end(), coarse.outerIndexPtr());
  std::copy(columns.begin(), columns.end(), coarse.innerIndexPtr());
  std::fill_n(coarse.valuePtr(), columns.size(), 0.0);
  galerkin.resize(static_cast<std::size_t>(a.nonZeros()));
  for (int i = 0; i < n; ++i) {
    const int c = coarse_of[i];
    const int* lo = columns.data() + row_start[c];
    const int* hi = columns.data() + row_start[c + 1];
    for (int k = start[i]; k < start[i + 1]; ++k)
      galerkin[k] = static_cast<int>(std::lower_bound(lo, hi, coarse_of[col[k]]) - columns.data());
  }
  return coarse;
}

std::vector<int> diagonal_positions(const CsrMatrix& a) {
  std::vector<int> d(static_cast<std::size_t>(a.rows()), -1);
  for (int i = 0; i < a.rows(); ++i)
    for (int k = a.outerIndexPtr()[i]; k < a.outerIndexPtr()[i + 1]; ++k)
      if (a.innerIndexPtr()[k] == i) d[i] = k;
  return d;
}

}  // namespace

AgglomerationMultigrid::AgglomerationMultigrid(const MultigridSettings& settings) : settings_(settings) {}

void AgglomerationMultigrid::set_row_structure(const RowStructure& rows) {
  if (rows == rows_) return;
  rows_ = rows;
  stale_ = true;
}

void AgglomerationMultigrid::set_distribution(std::vector<int> row_start, int rank, int replicated_rows) {
  if (row_start == row_start_ && rank == rank_ && replicated_rows == replicated_rows_) return;
  row_start_ = std::move(row_start);
  rank_ = rank;
  replicated_rows_ = replicated_rows;
  stale_ = true;
}

void AgglomerationMultigrid::exchange(int level, Eigen::Ref<Vector> v) const {
  parallel::all_gather_in_place({v.data(), static_cast<std::size_t>(v.size())}, levels_[level].rank_start);
}

void AgglomerationMultigrid::exchange_halo(int level, Eigen::Ref<Vector> v) const {
  const Level& lv = levels_[level];
  lv.halo->exchange_rows({v.data(), static_cast<std::size_t>(v.size())}, lv.rank_start[static_cast<std::size_t>(rank_)]);
}

int AgglomerationMultigrid::rows(int level) const {
  return static_cast<int>(matrix(level).rows());
}

double AgglomerationMultigrid::operator_complexity() const {
  double sum = 0.0;
  for (int l = 0; l < levels(); ++l) sum += static_cast<double>(matrix(l).nonZeros());
  return sum / static_cast<double>(a0_->nonZeros());
}

void AgglomerationMultigrid::build_hierarchy(const CsrMatrix& a) {
  const int n = static_cast<int>(a.rows());
  if (!rows_.status.empty() && static_cast<int>(rows_.status.size()) != n)
    throw std::invalid_argument(
        fmt::format("multigrid: {} row states for a system of {} rows", rows_.status.size(), n));
  levels_.assign(1, Level{});
  RowStructure structure = rows_;
  const CsrMatrix* fine = &a;
  while (fine->rows() > settings_.coarsest_rows && levels() < settings_.max_levels) {
    Agglomerates agg = agglomerate(*fine, structure, settings_.group_size);
    if (agg.n_coarse > kStalledCoarsening * static_cast<double>(fine->rows())) break;
    Level& f = levels_.back();
    f.coarse_of = std::move(agg.coarse_of);
    Level next;
    next.a = coarse_pattern(*fine, f.coarse_of, agg.n_coarse, f.galerkin);
    levels_.push_back(std::move(next));  // (may move the levels: fine is re-read below)
    galerkin(levels() - 2, matrix(levels() - 2));  // the next agglomeration looks at the values
    fine = &levels_.back().a;
    structure = std::move(agg.coarse);
  }
  first_replicated_ = 0;
  if (!row_start_.empty()) {
    // Each rank's rows on every level: agglomerates stay within a rank and coarse rows are
    // numbered block after block, so a rank's coarse rows follow its fine rows' order.
    if (row_start_.back() != n) throw std::invalid_argument("multigrid: the ranks' rows do not cover the system");
    levels_[0].rank_start = row_start_;
    for (int l = 0; l + 1 < levels(); ++l) {
      const auto& fine_start = levels_[l].rank_start;
      const auto& coarse_of = levels_[l].coarse_of;
      std::vector<int> next(fine_start.size(), static_cast<int>(levels_[l + 1].a.rows()));
      for (std::size_t r = 0; r + 1 < fine_start.size(); ++r)  // the rank's lowest coarse row
        for (int i = fine_start[r]; i < fine_start[r + 1]; ++i)
          next[r] = std::min(next[r], coarse_of[static_cast<std::size_t>(i)]);
      for (std::size_t r = fine_start.size() - 1; r-- > 0;)  // a rank without rows starts where the next does
        if (fine_start[r] == fine_start[r + 1]) next[r] = next[r + 1];
      for (std::size_t r = 0; r + 1 < fine_start.size(); ++r)
        for (int i = fine_start[r]; i < fine_start[r + 1]; ++i)
          if (coarse_of[static_cast<std::size_t>(i)] < next[r] || coarse_of[static_cast<std::size_t>(i)] >= next[r + 1])
            throw std::logic_error("multigrid: an agglomerate straddles two ranks (blocks must not)");
      levels_[l + 1].rank_start = std::move(next);
    }
    // The first level small enough to run alike on every rank; the coarsest always does.
    first_replicated_ = levels() - 1;
    for (int l = 0; l < levels(); ++l)
      if ((l == 0 ? a.rows() : levels_[l].a.rows()) <= replicated_rows_) {
        first_replicated_ = l;
        break;
      }
    // The split levels' halos: the other ranks' rows that this rank's rows couple to.
    for (int l = 0; l < first_replicated_; ++l) {
      Level& lv = levels_[l];
      const CsrMatrix& m = l == 0 ? a : lv.a;
      const auto& start = lv.rank_start;
      std::vector<int> part(static_cast<std::size_t>(m.rows()));
      for (std::size_t r = 0; r + 1 < start.size(); ++r)
        std::fill(part.begin() + start[r], part.begin() + start[r + 1], static_cast<int>(r));
      lv.rows = std::make_shared<const parallel::RowDistribution>(part, static_cast<int>(start.size()) - 1, rank_);
      const int lo = start[static_cast<std::size_t>(rank_)], hi = start[static_cast<std::size_t>(rank_) + 1];
      std::vector<int> halo;
      for (int i = lo; i < hi; ++i)
        for (int k = m.outerIndexPtr()[i]; k < m.outerIndexPtr()[i + 1]; ++k)
          if (const int j = m.innerIndexPtr()[k]; j < lo || j >= hi) halo.push_back(j);
      std::sort(halo.begin(), halo.end());
      halo.erase(std::unique(halo.begin(), halo.end()), halo.end());
      lv.halo = std::make_shared<const parallel::HaloExchange>(*lv.rows, halo);
    }
  }
  for (int l = 0; l < levels(); ++l) {
    Level& lv = levels_[l];
    lv.diagonal = diagonal_positions(l == 0 ? a : lv.a);
    const Eigen::Index m = l == 0 ? a.rows() : lv.a.rows();
    lv.x.resize(m);
    lv.b.resize(m);
    lv.r.resize(m);
  }
  pattern_start_.assign(a.outerIndexPtr(), a.outerIndexPtr() + a.rows() + 1);
  pattern_column_.assign(a.innerIndexPtr(), a.innerIndexPtr() + a.nonZeros());
  stale_ = false;
}

void AgglomerationMultigrid::galerkin(int level, const CsrMatrix& fine) {
  CsrMatrix& coarse = levels_[level + 1].a;
  double* out = coarse.valuePtr();
  std::fill_n(out, coarse.nonZeros(), 0.0);
  const double* v = fine.valuePtr();
  const std::vector<int>& map = levels_[level].galerkin;
  for (Eigen::Index k = 0; k < fine.nonZeros(); ++k) out[map[k]] += v[k];
}

bool AgglomerationMultigrid::prepare_level(int level) {
  Level& lv = levels_[level];
  const CsrMatrix& a = matrix(level);
  lv.inverse_diagonal.resize(a.rows());
  for (Eigen::Index i = 0; i < a.rows(); ++i) {
    const double d = lv.diagonal[i] < 0 ? 0.0 : a.valuePtr()[lv.diagonal[i]];
    if (d == 0.0 || !std::isfinite(d)) return false;
    lv.inverse_diagonal[i] = 1.0 / d;
  }
  if (settings_.smoother == Smoother::ilu0 && level + 1 < levels())
    return lv.ilu.compute(a).info() == Eigen::Success;
  return true;
}

bool AgglomerationMultigrid::scale_interpolation_rows(const CsrMatrix& a) {
  if (rows_.status.empty()) return false;
  const int n = static_cast<int>(a.rows());
  // Scale of interpolation row i: the sum of |a_ki| over the regular rows k of its own block that
  // couple to it (the diagonal a finite-volume row of that cell would have).
  row_scale_.setZero(n);
  const int* start = a.outerIndexPtr();
  const int* col = a.innerIndexPtr();
  const double* val = a.valuePtr();
  for (int k = 0; k < n; ++k) {
    if (rows_.status[k] != 1) continue;
    for (int e = start[k]; e < start[k + 1]; ++e)
      if (rows_.status[col[e]] == 2 && col[e] != k) row_scale_[col[e]] += std::abs(val[e]);
  }
  bool any = false;
  for (int i = 0; i < n; ++i) {
    if (rows_.status[i] != 2 || row_scale_[i] == 0.0 || !std::isfinite(row_scale_[i])) {
      row_scale_[i] = 1.0;
      continue;
    }
    double diagonal = 0.0;
    for (int e = start[i]; e < start[i + 1]; ++e)
      if (col[e] == i) diagonal = std::abs(val[e]);
    row_scale_[i] = diagonal > 0.0 ? row_scale_[i] / diagonal : 1.0;
    any = any || row_scale_[i] != 1.0;
  }
  if (!any) return false;
  // Same pattern as the scaled copy: the values only (no allocation per solve).
  if (scaled_.rows() == a.rows() && scaled_.nonZeros() == a.nonZeros() &&
      std::equal(start, start + n + 1, scaled_.outerIndexPtr()) &&
      std::equal(col, col + a.nonZeros(), scaled_.innerIndexPtr()))
    std::copy_n(val, a.nonZeros(), scaled_.valuePtr());
  else
    scaled_ = a;
  for (int i = 0; i < n; ++i)
    for (int e = start[i]; e < start[i + 1]; ++e) scaled_.valuePtr()[e] *= row_scale_[i];
  return true;
}

bool AgglomerationMultigrid::setup(const CsrMatrix& a) {
  if (a.rows() != a.cols()) throw std::invalid_argument("multigrid: the matrix is not square");
  if (!row_start_.empty() && settings_.smoother == Smoother::ilu0)
    throw std::invalid_argument("multigrid: the ILU(0) smoother runs on one rank (use gauss-seidel)");
  if (!a.isCompressed()) throw std::invalid_argument("multigrid: the matrix is not compressed");
  const bool same_pattern =
      !stale_ && static_cast<Eigen::Index>(pattern_start_.size()) == a.rows() + 1 &&
      static_cast<Eigen::Index>(pattern_column_.size()) == a.nonZeros() &&
      std::equal(pattern_start_.begin(), pattern_start_.end(), a.outerIndexPtr()) &&
      std::equal(pattern_column_.begin(), pattern_column_.end(), a.innerIndexPtr());
  scaled_rows_ = scale_interpolation_rows(a);
  a0_ = scaled_rows_ ? &scaled_ : &a;
  if (!same_pattern)
    build_hierarchy(*a0_);
  else
    for (int l = 0; l + 1 < levels(); ++l) galerkin(l, matrix(l));  // finest first
  for (int l = 0; l < levels(); ++l)
    if (!prepare_level(l)) return false;
  const CsrMatrix& last = matrix(levels() - 1);
  coarsest_direct_ = last.rows() <= kLargestDirect;
  if (coarsest_direct_) {
    const Eigen::MatrixXd dense = Eigen::MatrixXd(last);
    coarsest_.compute(dense);
  }
  return true;
}

void AgglomerationMultigrid::smooth(int level, Eigen::Ref<const Vector> b, Eigen::Ref<Vector> x,
                                    int sweeps, bool forward) {
  Level& lv = levels_[level];
  const CsrMatrix& a = matrix(level);
  const int* start = a.outerIndexPtr();
  const int* col = a.innerIndexPtr();
  const double* val = a.valuePtr();
  // This rank's rows (distributed), each sweep followed by the exchange; all rows otherwise.
  const bool own = split(level);
  const int lo = own ? lv.rank_start[static_cast<std::size_t>(rank_)] : 0;
  const int n = own ? lv.rank_start[static_cast<std::size_t>(rank_) + 1] - lo : static_cast<int>(a.rows());
  for (int s = 0; s < sweeps; ++s) {
    if (own && s > 0) exchange_halo(level, x);  // the neighbours' newest values
    if (settings_.smoother == Smoother::ilu0 && level + 1 < levels()) {
      lv.r = b;
      lv.r.noalias() -= a * x;
      lv.ilu.apply(lv.r, lv.r);
      x += lv.r;
      continue;
    }
    // Gauss-Seidel: a_ii x_i = b_i - sum_j a_ij x_j with the newest x_j.
    for (int t = 0; t < n; ++t) {
      const int i = lo + (forward ? t : n - 1 - t);
      double sum = b[i];
      for (int k = start[i]; k < start[i + 1]; ++k) sum -= val[k] * x[col[k]];
      x[i] += sum * lv.inverse_diagonal[i];  // the diagonal term was subtracted with the rest
    }
  }
}

void AgglomerationMultigrid::cycle_at(int level, Eigen::Ref<const Vector> b, Eigen::Ref<Vector> x) {
  if (level + 1 == levels()) {
    if (coarsest_direct_)
      x = coarsest_.solve(b);
    else {
      smooth(level, b, x, kCoarsestSweeps, true);
      smooth(level, b, x, kCoarsestSweeps, false);
    }
    return;
  }
  Level& lv = levels_[level];
  Level& next = levels_[level + 1];
  smooth(level, b, x, settings_.pre_sweeps, true);
  // Distributed: this rank's rows only (its agglomerates hold exactly its rows), with the
  // neighbours' values of x after their smoothing.
  const bool own = split(level);
  if (own) exchange_halo(level, x);
  const int lo = own ? lv.rank_start[static_cast<std::size_t>(rank_)] : 0;
  const int hi = own ? lv.rank_start[static_cast<std::size_t>(rank_) + 1] : static_cast<int>(x.size());
  const CsrMatrix& a = matrix(level);
  next.b.setZero();
  for (int i = lo; i < hi; ++i) {
    double r = b[i];
    for (int k = a.outerIndexPtr()[i]; k < a.outerIndexPtr()[i + 1]; ++k) r -= a.valuePtr()[k] * x[a.innerIndexPtr()[k]];
    next.b[lv.coarse_of[static_cast<std::size_t>(i)]] += r;
  }
  if (own && !split(level + 1)) exchange(level + 1, next.b);  // the levels below run on every rank alike
  next.x.setZero();
  const int visits = settings_.cycle == Cycle::w && level + 2 < levels() ? 2 : 1;
  for (int v = 0; v < visits; ++v) {
    if (v > 0 && split(level + 1)) exchange_halo(level + 1, next.x);  // the first visit's last smoothing
    cycle_at(level + 1, next.b, next.x);
  }
  const double alpha = settings_.correction_factor;
  for (int i = lo; i < hi; ++i) x[i] += alpha * next.x[lv.coarse_of[static_cast<std::size_t>(i)]];
  if (own) exchange_halo(level, x);
  // This rank's rows of x are final after the post-smoothing; the level above reads no other
  // (its prolongation takes this rank's coarse rows), so no exchange follows it.
  smooth(level, b, x, settings_.post_sweeps, false);
}

void AgglomerationMultigrid::cycle(Eigen::Ref<const Vector> b, Eigen::Ref<Vector> x) {
  if (levels_.empty() || a0_ == nullptr) throw std::logic_error("multigrid: cycle() before setup()");
  const bool gather = !row_start_.empty() && !split(0);  // a distributed system run alike: b whole
  if (!scaled_rows_ && !gather) {
    cycle_at(0, b, x);
    return;
  }
  scaled_b_ = scaled_rows_ ? Vector(row_scale_.cwiseProduct(b)) : Vector(b);
  if (gather) exchange(0, scaled_b_);
  cycle_at(0, scaled_b_, x);
}

MultigridSolver::MultigridSolver(const LinearSolverSettings& settings)
    : settings_(settings), multigrid_(settings.multigrid) {}

std::string MultigridSolver::name() const {
  return describe(settings_.multigrid);
}

SolveStats MultigridSolver::solve(const CsrMatrix& a, const Vector& b, Vector& x) {
  const SolveStart start = start_solve(settings_, a, b, x, r_);
  SolveStats stats = start.stats;
  if (start.finished) return stats;
  stats.final_residual = stats.initial_residual;
  if (!multigrid_.setup(a)) return stats;
  const Vector x0 = x;
  while (stats.iterations < settings_.max_iterations) {
    multigrid_.cycle(b, x);
    ++stats.iterations;
    stats.final_residual = residual_norm(a, b, x, r_);
    if (!std::isfinite(stats.final_residual)) {  // nothing non-finite reaches the caller
      x = x0;
      stats.final_residual = residual_norm(a, b, x, r_);
      break;
    }
    if (stats.final_residual <= start.target) {
      stats.converged = true;
      break;
    }
  }
  return stats;
}

std::string describe(const MultigridSettings& m) {
  return fmt::format("multigrid({}, {} {}+{})", to_string(m.cycle), to_string(m.smoother),
                     m.pre_sweeps, m.post_sweeps);
}

}  // namespace flapsim::cfd::linear
