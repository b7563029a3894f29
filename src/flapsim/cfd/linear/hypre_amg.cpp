#include "flapsim/cfd/linear/hypre_amg.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <type_traits>
#include <vector>

#include <HYPRE.h>
#include <HYPRE_IJ_mv.h>
#include <HYPRE_krylov.h>
#include <HYPRE_parcsr_ls.h>
#include <fmt/format.h>
#include <mpi.h>

#include "flapsim/cfd/linear/mpi_environment.hpp"
#include "flapsim/cfd/parallel/row_distribution.hpp"
#include "flapsim/cfd/linear/solve_start.hpp"
#include "flapsim/core/error.hpp"

// Eigen's CSR arrays go to hypre as they are: Debian's hypre has 32-bit HYPRE_Int and
// HYPRE_BigInt (no --enable-bigint/mixedint) and double HYPRE_Real.
static_assert(std::is_same_v<HYPRE_Int, int> && std::is_same_v<HYPRE_BigInt, int>);
static_assert(std::is_same_v<HYPRE_Real, double>);

namespace flapsim::cfd::linear {

namespace {

// BoomerAMG for finite-volume pressure-correction matrices: diagonally dominant, M-matrix-like,
// non-symmetric where upwinding/non-orthogonal corrections enter, 2D or 3D, possibly singular
// (pure Neumann). The usual hypre recommendations for such problems:
constexpr HYPRE_Int coarsen_hmis = 10;        // HMIS: low complexity, as good as Falgout serially
constexpr HYPRE_Int interp_extended_i = 6;    // extended+i: the interpolation to pair with HMIS
constexpr HYPRE_Int interp_max_elements = 4;  // truncation of P keeps the operator complexity low
// Aggressive coarsening (multipass interpolation) on the first level: on the 48^3 channel of
// bench_linear.cpp it nearly halves BoomerAMG alone (about 450 -> 250 ms CPU) and BiCGSTAB +
// BoomerAMG (480 -> 220 ms), at about +35% for BoomerAMG alone on the 128^2 and 256^2 grids (28
// cheaper cycles instead of 8; little change as a preconditioner). 3D meshes are the large ones.
// Strength threshold 0.25 (hypre's 2D value): its 3D value 0.5 was within the noise of the
// measurements (2 shared cores, +-25%).
constexpr double strong_threshold = 0.25;
constexpr HYPRE_Int aggressive_levels = 1;
// Hybrid Gauss-Seidel (serially plain Gauss-Seidel): forward going down, backward coming up, so
// that the V-cycle is symmetric for symmetric A. On the coarsest level (normally at most 9 rows)
// one symmetric Gauss-Seidel sweep instead of hypre's default Gaussian elimination: for a singular
// (pure-Neumann) matrix the elimination divides by a round-off pivot and adds a huge constant
// to the solution (a mean of 2032 against an RMS of 3.9 for the 16^3 box of the tests), while
// the iteration counts of the regular test problems are the same either way.
constexpr HYPRE_Int relax_gs_forward = 3;
constexpr HYPRE_Int relax_gs_backward = 4;
constexpr HYPRE_Int relax_symmetric_gs = 6;

void check(HYPRE_Int code, const char* what) {
  if (code == 0) return;
  HYPRE_ClearAllErrors();
  throw Error(fmt::format("hypre: {} failed (error {})", what, code));
}

// hypre objects cannot be destroyed once MPI is finalised (a solver that outlives the atexit
// handler of ensure_mpi(), e.g. a static one); the process is ending, so they are left.
bool hypre_usable() {
  int initialised = 0, finalised = 0;
  MPI_Initialized(&initialised);
  MPI_Finalized(&finalised);
  return initialised && !finalised;
}

void configure_boomeramg(HYPRE_Solver amg) {
  HYPRE_BoomerAMGSetPrintLevel(amg, 0);
  HYPRE_BoomerAMGSetLogging(amg, 0);
  HYPRE_BoomerAMGSetCoarsenType(amg, coarsen_hmis);
  HYPRE_BoomerAMGSetInterpType(amg, interp_extended_i);
  HYPRE_BoomerAMGSetPMaxElmts(amg, interp_max_elements);
  HYPRE_BoomerAMGSetStrongThreshold(amg, strong_threshold);
  HYPRE_BoomerAMGSetAggNumLevels(amg, aggressive_levels);
  HYPRE_BoomerAMGSetCycleRelaxType(amg, relax_gs_forward, 1);
  HYPRE_BoomerAMGSetCycleRelaxType(amg, relax_gs_backward, 2);
  HYPRE_BoomerAMGSetCycleRelaxType(amg, relax_symmetric_gs, 3);
  HYPRE_BoomerAMGSetNumSweeps(amg, 1);
  HYPRE_BoomerAMGSetMaxLevels(amg, 25);
}

}  // namespace

struct HypreSolver::Impl {
  // The system as hypre holds it, for the pattern in row_start/column.
  HYPRE_IJMatrix matrix = nullptr;
  HYPRE_IJVector rhs = nullptr, solution = nullptr;
  HYPRE_Solver preconditioner = nullptr, krylov = nullptr;
  Preconditioner preconditioner_type = Preconditioner::none;  // which Destroy it needs
  bool krylov_is_gmres = false;  // which Destroy krylov needs
  std::vector<int> row_start, column;
  // This rank's rows: their global numbers (the row distribution's; serially 0 .. n-1), their
  // lengths and, in a parallel run, their cells, their columns in global numbers and the
  // staging buffers of their values.
  std::vector<HYPRE_BigInt> rows;
  std::vector<HYPRE_Int> row_sizes;
  std::vector<int> owned;
  std::vector<HYPRE_BigInt> global_columns;
  std::vector<double> values, local_b, local_x;
  std::shared_ptr<const parallel::RowDistribution> distribution;
  Vector r, x0;
  int solves_on_setup = 0;  // solves since the last hierarchy was built (0: none built yet)

