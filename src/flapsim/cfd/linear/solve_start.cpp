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

namespace {

// The target and the cases that need no iteration, once ||b - A x0|| (r0) and ||b||^2 are known;
// `residual` gives ||b - A x|| for the x it is handed (x = 0 when b = 0).
template <class Residual>
SolveStart settle(const LinearSolverSettings& settings, double r0, double b2, Vector& x, Residual&& residual) {
  SolveStart start;
  SolveStats& s = start.stats;
  s.initial_residual = r0;
  start.target = std::max(settings.relative_tolerance * r0, settings.absolute_tolerance);
  if (b2 == 0.0) {
    x.setZero();
    s.final_residual = residual(x);  // 0, or NaN for a matrix holding NaN/Inf
    s.converged = s.final_residual == 0.0;
    start.finished = true;
  } else if (!std::isfinite(r0)) {
    s.final_residual = r0;
    start.finished = true;
  } else if (r0 <= start.target) {
    s.final_residual = r0;
    s.converged = true;
    start.finished = true;
  }
  return start;
}

void check_sizes(const CsrMatrix& a, const Vector& b, Vector& x) {
  if (a.rows() != a.cols() || b.size() != a.rows())
    throw std::invalid_argument(fmt::format(
        "linear solve: {}x{} matrix with a right-hand side of {}", a.rows(), a.cols(), b.size()));
  if (x.size() != b.size()) x.setZero(b.size());
}

}  // namespace

SolveStart start_solve(const LinearSolverSettings& settings, const CsrMatrix& a, const Vector& b,
                       Vector& x, Vector& r) {
  check_sizes(a, b, x);
  const double r0 = residual_norm(a, b, x, r);
  return settle(settings, r0, b.squaredNorm(), x, [&](const Vector& x0) { return residual_norm(a, b, x0, r); });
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
  check_sizes(a, b, x);
  const auto [r2, b2] = distributed_squares(a, b, x, owned);
  return settle(settings, std::sqrt(r2), b2, x,
                [&](const Vector& x0) { return distributed_residual_norm(a, b, x0, owned); });
}

}  // namespace flapsim::cfd::linear
