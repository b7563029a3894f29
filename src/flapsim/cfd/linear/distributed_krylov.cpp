#include "flapsim/cfd/linear/distributed_krylov.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "flapsim/cfd/linear/bicgstab_loop.hpp"
#include "flapsim/cfd/linear/solve_start.hpp"
#include "flapsim/cfd/parallel/communicator.hpp"
#include "flapsim/core/error.hpp"

namespace flapsim::cfd::linear {

namespace {

// A CSR matrix from its arrays (rows sorted by column).
CsrMatrix csr_from(int rows, int cols, const std::vector<int>& start, const std::vector<int>& column) {
  CsrMatrix m(rows, cols);
  m.resizeNonZeros(static_cast<Eigen::Index>(column.size()));
  std::copy(start.begin(), start.end(), m.outerIndexPtr());
  std::copy(column.begin(), column.end(), m.innerIndexPtr());
  std::fill(m.valuePtr(), m.valuePtr() + column.size(), 0.0);
  return m;
}

}  // namespace

DistributedKrylovSolver::DistributedKrylovSolver(const LinearSolverSettings& settings) : settings_(settings) {
  if (settings.method != Method::bicgstab)
    throw ConfigError(fmt::format("distributed Krylov solver: method '{}' is not bicgstab", to_string(settings.method)));
  if (settings.preconditioner == Preconditioner::amg)
    throw ConfigError("distributed Krylov solver: the amg preconditioner is hypre's (use make_linear_solver)");
  if (settings.preconditioner == Preconditioner::multigrid)
    multigrid_ = std::make_unique<AgglomerationMultigrid>(settings.multigrid);
}

DistributedKrylovSolver::~DistributedKrylovSolver() = default;

std::string DistributedKrylovSolver::name() const {
  const std::string p = multigrid_ ? describe(settings_.multigrid) : std::string(to_string(settings_.preconditioner));
  return multigrid_ ? fmt::format("bicgstab+{} over {} ranks", p, rows_ ? rows_->ranks() : 1)
                    : fmt::format("bicgstab+block-Jacobi {}", p);
}

void DistributedKrylovSolver::restart_setup() {
  if (multigrid_) multigrid_->reset();
}

void DistributedKrylovSolver::set_row_structure(const RowStructure& rows) {
  structure_ = rows;
  structure_stale_ = true;
}

void DistributedKrylovSolver::set_distribution(std::shared_ptr<const parallel::RowDistribution> rows) {
  rows_ = std::move(rows);
  pattern_start_.clear();  // analyse again at the next solve
}

void DistributedKrylovSolver::analyse(const CsrMatrix& a) {
  const parallel::RowDistribution& d = *rows_;
  const auto owned = d.owned_cells();
  const int nl = static_cast<int>(owned.size());
  const int first = d.row_start()[static_cast<std::size_t>(d.rank())];
  const auto& global = d.global_of_cell();
  // Halo: the columns of this rank's rows that other ranks own.
  std::vector<int> halo;
  for (int c : owned)
    for (int k = a.outerIndexPtr()[c]; k < a.outerIndexPtr()[c + 1]; ++k) {
      const int j = a.innerIndexPtr()[k];
      if (d.owner(j) != d.rank()) halo.push_back(j);
    }
  std::sort(halo.begin(), halo.end());
  halo.erase(std::unique(halo.begin(), halo.end()), halo.end());
  halo_ = std::make_unique<parallel::HaloExchange>(d, halo);
  std::vector<int> halo_position(static_cast<std::size_t>(d.n_cells()), -1);
  for (std::size_t i = 0; i < halo_->halo_cells().size(); ++i)
    halo_position[static_cast<std::size_t>(halo_->halo_cells()[i])] = nl + static_cast<int>(i);
  std::vector<int> l_start{0}, l_col, d_start{0}, d_col;
  local_entry_.clear();
  diagonal_entry_.clear();
  std::vector<std::pair<int, int>> row;  // (local column, entry)
  // The diagonal block only for the block-Jacobi preconditioners that factor or scale it.
  const bool block = settings_.preconditioner == Preconditioner::ilu0 || settings_.preconditioner == Preconditioner::jacobi;
  for (int c : owned) {
    row.clear();
    for (int k = a.outerIndexPtr()[c]; k < a.outerIndexPtr()[c + 1]; ++k) {
      const int j = a.innerIndexPtr()[k];
      row.emplace_back(d.owner(j) == d.rank() ? global[static_cast<std::size_t>(j)] - first
                                              : halo_position[static_cast<std::size_t>(j)],
                       k);
    }
    std::sort(row.begin(), row.end());
    for (const auto& [col, k] : row) {
      l_col.push_back(col);
      local_entry_.push_back(k);
      if (block && col < nl) {
        d_col.push_back(col);
        diagonal_entry_.push_back(k);
      }
    }
    l_start.push_back(static_cast<int>(l_col.size()));
    d_start.push_back(static_cast<int>(d_col.size()));
  }
  local_ = csr_from(nl, nl + halo_->n_halo(), l_start, l_col);
  diagonal_ = csr_from(nl, nl, d_start, d_col);
  if (multigrid_) {
    // The whole system in the global numbering (rank after rank) for the multigrid, whose
    // hierarchy every rank builds alike.
    const auto& cell_of = d.cell_of_global();
    std::vector<int> g_start{0}, g_col;
    global_entry_.clear();
    for (int g = 0; g < d.n_cells(); ++g) {
      const int c = cell_of[static_cast<std::size_t>(g)];
      row.clear();
      for (int k = a.outerIndexPtr()[c]; k < a.outerIndexPtr()[c + 1]; ++k)
        row.emplace_back(global[static_cast<std::size_t>(a.innerIndexPtr()[k])], k);
      std::sort(row.begin(), row.end());
      for (const auto& [col, k] : row) {
        g_col.push_back(col);
        global_entry_.push_back(k);
      }
      g_start.push_back(static_cast<int>(g_col.size()));
    }
    global_ = csr_from(d.n_cells(), d.n_cells(), g_start, g_col);
    full_b_.setZero(d.n_cells());
    full_x_.setZero(d.n_cells());
    // Where each rank's rows' entries begin: the ranges of the values' all-gather.
    entry_start_.resize(d.row_start().size());
    for (std::size_t r = 0; r < d.row_start().size(); ++r) entry_start_[r] = global_.outerIndexPtr()[d.row_start()[r]];
  }
  pattern_start_.assign(a.outerIndexPtr(), a.outerIndexPtr() + a.rows() + 1);
  pattern_column_.assign(a.innerIndexPtr(), a.innerIndexPtr() + a.nonZeros());
  structure_stale_ = true;
  for (Vector* v : {&b_, &x_, &r_, &r_hat_, &p_, &p_hat_, &v_, &s_hat_, &t_}) v->resize(nl);
  with_halo_.resize(nl + halo_->n_halo());
}

void DistributedKrylovSolver::extract(const CsrMatrix& a) {
  if (multigrid_) {
    // The whole system on every rank (the hierarchy is built alike everywhere), but each rank's
    // rows are exact only where it assembled them: its own rows, contiguous in the global
    // numbering, to every rank.
    const parallel::RowDistribution& d = *rows_;
    const int* start = global_.outerIndexPtr();
    const int lo = start[d.row_start()[static_cast<std::size_t>(d.rank())]];
    const int hi = start[d.row_start()[static_cast<std::size_t>(d.rank()) + 1]];
    for (int i = lo; i < hi; ++i) global_.valuePtr()[i] = a.valuePtr()[global_entry_[static_cast<std::size_t>(i)]];
    parallel::all_gather_in_place({global_.valuePtr(), static_cast<std::size_t>(global_.nonZeros())}, entry_start_);
  }
  for (std::size_t i = 0; i < local_entry_.size(); ++i) local_.valuePtr()[i] = a.valuePtr()[local_entry_[i]];
  for (std::size_t i = 0; i < diagonal_entry_.size(); ++i) diagonal_.valuePtr()[i] = a.valuePtr()[diagonal_entry_[i]];
}

bool DistributedKrylovSolver::setup_preconditioner() {
  bool ok = true;
  switch (settings_.preconditioner) {
    case Preconditioner::jacobi:
      inverse_diagonal_ = diagonal_.diagonal();
      for (double& v : inverse_diagonal_) {
        if (v == 0.0 || !std::isfinite(v)) ok = false;
        v = 1.0 / v;
      }
      break;
    case Preconditioner::ilu0:
      ok = ilu_.compute(diagonal_).info() == Eigen::Success;
      break;
    case Preconditioner::multigrid: {
      const parallel::RowDistribution& d = *rows_;
      if (structure_stale_) {
        // The structure in the global numbering, each block cut where the ranks' rows meet
        // (blocks of the global rows: rank r's cells of block b, rank after rank), so that no
        // agglomerate straddles two ranks.
        RowStructure global;
        const auto& cell_of = d.cell_of_global();
        if (!structure_.status.empty())
          for (int g = 0; g < d.n_cells(); ++g)
            global.status.push_back(structure_.status[static_cast<std::size_t>(cell_of[static_cast<std::size_t>(g)])]);
        const std::vector<int> blocks =
            structure_.block_start.empty() ? std::vector<int>{0, d.n_cells()} : structure_.block_start;
        const std::size_t n_blocks = blocks.size() - 1;
        std::vector<int> count(static_cast<std::size_t>(d.ranks()) * n_blocks, 0);
        for (std::size_t b = 0; b < n_blocks; ++b)
          for (int c = blocks[b]; c < blocks[b + 1]; ++c) ++count[static_cast<std::size_t>(d.owner(c)) * n_blocks + b];
        global.block_start.push_back(0);
        for (int v : count) global.block_start.push_back(global.block_start.back() + v);
        multigrid_->set_row_structure(global);
        multigrid_->set_distribution(d.row_start(), d.rank());
        structure_stale_ = false;
      }
      try {
        ok = multigrid_->setup(global_);
      } catch (const std::invalid_argument& e) {
        throw ConfigError(fmt::format("distributed multigrid: {}", e.what()));
      }
      break;
    }
    case Preconditioner::none:
    case Preconditioner::amg:
      break;
  }
  // Every rank goes on or none: a rank that stopped alone would leave the others waiting.
  return parallel::all_sum(ok ? 0.0 : 1.0) == 0.0;
}

void DistributedKrylovSolver::precondition(Eigen::Ref<const Vector> r, Eigen::Ref<Vector> z) {
  switch (settings_.preconditioner) {
    case Preconditioner::jacobi: z = inverse_diagonal_.cwiseProduct(r); return;
    case Preconditioner::ilu0: ilu_.apply(r, z); return;
    case Preconditioner::multigrid: {
      const int lo = rows_->row_start()[static_cast<std::size_t>(rows_->rank())];
      full_b_.segment(lo, r.size()) = r;
      full_x_.setZero();
      multigrid_->cycle(full_b_, full_x_);
      z = full_x_.segment(lo, r.size());
      return;
    }
    case Preconditioner::none:
    case Preconditioner::amg: z = r; return;
  }
}

void DistributedKrylovSolver::multiply(const Vector& x, Vector& y) {
  with_halo_.head(x.size()) = x;
  halo_->exchange({with_halo_.data(), static_cast<std::size_t>(with_halo_.size())});
  y.noalias() = local_ * with_halo_;
}

double DistributedKrylovSolver::dot(const Vector& u, const Vector& v) const { return parallel::all_sum(u.dot(v)); }

SolveStats DistributedKrylovSolver::solve(const CsrMatrix& a, const Vector& b, Vector& x) {
  if (rows_ == nullptr) throw Error("distributed Krylov solver: no row distribution set");
  if (rows_->n_cells() != a.rows())
    throw Error(fmt::format("distributed Krylov solver: {} rows distributed, a matrix of {}", rows_->n_cells(), a.rows()));
  // The system is exact in each rank's own rows (the flow solver assembles those): the norms
  // over them, summed over the ranks, and the trivial cases as the serial solvers have them.
  const SolveStart start = start_distributed_solve(settings_, a, b, x, rows_->owned_cells());
  SolveStats stats = start.stats;
  if (start.finished) return stats;
  stats.final_residual = stats.initial_residual;
  const bool same = static_cast<std::size_t>(a.rows()) + 1 == pattern_start_.size() &&
                    static_cast<std::size_t>(a.nonZeros()) == pattern_column_.size() &&
                    std::equal(pattern_start_.begin(), pattern_start_.end(), a.outerIndexPtr()) &&
                    std::equal(pattern_column_.begin(), pattern_column_.end(), a.innerIndexPtr());
  // The pattern test is local, the analysis collective: agree on it.
  if (parallel::all_sum(same ? 0.0 : 1.0) != 0.0) analyse(a);
  extract(a);
  if (!setup_preconditioner()) return stats;
  const auto owned = rows_->owned_cells();
  for (std::size_t i = 0; i < owned.size(); ++i) {
    b_[static_cast<Eigen::Index>(i)] = b[owned[i]];
    x_[static_cast<Eigen::Index>(i)] = x[owned[i]];
  }
  multiply(x_, t_);
  r_ = b_ - t_;
  bicgstab(start.target, stats);
  rows_->gather({x_.data(), static_cast<std::size_t>(x_.size())}, x);
  if (confirmed_) return stats;  // the true residual over the ranks' rows, checked in the loop
  stats.final_residual = distributed_residual_norm(a, b, x, owned);
  stats.converged = stats.final_residual <= start.target;
  return stats;
}

// BiCGStab (bicgstab_loop.hpp) on the rank's rows: global inner products, the halo exchanged
// before each product with A. r_ holds b - A x0 on entry.
void DistributedKrylovSolver::bicgstab(double target, SolveStats& s) {
  struct Ops {
    DistributedKrylovSolver& k;
    void apply(const Vector& in, Vector& out) const { k.multiply(in, out); }
    void precondition(const Vector& in, Vector& out) const { k.precondition(in, out); }
    double dot(const Vector& u, const Vector& v) const { return k.dot(u, v); }
    std::pair<double, double> dots(const Vector& t, const Vector& r) const {
      double sums[2] = {t.squaredNorm(), t.dot(r)};
      parallel::all_sum(sums);
      return {sums[0], sums[1]};
    }
    double true_residual() const {
      k.multiply(k.x_, k.t_);
      k.r_ = k.b_ - k.t_;
      return std::sqrt(k.dot(k.r_, k.r_));
    }
  } ops{*this};
  confirmed_ = detail::bicgstab_loop(ops, {x_, r_, r_hat_, p_, p_hat_, v_, s_hat_, t_}, settings_.max_iterations,
                                     target, s);
}

}  // namespace flapsim::cfd::linear