  ~Impl() {
    if (hypre_usable()) release();
  }

  bool distributed() const { return distribution != nullptr && distribution->ranks() > 1; }

  void release() {
    if (krylov != nullptr) {
      if (krylov_is_gmres)
        HYPRE_ParCSRGMRESDestroy(krylov);
      else
        HYPRE_ParCSRBiCGSTABDestroy(krylov);
    }
    if (preconditioner != nullptr) {
      if (preconditioner_type == Preconditioner::ilu0)
        HYPRE_ILUDestroy(preconditioner);
      else
        HYPRE_BoomerAMGDestroy(preconditioner);
    }
    if (solution != nullptr) HYPRE_IJVectorDestroy(solution);
    if (rhs != nullptr) HYPRE_IJVectorDestroy(rhs);
    if (matrix != nullptr) HYPRE_IJMatrixDestroy(matrix);
    krylov = preconditioner = nullptr;
    solves_on_setup = 0;
    solution = rhs = nullptr;
    matrix = nullptr;
    row_start.clear();
    column.clear();
  }

  bool same_pattern(const CsrMatrix& a) const {
    return matrix != nullptr && static_cast<std::size_t>(a.rows()) + 1 == row_start.size() &&
           static_cast<std::size_t>(a.nonZeros()) == column.size() &&
           std::equal(row_start.begin(), row_start.end(), a.outerIndexPtr()) &&
           std::equal(column.begin(), column.end(), a.innerIndexPtr());
  }

