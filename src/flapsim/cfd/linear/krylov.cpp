#include "flapsim/cfd/linear/krylov.hpp"

#include <cmath>
#include <limits>

#include <fmt/format.h>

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

// Right-preconditioned BiCGStab (van der Vorst 1992; Saad, Iterative Methods, Alg. 7.7 with
// M^-1 applied to p and s). r_ holds b - A x0 on entry.
void KrylovSolver::bicgstab(const CsrMatrix& a, const Vector& b, Vector& x, double target,
                            SolveStats& s) {
  double r_norm = s.initial_residual;
  double r_hat_norm = r_norm;
  double rho = 1.0, alpha = 1.0, omega = 1.0;
  bool restart = true;  // shadow residual r_hat = r and p = r: at the start and after a breakdown
  // The recursive residual only proposes convergence; b - A x decides. When they disagree (lost
  // accuracy), iterate on from the true residual.
  bool failed = false;
  auto confirmed = [&] {
    s.final_residual = residual_norm(a, b, x, r_);
    r_norm = s.final_residual;
    if (!finite(r_norm)) failed = true;
    s.converged = r_norm <= target;
    restart = true;
    return s.converged;
  };
  while (s.iterations < settings_.max_iterations && !failed) {
    if (restart) {
      r_hat_ = r_;
      r_hat_norm = r_norm;
      rho = r_norm * r_norm;
      p_ = r_;
    } else {
      const double rho_new = r_hat_.dot(r_);
      if (!finite(rho_new)) break;
      // r (nearly) orthogonal to the shadow residual: beta would be noise. Restart from r (as
      // Eigen's BiCGSTAB does).
      if (std::abs(rho_new) <= epsilon * r_hat_norm * r_norm) {
        restart = true;
        continue;
      }
      const double beta = (rho_new / rho) * (alpha / omega);
      p_ = r_ + beta * (p_ - omega * v_);
      rho = rho_new;
    }
    const bool restarted = restart;
    restart = false;
    ++s.iterations;
    precondition(p_, p_hat_);
    v_.noalias() = a * p_hat_;
    const double r_hat_v = r_hat_.dot(v_);
    if (!finite(r_hat_v) || r_hat_v == 0.0) {
      // alpha undefined. Right after a restart there is nothing left to try.
      if (restarted || !finite(r_hat_v)) break;
      restart = true;
      continue;
    }
    alpha = rho / r_hat_v;
    if (!finite(alpha)) break;
    // s = r - alpha v, in r_. Its norm is not checked (one reduction per iteration, 4% of the
    // time on the benchmark grids, for half an iteration saved now and then), as in Eigen's and
    // hypre's BiCGSTAB; only s = 0 exactly (t = 0 below) ends the iteration half-way.
    r_.noalias() -= alpha * v_;
    precondition(r_, s_hat_);
    t_.noalias() = a * s_hat_;
    const double tt = t_.squaredNorm();
    if (!finite(tt)) {
      x.noalias() += alpha * p_hat_;  // the half step is still good
      break;
    }
    if (tt == 0.0) {  // A M^-1 s = 0: s = 0 (converged half-way), or omega undefined: restart
      x.noalias() += alpha * p_hat_;
      r_norm = r_.norm();
      if (r_norm <= target && confirmed()) return;
      restart = true;
      continue;
    }
    omega = t_.dot(r_) / tt;
    if (!finite(omega)) {
      x.noalias() += alpha * p_hat_;  // the half step is still good
      break;
    }
    x.noalias() += alpha * p_hat_ + omega * s_hat_;
    r_.noalias() -= omega * t_;
    r_norm = r_.norm();
    if (!finite(r_norm)) break;
    if (r_norm <= target) {
      if (confirmed()) return;
      continue;
    }
    if (omega == 0.0) restart = true;  // stagnation: the next beta would divide by omega
  }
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
