#pragma once
/// @file
/// BiCGStab and restarted GMRES on CSR matrices, right-preconditioned by nothing, Jacobi or
/// ILU(0).
///
/// The Krylov loops are written here rather than taken from Eigen (Eigen::BiCGSTAB,
/// unsupported/Eigen/IterativeSolvers GMRES) because:
/// - Eigen's GMRES is left-preconditioned: it stops on ||M^-1 (b - A x)|| / ||M^-1 (b - A x0)||,
///   which no tolerance scaling turns into the unpreconditioned criterion of LinearSolverSettings
///   (||b - A x|| <= max(rtol ||b - A x0||, atol)); Eigen's BiCGSTAB measures against ||b||. With
///   right preconditioning (here) the Arnoldi estimate is the true residual norm, up to
///   round-off, and every claim is checked against b - A x anyway.
/// - Both Eigen solvers allocate their work vectors (ten for BiCGSTAB, an n x restart basis for
///   GMRES) on every call; the solver is called thousands of times per run on matrices of one
///   pattern, so here they are members, sized once.
/// - Eigen reports its recursively updated residual; a breakdown or a NaN shows up only as
///   NoConvergence with a NaN error. Here the final residual is always the recomputed
///   ||b - A x||, a breakdown stops before a non-finite coefficient reaches x, and converged is
///   set only from that recomputed residual.
/// Measured: no heap allocation in a repeated solve of the same size and pattern, and the same
/// time as Eigen::BiCGSTAB<CsrMatrix, Ilu0> for the same iterations (bench_linear.cpp grids).
/// Ilu0 (ilu0.hpp) still works as an Eigen preconditioner for anyone who wants Eigen's solvers.
#include <memory>
#include <string>

#include <Eigen/Dense>

#include "flapsim/cfd/linear/ilu0.hpp"
#include "flapsim/cfd/linear/linear_solver.hpp"
#include "flapsim/cfd/linear/multigrid.hpp"

namespace flapsim::cfd::linear {

/// Method::bicgstab or Method::gmres with Preconditioner::none, jacobi, ilu0 or multigrid (one
/// cycle of the agglomeration multigrid from a zero guess per application, multigrid.hpp). The
/// preconditioner is rebuilt on every solve (the values change with every assembly); the
/// ILU(0) pattern analysis, the multigrid's agglomerates and all work vectors are kept while the
/// size and pattern stay the same. One iteration is one BiCGStab step (two products with A) or one Arnoldi step of GMRES
/// (one product).
class KrylovSolver final : public LinearSolver {
 public:
  /// Throws ConfigError for another method or preconditioner, or a restart length below 1.
  explicit KrylovSolver(const LinearSolverSettings& settings);

  SolveStats solve(const CsrMatrix& a, const Vector& b, Vector& x) override;
  std::string name() const override;
  void restart_setup() override;
  void set_row_structure(const RowStructure& rows) override;

 private:
  /// Builds the preconditioner of A; false when it cannot be built (zero or non-finite diagonal
  /// for Jacobi, a zero or non-finite pivot for ILU(0)).
  bool setup_preconditioner(const CsrMatrix& a);
  /// z = M^-1 r (z may not be r).
  void precondition(Eigen::Ref<const Vector> r, Eigen::Ref<Vector> z) const;
  void bicgstab(const CsrMatrix& a, const Vector& b, Vector& x, double target, SolveStats& s);
  void gmres(const CsrMatrix& a, const Vector& b, Vector& x, double target, SolveStats& s);

  LinearSolverSettings settings_;
  Ilu0 ilu_;
  std::unique_ptr<AgglomerationMultigrid> multigrid_;  // Preconditioner::multigrid only
  Vector inverse_diagonal_;  // Jacobi
  // Work vectors (BiCGStab uses all, GMRES r_, y_ and z_), kept between solves.
  Vector r_, r_hat_, p_, p_hat_, v_, s_hat_, t_, y_, z_;
  // GMRES: Krylov basis (n x (restart + 1)), Hessenberg matrix after the Givens rotations (the
  // upper triangle), the rotations and the rotated right-hand side beta e_1.
  Eigen::MatrixXd basis_, hessenberg_;
  Vector cosine_, sine_, g_;
};

}  // namespace flapsim::cfd::linear
