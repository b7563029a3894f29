// The overset-aware agglomeration multigrid (dissertation Sec. 4.2.2, Table 4.4; spec/cfd.md §6):
// the coarsening rules on structured grids and on a two-block overset system built here (hidden
// holes, fringe rows with interpolation weights into the other block), the Galerkin operators
// against P^T A P from Eigen's sparse products, and the cycles as solver and as Krylov
// preconditioner against Eigen's sparse LU.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <set>
#include <vector>

#include <Eigen/SparseLU>

#include "flapsim/cfd/linear/agglomeration.hpp"
#include "flapsim/cfd/linear/linear_solver.hpp"
#include "flapsim/cfd/linear/multigrid.hpp"
#include "flapsim/core/error.hpp"
#include "model_matrices.hpp"

using namespace flapsim::cfd::linear;
using flapsim::cfd::linear::testing::finite_volume_matrix;
using flapsim::cfd::linear::testing::random_vector;
using flapsim::cfd::linear::testing::Walls;

namespace {

using ColMatrix = Eigen::SparseMatrix<double>;

Vector lu_solve(const CsrMatrix& a, const Vector& b) {
  const ColMatrix ac(a);
  Eigen::SparseLU<ColMatrix> lu(ac);
  EXPECT_EQ(lu.info(), Eigen::Success);
  return lu.solve(b);
}

// Two overlapping blocks as the overset assembly leaves them (spec/cfd.md §3): a background of
// nb x nb unit cells with a hole of hidden cells ringed by fringe cells, and a body block of
// nc x nc cells whose outer ring is fringe. Regular rows are the 5-point Laplacian within their
// block (Dirichlet at the block edges, no coupling to hidden cells); fringe rows are 1 on the
// diagonal and minus bilinear-like weights on two cells of the other block; hidden rows hold only
// their diagonal (P1, P2).
struct OversetSystem {
  CsrMatrix a;
  RowStructure rows;
};

OversetSystem overset_system(int nb, int nc) {
  const int n_back = nb * nb, n = n_back + nc * nc;
  std::vector<std::uint8_t> status(static_cast<std::size_t>(n), 1);
  const int h0 = nb / 2 - nb / 8, h1 = nb / 2 + nb / 8;  // hidden square [h0, h1)^2
  auto back = [&](int i, int j) { return i + nb * j; };
  auto body = [&](int i, int j) { return n_back + i + nc * j; };
  for (int j = h0 - 1; j <= h1; ++j)
    for (int i = h0 - 1; i <= h1; ++i)
      status[back(i, j)] = (i >= h0 && i < h1 && j >= h0 && j < h1) ? 0 : 2;
  for (int j = 0; j < nc; ++j)
    for (int i = 0; i < nc; ++i)
      if (i == 0 || j == 0 || i == nc - 1 || j == nc - 1) status[body(i, j)] = 2;
  std::vector<Eigen::Triplet<double>> t;
  auto laplace = [&](int m, auto id, int i, int j) {
    const int p = id(i, j);
    double diagonal = 0.0;
    const int di[4] = {1, -1, 0, 0}, dj[4] = {0, 0, 1, -1};
    for (int f = 0; f < 4; ++f) {
      const int in = i + di[f], jn = j + dj[f];
      if (in < 0 || jn < 0 || in >= m || jn >= m) {
        diagonal += 2.0;
        continue;
      }
      if (status[id(in, jn)] == 0) continue;
      diagonal += 1.0;
      t.emplace_back(p, id(in, jn), -1.0);
    }
    t.emplace_back(p, p, diagonal);
  };
  for (int j = 0; j < nb; ++j)
    for (int i = 0; i < nb; ++i) {
      const int p = back(i, j);
      if (status[p] == 1) laplace(nb, back, i, j);
      else t.emplace_back(p, p, 1.0);
      if (status[p] == 2) {  // donors in the body block, near its middle ring
        const int bi = std::clamp((i - h0 + 1) * nc / (h1 - h0 + 2), 1, nc - 3);
        const int bj = std::clamp((j - h0 + 1) * nc / (h1 - h0 + 2), 1, nc - 2);
        t.emplace_back(p, body(bi, bj), -0.6);
        t.emplace_back(p, body(bi + 1, bj), -0.4);
      }
    }
  for (int j = 0; j < nc; ++j)
    for (int i = 0; i < nc; ++i) {
      const int p = body(i, j);
      if (status[p] == 1) {
        laplace(nc, body, i, j);
        continue;
      }
      t.emplace_back(p, p, 1.0);  // donors in the background, outside its hole
      const int bi = std::clamp(h0 - 3 + i * (h1 - h0 + 6) / nc, 0, nb - 2);
      const int bj = std::clamp(h0 - 3 + j * (h1 - h0 + 6) / nc, 0, nb - 1);
      const int d = status[back(bi, bj)] == 1 ? back(bi, bj) : back(std::max(bi - 3, 0), bj);
      t.emplace_back(p, d, -0.7);
      t.emplace_back(p, d + 1, -0.3);
    }
  OversetSystem s;
  s.a = CsrMatrix(n, n);
  s.a.setFromTriplets(t.begin(), t.end());
  s.a.makeCompressed();
  s.rows.status = std::move(status);
  s.rows.block_start = {0, n_back, n};
  return s;
}

// Members of each coarse row.
std::map<int, std::vector<int>> groups(const std::vector<int>& coarse_of) {
  std::map<int, std::vector<int>> g;
  for (int i = 0; i < static_cast<int>(coarse_of.size()); ++i) g[coarse_of[i]].push_back(i);
  return g;
}

// The members are connected through the matrix's off-diagonal entries among themselves.
bool connected(const CsrMatrix& a, const std::vector<int>& members) {
  const std::set<int> in(members.begin(), members.end());
  std::set<int> seen = {members.front()};
  std::vector<int> front = {members.front()};
  while (!front.empty()) {
    const int i = front.back();
    front.pop_back();
    for (CsrMatrix::InnerIterator it(a, i); it; ++it)
      if (in.count(static_cast<int>(it.col())) && seen.insert(static_cast<int>(it.col())).second)
        front.push_back(static_cast<int>(it.col()));
  }
  return seen.size() == in.size();
}

// P (fine x coarse, one 1 per row) from the agglomerates.
ColMatrix prolongation(const std::vector<int>& coarse_of, int n_coarse) {
  std::vector<Eigen::Triplet<double>> t;
  for (int i = 0; i < static_cast<int>(coarse_of.size()); ++i) t.emplace_back(i, coarse_of[i], 1.0);
  ColMatrix p(static_cast<Eigen::Index>(coarse_of.size()), n_coarse);
  p.setFromTriplets(t.begin(), t.end());
  return p;
}

LinearSolverSettings multigrid_settings(Method method, Preconditioner pre, double rtol = 1e-10) {
  LinearSolverSettings s;
  s.method = method;
  s.preconditioner = pre;
  s.relative_tolerance = rtol;
  s.absolute_tolerance = 0.0;
  s.max_iterations = 500;
  return s;
}

}  // namespace