  // This rank's rows of A: all of them serially; in a parallel run the distribution's, with
  // their columns renumbered to global rows. Returns the first and last global row.
  std::pair<int, int> claim_rows(const CsrMatrix& a, std::vector<HYPRE_Int>& diagonal_sizes,
                                 std::vector<HYPRE_Int>& off_diagonal_sizes) {
    const int* start = a.outerIndexPtr();
    if (!distributed()) {
      const int n = static_cast<int>(a.rows());
      rows.resize(static_cast<std::size_t>(n));
      std::iota(rows.begin(), rows.end(), 0);
      row_sizes.resize(static_cast<std::size_t>(n));
      for (int i = 0; i < n; ++i) row_sizes[static_cast<std::size_t>(i)] = start[i + 1] - start[i];
      diagonal_sizes = row_sizes;
      off_diagonal_sizes.assign(static_cast<std::size_t>(n), 0);
      return {0, n - 1};
    }
    const parallel::RowDistribution& d = *distribution;
    if (d.n_cells() != a.rows())
      throw Error(fmt::format("hypre solver: a row distribution of {} rows for a matrix of {}", d.n_cells(), a.rows()));
    const auto span = d.owned_cells();
    owned.assign(span.begin(), span.end());
    const int lo = d.row_start()[static_cast<std::size_t>(d.rank())];
    const int hi = d.row_start()[static_cast<std::size_t>(d.rank()) + 1] - 1;
    const auto& global = d.global_of_cell();
    rows.resize(owned.size());
    row_sizes.resize(owned.size());
    diagonal_sizes.assign(owned.size(), 0);
    off_diagonal_sizes.assign(owned.size(), 0);
    global_columns.clear();
    for (std::size_t i = 0; i < owned.size(); ++i) {
      const int c = owned[i];
      rows[i] = lo + static_cast<int>(i);
      row_sizes[i] = start[c + 1] - start[c];
      for (int k = start[c]; k < start[c + 1]; ++k) {
        const int g = global[static_cast<std::size_t>(a.innerIndexPtr()[k])];
        global_columns.push_back(g);
        ++(g >= lo && g <= hi ? diagonal_sizes[i] : off_diagonal_sizes[i]);
      }
    }
    values.resize(global_columns.size());
    local_b.resize(owned.size());
    local_x.resize(owned.size());
    return {lo, hi};
  }

  // New hypre objects for the pattern of A (sized exactly: the diagonal and off-diagonal
  // blocks of this rank's rows).
  void create(const CsrMatrix& a, const LinearSolverSettings& settings) {
    release();
    std::vector<HYPRE_Int> diagonal_sizes, off_diagonal_sizes;
    const auto [lo, hi] = claim_rows(a, diagonal_sizes, off_diagonal_sizes);
    check(HYPRE_IJMatrixCreate(MPI_COMM_WORLD, lo, hi, lo, hi, &matrix), "IJMatrixCreate");
    check(HYPRE_IJMatrixSetObjectType(matrix, HYPRE_PARCSR), "IJMatrixSetObjectType");
    check(HYPRE_IJMatrixSetDiagOffdSizes(matrix, diagonal_sizes.data(), off_diagonal_sizes.data()),
          "IJMatrixSetDiagOffdSizes");
    for (HYPRE_IJVector* v : {&rhs, &solution}) {
      check(HYPRE_IJVectorCreate(MPI_COMM_WORLD, lo, hi, v), "IJVectorCreate");
      check(HYPRE_IJVectorSetObjectType(*v, HYPRE_PARCSR), "IJVectorSetObjectType");
    }
    krylov_is_gmres = settings.method == Method::gmres;
    preconditioner_type = settings.method == Method::amg ? Preconditioner::amg : settings.preconditioner;
    if (preconditioner_type == Preconditioner::amg) {
      check(HYPRE_BoomerAMGCreate(&preconditioner), "BoomerAMGCreate");
      configure_boomeramg(preconditioner);
    } else if (preconditioner_type == Preconditioner::ilu0) {
      // Block-Jacobi across the ranks with ILU(0) on each rank's diagonal block (serially: ILU(0)).
      check(HYPRE_ILUCreate(&preconditioner), "ILUCreate");
      HYPRE_ILUSetType(preconditioner, 0);
      HYPRE_ILUSetLevelOfFill(preconditioner, 0);
      HYPRE_ILUSetLocalReordering(preconditioner, 0);  // the cells' order, as the serial ILU(0)
      HYPRE_ILUSetMaxIter(preconditioner, 1);
      HYPRE_ILUSetTol(preconditioner, 0.0);
      HYPRE_ILUSetPrintLevel(preconditioner, 0);
    }
    if (settings.method == Method::amg) {
      remember_pattern(a);
      return;
    }
    if (preconditioner_type == Preconditioner::amg) {
      // One V-cycle per preconditioner application.
      HYPRE_BoomerAMGSetTol(preconditioner, 0.0);
      HYPRE_BoomerAMGSetMaxIter(preconditioner, 1);
    }
    HYPRE_PtrToParSolverFcn solve = nullptr, setup = nullptr;
    switch (preconditioner_type) {
      case Preconditioner::amg: solve = HYPRE_BoomerAMGSolve, setup = HYPRE_BoomerAMGSetup; break;
      case Preconditioner::ilu0: solve = HYPRE_ILUSolve, setup = HYPRE_ILUSetup; break;
      case Preconditioner::jacobi: solve = HYPRE_ParCSRDiagScale, setup = HYPRE_ParCSRDiagScaleSetup; break;
      default: break;
    }
    if (krylov_is_gmres) {
      check(HYPRE_ParCSRGMRESCreate(MPI_COMM_WORLD, &krylov), "ParCSRGMRESCreate");
      HYPRE_ParCSRGMRESSetKDim(krylov, settings.restart);
      HYPRE_ParCSRGMRESSetPrintLevel(krylov, 0);
      HYPRE_ParCSRGMRESSetLogging(krylov, 0);
      if (solve != nullptr) HYPRE_ParCSRGMRESSetPrecond(krylov, solve, setup, preconditioner);
    } else {
      check(HYPRE_ParCSRBiCGSTABCreate(MPI_COMM_WORLD, &krylov), "ParCSRBiCGSTABCreate");
      HYPRE_ParCSRBiCGSTABSetPrintLevel(krylov, 0);
      HYPRE_ParCSRBiCGSTABSetLogging(krylov, 0);
      if (solve != nullptr) HYPRE_ParCSRBiCGSTABSetPrecond(krylov, solve, setup, preconditioner);
    }
    remember_pattern(a);
  }

