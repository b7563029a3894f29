// Run by ctest under `mpirun -np 2` (tests/CMakeLists.txt, cfd_parallel.two_ranks): the halo
// exchange and the distributed linear solvers against the serial ones on the same systems. Every
// rank runs every test; a failure on either fails the job.
#include <gtest/gtest.h>

#include <numeric>

#include "../linear/model_matrices.hpp"
#include "flapsim/cfd/linear/krylov.hpp"
#include "flapsim/cfd/parallel/communicator.hpp"
#include "flapsim/cfd/parallel/halo_exchange.hpp"
#include "flapsim/cfd/parallel/row_distribution.hpp"
#include "flapsim/core/error.hpp"

namespace flapsim::cfd::linear {
namespace {

using parallel::RowDistribution;

// Cells of an nx x ny grid in two interleaved halves (odd rows on rank 1): a partition with
// many cut faces, so that every product crosses the ranks.
std::shared_ptr<const RowDistribution> striped(int nx, int ny) {
  std::vector<int> part(static_cast<std::size_t>(nx * ny));
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) part[static_cast<std::size_t>(i + nx * j)] = (j / 4) % 2;
  return std::make_shared<const RowDistribution>(part, 2, parallel::world_rank());
}

TEST(TwoRanks, RunUnderMpirunWithTwoRanks) { ASSERT_EQ(parallel::world_size(), 2); }

TEST(TwoRanks, HaloExchangeBringsEachCellItsOwnersValue) {
  const auto d = striped(8, 16);
  // The halo: every cell of the other rank.
  std::vector<int> halo;
  for (int c = 0; c < d->n_cells(); ++c)
    if (d->owner(c) != d->rank()) halo.push_back(c);
  const parallel::HaloExchange ex(*d, halo);
  const auto owned = d->owned_cells();
  std::vector<double> values(owned.size() + halo.size(), -1.0);
  for (std::size_t i = 0; i < owned.size(); ++i) values[i] = 10.0 * owned[i] + 0.5;
  ex.exchange(values);
  for (std::size_t i = 0; i < ex.halo_cells().size(); ++i)
    EXPECT_EQ(values[owned.size() + i], 10.0 * ex.halo_cells()[i] + 0.5);
}

TEST(TwoRanks, GatherGivesEveryRankTheWholeVectorInCellOrder) {
  const auto d = striped(8, 16);
  std::vector<double> mine;
  for (int c : d->owned_cells()) mine.push_back(3.0 * c);
  Vector x;
  d->gather(mine, x);
  ASSERT_EQ(x.size(), d->n_cells());
  for (int c = 0; c < d->n_cells(); ++c) EXPECT_EQ(x[c], 3.0 * c);
}

// The solution of a distributed solve against the serial KrylovSolver's (BiCGStab + ILU(0)), on a convection-
// diffusion matrix (non-symmetric) or the singular Neumann Laplacian of a pressure correction.
void expect_serial_solution(LinearSolverSettings settings, testing::Walls walls, double ux, int nx = 24) {
  const int ny = nx;
  const CsrMatrix a = testing::finite_volume_matrix(nx, ny, 1, walls, ux, 0.3 * ux);
  Vector b = Vector::LinSpaced(a.rows(), -1.0, 1.0);
  if (walls == testing::Walls::neumann) b.array() -= b.mean();  // a consistent right-hand side
  settings.relative_tolerance = 1e-10;
  settings.max_iterations = 1000;
  // The reference: serial BiCGStab + ILU(0) to the same tolerance (the solution, not the path).
  LinearSolverSettings reference = settings;
  reference.method = Method::bicgstab;
  reference.preconditioner = Preconditioner::ilu0;
  KrylovSolver serial(reference);
  Vector x_serial = Vector::Zero(a.rows());
  ASSERT_TRUE(serial.solve(a, b, x_serial).converged);
  auto solver = make_linear_solver(settings, true);
  solver->set_distribution(striped(nx, ny));
  Vector x = Vector::Zero(a.rows());
  const SolveStats st = solver->solve(a, b, x);
  EXPECT_TRUE(st.converged) << solver->name() << ": " << st.final_residual;
  EXPECT_LE(st.final_residual, 1e-10 * st.initial_residual);
  Vector diff = x - x_serial;
  if (walls == testing::Walls::neumann) diff.array() -= diff.mean();  // defined up to a constant
  EXPECT_LT(diff.norm(), 1e-7 * x_serial.norm()) << solver->name();
  // Every rank holds the same whole solution.
  const double sum = x.sum();
  EXPECT_EQ(parallel::all_sum(sum), 2.0 * sum);
}

LinearSolverSettings settings(Method m, Preconditioner p) {
  LinearSolverSettings s;
  s.method = m;
  s.preconditioner = p;
  return s;
}

TEST(TwoRanks, BlockJacobiIlu0BicgstabGivesTheSerialSolution) {
  expect_serial_solution(settings(Method::bicgstab, Preconditioner::ilu0), testing::Walls::dirichlet, 2.0);
}

// 120 x 120: the two finest levels (14 400 and about 3 600 rows) are smoothed rank by rank with
// exchanges, the coarser ones run alike on both ranks.
TEST(TwoRanks, DistributedMultigridBicgstabGivesTheSerialSolutionOfASingularSystem) {
  expect_serial_solution(settings(Method::bicgstab, Preconditioner::multigrid), testing::Walls::neumann, 0.0, 120);
  expect_serial_solution(settings(Method::bicgstab, Preconditioner::multigrid), testing::Walls::outlet, 1.0, 120);
}

// The distributed cycles converge like the serial ones: the coarse operators couple the ranks.
TEST(TwoRanks, DistributedMultigridTakesAboutTheSerialIterations) {
  const int n = 120;
  const CsrMatrix a = testing::finite_volume_matrix(n, n, 1, testing::Walls::outlet);
  const Vector b = Vector::LinSpaced(a.rows(), -1.0, 1.0);
  LinearSolverSettings s = settings(Method::bicgstab, Preconditioner::multigrid);
  s.relative_tolerance = 1e-8;
  KrylovSolver serial(s);
  Vector x = Vector::Zero(a.rows());
  const int serial_iterations = serial.solve(a, b, x).iterations;
  auto distributed = make_linear_solver(s, true);
  distributed->set_distribution(striped(n, n));
  x.setZero();
  const SolveStats st = distributed->solve(a, b, x);
  EXPECT_TRUE(st.converged);
  EXPECT_LE(st.iterations, serial_iterations + 3) << serial_iterations;
}

TEST(TwoRanks, JacobiAndUnpreconditionedBicgstabGiveTheSerialSolution) {
  expect_serial_solution(settings(Method::bicgstab, Preconditioner::jacobi), testing::Walls::outlet, 1.0);
  expect_serial_solution(settings(Method::bicgstab, Preconditioner::none), testing::Walls::outlet, 1.0);
}

TEST(TwoRanks, HypreBoomerAmgAndIluOnParCsrRowsGiveTheSerialSolution) {
  expect_serial_solution(settings(Method::bicgstab, Preconditioner::amg), testing::Walls::outlet, 0.0);
  expect_serial_solution(settings(Method::gmres, Preconditioner::ilu0), testing::Walls::dirichlet, 2.0);
}

TEST(TwoRanks, SerialOnlySolversAreRefusedWithTheAlternative) {
  EXPECT_THROW(make_linear_solver(settings(Method::multigrid, Preconditioner::none), true), ConfigError);
  EXPECT_THROW(make_linear_solver(settings(Method::gmres, Preconditioner::multigrid), true), ConfigError);
  KrylovSolver serial(settings(Method::bicgstab, Preconditioner::ilu0));
  EXPECT_THROW(serial.set_distribution(striped(8, 8)), ConfigError);
}

}  // namespace
}  // namespace flapsim::cfd::linear
