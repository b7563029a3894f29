#include "flapsim/cfd/linear/solve_start.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "flapsim/cfd/parallel/communicator.hpp"

namespace flapsim::cfd::linear {

double residual_norm(const CsrMatrix& a, const Vector& b, const Vector& x, Vector& r) {
  r = b;
  r.noalias() -= a * x;
  return r.norm();
}

SolveStart start_solve(const LinearSolverSettings& settings, const CsrMatrix& a, const Vector& b,
                       Vector& x, Vector& r) {
  if (a.rows() != a.cols() || b.size() != a.rows())
    throw std::invalid_argument(fmt::format(
        "linear solve: {}x{} matrix with a right-hand side of {}", a.rows(), a.cols(), b.size()));
  if (x.size() != b.size()) x.setZero(b.size());
  SolveStart start;
  SolveStats& s = start.stats;
  s.initial_residual = residual_norm(a, b, x, r);
  start.target =
      std::max(settings.relative_tolerance * s.initial_residual, settings.absolute_tolerance);
  if (b.squaredNorm() == 0.0) {
    x.setZero();
    s.final_residual = residual_norm(a, b, x, r);  // 0, or NaN for a matrix holding NaN/Inf
    s.converged = s.final_residual == 0.0;
    start.finished = true;
  } else if (!std::isfinite(s.initial_residual)) {
    s.final_residual = s.initial_residual;
    start.finished = true;
  } else if (s.initial_residual <= start.target) {
    s.final_residual = s.initial_residual;
    s.converged = true;
    start.finished = true;
  }
  return start;
}

namespace {

// Sum over `owned` rows of (b - A x)_i^2 and b_i^2, summed over the ranks.
std::pair<double, double> distributed_squares(const CsrMatrix& a, const Vector& b, const Vector& x,
                                              std::span<const int> owned) {
  double sums[2] = {0.0, 0.0};
  const int* start = a.outerIndexPtr();
  for (const int c : owned) {
    double r = b[c];
    for (int k = start[c]; k < start[c + 1]; ++k) r -= a.valuePtr()[k] * x[a.innerIndexPtr()[k]];
    sums[0] += r * r;
    sums[1] += b[c] * b[c];
  }
  parallel::all_sum(sums);
  return {sums[0], sums[1]};
}

}  // namespace

double distributed_residual_norm(const CsrMatrix& a, const Vector& b, const Vector& x, std::span<const int> owned) {
  return std::sqrt(distributed_squares(a, b, x, owned).first);
}

SolveStart start_distributed_solve(const LinearSolverSettings& settings, const CsrMatrix& a, const Vector& b,
                                   Vector& x, std::span<const int> owned) {
  if (a.rows() != a.cols() || b.size() != a.rows())
    throw std::invalid_argument(fmt::format(
        "linear solve: {}x{} matrix with a right-hand side of {}", a.rows(), a.cols(), b.size()));
  if (x.size() != b.size()) x.setZero(b.size());
  SolveStart start;
  SolveStats& s = start.stats;
  const auto [r2, b2] = distributed_squares(a, b, x, owned);
  s.initial_residual = std::sqrt(r2);
  start.target = std::max(settings.relative_tolerance * s.initial_residual, settings.absolute_tolerance);
  if (b2 == 0.0) {
    x.setZero();
    s.final_residual = distributed_residual_norm(a, b, x, owned);
    s.converged = s.final_residual == 0.0;
    start.finished = true;
  } else if (!std::isfinite(s.initial_residual)) {
    s.final_residual = s.initial_residual;
    start.finished = true;
  } else if (s.initial_residual <= start.target) {
    s.final_residual = s.initial_residual;
    s.converged = true;
    start.finished = true;
  }
  return start;
}

}  // namespace flapsim::cfd::linear