  // Recorded last, so that a create() that threw is redone by the next solve.
  void remember_pattern(const CsrMatrix& a) {
    row_start.assign(a.outerIndexPtr(), a.outerIndexPtr() + a.rows() + 1);
    column.assign(a.innerIndexPtr(), a.innerIndexPtr() + a.nonZeros());
  }

  // Values of this rank's rows of A, b and x0 into the hypre objects. Initialize on an
  // assembled IJ object reopens it for new values on the same pattern (HYPRE_IJ_mv.h), so
  // nothing is reallocated.
  void upload(const CsrMatrix& a, const Vector& b, const Vector& x) {
    const int n = static_cast<int>(rows.size());
    const double* b_values = b.data();
    const double* x_values = x.data();
    const double* a_values = a.valuePtr();
    const HYPRE_BigInt* columns = a.innerIndexPtr();
    if (distributed()) {
      const int* start = a.outerIndexPtr();
      std::size_t j = 0;
      for (std::size_t i = 0; i < owned.size(); ++i) {
        const int c = owned[i];
        for (int k = start[c]; k < start[c + 1]; ++k) values[j++] = a.valuePtr()[k];
        local_b[i] = b[c];
        local_x[i] = x[c];
      }
      b_values = local_b.data(), x_values = local_x.data(), a_values = values.data();
      columns = global_columns.data();
    }
    check(HYPRE_IJMatrixInitialize(matrix), "IJMatrixInitialize");
    check(HYPRE_IJMatrixSetValues(matrix, n, row_sizes.data(), rows.data(), columns, a_values),
          "IJMatrixSetValues");
    check(HYPRE_IJMatrixAssemble(matrix), "IJMatrixAssemble");
    for (auto [v, v_values] : {std::pair{rhs, b_values}, std::pair{solution, x_values}}) {
      check(HYPRE_IJVectorInitialize(v), "IJVectorInitialize");
      check(HYPRE_IJVectorSetValues(v, n, rows.data(), v_values), "IJVectorSetValues");
      check(HYPRE_IJVectorAssemble(v), "IJVectorAssemble");
    }
  }

