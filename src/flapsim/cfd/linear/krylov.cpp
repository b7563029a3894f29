#include "flapsim/cfd/linear/krylov.hpp"

#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "flapsim/cfd/linear/bicgstab_loop.hpp"
#include "flapsim/cfd/linear/solve_start.hpp"
#include "flapsim/core/error.hpp"

namespace flapsim::cfd::linear {

namespace {

constexpr double epsilon = std::numeric_limits<double>::epsilon();

bool finite(double v) {
  return std::isfinite(v);
}

}  // namespace

KrylovSolver::KrylovSolver(const LinearSolverSettings& settings) : settings_(settings) {
  if (settings.method != Method::bicgstab && settings.method != Method::gmres)
    throw ConfigError(fmt::format("Krylov solver: method '{}' is not bicgstab or gmres",
                                  to_string(settings.method)));
  if (settings.preconditioner == Preconditioner::amg)
    throw ConfigError("Krylov solver: the amg preconditioner is hypre's (use make_linear_solver)");
  if (settings.method == Method::gmres && settings.restart < 1)
    throw ConfigError(
        fmt::format("GMRES restart length {} (must be at least 1)", settings.restart));
  if (settings.preconditioner == Preconditioner::multigrid)
    multigrid_ = std::make_unique<AgglomerationMultigrid>(settings.multigrid);
}

std::string KrylovSolver::name() const {
  if (multigrid_) return fmt::format("{}+{}", to_string(settings_.method), describe(settings_.multigrid));
  return fmt::format("{}+{}", to_string(settings_.method), to_string(settings_.preconditioner));
}

void KrylovSolver::restart_setup() {
  if (multigrid_) multigrid_->reset();
}

void KrylovSolver::set_row_structure(const RowStructure& rows) {
  if (multigrid_) multigrid_->set_row_structure(rows);
}

bool KrylovSolver::setup_preconditioner(const CsrMatrix& a) {
  switch (settings_.preconditioner) {
    case Preconditioner::jacobi:
      inverse_diagonal_ = a.diagonal();
      for (double& d : inverse_diagonal_) {
        if (d == 0.0 || !finite(d)) return false;
        d = 1.0 / d;
      }
      return true;
    case Preconditioner::ilu0:
      return ilu_.compute(a).info() == Eigen::Success;
    case Preconditioner::multigrid:
      return multigrid_->setup(a);
    case Preconditioner::none:
    case Preconditioner::amg:
      return true;
  }
  return true;
}

void KrylovSolver::precondition(Eigen::Ref<const Vector> r, Eigen::Ref<Vector> z) const {
  switch (settings_.preconditioner) {
    case Preconditioner::jacobi:
      z = inverse_diagonal_.cwiseProduct(r);
      return;
    case Preconditioner::ilu0:
      ilu_.apply(r, z);
      return;
    case Preconditioner::multigrid:
      z.setZero();
      multigrid_->cycle(r, z);
      return;
    case Preconditioner::none:
    case Preconditioner::amg:
      z = r;
      return;
  }
}

SolveStats KrylovSolver::solve(const CsrMatrix& a, const Vector& b, Vector& x) {
  const SolveStart start = start_solve(settings_, a, b, x, r_);
  SolveStats stats = start.stats;
  if (start.finished) return stats;
  stats.final_residual = stats.initial_residual;
  // A preconditioner that cannot be built (zero pivot, NaN): not converged, x untouched.
  if (!setup_preconditioner(a)) return stats;
  const Eigen::Index n = b.size();
  for (Vector* v : {&r_hat_, &p_, &p_hat_, &v_, &s_hat_, &t_, &y_, &z_}) v->resize(n);
  if (settings_.method == Method::bicgstab)
    bicgstab(a, b, x, start.target, stats);
  else
    gmres(a, b, x, start.target, stats);
  return stats;
}

// Right-preconditioned BiCGStab (bicgstab_loop.hpp), on the whole system. r_ holds b - A x0 on
// entry.
void KrylovSolver::bicgstab(const CsrMatrix& a, const Vector& b, Vector& x, double target,
                            SolveStats& s) {
  struct Ops {
    KrylovSolver& k;
    const CsrMatrix& a;
    const Vector& b;
    Vector& x;
    void apply(const Vector& in, Vector& out) const { out.noalias() = a * in; }
    void precondition(const Vector& in, Vector& out) const { k.precondition(in, out); }
    double dot(const Vector& u, const Vector& v) const { return u.dot(v); }
    std::pair<double, double> dots(const Vector& t, const Vector& r) const { return {t.squaredNorm(), t.dot(r)}; }
    double true_residual() const { return residual_norm(a, b, x, k.r_); }
  } ops{*this, a, b, x};
  if (detail::bicgstab_loop(ops, {x, r_, r_hat_, p_, p_hat_, v_, s_hat_, t_}, settings_.max_iterations, target, s))
    return;
  s.final_residual = residual_norm(a, b, x, r_);
  s.converged = s.final_residual <= target;
}

// Restarted right-preconditioned GMRES(m) with modified Gram-Schmidt and Givens rotations (Saad,
// Alg. 6.9 and 9.5). With right preconditioning |g_k| estimates ||b - A x_k|| itself; each cycle
// ends with the true residual, which alone decides convergence. r_ holds b - A x0 on entry.
void KrylovSolver::gmres(const CsrMatrix& a, const Vector& b, Vector& x, double target,
                         SolveStats& s) {
  const int m = settings_.restart;
  const Eigen::Index n = b.size();
  basis_.resize(n, m + 1);
  hessenberg_.resize(m + 1, m);
  cosine_.resize(m);
  sine_.resize(m);
  g_.resize(m + 1);
  double beta = s.initial_residual;
  bool failed = false;
  while (true) {
    if (beta <= target) {
      s.converged = true;
      break;
    }
    if (failed || s.iterations >= settings_.max_iterations) break;
    basis_.col(0) = r_ / beta;
    g_.setZero();
    g_(0) = beta;
    int k = 0;
    while (k < m && s.iterations < settings_.max_iterations) {
      precondition(basis_.col(k), z_);
      auto w = basis_.col(k + 1);
      w.noalias() = a * z_;
      ++s.iterations;
      const double w_norm = w.norm();
      // Modified Gram-Schmidt, repeated once when it cancelled most of w ("twice is enough"):
      // an orthogonal basis keeps |g_k| the residual norm, so the cycle stops when it should.
      for (int j = 0; j <= k; ++j) {
        hessenberg_(j, k) = basis_.col(j).dot(w);
        w.noalias() -= hessenberg_(j, k) * basis_.col(j);
      }
      double h_next = w.norm();
      if (h_next <= 0.5 * w_norm) {
        for (int j = 0; j <= k; ++j) {
          const double h = basis_.col(j).dot(w);
          hessenberg_(j, k) += h;
          w.noalias() -= h * basis_.col(j);
        }
        h_next = w.norm();
      }
      if (!finite(h_next) || !finite(w_norm)) {
        failed = true;  // column k unusable; the cycle ends with the k columns before it
        break;
      }
      if (h_next > 0.0) w /= h_next;
      for (int j = 0; j < k; ++j) {
        const double upper = hessenberg_(j, k);
        hessenberg_(j, k) = cosine_(j) * upper + sine_(j) * hessenberg_(j + 1, k);
        hessenberg_(j + 1, k) = -sine_(j) * upper + cosine_(j) * hessenberg_(j + 1, k);
      }
      const double diagonal = std::hypot(hessenberg_(k, k), h_next);
      if (!(diagonal > 0.0)) {
        failed = true;  // A M^-1 v_k in span(v_0..v_k-1) and singular: no new direction
        break;
      }
      cosine_(k) = hessenberg_(k, k) / diagonal;
      sine_(k) = h_next / diagonal;
      hessenberg_(k, k) = diagonal;
      hessenberg_(k + 1, k) = 0.0;
      g_(k + 1) = -sine_(k) * g_(k);
      g_(k) = cosine_(k) * g_(k);
      ++k;
      // Estimated residual within target, or an invariant Krylov space (exact solution in it).
      if (std::abs(g_(k)) <= target || h_next <= epsilon * w_norm) break;
    }
    if (k > 0) {
      auto y = g_.head(k);
      hessenberg_.topLeftCorner(k, k).triangularView<Eigen::Upper>().solveInPlace(y);
      y_.noalias() = basis_.leftCols(k) * y;
      precondition(y_, z_);
      if (z_.allFinite())
        x += z_;
      else
        failed = true;
    }
    beta = residual_norm(a, b, x, r_);
    if (!finite(beta)) break;
  }
  s.final_residual = beta;
}

}  // namespace flapsim::cfd::linear
