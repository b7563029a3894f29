#pragma once
/// @file
/// The overset-aware agglomeration multigrid (dissertation Sec. 4.2.2; spec/cfd.md §6): a
/// hierarchy of agglomerated levels (agglomeration.hpp) with Galerkin coarse operators, Gauss-Seidel
/// or ILU(0) smoothing and V- or W-cycles, as a stand-alone solver (MultigridSolver) and as the
/// preconditioner of the Krylov methods (KrylovSolver with Preconditioner::multigrid).
///
/// Written here rather than taken from a library: hypre's BoomerAMG (hypre_amg.hpp, the other
/// backend) coarsens by strength of connection alone and cannot be told that hidden rows hold only
/// a diagonal and interpolation rows couple other blocks (problems P1/P2), and no Debian package
/// has an aggregation AMG that takes the cell status and blocks the method is built on.
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "flapsim/cfd/linear/ilu0.hpp"
#include "flapsim/cfd/linear/linear_solver.hpp"
#include "flapsim/cfd/parallel/halo_exchange.hpp"

namespace flapsim::cfd::linear {

/// The multigrid hierarchy of one system. The agglomerates are built from the first matrix after a
/// new row structure, a new pattern or reset() (the dissertation runs the generator at the first
/// outer iteration of a step, when the overset assembly has changed); every setup() recomputes the
/// coarse operators A_c = P^T A P from the current values, P the piecewise-constant prolongation
/// (additive correction: restriction sums the members' residuals, prolongation injects the coarse
/// correction into every member). The coarsest level is solved directly (rank-revealing, so a
/// singular pure-Neumann pressure system is solved in the least-squares sense).
class AgglomerationMultigrid {
 public:
  explicit AgglomerationMultigrid(const MultigridSettings& settings);

  /// The rows' overset status and blocks for the next agglomeration (empty: one block, all
  /// regular).
  void set_row_structure(const RowStructure& rows);
  /// The next setup() agglomerates anew.
  void reset() { stale_ = true; }

  /// Prepares the cycles for A, which must stay alive and unchanged until the last cycle().
  /// False when a smoother cannot be built (a zero or non-finite diagonal, an ILU(0) pivot).
  /// Throws std::invalid_argument when the row structure does not fit A.
  bool setup(const CsrMatrix& a);
  /// One cycle for A x = b from the guess in x (x is updated in place).
  void cycle(Eigen::Ref<const Vector> b, Eigen::Ref<Vector> x);

  /// Distributed cycles, for a parallel run (DistributedKrylovSolver): the rows are numbered rank
  /// after rank, `row_start` (size ranks + 1) the first row of each, and the row structure's
  /// blocks do not straddle two ranks, so that the agglomerates stay within a rank (the parallel
  /// variant of Table 4.5) and every coarse level's rows are rank after rank too. The hierarchy
  /// and its coarse operators are the same on every rank (each has the whole matrix); in a cycle
  /// each rank smooths (Gauss-Seidel on its rows with its neighbours' values of the last
  /// exchange: hybrid Gauss-Seidel, as hypre's), restricts and prolongates its own rows, and the
  /// ranks exchange a level's values after each change; levels of at most `replicated_rows` rows
  /// run alike on every rank, without exchanges. b then needs only this rank's rows, and x comes
  /// back complete on every rank. Empty row_start: serial. The ILU(0) smoother is serial only
  /// (setup() throws std::invalid_argument).
  void set_distribution(std::vector<int> row_start, int rank, int replicated_rows = 2000);

  /// Levels in the hierarchy (1: A is solved directly); rows of a level.
  int levels() const { return static_cast<int>(levels_.size()); }
  int rows(int level) const;
  /// Stored entries of all levels over those of A (the operator complexity).
  double operator_complexity() const;
  /// The agglomerate of each row of `level` in the next coarser level (for tests and plots).
  const std::vector<int>& coarse_of(int level) const { return levels_.at(level).coarse_of; }
  /// The operator of level >= 1.
  const CsrMatrix& coarse_matrix(int level) const { return levels_.at(level).a; }

