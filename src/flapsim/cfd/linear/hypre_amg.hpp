#pragma once
/// @file
/// hypre's BoomerAMG (algebraic multigrid, IJ interface, ParCSR storage) as a stand-alone solver
/// and as the preconditioner of hypre's BiCGSTAB and GMRES, on one MPI rank or with the rows
/// distributed over the ranks of a parallel run (set_distribution()); in a parallel run also
/// hypre's BiCGSTAB/GMRES with block-Jacobi ILU(0), Jacobi or no preconditioner, for the systems
/// the serial KrylovSolver takes on one rank. No hypre or MPI header is included here: they stay
/// private to flapsim_cfd.
#include <memory>
#include <string>

#include "flapsim/cfd/linear/linear_solver.hpp"

namespace flapsim::cfd::linear {

/// Method::amg (BoomerAMG V-cycles until the tolerance; Preconditioner none or amg), or
/// Method::bicgstab / gmres with Preconditioner::amg (one V-cycle per application), ilu0
/// (hypre's ILU type 0: ILU(0) of each rank's diagonal block, block-Jacobi across the ranks),
/// jacobi or none.
///
/// Distributed (set_distribution() over several ranks): every rank passes the whole system,
/// equal on all ranks (the flow solver's fields are replicated); each gives hypre its own rows,
/// renumbered to the distribution's global rows, and the solution of all rows is gathered back
/// into x on every rank, so the stopping rule and the residuals below are the same everywhere.
///
/// The stopping rule is that of LinearSolverSettings: ||b - A x0|| is computed here, and hypre is
/// given the absolute target (Krylov: tol 0, absolute tol = target; BoomerAMG: tol = target /
/// ||b||, its default ||r|| / ||b|| test). The reported residual and `converged` come from
/// ||b - A x|| recomputed here, never from hypre's own flags. NaN/Inf in A or b returns at once,
/// not converged, without calling hypre; a non-finite hypre result is replaced by x0.
///
/// The IJ matrix and vectors are created once per size and pattern; later solves on the same
/// pattern overwrite the values in place. The AMG hierarchy is rebuilt on every solve (values
/// change with every assembly). Calls ensure_mpi() on first use.
class HypreSolver final : public LinearSolver {
 public:
  /// Throws ConfigError for a combination other than those above.
  explicit HypreSolver(const LinearSolverSettings& settings);
  ~HypreSolver() override;
  HypreSolver(const HypreSolver&) = delete;
  HypreSolver& operator=(const HypreSolver&) = delete;

  SolveStats solve(const CsrMatrix& a, const Vector& b, Vector& x) override;
  std::string name() const override;
  void restart_setup() override;
  void set_distribution(std::shared_ptr<const parallel::RowDistribution> rows) override;

 private:
  struct Impl;
  LinearSolverSettings settings_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace flapsim::cfd::linear
