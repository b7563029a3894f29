#pragma once
/// @file
/// BiCGStab over the ranks of a parallel run, preconditioned block by block: each rank keeps its
/// own rows (owned cells) and the values of its halo (halo_exchange.hpp), the products with A
/// exchange the halo, the inner products are summed over the ranks, and the preconditioner is
/// that of the serial KrylovSolver applied to the rank's diagonal block (block-Jacobi): ILU(0),
/// Jacobi; or, not block by block, the agglomeration multigrid in its parallel form: agglomerates
/// within each rank's cells (the parallel variant of Table 4.5), coarse operators coupling the
/// ranks, hybrid Gauss-Seidel with exchanges on the fine levels (AgglomerationMultigrid::
/// set_distribution()). Block-Jacobi multigrid, without coarse couplings between the ranks, took
/// 35 pressure iterations where one rank takes 7 (a 242 k-cell overset cylinder, 2 ranks).
#include <memory>
#include <string>

#include "flapsim/cfd/linear/ilu0.hpp"
#include "flapsim/cfd/linear/linear_solver.hpp"
#include "flapsim/cfd/linear/multigrid.hpp"
#include "flapsim/cfd/parallel/halo_exchange.hpp"

namespace flapsim::cfd::linear {

/// Method::bicgstab with Preconditioner none, jacobi, ilu0 or multigrid (Gauss-Seidel smoother),
/// on the rows of a
/// distribution (set_distribution(), before the first solve). solve() takes the whole system, the
/// same on every rank (the flow solver's replicated fields), and returns the whole solution on
/// every rank; the stopping rule is LinearSolverSettings', with the global norms.
class DistributedKrylovSolver final : public LinearSolver {
 public:
  /// Throws ConfigError for another method or preconditioner.
  explicit DistributedKrylovSolver(const LinearSolverSettings& settings);
  ~DistributedKrylovSolver() override;

  SolveStats solve(const CsrMatrix& a, const Vector& b, Vector& x) override;
  std::string name() const override;
  void restart_setup() override;
  void set_row_structure(const RowStructure& rows) override;
  void set_distribution(std::shared_ptr<const parallel::RowDistribution> rows) override;

 private:
  /// The local matrices and the halo for the pattern of A (collective).
  void analyse(const CsrMatrix& a);
  /// Copies this rank's values of A into the local matrices.
  void extract(const CsrMatrix& a);
  /// Builds the preconditioner of the diagonal block; false on any rank when one cannot.
  bool setup_preconditioner();
  void precondition(Eigen::Ref<const Vector> r, Eigen::Ref<Vector> z);
  /// y = A x over this rank's rows (x: the owned values; the halo is exchanged).
  void multiply(const Vector& x, Vector& y);
  double dot(const Vector& u, const Vector& v) const;
  void bicgstab(double target, SolveStats& s);

  LinearSolverSettings settings_;
  std::shared_ptr<const parallel::RowDistribution> rows_;
  RowStructure structure_;  // the whole system's
  std::unique_ptr<parallel::HaloExchange> halo_;
  // The pattern the local matrices were built for, and where each local entry comes from.
  std::vector<int> pattern_start_, pattern_column_;
  CsrMatrix local_;     // owned rows x (owned | halo) columns
  CsrMatrix diagonal_;  // owned rows x owned columns
  std::vector<int> local_entry_, diagonal_entry_;  // index into the whole matrix's values
  CsrMatrix global_;  // multigrid: the whole system in the global numbering
  std::vector<int> global_entry_, entry_start_;
  Vector full_b_, full_x_;
  Ilu0 ilu_;
  std::unique_ptr<AgglomerationMultigrid> multigrid_;
  bool structure_stale_ = true;
  Vector inverse_diagonal_;
  Vector b_, x_, r_, r_hat_, p_, p_hat_, v_, s_hat_, t_, with_halo_;
  bool confirmed_ = false;  // the last iteration ended on a confirmed true residual
};

}  // namespace flapsim::cfd::linear