TEST(Agglomeration, StructuredGridGroupsConnectedCellsOfAboutFour) {
  const CsrMatrix a = finite_volume_matrix(32, 32, 1, Walls::dirichlet);
  const Agglomerates agg = agglomerate(a, {}, 4);
  const int n = static_cast<int>(a.rows());
  EXPECT_TRUE(std::all_of(agg.coarse_of.begin(), agg.coarse_of.end(), [&](int c) { return c >= 0 && c < agg.n_coarse; }));
  // Table 4.4 aims at groups of 4: the mean must be near it (the leftovers join neighbours).
  const double mean = static_cast<double>(n) / agg.n_coarse;
  EXPECT_GT(mean, 3.2) << agg.n_coarse;
  EXPECT_LT(mean, 5.0) << agg.n_coarse;
  for (const auto& [c, members] : groups(agg.coarse_of)) {
    EXPECT_TRUE(connected(a, members)) << "agglomerate " << c;
    EXPECT_LE(members.size(), 6u) << "agglomerate " << c;
  }
  EXPECT_EQ(agg.coarse.block_start, (std::vector<int>{0, agg.n_coarse}));
  EXPECT_TRUE(std::all_of(agg.coarse.status.begin(), agg.coarse.status.end(), [](auto s) { return s == 1; }));
}

