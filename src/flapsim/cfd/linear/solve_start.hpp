#pragma once
/// @file
/// The part of a solve every backend shares: argument checks, the initial residual, the stopping
/// target of LinearSolverSettings and the cases that need no iteration at all. Internal to the
/// linear-solver backends (krylov.cpp, hypre_amg.cpp).
#include <span>

#include "flapsim/cfd/linear/linear_solver.hpp"

namespace flapsim::cfd::linear {

/// r = b - A x; returns ||r||_2.
double residual_norm(const CsrMatrix& a, const Vector& b, const Vector& x, Vector& r);

/// Where a solve stands before its first iteration.
struct SolveStart {
  SolveStats stats;       ///< iterations 0; initial_residual set; the rest set when finished
  double target = 0.0;    ///< max(relative_tolerance * ||b - A x0||, absolute_tolerance)
  bool finished = false;  ///< nothing to iterate: stats is final
};

/// Checks sizes (std::invalid_argument for a non-square A or a b of another size), takes an x of
/// the wrong size as the zero guess, leaves r = b - A x0 and settles the trivial cases: b = 0
/// gives x = 0 (the only solution of a regular system, and an honest one: its residual is
/// recomputed); a non-finite ||b - A x0|| (NaN/Inf in A, b or x0) is not converged; an x0 within
/// the target is converged after 0 iterations.
SolveStart start_solve(const LinearSolverSettings& settings, const CsrMatrix& a, const Vector& b,
                       Vector& x, Vector& r);

/// ||b - A x||_2 of a parallel run, whose rows are exact in each rank's own rows only: the sum
/// over this rank's `owned` rows (x whole), summed over the ranks. Collective.
double distributed_residual_norm(const CsrMatrix& a, const Vector& b, const Vector& x, std::span<const int> owned);
/// start_solve() with those norms: the same decision on every rank.
SolveStart start_distributed_solve(const LinearSolverSettings& settings, const CsrMatrix& a, const Vector& b,
                                   Vector& x, std::span<const int> owned);

}  // namespace flapsim::cfd::linear
