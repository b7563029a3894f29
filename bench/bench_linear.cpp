// Pressure-correction solves of the finite-volume tier: the 2D/3D Laplacian of a channel (walls
// all round, a fixed-pressure outlet at x = max; cell-centred, 5-/7-point), as the SIMPLE loop
// solves it every outer iteration: values assembled, preconditioner/hierarchy rebuilt, solve
// from x0 = 0 to ||r|| <= 1e-6 ||b||. BoomerAMG (alone) against BiCGStab with ILU(0) and with
// Jacobi, and hypre's BiCGSTAB preconditioned by BoomerAMG. The timed solve includes the setup
// (ILU(0) factorisation, AMG hierarchy), because the values change with every assembly. The
// agglomeration multigrid (multigrid.hpp) is timed twice: with its agglomerates kept (a static
// assembly: only the Galerkin operators are recomputed, as in the flow solver) and agglomerated
// anew for every solve (the first solve after a moving overset step's assembly).
#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <tuple>

#include "flapsim/cfd/linear/linear_solver.hpp"
#include "model_matrices.hpp"

using namespace flapsim::cfd::linear;
using testing::Walls;

namespace {

struct Problem {
  CsrMatrix a;
  Vector b;
};

const Problem& problem(int nx, int ny, int nz) {
  static std::map<std::tuple<int, int, int>, Problem> cache;
  auto [it, inserted] = cache.try_emplace({nx, ny, nz});
  if (inserted) {
    it->second.a = testing::finite_volume_matrix(nx, ny, nz, Walls::outlet);
    it->second.b = testing::random_vector(it->second.a.rows(), 1);
  }
  return it->second;
}

void solve(benchmark::State& state, Method method, Preconditioner preconditioner,
           bool agglomerate_every_solve = false) {
  const int n = static_cast<int>(state.range(0));
  const int nz = static_cast<int>(state.range(1));
  const Problem& p = problem(n, n, nz);
  LinearSolverSettings settings;
  settings.method = method;
  settings.preconditioner = preconditioner;
  settings.relative_tolerance = 1e-6;
  settings.absolute_tolerance = 0.0;
  settings.max_iterations = 5000;
  auto solver = make_linear_solver(settings);
  Vector x = Vector::Zero(p.b.size());
  (void)solver->solve(p.a, p.b, x);  // first call: MPI/hypre start-up, pattern analysis
  SolveStats stats;
  for (auto _ : state) {
    x.setZero();
    if (agglomerate_every_solve) solver->restart_setup();
    stats = solver->solve(p.a, p.b, x);
    benchmark::DoNotOptimize(x.data());
  }
  state.counters["rows"] = static_cast<double>(p.a.rows());
  state.counters["iterations"] = stats.iterations;
  state.counters["converged"] = stats.converged ? 1 : 0;
  state.counters["rel_residual"] = stats.final_residual / stats.initial_residual;
  state.SetLabel(solver->name());
}

void sizes(benchmark::internal::Benchmark* b) {
  b->Args({128, 1})->Args({256, 1})->Args({48, 48})->Unit(benchmark::kMillisecond);
}

// The 1 M-unknown 3D Poisson system, for the AMG methods only.
void million(benchmark::internal::Benchmark* b) {
  b->Args({100, 100})->Unit(benchmark::kMillisecond)->Iterations(3);
}

}  // namespace

BENCHMARK_CAPTURE(solve, boomeramg, Method::amg, Preconditioner::none)->Apply(sizes);
BENCHMARK_CAPTURE(solve, bicgstab_ilu0, Method::bicgstab, Preconditioner::ilu0)->Apply(sizes);
BENCHMARK_CAPTURE(solve, bicgstab_jacobi, Method::bicgstab, Preconditioner::jacobi)->Apply(sizes);
// hypre's BiCGSTAB with one BoomerAMG V-cycle as preconditioner, for comparison.
BENCHMARK_CAPTURE(solve, bicgstab_boomeramg, Method::bicgstab, Preconditioner::amg)->Apply(sizes);

// The overset-aware agglomeration multigrid (W-cycle, Gauss-Seidel 1+1, over-correction 1.5).
BENCHMARK_CAPTURE(solve, bicgstab_multigrid, Method::bicgstab, Preconditioner::multigrid)->Apply(sizes);
BENCHMARK_CAPTURE(solve, bicgstab_multigrid_new_agglomerates, Method::bicgstab, Preconditioner::multigrid, true)
    ->Apply(sizes);
BENCHMARK_CAPTURE(solve, multigrid_alone, Method::multigrid, Preconditioner::none)->Apply(sizes);
BENCHMARK_CAPTURE(solve, boomeramg_1m, Method::amg, Preconditioner::none)->Apply(million);
BENCHMARK_CAPTURE(solve, bicgstab_boomeramg_1m, Method::bicgstab, Preconditioner::amg)->Apply(million);
BENCHMARK_CAPTURE(solve, bicgstab_multigrid_1m, Method::bicgstab, Preconditioner::multigrid)->Apply(million);
BENCHMARK_CAPTURE(solve, bicgstab_multigrid_new_agglomerates_1m, Method::bicgstab, Preconditioner::multigrid, true)
    ->Apply(million);

BENCHMARK_MAIN();