  // The solution: this rank's rows straight into x (serial), or every rank's rows gathered
  // into x on every rank.
  void download(Vector& x) {
    const int n = static_cast<int>(rows.size());
    if (!distributed()) {
      check(HYPRE_IJVectorGetValues(solution, n, rows.data(), x.data()), "IJVectorGetValues");
      return;
    }
    check(HYPRE_IJVectorGetValues(solution, n, rows.data(), local_x.data()), "IJVectorGetValues");
    distribution->gather(local_x, x);
  }
};

HypreSolver::HypreSolver(const LinearSolverSettings& settings)
    : settings_(settings), impl_(std::make_unique<Impl>()) {
  const bool amg_alone =
      settings.method == Method::amg && (settings.preconditioner == Preconditioner::none ||
                                         settings.preconditioner == Preconditioner::amg);
  const bool krylov = settings.method == Method::bicgstab || settings.method == Method::gmres;
  if (!amg_alone && !(krylov && settings.preconditioner != Preconditioner::multigrid))
    throw ConfigError(
        fmt::format("hypre solver: method {} with preconditioner {} (amg takes none "
                    "or amg; bicgstab and gmres take none, jacobi, ilu0 or amg here)",
                    to_string(settings.method), to_string(settings.preconditioner)));
  if (settings.method == Method::gmres && settings.restart < 1)
    throw ConfigError(
        fmt::format("GMRES restart length {} (must be at least 1)", settings.restart));
}

HypreSolver::~HypreSolver() = default;

void HypreSolver::restart_setup() { impl_->solves_on_setup = 0; }

void HypreSolver::set_distribution(std::shared_ptr<const parallel::RowDistribution> rows) {
  if (rows == impl_->distribution) return;
  if (hypre_usable()) impl_->release();  // the rows of the next solve are other ones
  impl_->distribution = std::move(rows);
}

std::string HypreSolver::name() const {
  if (settings_.method == Method::amg) return "boomeramg";
  const Preconditioner p = settings_.preconditioner;
  return fmt::format("{}+{}", to_string(settings_.method),
                     p == Preconditioner::amg    ? "boomeramg"
                     : p == Preconditioner::ilu0 ? "ilu0(hypre, block-Jacobi)"
                     : p == Preconditioner::jacobi ? "jacobi(hypre)"
                                                  : "none(hypre)");
}

SolveStats HypreSolver::solve(const CsrMatrix& a_in, const Vector& b, Vector& x) {
  Impl& m = *impl_;
  // hypre reads CSR arrays directly; an uncompressed Eigen matrix has gaps in them.
  CsrMatrix compressed;
  const CsrMatrix* a_ptr = &a_in;
  if (!a_in.isCompressed()) {
    compressed = a_in;
    compressed.makeCompressed();
    a_ptr = &compressed;
  }
  const CsrMatrix& a = *a_ptr;
  // Distributed: the system is exact in each rank's own rows only (the flow solver assembles
  // those), so the norms are over them, summed over the ranks.
  const SolveStart start = m.distributed() ? start_distributed_solve(settings_, a, b, x, m.distribution->owned_cells())
                                           : start_solve(settings_, a, b, x, m.r);
  SolveStats stats = start.stats;
  // A finite ||b - A x0|| also means finite A and b (NaN or Inf anywhere in them reaches r0).
  if (start.finished) return stats;
  stats.final_residual = stats.initial_residual;

  ensure_mpi();
  int ranks = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  // Without a distribution every rank would claim rows 0..n-1 of one distributed matrix: wrong
  // answers, not an error.
  const int distributed_over = m.distribution != nullptr ? m.distribution->ranks() : 1;
  if (ranks != distributed_over)
    throw Error(fmt::format("hypre solver: rows distributed over {} rank(s), started on {} MPI ranks",
                            distributed_over, ranks));
  if (!m.same_pattern(a)) m.create(a, settings_);
  m.x0 = x;
  m.upload(a, b, x);
  HYPRE_ParCSRMatrix parcsr = nullptr;
  HYPRE_ParVector par_b = nullptr, par_x = nullptr;
  check(HYPRE_IJMatrixGetObject(m.matrix, reinterpret_cast<void**>(&parcsr)), "IJMatrixGetObject");
  check(HYPRE_IJVectorGetObject(m.rhs, reinterpret_cast<void**>(&par_b)), "IJVectorGetObject");
  check(HYPRE_IJVectorGetObject(m.solution, reinterpret_cast<void**>(&par_x)), "IJVectorGetObject");

  // Setup/solve error codes (no convergence, breakdown) are not exceptions: the recomputed
  // residual below decides.
  HYPRE_Int iterations = 0;
  const HYPRE_Int max_iterations = std::max(settings_.max_iterations, 0);
  // A new hierarchy for the first solve on a pattern and after every setup_reuse solves; the
  // Krylov objects keep pointers to the matrix object, whose values upload() replaced. (A
  // stand-alone BoomerAMGSolve on a re-uploaded matrix without a new setup returned x0
  // unchanged in the tests, so reuse is for the Krylov methods only.)
  const bool setup = m.solves_on_setup == 0 || m.solves_on_setup >= std::max(settings_.setup_reuse, 1);
  m.solves_on_setup = setup ? 1 : m.solves_on_setup + 1;
  if (settings_.method == Method::amg) {
    // BoomerAMG stops on ||r|| / ||b|| < tol (b != 0 here): tol = target / ||b||.
    HYPRE_BoomerAMGSetTol(m.preconditioner, start.target / b.norm());
    HYPRE_BoomerAMGSetMaxIter(m.preconditioner, max_iterations);
    HYPRE_BoomerAMGSetup(m.preconditioner, parcsr, par_b, par_x);  // setup_reuse is refused for AMG alone
    HYPRE_BoomerAMGSolve(m.preconditioner, parcsr, par_b, par_x);
    HYPRE_BoomerAMGGetNumIterations(m.preconditioner, &iterations);
  } else if (settings_.method == Method::gmres) {
    // hypre's Krylov methods stop on ||r|| <= max(a_tol, tol ||b||): tol 0, a_tol = target.
    HYPRE_ParCSRGMRESSetTol(m.krylov, 0.0);
    HYPRE_ParCSRGMRESSetAbsoluteTol(m.krylov, start.target);
    HYPRE_ParCSRGMRESSetMaxIter(m.krylov, max_iterations);
    if (setup) HYPRE_ParCSRGMRESSetup(m.krylov, parcsr, par_b, par_x);
    HYPRE_ParCSRGMRESSolve(m.krylov, parcsr, par_b, par_x);
    HYPRE_ParCSRGMRESGetNumIterations(m.krylov, &iterations);
  } else {
    HYPRE_ParCSRBiCGSTABSetTol(m.krylov, 0.0);
    HYPRE_ParCSRBiCGSTABSetAbsoluteTol(m.krylov, start.target);
    HYPRE_ParCSRBiCGSTABSetMaxIter(m.krylov, max_iterations);
    if (setup) HYPRE_ParCSRBiCGSTABSetup(m.krylov, parcsr, par_b, par_x);
    HYPRE_ParCSRBiCGSTABSolve(m.krylov, parcsr, par_b, par_x);
    HYPRE_ParCSRBiCGSTABGetNumIterations(m.krylov, &iterations);
  }
  HYPRE_ClearAllErrors();
  m.download(x);
  stats.iterations = iterations;
  stats.final_residual = m.distributed() ? distributed_residual_norm(a, b, x, m.distribution->owned_cells())
                                         : residual_norm(a, b, x, m.r);
  if (!std::isfinite(stats.final_residual)) {
    // A breakdown that produced NaN/Inf: hand back the guess rather than a poisoned field.
    x = m.x0;
    stats.final_residual = stats.initial_residual;
  }
  stats.converged = stats.final_residual <= start.target;
  return stats;
}

}  // namespace flapsim::cfd::linear
