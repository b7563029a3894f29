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
  HYPRE_Solver amg = nullptr, krylov = nullptr;
  bool krylov_is_gmres = false;  // which Destroy krylov needs
  std::vector<int> row_start, column;
  std::vector<HYPRE_BigInt> rows;  // 0 .. n-1: the row numbers SetValues/GetValues want
  std::vector<HYPRE_Int> row_sizes, zeros;
  Vector r, x0;
  int solves_on_setup = 0;  // solves since the last hierarchy was built (0: none built yet)

  ~Impl() {
    if (hypre_usable()) release();
  }

  void release() {
    if (krylov != nullptr) {
      if (krylov_is_gmres)
        HYPRE_ParCSRGMRESDestroy(krylov);
      else
        HYPRE_ParCSRBiCGSTABDestroy(krylov);
    }
    if (amg != nullptr) HYPRE_BoomerAMGDestroy(amg);
    if (solution != nullptr) HYPRE_IJVectorDestroy(solution);
    if (rhs != nullptr) HYPRE_IJVectorDestroy(rhs);
    if (matrix != nullptr) HYPRE_IJMatrixDestroy(matrix);
    krylov = amg = nullptr;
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

  // New hypre objects for the pattern of A (sized exactly: one rank, no off-diagonal block).
  void create(const CsrMatrix& a, const LinearSolverSettings& settings) {
    release();
    const int n = static_cast<int>(a.rows());
    const int* start = a.outerIndexPtr();
    rows.resize(static_cast<std::size_t>(n));
    std::iota(rows.begin(), rows.end(), 0);
    row_sizes.resize(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) row_sizes[static_cast<std::size_t>(i)] = start[i + 1] - start[i];
    zeros.assign(static_cast<std::size_t>(n), 0);
    check(HYPRE_IJMatrixCreate(MPI_COMM_WORLD, 0, n - 1, 0, n - 1, &matrix), "IJMatrixCreate");
    check(HYPRE_IJMatrixSetObjectType(matrix, HYPRE_PARCSR), "IJMatrixSetObjectType");
    check(HYPRE_IJMatrixSetDiagOffdSizes(matrix, row_sizes.data(), zeros.data()),
          "IJMatrixSetDiagOffdSizes");
    for (HYPRE_IJVector* v : {&rhs, &solution}) {
      check(HYPRE_IJVectorCreate(MPI_COMM_WORLD, 0, n - 1, v), "IJVectorCreate");
      check(HYPRE_IJVectorSetObjectType(*v, HYPRE_PARCSR), "IJVectorSetObjectType");
    }
    check(HYPRE_BoomerAMGCreate(&amg), "BoomerAMGCreate");
    configure_boomeramg(amg);
    krylov_is_gmres = settings.method == Method::gmres;
    if (settings.method == Method::amg) {
      remember_pattern(a);
      return;
    }
    // One V-cycle per preconditioner application.
    HYPRE_BoomerAMGSetTol(amg, 0.0);
    HYPRE_BoomerAMGSetMaxIter(amg, 1);
    if (krylov_is_gmres) {
      check(HYPRE_ParCSRGMRESCreate(MPI_COMM_WORLD, &krylov), "ParCSRGMRESCreate");
      HYPRE_ParCSRGMRESSetKDim(krylov, settings.restart);
      HYPRE_ParCSRGMRESSetPrintLevel(krylov, 0);
      HYPRE_ParCSRGMRESSetLogging(krylov, 0);
      HYPRE_ParCSRGMRESSetPrecond(krylov, HYPRE_BoomerAMGSolve, HYPRE_BoomerAMGSetup, amg);
    } else {
      check(HYPRE_ParCSRBiCGSTABCreate(MPI_COMM_WORLD, &krylov), "ParCSRBiCGSTABCreate");
      HYPRE_ParCSRBiCGSTABSetPrintLevel(krylov, 0);
      HYPRE_ParCSRBiCGSTABSetLogging(krylov, 0);
      HYPRE_ParCSRBiCGSTABSetPrecond(krylov, HYPRE_BoomerAMGSolve, HYPRE_BoomerAMGSetup, amg);
    }
    remember_pattern(a);
  }

  // Recorded last, so that a create() that threw is redone by the next solve.
  void remember_pattern(const CsrMatrix& a) {
    row_start.assign(a.outerIndexPtr(), a.outerIndexPtr() + a.rows() + 1);
    column.assign(a.innerIndexPtr(), a.innerIndexPtr() + a.nonZeros());
  }

  // Values of A, b and x0 into the hypre objects. Initialize on an assembled IJ object reopens
  // it for new values on the same pattern (HYPRE_IJ_mv.h), so nothing is reallocated.
  void upload(const CsrMatrix& a, const Vector& b, const Vector& x) {
    const int n = static_cast<int>(a.rows());
    check(HYPRE_IJMatrixInitialize(matrix), "IJMatrixInitialize");
    check(HYPRE_IJMatrixSetValues(matrix, n, row_sizes.data(), rows.data(), a.innerIndexPtr(),
                                  a.valuePtr()),
          "IJMatrixSetValues");
    check(HYPRE_IJMatrixAssemble(matrix), "IJMatrixAssemble");
    for (auto [v, values] : {std::pair{rhs, &b}, std::pair{solution, &x}}) {
      check(HYPRE_IJVectorInitialize(v), "IJVectorInitialize");
      check(HYPRE_IJVectorSetValues(v, n, rows.data(), values->data()), "IJVectorSetValues");
      check(HYPRE_IJVectorAssemble(v), "IJVectorAssemble");
    }
  }
};

