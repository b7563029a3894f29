#pragma once
/// @file
/// The right-preconditioned BiCGStab iteration (van der Vorst 1992; Saad, Iterative Methods,
/// Alg. 7.7 with M^-1 applied to p and s), written once for the serial KrylovSolver (krylov.cpp)
/// and the DistributedKrylovSolver (distributed_krylov.cpp), which differ only in how they form
/// products, inner products and the true residual. Internal to those two backends.
#include <cmath>
#include <limits>
#include <utility>

#include "flapsim/cfd/linear/linear_solver.hpp"

namespace flapsim::cfd::linear::detail {

/// The vectors of the iteration (sized by the caller) and what a backend supplies:
/// - `void apply(const Vector& in, Vector& out)`: out = A in;
/// - `void precondition(const Vector& in, Vector& out)`: out = M^-1 in;
/// - `double dot(const Vector& u, const Vector& v)`;
/// - `std::pair<double, double> dots(t, r)`: (t . t, t . r), in one reduction where that matters;
/// - `double true_residual()`: r = b - A x recomputed into `r`, its norm.
struct BicgstabVectors {
  Vector& x;
  Vector &r, &r_hat, &p, &p_hat, &v, &s_hat, &t;
};

/// Iterates from r = b - A x0 (in `w.r`, of norm s.initial_residual) until ||r|| <= target, as
/// confirmed by the true residual, or s.iterations reaches max_iterations, or a breakdown. A
/// breakdown restarts from the current r (as Eigen's BiCGSTAB does) unless it happens right after
/// a restart; a non-finite coefficient stops before it reaches x. Sets s.iterations; returns
/// whether the true residual confirmed convergence, and then sets s.final_residual and
/// s.converged from it (otherwise the caller recomputes the final residual).
template <class Ops>
bool bicgstab_loop(Ops& ops, BicgstabVectors w, int max_iterations, double target, SolveStats& s) {
  constexpr double epsilon = std::numeric_limits<double>::epsilon();
  double r_norm = s.initial_residual;
  double r_hat_norm = r_norm;
  double rho = 1.0, alpha = 1.0, omega = 1.0;
  bool restart = true;  // shadow residual r_hat = r and p = r: at the start and after a breakdown
  // The recursive residual only proposes convergence; b - A x decides. When they disagree (lost
  // accuracy), iterate on from the true residual.
  bool failed = false, done = false;
  auto confirmed = [&] {
    r_norm = ops.true_residual();
    if (!std::isfinite(r_norm)) failed = true;
    restart = true;
    return r_norm <= target;
  };
  while (s.iterations < max_iterations && !failed) {
    if (restart) {
      w.r_hat = w.r;
      r_hat_norm = r_norm;
      rho = r_norm * r_norm;
      w.p = w.r;
    } else {
      const double rho_new = ops.dot(w.r_hat, w.r);
      if (!std::isfinite(rho_new)) break;
      // r (nearly) orthogonal to the shadow residual: beta would be noise. Restart from r.
      if (std::abs(rho_new) <= epsilon * r_hat_norm * r_norm) {
        restart = true;
        continue;
      }
      const double beta = (rho_new / rho) * (alpha / omega);
      w.p = w.r + beta * (w.p - omega * w.v);
      rho = rho_new;
    }
    const bool restarted = restart;
    restart = false;
    ++s.iterations;
    ops.precondition(w.p, w.p_hat);
    ops.apply(w.p_hat, w.v);
    const double r_hat_v = ops.dot(w.r_hat, w.v);
    if (!std::isfinite(r_hat_v) || r_hat_v == 0.0) {
      // alpha undefined. Right after a restart there is nothing left to try.
      if (restarted || !std::isfinite(r_hat_v)) break;
      restart = true;
      continue;
    }
    alpha = rho / r_hat_v;
    if (!std::isfinite(alpha)) break;
    // s = r - alpha v, in r. Its norm is not checked (one reduction per iteration, 4% of the
    // time on the benchmark grids, for half an iteration saved now and then), as in Eigen's and
    // hypre's BiCGSTAB; only s = 0 exactly (t = 0 below) ends the iteration half-way.
    w.r.noalias() -= alpha * w.v;
    ops.precondition(w.r, w.s_hat);
    ops.apply(w.s_hat, w.t);
    const auto [tt, tr] = ops.dots(w.t, w.r);
    if (!std::isfinite(tt)) {
      w.x.noalias() += alpha * w.p_hat;  // the half step is still good
      break;
    }
    if (tt == 0.0) {  // A M^-1 s = 0: s = 0 (converged half-way), or omega undefined: restart
      w.x.noalias() += alpha * w.p_hat;
      r_norm = std::sqrt(ops.dot(w.r, w.r));
      if (r_norm <= target && (done = confirmed())) break;
      restart = true;
      continue;
    }
    omega = tr / tt;
    if (!std::isfinite(omega)) {
      w.x.noalias() += alpha * w.p_hat;  // the half step is still good
      break;
    }
    w.x.noalias() += alpha * w.p_hat + omega * w.s_hat;
    w.r.noalias() -= omega * w.t;
    r_norm = std::sqrt(ops.dot(w.r, w.r));
    if (!std::isfinite(r_norm)) break;
    if (r_norm <= target) {
      if ((done = confirmed())) break;
      continue;
    }
    if (omega == 0.0) restart = true;  // stagnation: the next beta would divide by omega
  }
  if (done) {
    s.final_residual = r_norm;  // the true residual of confirmed()
    s.converged = true;
    return true;
  }
  return false;
}

}  // namespace flapsim::cfd::linear::detail