 private:
  struct Level {
    CsrMatrix a;                 // level >= 1: the Galerkin operator (level 0 uses the caller's A)
    std::vector<int> coarse_of;  // per row: its row in the next level (all levels but the last)
    std::vector<int> galerkin;   // per stored entry: the entry of the next level it adds to
    std::vector<int> diagonal;   // position of a_ii
    Vector inverse_diagonal, x, b, r;
    Ilu0 ilu;
    std::vector<int> rank_start;  // distributed: each rank's first row (size ranks + 1)
    // Distributed, the levels smoothed rank by rank: the rows of this level as a distribution
    // and the exchange of the other ranks' rows that this rank's rows couple to.
    std::shared_ptr<const parallel::RowDistribution> rows;
    std::shared_ptr<const parallel::HaloExchange> halo;
  };
  const CsrMatrix& matrix(int level) const { return level == 0 ? *a0_ : levels_[level].a; }
  void build_hierarchy(const CsrMatrix& a);
  /// The values of level + 1 from those of `fine` (level's matrix): A_c = P^T A P.
  void galerkin(int level, const CsrMatrix& fine);
  bool prepare_level(int level);
  void smooth(int level, Eigen::Ref<const Vector> b, Eigen::Ref<Vector> x, int sweeps, bool forward);
  void cycle_at(int level, Eigen::Ref<const Vector> b, Eigen::Ref<Vector> x);
  /// Distributed: whether `level` is smoothed rank by rank; the exchange that gives every rank
  /// every rank's values of a level's vector, and the one that gives it those its rows couple to.
  bool split(int level) const { return !row_start_.empty() && level < first_replicated_; }
  void exchange(int level, Eigen::Ref<Vector> v) const;
  void exchange_halo(int level, Eigen::Ref<Vector> v) const;

  /// Row scales for the interpolation rows (1 elsewhere); false when none differs from 1.
  bool scale_interpolation_rows(const CsrMatrix& a);

  MultigridSettings settings_;
  RowStructure rows_;
  // The interpolation rows scaled to their block's couplings (D A, D diagonal): a fringe row is
  // 1 on the diagonal and weights off it, while the finite-volume rows around it scale with the
  // mesh, so an agglomerate summing both weighted the interpolation constraint by the mesh size
  // (the iterations on an overset cavity grew from 22 to 83 over 16x the cells). The cycles solve
  // D A x = D b, which has the same solution.
  CsrMatrix scaled_;
  Vector row_scale_, scaled_b_;
  bool scaled_rows_ = false;
  bool stale_ = true;
  std::vector<int> pattern_start_, pattern_column_;  // A's pattern when the hierarchy was built
  const CsrMatrix* a0_ = nullptr;
  std::vector<Level> levels_;
  Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> coarsest_;
  bool coarsest_direct_ = true;
  std::vector<int> row_start_;  // distributed: level 0's rank ranges
  int rank_ = 0;
  int replicated_rows_ = 2000;
  int first_replicated_ = 0;  // the first level every rank runs alike
  Vector full_b_;             // a replicated finest level's b, gathered
};

/// Method::multigrid: cycles of AgglomerationMultigrid until the tolerance of the settings
/// (one iteration is one cycle).
class MultigridSolver final : public LinearSolver {
 public:
  explicit MultigridSolver(const LinearSolverSettings& settings);
  SolveStats solve(const CsrMatrix& a, const Vector& b, Vector& x) override;
  std::string name() const override;
  void restart_setup() override { multigrid_.reset(); }
  void set_row_structure(const RowStructure& rows) override { multigrid_.set_row_structure(rows); }

 private:
  LinearSolverSettings settings_;
  AgglomerationMultigrid multigrid_;
  Vector r_;
};

/// "multigrid(V, gauss-seidel 1+1)": the cycle, smoother and sweeps, for names and logs.
std::string describe(const MultigridSettings& settings);

}  // namespace flapsim::cfd::linear