HypreSolver::HypreSolver(const LinearSolverSettings& settings)
    : settings_(settings), impl_(std::make_unique<Impl>()) {
  const bool amg_alone =
      settings.method == Method::amg && (settings.preconditioner == Preconditioner::none ||
                                         settings.preconditioner == Preconditioner::amg);
  const bool amg_preconditioned =
      settings.method != Method::amg && settings.preconditioner == Preconditioner::amg;
  if (!amg_alone && !amg_preconditioned)
    throw ConfigError(
        fmt::format("hypre solver: method {} with preconditioner {} (amg takes none "
                    "or amg; bicgstab and gmres take amg here)",
                    to_string(settings.method), to_string(settings.preconditioner)));
  if (settings.method == Method::gmres && settings.restart < 1)
    throw ConfigError(
        fmt::format("GMRES restart length {} (must be at least 1)", settings.restart));
}

HypreSolver::~HypreSolver() = default;

void HypreSolver::restart_setup() { impl_->solves_on_setup = 0; }

std::string HypreSolver::name() const {
  if (settings_.method == Method::amg) return "boomeramg";
  return fmt::format("{}+boomeramg", to_string(settings_.method));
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
  const SolveStart start = start_solve(settings_, a, b, x, m.r);
  SolveStats stats = start.stats;
  // A finite ||b - A x0|| also means finite A and b (NaN or Inf anywhere in them reaches r0).
  if (start.finished) return stats;
  stats.final_residual = stats.initial_residual;

  ensure_mpi();
  int ranks = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  // Every rank would claim rows 0..n-1 of one distributed matrix: wrong answers, not an error.
  if (ranks != 1)
    throw Error(fmt::format("hypre solver: serial (one rank), started on {} MPI ranks", ranks));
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
    HYPRE_BoomerAMGSetTol(m.amg, start.target / b.norm());
    HYPRE_BoomerAMGSetMaxIter(m.amg, max_iterations);
    HYPRE_BoomerAMGSetup(m.amg, parcsr, par_b, par_x);  // setup_reuse is refused for AMG alone
    HYPRE_BoomerAMGSolve(m.amg, parcsr, par_b, par_x);
    HYPRE_BoomerAMGGetNumIterations(m.amg, &iterations);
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
  check(HYPRE_IJVectorGetValues(m.solution, static_cast<HYPRE_Int>(b.size()), m.rows.data(),
                                x.data()),
        "IJVectorGetValues");
  stats.iterations = iterations;
  stats.final_residual = residual_norm(a, b, x, m.r);
  if (!std::isfinite(stats.final_residual)) {
    // A breakdown that produced NaN/Inf: hand back the guess rather than a poisoned field.
    x = m.x0;
    stats.final_residual = stats.initial_residual;
  }
  stats.converged = stats.final_residual <= start.target;
  return stats;
}

}  // namespace flapsim::cfd::linear