TEST(Agglomeration, ThreeDimensionalGridAlsoGroupsAboutFour) {
  const CsrMatrix a = finite_volume_matrix(12, 12, 12, Walls::dirichlet);
  const Agglomerates agg = agglomerate(a, {}, 4);
  const double mean = static_cast<double>(a.rows()) / agg.n_coarse;
  EXPECT_GT(mean, 3.2);
  EXPECT_LT(mean, 5.0);
}

TEST(Agglomeration, OversetRulesHiddenCellsOneCoarseCellPerBlockNothingAcrossBlocks) {
  const OversetSystem s = overset_system(32, 16);
  const Agglomerates agg = agglomerate(s.a, s.rows, 4);
  const auto& st = s.rows.status;
  auto block = [&](int i) { return i < s.rows.block_start[1] ? 0 : 1; };
  const auto g = groups(agg.coarse_of);
  int hidden_groups = 0;
  for (const auto& [c, members] : g) {
    // No agglomerate spans blocks, and the coarse blocks follow the fine ones.
    for (int i : members) EXPECT_EQ(block(i), block(members.front())) << "agglomerate " << c;
    EXPECT_EQ(c < agg.coarse.block_start[1] ? 0 : 1, block(members.front()));
    const bool any_hidden = std::any_of(members.begin(), members.end(), [&](int i) { return st[i] == 0; });
    const bool all_hidden = std::all_of(members.begin(), members.end(), [&](int i) { return st[i] == 0; });
    EXPECT_EQ(any_hidden, all_hidden) << "hidden cells mixed into agglomerate " << c;
    hidden_groups += all_hidden;
    if (all_hidden) {
      EXPECT_EQ(agg.coarse.status[c], 0);
    }
    const bool any_fringe = std::any_of(members.begin(), members.end(), [&](int i) { return st[i] == 2; });
    if (!all_hidden) {
      EXPECT_EQ(agg.coarse.status[c], any_fringe ? 2 : 1) << "flag of agglomerate " << c;
    }
  }
  // Only the background has a hole: one coarse cell holds all of it.
  EXPECT_EQ(hidden_groups, 1);
  // An interpolation cell never seeds: one that a regular row of its block refers to sits in an
  // agglomerate with a regular cell.
  for (int i = 0; i < s.a.rows(); ++i) {
    if (st[i] != 1) continue;
    for (CsrMatrix::InnerIterator it(s.a, i); it; ++it) {
      const int j = static_cast<int>(it.col());
      if (st[j] != 2) continue;
      const auto& members = g.at(agg.coarse_of[j]);
      EXPECT_TRUE(std::any_of(members.begin(), members.end(), [&](int m) { return st[m] == 1; }))
          << "interpolation cell " << j << " alone";
    }
  }
}

TEST(Agglomeration, StructureThatDoesNotFitTheMatrixIsRefused) {
  const CsrMatrix a = finite_volume_matrix(4, 4, 1, Walls::dirichlet);
  RowStructure rows;
  rows.status.assign(10, 1);
  EXPECT_THROW(agglomerate(a, rows, 4), std::invalid_argument);
  rows.status.clear();
  rows.block_start = {0, 8};
  EXPECT_THROW(agglomerate(a, rows, 4), std::invalid_argument);
}

