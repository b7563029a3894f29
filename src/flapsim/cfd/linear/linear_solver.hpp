#pragma once
/// @file
/// Sparse linear systems of the finite-volume solver (spec/cfd.md §5.1, §6): CSR matrices and a
/// solver interface, so that each equation (momentum, pressure correction) picks its backend
/// (Krylov with ILU(0)/Jacobi, hypre BoomerAMG, later the in-house overset multigrid).
#include <memory>
#include <string>
#include <string_view>

#include <Eigen/Sparse>

namespace flapsim::cfd::linear {

/// Compressed sparse row matrix (Eigen's row-major storage is CSR: outerIndexPtr = row starts,
/// innerIndexPtr = column indices, valuePtr = values). Rows are cells; the pattern is fixed per
/// mesh and the assembly writes values in place.
using CsrMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor, int>;
using Vector = Eigen::VectorXd;

/// Krylov method or stand-alone multigrid.
enum class Method { bicgstab, gmres, amg };
/// Preconditioner of a Krylov method (ignored by Method::amg).
enum class Preconditioner { none, jacobi, ilu0, amg };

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
};

/// The backend for the settings. Throws ConfigError for a combination that does not exist
/// (e.g. amg with a preconditioner other than none/amg), a negative or non-finite tolerance,
/// negative max_iterations or (GMRES) a restart below 1. Backends: KrylovSolver (krylov.hpp) for
/// bicgstab/gmres with none/jacobi/ilu0, HypreSolver (hypre_amg.hpp) for amg and for
/// bicgstab/gmres preconditioned by amg (hypre's own BiCGSTAB/GMRES).
std::unique_ptr<LinearSolver> make_linear_solver(const LinearSolverSettings& settings);

/// Parses "bicgstab", "gmres", "amg" / "none", "jacobi", "ilu0", "amg"; throws ConfigError naming
/// `where` for anything else.
Method parse_method(std::string_view text, std::string_view where);
Preconditioner parse_preconditioner(std::string_view text, std::string_view where);

/// The names parse_method / parse_preconditioner accept ("bicgstab", "ilu0", ...).
std::string_view to_string(Method method);
std::string_view to_string(Preconditioner preconditioner);

}  // namespace flapsim::cfd::linear
