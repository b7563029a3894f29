#pragma once
/// @file
/// Sparse linear systems of the finite-volume solver (spec/cfd.md §5.1, §6): CSR matrices and a
/// solver interface, so that each equation (momentum, pressure correction) picks its backend
/// (Krylov with ILU(0)/Jacobi, hypre BoomerAMG, the overset-aware agglomeration multigrid).
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Sparse>

namespace flapsim::cfd::parallel {
class RowDistribution;
}

namespace flapsim::cfd::linear {

/// Compressed sparse row matrix (Eigen's row-major storage is CSR: outerIndexPtr = row starts,
/// innerIndexPtr = column indices, valuePtr = values). Rows are cells; the pattern is fixed per
/// mesh and the assembly writes values in place.
using CsrMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor, int>;
using Vector = Eigen::VectorXd;

/// Krylov method or stand-alone multigrid (amg: hypre's BoomerAMG; multigrid: the overset-aware
/// agglomeration multigrid of spec/cfd.md §6, multigrid.hpp).
enum class Method { bicgstab, gmres, amg, multigrid };
/// Preconditioner of a Krylov method (ignored by Method::amg and Method::multigrid).
enum class Preconditioner { none, jacobi, ilu0, amg, multigrid };

/// Multigrid cycle: one coarse-grid correction per level (V) or two (W).
enum class Cycle { v, w };
/// Smoother of the agglomeration multigrid: Gauss-Seidel (forward before the coarse
/// correction, backward after it) or ILU(0) (x += (LU)^-1 (b - A x)).
enum class Smoother { gauss_seidel, ilu0 };

/// The agglomeration multigrid's settings (Table 4.4: groups of about 4 cells). Cycle, smoother
/// and correction are not given in the dissertation; the defaults are what converged fastest on
/// the Poisson and overset systems of tests/cfd/linear/test_multigrid.cpp (docs/performance.md):
/// the piecewise-constant prolongation of additive correction under-corrects smooth errors, which
/// a W-cycle and an over-correction make up (D. Braess, Computing 55 (1995) 379-393: a factor
/// of about 1.5-2 on the coarse correction).
struct MultigridSettings {
  Cycle cycle = Cycle::w;
  Smoother smoother = Smoother::gauss_seidel;
  int group_size = 4;     ///< cells per agglomerate (interpolation cells may enlarge it)
  int pre_sweeps = 1;     ///< smoothing sweeps before the coarse correction, per level
  int post_sweeps = 1;    ///< and after it
  int coarsest_rows = 64; ///< coarsen until a level has at most this many rows (then a direct solve)
  double correction_factor = 1.5;  ///< the coarse correction is added times this (1: plain)
  int max_levels = 25;
};

/// What the rows of a system are, for the agglomeration multigrid (spec/cfd.md §6, problems
/// P1/P2): the matrix alone cannot tell, because a hidden row holds only its diagonal and an
/// interpolation row holds weights into another block instead of its mesh neighbours.
struct RowStructure {
  /// Per row, the overset status of its cell: 0 hidden, 1 regular, 2 interpolation (fringe), as
  /// in fvm::OversetCoupling. Empty: every row regular.
  std::vector<std::uint8_t> status;
  /// Rows of block b are [block_start[b], block_start[b + 1]). Empty: one block.
  std::vector<int> block_start;
  bool operator==(const RowStructure&) const = default;
};

/// Settings of one equation's solver. Converged when ||b - A x||_2 <= max(relative_tolerance *
/// ||b - A x0||_2, absolute_tolerance).
struct LinearSolverSettings {
  Method method = Method::bicgstab;
  Preconditioner preconditioner = Preconditioner::ilu0;
  double relative_tolerance = 1e-6;
  double absolute_tolerance = 1e-15;
  int max_iterations = 500;
  int restart = 30;  ///< GMRES restart length
  /// hypre: solves that share one BoomerAMG hierarchy (1: a new one for every solve). Above 1,
  /// later solves on the same pattern keep the hierarchy built for the first one: the outer
  /// iterations of a time step change the pressure matrix little, and the setup is the larger
  /// part of a preconditioned solve. The Krylov method always uses the current matrix. Only for
  /// bicgstab/gmres with the amg preconditioner.
  int setup_reuse = 1;
  /// Method::multigrid and Preconditioner::multigrid.
  MultigridSettings multigrid;
};

/// What one solve did.
struct SolveStats {
  int iterations = 0;
  double initial_residual = 0.0;  ///< ||b - A x0||_2
  double final_residual = 0.0;    ///< ||b - A x||_2
  bool converged = false;
};

/// A linear solver backend. solve() may be called many times with matrices of the same or of a
/// new pattern; x holds the initial guess on entry and the solution on return (an x of another
/// size than b is taken as the zero guess). The final residual is always ||b - A x|| recomputed
/// for the returned x, and converged says whether that meets the tolerance (so it is false when
/// max_iterations ran out first, after a breakdown, and for NaN/Inf).
class LinearSolver {
 public:
  virtual ~LinearSolver() = default;
  virtual SolveStats solve(const CsrMatrix& a, const Vector& b, Vector& x) = 0;
  /// e.g. "bicgstab+ilu0", "boomeramg", for logs and summaries.
  virtual std::string name() const = 0;
  /// The next solve builds its preconditioner anew, as the first solve does (a solver that keeps
  /// one across solves, hypre with setup_reuse > 1): a saved and restored flow then repeats the
  /// same solves exactly.
  virtual void restart_setup() {}
  /// The rows' overset status and blocks, for a backend that coarsens by them (the agglomeration
  /// multigrid; the others ignore it). Holds for later solves until it is set again.
  virtual void set_row_structure(const RowStructure& /*rows*/) {}
  /// This rank's rows in a parallel run (parallel/row_distribution.hpp): the systems passed to
  /// solve() are then the whole system on every rank, equal on all, and each rank solves its
  /// own rows. The serial backends (KrylovSolver, MultigridSolver) throw ConfigError for a
  /// distribution over several ranks; null or one rank: serial again.
  virtual void set_distribution(std::shared_ptr<const parallel::RowDistribution> rows);
};

/// The backend for the settings. Throws ConfigError for a combination that does not exist
/// (e.g. amg with a preconditioner other than none/amg), a negative or non-finite tolerance,
/// negative max_iterations or (GMRES) a restart below 1. Backends: KrylovSolver (krylov.hpp) for
/// bicgstab/gmres with none/jacobi/ilu0/multigrid, HypreSolver (hypre_amg.hpp) for amg and for
/// bicgstab/gmres preconditioned by amg (hypre's own BiCGSTAB/GMRES), MultigridSolver
/// (multigrid.hpp) for multigrid. Multigrid settings out of range (group_size below 2, sweeps
/// below 0 or both 0, coarsest_rows below 1, max_levels below 1, a correction_factor outside
/// (0, 2]) are a ConfigError too.
///
/// `distributed`: the backend of a parallel run: DistributedKrylovSolver (distributed_krylov.hpp)
/// for bicgstab with none/jacobi/ilu0/multigrid (block-Jacobi: the serial preconditioner on each
/// rank's diagonal block), HypreSolver for amg and for gmres with none/jacobi/ilu0/amg; the
/// multigrid alone and gmres with the multigrid are then a ConfigError naming the alternatives.
std::unique_ptr<LinearSolver> make_linear_solver(const LinearSolverSettings& settings, bool distributed = false);

/// Parses "bicgstab", "gmres", "amg", "multigrid" / "none", "jacobi", "ilu0", "amg",
/// "multigrid" / "V", "W" / "gauss-seidel", "ilu0"; throws ConfigError naming `where` for anything
/// else.
Method parse_method(std::string_view text, std::string_view where);
Preconditioner parse_preconditioner(std::string_view text, std::string_view where);
Cycle parse_cycle(std::string_view text, std::string_view where);
Smoother parse_smoother(std::string_view text, std::string_view where);

/// The names the parsers accept ("bicgstab", "ilu0", "V", "gauss-seidel", ...).
std::string_view to_string(Method method);
std::string_view to_string(Preconditioner preconditioner);
std::string_view to_string(Cycle cycle);
std::string_view to_string(Smoother smoother);

}  // namespace flapsim::cfd::linear