TEST(AgglomerationMultigrid, CoarseOperatorsArePTransposeAP) {
  const OversetSystem s = overset_system(32, 16);
  MultigridSettings settings;
  settings.coarsest_rows = 8;
  AgglomerationMultigrid mg(settings);
  mg.set_row_structure(s.rows);
  ASSERT_TRUE(mg.setup(s.a));
  ASSERT_GE(mg.levels(), 3);
  // The hierarchy is that of D A, D scaling each interpolation row to the couplings of the
  // regular rows of its block that refer to it (multigrid.hpp): D_ii = sum_k |a_ki| / |a_ii|.
  Vector d = Vector::Ones(s.a.rows());
  Vector coupling = Vector::Zero(s.a.rows());
  for (int k = 0; k < s.a.rows(); ++k)
    if (s.rows.status[k] == 1)
      for (CsrMatrix::InnerIterator it(s.a, k); it; ++it)
        if (s.rows.status[it.col()] == 2) coupling[it.col()] += std::abs(it.value());
  for (int i = 0; i < s.a.rows(); ++i)
    if (s.rows.status[i] == 2 && coupling[i] > 0.0) d[i] = coupling[i] / std::abs(s.a.coeff(i, i));
  EXPECT_GT(d.maxCoeff(), 1.0);
  ColMatrix fine = ColMatrix(d.asDiagonal() * ColMatrix(s.a));
  for (int l = 0; l + 1 < mg.levels(); ++l) {
    const ColMatrix p = prolongation(mg.coarse_of(l), mg.rows(l + 1));
    const ColMatrix expected = ColMatrix(p.transpose()) * fine * p;
    const ColMatrix got(mg.coarse_matrix(l + 1));
    EXPECT_LT((Eigen::MatrixXd(expected) - Eigen::MatrixXd(got)).cwiseAbs().maxCoeff(), 1e-12) << "level " << l + 1;
    fine = expected;
  }
  // After new values on the same pattern, the operators follow them.
  CsrMatrix scaled = s.a * 3.0;
  ASSERT_TRUE(mg.setup(scaled));
  const ColMatrix p = prolongation(mg.coarse_of(0), mg.rows(1));
  const ColMatrix expected = ColMatrix(p.transpose()) * ColMatrix(d.asDiagonal() * ColMatrix(scaled)) * p;
  EXPECT_LT((Eigen::MatrixXd(expected) - Eigen::MatrixXd(ColMatrix(mg.coarse_matrix(1)))).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_GT(mg.operator_complexity(), 1.0);
  EXPECT_LT(mg.operator_complexity(), 2.0);
}

namespace {

struct Outcome {
  SolveStats stats;
  double error = 0.0;  // ||x - x_LU|| / ||x_LU||
};

Outcome run(const LinearSolverSettings& settings, const CsrMatrix& a, const Vector& b,
        const RowStructure& rows = {}) {
  auto solver = make_linear_solver(settings);
  solver->set_row_structure(rows);
  Vector x;
  Outcome r;
  r.stats = solver->solve(a, b, x);
  const Vector exact = lu_solve(a, b);
  r.error = (x - exact).norm() / exact.norm();
  std::printf("%-40s %6ld rows: %3d iterations, error %.2e\n", solver->name().c_str(),
              static_cast<long>(a.rows()), r.stats.iterations, r.error);
  return r;
}

}  // namespace

TEST(MultigridSolver, CyclesReachTheSparseLuSolutionOfThePoissonEquation) {
  const CsrMatrix a = finite_volume_matrix(64, 64, 1, Walls::dirichlet);
  const Vector b = random_vector(a.rows(), 1);
  const Outcome r = run(multigrid_settings(Method::multigrid, Preconditioner::none), a, b);
  EXPECT_TRUE(r.stats.converged);
  EXPECT_LT(r.error, 1e-8);
  EXPECT_LE(r.stats.final_residual, 1e-10 * r.stats.initial_residual);
}

TEST(MultigridSolver, AsBicgstabPreconditionerItsIterationsGrowSlowerThanIlu0s) {
  std::vector<int> mg, ilu;
  for (int n : {32, 64, 128, 256}) {
    const CsrMatrix a = finite_volume_matrix(n, n, 1, Walls::dirichlet);
    const Vector b = random_vector(a.rows(), 2);
    const Outcome m = run(multigrid_settings(Method::bicgstab, Preconditioner::multigrid), a, b);
    const Outcome i = run(multigrid_settings(Method::bicgstab, Preconditioner::ilu0), a, b);
    EXPECT_TRUE(m.stats.converged) << n;
    EXPECT_LT(m.error, 1e-7) << n;
    mg.push_back(m.stats.iterations);
    ilu.push_back(i.stats.iterations);
  }
  // 8x the cells: ILU(0)'s count grows like the grid size (x ~8 over three refinements); the
  // multigrid's far less.
  EXPECT_LT(static_cast<double>(mg.back()) / mg.front(), 0.5 * static_cast<double>(ilu.back()) / ilu.front());
  EXPECT_LT(mg.back(), ilu.back() / 3);
}

TEST(MultigridSolver, OversetSystemWithHiddenAndInterpolationRows) {
  const OversetSystem s = overset_system(64, 32);
  const Vector b = random_vector(s.a.rows(), 3);
  for (Method m : {Method::bicgstab, Method::gmres}) {
    const Outcome r = run(multigrid_settings(m, Preconditioner::multigrid), s.a, b, s.rows);
    EXPECT_TRUE(r.stats.converged);
    EXPECT_LT(r.error, 1e-7);
  }
  const Outcome alone = run(multigrid_settings(Method::multigrid, Preconditioner::none), s.a, b, s.rows);
  EXPECT_TRUE(alone.stats.converged);
  EXPECT_LT(alone.error, 1e-7);
}

TEST(MultigridSolver, PureNeumannPressureEquationWithAConsistentRightHandSide) {
  // Walls all round: constants are the kernel; b with zero sum is in the range.
  const CsrMatrix a = finite_volume_matrix(48, 48, 1, Walls::neumann);
  Vector b = random_vector(a.rows(), 4);
  b.array() -= b.mean();
  auto solver = make_linear_solver(multigrid_settings(Method::bicgstab, Preconditioner::multigrid, 1e-8));
  Vector x;
  const SolveStats st = solver->solve(a, b, x);
  EXPECT_TRUE(st.converged) << st.iterations;
  EXPECT_LE((b - a * x).norm(), 1e-8 * b.norm() * 1.0001);
}

TEST(MultigridSolver, UpwindConvectionDiffusionIsSolvedByPreconditionedGmres) {
  const CsrMatrix a = finite_volume_matrix(64, 64, 1, Walls::outlet, 3.0, 1.0);
  const Vector b = random_vector(a.rows(), 5);
  const Outcome r = run(multigrid_settings(Method::gmres, Preconditioner::multigrid), a, b);
  EXPECT_TRUE(r.stats.converged);
  EXPECT_LT(r.error, 1e-7);
}

TEST(MultigridSolver, WCycleAndIlu0SmootherConverge) {
  const CsrMatrix a = finite_volume_matrix(16, 16, 16, Walls::outlet);
  const Vector b = random_vector(a.rows(), 6);
  for (Cycle c : {Cycle::v, Cycle::w})
    for (Smoother sm : {Smoother::gauss_seidel, Smoother::ilu0}) {
      LinearSolverSettings s = multigrid_settings(Method::bicgstab, Preconditioner::multigrid);
      s.multigrid.cycle = c;
      s.multigrid.smoother = sm;
      const Outcome r = run(s, a, b);
      EXPECT_TRUE(r.stats.converged) << to_string(c) << " " << to_string(sm);
      EXPECT_LT(r.error, 1e-7);
    }
}

TEST(MultigridSolver, ZeroDiagonalIsNotConvergedAndLeavesTheGuess) {
  CsrMatrix a = finite_volume_matrix(8, 8, 1, Walls::dirichlet);
  a.coeffRef(5, 5) = 0.0;
  const Vector b = Vector::Ones(a.rows());
  auto solver = make_linear_solver(multigrid_settings(Method::multigrid, Preconditioner::none));
  Vector x = Vector::Constant(a.rows(), 0.5);
  const SolveStats st = solver->solve(a, b, x);
  EXPECT_FALSE(st.converged);
  EXPECT_EQ(st.iterations, 0);
  EXPECT_TRUE((x.array() == 0.5).all());
}

TEST(MultigridSolver, SettingsOutOfRangeAreConfigErrors) {
  LinearSolverSettings s = multigrid_settings(Method::multigrid, Preconditioner::none);
  s.multigrid.group_size = 1;
  EXPECT_THROW(make_linear_solver(s), flapsim::ConfigError);
  s = multigrid_settings(Method::multigrid, Preconditioner::ilu0);
  EXPECT_THROW(make_linear_solver(s), flapsim::ConfigError);
  s = multigrid_settings(Method::amg, Preconditioner::multigrid);
  EXPECT_THROW(make_linear_solver(s), flapsim::ConfigError);
  s = multigrid_settings(Method::bicgstab, Preconditioner::multigrid);
  s.multigrid.pre_sweeps = 0;
  s.multigrid.post_sweeps = 0;
  EXPECT_THROW(make_linear_solver(s), flapsim::ConfigError);
  EXPECT_EQ(parse_cycle("W", "here"), Cycle::w);
  EXPECT_THROW(parse_cycle("F", "here"), flapsim::ConfigError);
  EXPECT_EQ(parse_smoother("gauss-seidel", "here"), Smoother::gauss_seidel);
  EXPECT_THROW(parse_smoother("jacobi", "here"), flapsim::ConfigError);
}

namespace {

// The cell-centred Poisson system of finite_volume_matrix (unit cells, Dirichlet 0 at half a cell
// outside) for the manufactured solution u = prod sin(pi (i + 1/2) / n) of each direction: b = A u,
// so the exact discrete solution is known and smooth at every refinement.
Vector manufactured(int nx, int ny, int nz, Vector& exact) {
  const CsrMatrix a = finite_volume_matrix(nx, ny, nz, Walls::dirichlet);
  exact.resize(a.rows());
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        double u = std::sin(std::numbers::pi * (i + 0.5) / nx) * std::sin(std::numbers::pi * (j + 0.5) / ny);
        if (nz > 1) u *= std::sin(std::numbers::pi * (k + 0.5) / nz);
        exact[i + nx * (j + ny * k)] = u;
      }
  return a * exact;
}

std::vector<int> manufactured_iterations(const std::vector<int>& sizes, bool three_d) {
  std::vector<int> its;
  for (int n : sizes) {
    Vector exact;
    const Vector b = manufactured(n, n, three_d ? n : 1, exact);
    const CsrMatrix a = finite_volume_matrix(n, n, three_d ? n : 1, Walls::dirichlet);
    auto solver = make_linear_solver(multigrid_settings(Method::bicgstab, Preconditioner::multigrid, 1e-8));
    Vector x;
    const SolveStats st = solver->solve(a, b, x);
    EXPECT_TRUE(st.converged) << n;
    EXPECT_LT((x - exact).norm() / exact.norm(), 1e-6) << n;
    std::printf("manufactured %s %d: %d iterations\n", three_d ? "3D" : "2D", n, st.iterations);
    its.push_back(st.iterations);
  }
  return its;
}

}  // namespace

TEST(MultigridSolver, IterationsDoNotGrowWithRefinementOnManufactured2dAnd3dPoisson) {
  const auto two = manufactured_iterations({64, 128, 256}, false);
  const auto three = manufactured_iterations({16, 32, 48}, true);
  EXPECT_LE(two.back(), 1.5 * two.front());      // 16x the cells
  EXPECT_LE(three.back(), 1.5 * three.front());  // 27x the cells
}
