// Linear solvers of the finite-volume tier (spec/cfd.md §5.1, §6): every method x preconditioner
// (own BiCGStab/GMRES with none/Jacobi/ILU(0), hypre BiCGSTAB/GMRES + BoomerAMG, BoomerAMG
// alone) against Eigen's sparse LU on Poisson and upwind convection-diffusion matrices, the
// stopping rule ||b - A x|| <= max(rtol ||b - A x0||, atol), honest statistics for the cases that
// must not converge, and the pure-Neumann pressure-correction equation.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <ostream>
#include <random>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/LU>
#include <Eigen/SparseLU>

#include "flapsim/cfd/linear/ilu0.hpp"
#include "flapsim/cfd/linear/linear_solver.hpp"
#include "flapsim/core/error.hpp"
#include "model_matrices.hpp"

using namespace flapsim::cfd::linear;
using flapsim::cfd::linear::testing::finite_volume_matrix;
using flapsim::cfd::linear::testing::random_vector;
using flapsim::cfd::linear::testing::Walls;

namespace {

using Triplets = std::vector<Eigen::Triplet<double>>;
using ColMatrix = Eigen::SparseMatrix<double>;

CsrMatrix from_triplets(int n, const Triplets& t) {
  CsrMatrix a(n, n);
  a.setFromTriplets(t.begin(), t.end());
  a.makeCompressed();
  return a;
}

Vector lu_solve(const CsrMatrix& a, const Vector& b) {
  const ColMatrix ac(a);
  Eigen::SparseLU<ColMatrix> lu(ac);
  EXPECT_EQ(lu.info(), Eigen::Success);
  return lu.solve(b);
}

// kappa_2(A) from above-ish: ||A||_2 <= sqrt(||A||_1 ||A||_inf) (rigorous), ||A^-1||_2 by
// inverse iteration on (A^T A)^-1 with the LU of A (converges from below, fast for the smallest
// singular value of these matrices); the tests allow a factor 2 on top.
double condition_number(const CsrMatrix& a) {
  const ColMatrix ac(a);
  const Vector row_sums = a.cwiseAbs() * Vector::Ones(a.cols());
  const Vector col_sums = CsrMatrix(a.cwiseAbs().transpose()) * Vector::Ones(a.rows());
  const double norm_2_bound = std::sqrt(row_sums.maxCoeff() * col_sums.maxCoeff());
  const ColMatrix act(ac.transpose());
  Eigen::SparseLU<ColMatrix> lu(ac), lu_t(act);
  Vector v = random_vector(a.rows(), 3).normalized();
  double inverse_norm = 0.0;
  for (int it = 0; it < 60; ++it) {
    const Vector w = lu.solve(Vector(lu_t.solve(v)));
    inverse_norm = std::sqrt(w.norm());
    v = w.normalized();
  }
  return norm_2_bound * inverse_norm;
}

struct Backend {
  Method method;
  Preconditioner preconditioner;
};

LinearSolverSettings settings_of(Method method, Preconditioner preconditioner) {
  LinearSolverSettings s;
  s.method = method;
  s.preconditioner = preconditioner;
  return s;
}

// gtest prints failing parameters with this (instead of their bytes).
[[maybe_unused]] void PrintTo(const Backend& b, std::ostream* os) {
  *os << to_string(b.method) << "+" << to_string(b.preconditioner);
}

std::string backend_name(const ::testing::TestParamInfo<Backend>& info) {
  return fmt::format("{}_{}", to_string(info.param.method), to_string(info.param.preconditioner));
}

const Backend every_backend[] = {
    {Method::bicgstab, Preconditioner::none}, {Method::bicgstab, Preconditioner::jacobi},
    {Method::bicgstab, Preconditioner::ilu0}, {Method::bicgstab, Preconditioner::amg},
    {Method::gmres, Preconditioner::none},    {Method::gmres, Preconditioner::jacobi},
    {Method::gmres, Preconditioner::ilu0},    {Method::gmres, Preconditioner::amg},
    {Method::amg, Preconditioner::none},
};

class EveryBackend : public ::testing::TestWithParam<Backend> {
 protected:
  LinearSolverSettings settings(double rtol = 1e-8, int max_iterations = 20000) const {
    LinearSolverSettings s;
    s.method = GetParam().method;
    s.preconditioner = GetParam().preconditioner;
    s.relative_tolerance = rtol;
    s.absolute_tolerance = 0.0;
    s.max_iterations = max_iterations;
    return s;
  }

  // Solves from x0 = 0 to rtol and checks: converged, the reported residuals are the recomputed
  // ones, the residual meets the tolerance, and the error against sparse LU is within
  // kappa * rtol (||x - x*|| / ||x*|| <= kappa ||r|| / ||b||, and ||r|| <= rtol ||b|| here).
  void expect_solves(const std::string& problem, const CsrMatrix& a, const Vector& b, double rtol) {
    auto solver = make_linear_solver(settings(rtol));
    Vector x = Vector::Zero(b.size());
    const SolveStats s = solver->solve(a, b, x);
    EXPECT_TRUE(s.converged) << solver->name() << " after " << s.iterations;
    EXPECT_GT(s.iterations, 0);
    EXPECT_NEAR(s.initial_residual, b.norm(), 1e-12 * b.norm());
    EXPECT_NEAR(s.final_residual, (b - a * x).norm(), 1e-12 * b.norm());
    EXPECT_LE(s.final_residual, rtol * s.initial_residual);
    // The reference and kappa once per problem (the 3D LU dominates the run time otherwise).
    static std::map<std::string, std::pair<Vector, double>> references;
    if (!references.contains(problem)) references[problem] = {lu_solve(a, b), condition_number(a)};
    const auto& [exact, kappa] = references[problem];
    EXPECT_LE((x - exact).norm() / exact.norm(), 2.0 * kappa * rtol)
        << solver->name() << ", kappa " << kappa;
  }
};

INSTANTIATE_TEST_SUITE_P(Backends, EveryBackend, ::testing::ValuesIn(every_backend), backend_name);

TEST_P(EveryBackend, SolvesDirichletPoisson2dToToleranceAgainstSparseLu) {
  const CsrMatrix a = finite_volume_matrix(64, 64, 1, Walls::dirichlet);
  expect_solves("poisson2d", a, random_vector(a.rows(), 1), 1e-8);
}

TEST_P(EveryBackend, SolvesNonSymmetricUpwindConvectionDiffusionAtCellPeclet10) {
  // |u| h / nu = 10 at 30 degrees to the grid: convection dominates, A is far from symmetric.
  const CsrMatrix a =
      finite_volume_matrix(64, 64, 1, Walls::dirichlet, 10.0 * std::cos(std::numbers::pi / 6),
                           10.0 * std::sin(std::numbers::pi / 6));
  ASSERT_GT((CsrMatrix(a.transpose()) - a).norm(), 0.5 * a.norm());
  expect_solves("convection", a, random_vector(a.rows(), 2), 1e-8);
}

TEST_P(EveryBackend, SolvesDirichletPoisson3dToToleranceAgainstSparseLu) {
  const CsrMatrix a = finite_volume_matrix(16, 16, 16, Walls::dirichlet);
  expect_solves("poisson3d", a, random_vector(a.rows(), 3), 1e-8);
}

TEST_P(EveryBackend, StartingFromTheExactSolutionTakesNoIteration) {
  // Integer A and x: b = A x is exact, so ||b - A x0|| = 0 within any tolerance.
  const CsrMatrix a = finite_volume_matrix(20, 20, 1, Walls::dirichlet);
  Vector exact(a.rows());
  for (Eigen::Index i = 0; i < exact.size(); ++i) exact(i) = static_cast<double>(i % 7) - 3.0;
  const Vector b = a * exact;
  auto solver = make_linear_solver(settings());
  Vector x = exact;
  const SolveStats s = solver->solve(a, b, x);
  EXPECT_TRUE(s.converged);
  EXPECT_EQ(s.iterations, 0);
  EXPECT_EQ(s.initial_residual, 0.0);
  EXPECT_EQ(x, exact);
}

TEST_P(EveryBackend, InitialGuessIsUsedAndMeasuredAgainst) {
  // A guess close to the solution: the relative tolerance counts from ||b - A x0||, and fewer
  // iterations are needed than from zero to reach the same absolute residual.
  const CsrMatrix a = finite_volume_matrix(32, 32, 1, Walls::dirichlet);
  const Vector b = random_vector(a.rows(), 4);
  const Vector exact = lu_solve(a, b);
  const Vector guess = exact + 1e-4 * random_vector(a.rows(), 5);
  LinearSolverSettings st = settings(0.0);
  st.absolute_tolerance = 1e-9 * b.norm();
  auto solver = make_linear_solver(st);
  Vector x_zero = Vector::Zero(b.size());
  const SolveStats from_zero = solver->solve(a, b, x_zero);
  Vector x = guess;
  const SolveStats from_guess = solver->solve(a, b, x);
  EXPECT_TRUE(from_zero.converged);
  EXPECT_TRUE(from_guess.converged);
  EXPECT_NEAR(from_guess.initial_residual, (b - a * guess).norm(), 1e-12 * b.norm());
  EXPECT_LT(from_guess.iterations, from_zero.iterations);
}

TEST_P(EveryBackend, ZeroRightHandSideReturnsZeroSolutionConverged) {
  const CsrMatrix a = finite_volume_matrix(16, 16, 1, Walls::dirichlet);
  auto solver = make_linear_solver(settings());
  Vector x = random_vector(a.rows(), 6);
  const Vector x0 = x;
  const SolveStats s = solver->solve(a, Vector::Zero(a.rows()), x);
  EXPECT_TRUE(s.converged);
  EXPECT_EQ(s.iterations, 0);
  EXPECT_EQ(x, Vector::Zero(a.rows()));
  EXPECT_DOUBLE_EQ(s.initial_residual, (a * x0).norm());
  EXPECT_EQ(s.final_residual, 0.0);
}

TEST_P(EveryBackend, ExhaustedMaxIterationsReportsNotConverged) {
  const CsrMatrix a = finite_volume_matrix(64, 64, 1, Walls::dirichlet);
  const Vector b = random_vector(a.rows(), 7);
  auto solver = make_linear_solver(settings(1e-12, 2));
  Vector x = Vector::Zero(b.size());
  const SolveStats s = solver->solve(a, b, x);
  EXPECT_FALSE(s.converged);
  EXPECT_LE(s.iterations, 2);
  EXPECT_TRUE(x.allFinite());
  EXPECT_NEAR(s.final_residual, (b - a * x).norm(), 1e-12 * b.norm());
  EXPECT_GT(s.final_residual, 1e-12 * s.initial_residual);
}

TEST_P(EveryBackend, SingularMatrixWithInconsistentRightHandSideIsNotConverged) {
  // Row 5 is zero but b_5 is not: no x satisfies it, whatever the solver claims.
  const int n = 100;
  Triplets t;
  for (int i = 0; i < n; ++i) {
    if (i == 5) continue;
    t.emplace_back(i, i, 2.0);
    if (i > 0 && i - 1 != 5) t.emplace_back(i, i - 1, -1.0);
    if (i + 1 < n && i + 1 != 5) t.emplace_back(i, i + 1, -1.0);
  }
  t.emplace_back(5, 5, 0.0);  // stored zero diagonal (ILU(0)/Jacobi need the entry to exist)
  const CsrMatrix a = from_triplets(n, t);
  const Vector b = Vector::Ones(n);
  auto solver = make_linear_solver(settings(1e-8, 300));
  Vector x = Vector::Zero(n);
  const SolveStats s = solver->solve(a, b, x);
  EXPECT_FALSE(s.converged) << solver->name();
  EXPECT_TRUE(x.allFinite()) << solver->name();
  EXPECT_GE(s.final_residual, 1.0 - 1e-12);  // |b_5 - 0| can never shrink
  EXPECT_NEAR(s.final_residual, (b - a * x).norm(), 1e-12 * std::max(1.0, s.final_residual));
}

TEST_P(EveryBackend, NanInTheMatrixIsNotConvergedAndLeavesTheGuess) {
  CsrMatrix a = finite_volume_matrix(16, 16, 1, Walls::dirichlet);
  a.coeffRef(40, 40) = std::numeric_limits<double>::quiet_NaN();
  const Vector b = random_vector(a.rows(), 8);
  auto solver = make_linear_solver(settings());
  Vector x = Vector::Constant(a.rows(), 0.5);
  const SolveStats s = solver->solve(a, b, x);
  EXPECT_FALSE(s.converged);
  EXPECT_EQ(x, Vector::Constant(a.rows(), 0.5));
}

TEST_P(EveryBackend, RepeatedSolvesFollowNewValuesOnTheSamePatternAndNewPatterns) {
  // The assembly rewrites values in place; the backends keep their pattern analysis, hypre its
  // IJ matrix. Changed values must be seen, and a new size/pattern must also work.
  CsrMatrix a = finite_volume_matrix(32, 32, 1, Walls::dirichlet);
  const CsrMatrix small = finite_volume_matrix(10, 12, 1, Walls::dirichlet, 2.0, -1.0);
  const Vector b = random_vector(a.rows(), 9);
  auto solver = make_linear_solver(settings(1e-10));
  for (int round = 0; round < 4; ++round) {
    if (round == 3) {
      const Vector bs = random_vector(small.rows(), 10);
      Vector xs = Vector::Zero(bs.size());
      EXPECT_TRUE(solver->solve(small, bs, xs).converged);
      EXPECT_LT((xs - lu_solve(small, bs)).norm(), 1e-6 * lu_solve(small, bs).norm());
      continue;
    }
    // Scale each row's off-diagonals differently per round (diagonal dominance kept).
    for (int i = 0; i < a.outerSize(); ++i)
      for (CsrMatrix::InnerIterator it(a, i); it; ++it)
        if (it.col() != it.row()) it.valueRef() = -(1.0 + 0.3 * round * ((i + it.col()) % 3));
    for (int i = 0; i < a.rows(); ++i) {
      double off = 0.0;
      for (CsrMatrix::InnerIterator it(a, i); it; ++it)
        if (it.col() != it.row()) off -= it.value();
      a.coeffRef(i, i) = off + 0.5 + round;
    }
    Vector x = Vector::Zero(b.size());
    const SolveStats s = solver->solve(a, b, x);
    EXPECT_TRUE(s.converged) << "round " << round;
    const Vector exact = lu_solve(a, b);
    EXPECT_LT((x - exact).norm(), 1e-6 * exact.norm()) << "round " << round;
  }
}

TEST_P(EveryBackend, ReportedResidualsAreTheRecomputedOnes) {
  const CsrMatrix a = finite_volume_matrix(40, 30, 1, Walls::dirichlet, 3.0, 1.0);
  const Vector b = random_vector(a.rows(), 11);
  for (double rtol : {1e-2, 1e-6}) {
    auto solver = make_linear_solver(settings(rtol));
    Vector x = random_vector(a.rows(), 12);
    const Vector x0 = x;
    const SolveStats s = solver->solve(a, b, x);
    EXPECT_DOUBLE_EQ(s.initial_residual, (b - a * x0).norm());
    EXPECT_NEAR(s.final_residual, (b - a * x).norm(), 1e-13 * s.initial_residual);
    EXPECT_EQ(s.converged, s.final_residual <= rtol * s.initial_residual);
    EXPECT_TRUE(s.converged);
  }
}

TEST_P(EveryBackend, WrongSizeGuessIsTakenAsZero) {
  const CsrMatrix a = finite_volume_matrix(12, 12, 1, Walls::dirichlet);
  const Vector b = random_vector(a.rows(), 13);
  auto solver = make_linear_solver(settings());
  Vector x;
  const SolveStats s = solver->solve(a, b, x);
  ASSERT_EQ(x.size(), b.size());
  EXPECT_TRUE(s.converged);
  EXPECT_DOUBLE_EQ(s.initial_residual, b.norm());
}

// The pressure-correction equation of a closed box (walls only): a_P = sum of neighbours, A is
// singular with the constants as null space, and b has zero mean (compatible). A solution is
// defined up to a constant; the residual must still reach the tolerance. What the backends do:
//  - BoomerAMG (alone or as preconditioner): coarsening and smoothing never divide by anything
//    but diagonals, and the coarsest level is smoothed by Gauss-Seidel rather than eliminated
//    (hypre_amg.cpp), so the cycle is well defined and converges as in the regular case; the
//    constant is whatever the cycles leave, O(solution).
//  - BiCGStab/GMRES + ILU(0): the incomplete factors of the singular M-matrix keep positive
//    pivots (only the complete LU has a zero last pivot), and a Krylov method on a consistent
//    system converges; the constant stays near that of x0.
// Either way a caller that needs a pressure level must fix it itself (subtract the mean, or pin
// a reference cell).
class NeumannPoisson : public ::testing::TestWithParam<Backend> {};

INSTANTIATE_TEST_SUITE_P(Backends, NeumannPoisson,
                         ::testing::Values(Backend{Method::amg, Preconditioner::none},
                                           Backend{Method::bicgstab, Preconditioner::ilu0},
                                           Backend{Method::bicgstab, Preconditioner::amg},
                                           Backend{Method::gmres, Preconditioner::ilu0}),
                         backend_name);

TEST_P(NeumannPoisson, SingularWallsOnlyPressureCorrectionReachesToleranceUpToAConstant) {
  for (const auto& [nx, ny, nz] : {std::array{64, 64, 1}, std::array{16, 16, 16}}) {
    const CsrMatrix a = finite_volume_matrix(nx, ny, nz, Walls::neumann);
    ASSERT_LT((a * Vector::Ones(a.rows())).norm(), 1e-12);  // singular: constants in the kernel
    Vector b = random_vector(a.rows(), 14);
    b.array() -= b.mean();  // compatible: b orthogonal to the kernel of A^T = A
    LinearSolverSettings st;
    st.method = GetParam().method;
    st.preconditioner = GetParam().preconditioner;
    st.relative_tolerance = 1e-8;
    st.absolute_tolerance = 0.0;
    st.max_iterations = 2000;
    auto solver = make_linear_solver(st);
    Vector x = Vector::Zero(b.size());
    const SolveStats s = solver->solve(a, b, x);
    EXPECT_TRUE(s.converged) << solver->name() << " " << nx << "x" << ny << "x" << nz << " after "
                             << s.iterations;
    EXPECT_LE((b - a * x).norm(), 1e-8 * b.norm());
    EXPECT_TRUE(x.allFinite());
    // Against the solution with cell 0 pinned (row 0 replaced by x_0 = 0: a regular system
    // whose solution also satisfies the dropped equation, b being compatible), means removed.
    CsrMatrix pinned = a;
    for (CsrMatrix::InnerIterator it(pinned, 0); it; ++it)
      it.valueRef() = it.col() == 0 ? 1.0 : 0.0;
    Vector bp = b;
    bp(0) = 0.0;
    Vector exact = lu_solve(pinned, bp);
    exact.array() -= exact.mean();
    // No huge constant either (a Gaussian elimination on the singular coarsest level adds one).
    const double mean = x.mean();
    x.array() -= mean;
    EXPECT_LT(std::abs(mean), 10.0 * x.norm() / std::sqrt(static_cast<double>(x.size())))
        << solver->name();
    EXPECT_LT((x - exact).norm(), 1e-4 * exact.norm()) << solver->name();
  }
}

TEST(Ilu0, EqualsTheExactLuOfATridiagonalMatrix) {
  // No fill outside a tridiagonal pattern: ILU(0) is the complete LU, its solve exact.
  const int n = 50;
  Triplets t;
  std::mt19937 rng(15);
  std::uniform_real_distribution<double> u(0.1, 1.0);
  for (int i = 0; i < n; ++i) {
    const double lower = i > 0 ? -u(rng) : 0.0, upper = i + 1 < n ? -u(rng) : 0.0;
    if (i > 0) t.emplace_back(i, i - 1, lower);
    if (i + 1 < n) t.emplace_back(i, i + 1, upper);
    t.emplace_back(i, i, 0.5 + std::abs(lower) + u(rng));  // non-symmetric, dominant
  }
  const CsrMatrix a = from_triplets(n, t);
  Ilu0 ilu(a);
  ASSERT_EQ(ilu.info(), Eigen::Success);
  const Vector b = random_vector(n, 16);
  const Vector exact = lu_solve(a, b);
  EXPECT_LT((ilu.solve(b) - exact).norm(), 1e-13 * exact.norm());
  // As a preconditioner it is exact: BiCGStab is done within its first step.
  LinearSolverSettings st;
  st.relative_tolerance = 1e-12;
  auto solver = make_linear_solver(st);
  Vector x = Vector::Zero(n);
  const SolveStats s = solver->solve(a, b, x);
  EXPECT_TRUE(s.converged);
  EXPECT_EQ(s.iterations, 1);
}

TEST(Ilu0, KeepsTheProductEqualToAOnItsPattern) {
  // (LU)_ij = a_ij on the stored pattern (the defining property of ILU(0)), checked on the 2D
  // Laplacian, where fill is dropped.
  const CsrMatrix a = finite_volume_matrix(8, 8, 1, Walls::dirichlet);
  const int n = static_cast<int>(a.rows());
  Ilu0 ilu(a);
  ASSERT_EQ(ilu.info(), Eigen::Success);
  // LU as a dense matrix: the inverse of the dense (LU)^-1 whose columns are solves of e_j.
  Eigen::MatrixXd lu_inverse(n, n);
  for (int j = 0; j < n; ++j) lu_inverse.col(j) = ilu.solve(Vector::Unit(n, j));
  const Eigen::MatrixXd product = lu_inverse.inverse();
  const Eigen::MatrixXd dense = Eigen::MatrixXd(a);
  for (int i = 0; i < n; ++i)
    for (CsrMatrix::InnerIterator it(a, i); it; ++it)
      EXPECT_NEAR(product(i, it.col()), dense(i, it.col()), 1e-12) << i << "," << it.col();
  EXPECT_GT((product - dense).cwiseAbs().maxCoeff(), 1e-3);  // fill was dropped elsewhere
}

TEST(Ilu0, WorksAsThePreconditionerOfEigensBiCGSTAB) {
  const CsrMatrix a = finite_volume_matrix(32, 32, 1, Walls::dirichlet, 1.0, 0.5);
  const Vector b = random_vector(a.rows(), 17);
  Eigen::BiCGSTAB<CsrMatrix, Ilu0> eigen_solver;
  eigen_solver.setTolerance(1e-10);
  eigen_solver.compute(a);
  const Vector x = eigen_solver.solve(b);
  EXPECT_EQ(eigen_solver.info(), Eigen::Success);
  EXPECT_LT((b - a * x).norm(), 1e-9 * b.norm());
}

TEST(Ilu0, ZeroPivotIsReportedNotDividedBy) {
  Triplets t{{0, 0, 0.0}, {0, 1, 1.0}, {1, 0, 1.0}, {1, 1, 1.0}};
  Ilu0 ilu(from_triplets(2, t));
  EXPECT_EQ(ilu.info(), Eigen::NumericalIssue);
}

TEST(LinearSolverConfig, ParseErrorsNameWhereAndTheBadValue) {
  EXPECT_EQ(parse_method("gmres", "x"), Method::gmres);
  EXPECT_EQ(parse_preconditioner("ilu0", "x"), Preconditioner::ilu0);
  for (Method m : {Method::bicgstab, Method::gmres, Method::amg})
    EXPECT_EQ(parse_method(to_string(m), "x"), m);
  for (Preconditioner p :
       {Preconditioner::none, Preconditioner::jacobi, Preconditioner::ilu0, Preconditioner::amg})
    EXPECT_EQ(parse_preconditioner(to_string(p), "x"), p);
  const auto message = [](auto f) {
    try {
      f();
    } catch (const flapsim::ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no ConfigError");
  };
  const std::string m = message([] { parse_method("cg", "cavity.yaml: pressure.solver"); });
  EXPECT_NE(m.find("cavity.yaml: pressure.solver"), std::string::npos) << m;
  EXPECT_NE(m.find("'cg'"), std::string::npos) << m;
  const std::string p =
      message([] { parse_preconditioner("ILU0", "cavity.yaml: momentum.preconditioner"); });
  EXPECT_NE(p.find("cavity.yaml: momentum.preconditioner"), std::string::npos) << p;
  EXPECT_NE(p.find("'ILU0'"), std::string::npos) << p;
}

TEST(LinearSolverConfig, NonexistentCombinationsAndBadSettingsThrowConfigError) {
  for (Preconditioner p : {Preconditioner::jacobi, Preconditioner::ilu0})
    EXPECT_THROW(make_linear_solver(settings_of(Method::amg, p)), flapsim::ConfigError);
  LinearSolverSettings s;
  s.relative_tolerance = -1.0;
  EXPECT_THROW(make_linear_solver(s), flapsim::ConfigError);
  s = {};
  s.max_iterations = -1;
  EXPECT_THROW(make_linear_solver(s), flapsim::ConfigError);
  s = {};
  s.method = Method::gmres;
  s.restart = 0;
  EXPECT_THROW(make_linear_solver(s), flapsim::ConfigError);
  s = settings_of(Method::bicgstab, Preconditioner::amg);
  s.setup_reuse = 0;
  EXPECT_THROW(make_linear_solver(s), flapsim::ConfigError);
  s = settings_of(Method::amg, Preconditioner::none);  // reuse is for the Krylov methods
  s.setup_reuse = 2;
  EXPECT_THROW(make_linear_solver(s), flapsim::ConfigError);
  s = settings_of(Method::bicgstab, Preconditioner::ilu0);
  s.setup_reuse = 2;
  EXPECT_THROW(make_linear_solver(s), flapsim::ConfigError);
}

TEST(HypreSolver, AReusedAmgHierarchyStillSolvesChangedMatricesToTolerance) {
  // Outer iterations change the pressure matrix a little between solves: the Krylov method
  // works on each new matrix, preconditioned by the hierarchy of the first one.
  for (Method method : {Method::bicgstab, Method::gmres}) {
    LinearSolverSettings s = settings_of(method, Preconditioner::amg);
    s.relative_tolerance = 1e-8;
    s.setup_reuse = 4;
    auto solver = make_linear_solver(s);
    CsrMatrix a = finite_volume_matrix(40, 40, 1, Walls::outlet, 0.3, 0.1);
    const Vector b = random_vector(a.rows(), 11);
    for (int solve = 0; solve < 6; ++solve) {
      SCOPED_TRACE(fmt::format("{} solve {}", solver->name(), solve));
      // Scale the diagonal as a relaxed momentum coefficient change would (V / a_P).
      for (int i = 0; i < a.rows(); ++i) a.coeffRef(i, i) *= 1.0 + 0.05 * solve;
      Vector x = Vector::Zero(a.rows());
      const SolveStats st = solver->solve(a, b, x);
      EXPECT_TRUE(st.converged);
      EXPECT_LE((b - a * x).norm(), 1.0001e-8 * b.norm());
    }
  }
}

TEST(LinearSolverConfig, NamesSayMethodAndPreconditioner) {
  EXPECT_EQ(make_linear_solver(settings_of(Method::bicgstab, Preconditioner::ilu0))->name(),
            "bicgstab+ilu0");
  EXPECT_EQ(make_linear_solver(settings_of(Method::gmres, Preconditioner::none))->name(),
            "gmres+none");
  EXPECT_EQ(make_linear_solver(settings_of(Method::amg, Preconditioner::none))->name(),
            "boomeramg");
  EXPECT_EQ(make_linear_solver(settings_of(Method::amg, Preconditioner::amg))->name(), "boomeramg");
  EXPECT_EQ(make_linear_solver(settings_of(Method::gmres, Preconditioner::amg))->name(),
            "gmres+boomeramg");
}

}  // namespace
