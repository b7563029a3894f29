// The flow solver against published benchmarks (tables in tests/data/ with their citations):
// the lid-driven cavity of Ghia, Ghia & Shin (1982) at Re = 100 and 1000, and the steady
// cylinder benchmark 2D-1 of Schaefer & Turek (1996); the small-amplitude oscillating cylinder of
// Stokes (1851) and Wang (1968) (forces on a body moving in fluid at rest).
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <numbers>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "flapsim/cfd/flow_case.hpp"
#include "flapsim/cfd/flow_simulation.hpp"
#include "flapsim/cfd/fvm/analytic.hpp"
#include "flapsim/cfd/fvm/flow_solver.hpp"
#include "flapsim/cfd/fvm/forces.hpp"
#include "flapsim/cfd/generate/channel_cylinder.hpp"
#include "flapsim/cfd/mesh/renumbering.hpp"
#include "flapsim/cfd/mesh/structured.hpp"
#include "../cfd/fvm/fixtures.hpp"

namespace {

using namespace flapsim::cfd;
using namespace flapsim::cfd::fvm;
using mesh::Index;
using mesh::Mesh;

std::vector<std::vector<double>> read_table(const std::string& name) {
  std::ifstream in(std::string(FLAPSIM_TEST_DATA) + "/" + name);
  EXPECT_TRUE(in) << name;
  std::vector<std::vector<double>> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<double> row;
    std::stringstream ss(line);
    std::string item;
    while (std::getline(ss, item, ',')) row.push_back(item.empty() ? NAN : std::stod(item));
    rows.push_back(row);
  }
  return rows;
}

BoundaryConditions by_name(const Mesh& m, const std::map<std::string, BoundaryCondition>& bcs) {
  BoundaryConditions out;
  for (const auto& p : m.patches()) out.push_back(bcs.count(p.name) ? bcs.at(p.name) : BoundaryCondition{});
  return out;
}

// Linear reconstruction of a cell field at x from the nearest cell.
Vec3 sample(const FlowSolver& solver, const FlowState& s, const std::vector<Mat3>& grad,
            const Vec3& x) {
  const Index c = mesh::nearest_cell(solver.mesh(), x);
  return s.velocity[c] + grad[c] * (x - solver.mesh().cell_centroid(c));
}

struct CavityErrors {
  double max_error = 0.0;
  double rms_error = 0.0;
};

CavityErrors cavity_against_ghia(int n, double re, int u_column, int v_column) {
  const Mesh m = Mesh::from_elements(mesh::structured_block(
      "cavity", n + 1, n + 1, 1, [n](int i, int j, int) { return Vec3(double(i) / n, double(j) / n, 0.0); }));
  FlowModel model;
  model.fluid = {1.0, 1.0 / re};  // U = L = 1
  model.discretisation.time = TimeScheme::steady;
  model.coupling.max_outer_iterations = 6000;
  // Re = 1000 converges slowly with SIMPLE: 1e-5 (OpenFOAM-normalised) takes ~2200 iterations
  // (1e-7 was not reached in 6000).
  model.coupling.tolerance = re > 500 ? 1e-5 : 1e-7;
  model.coupling.velocity_relaxation = re > 500 ? 0.6 : 0.7;
  model.coupling.pressure_relaxation = re > 500 ? 0.2 : 0.3;
  model.boundaries = by_name(m, {{"jmax", {BcType::wall, [](const Vec3&, double) { return Vec3(1, 0, 0); }, 0.0, ""}},
                                 {"jmin", {}}, {"imin", {}}, {"imax", {}}});
  FlowSolver solver(m, model);
  FlowState s = solver.initial_state(Vec3::Zero(), 0.0);
  const IterationReport r = solver.solve_steady(s);
  EXPECT_TRUE(r.converged) << "Re " << re << ": " << r.outer_iterations << " iterations";
  const auto grad = solver.velocity_gradient(s);
  const auto table = read_table("ghia1982_cavity_re100_re1000.csv");
  CavityErrors e;
  int count = 0;
  for (const auto& row : table) {
    // Interior points only: the wall values are boundary conditions, not results.
    if (row[0] > 0.0 && row[0] < 1.0) {
      const double u = sample(solver, s, grad, Vec3(0.5, row[0], 0.0)).x();
      const double d = std::abs(u - row[static_cast<std::size_t>(u_column)]);
      e.max_error = std::max(e.max_error, d);
      e.rms_error += d * d;
      ++count;
    }
    if (row[3] > 0.0 && row[3] < 1.0) {
      const double v = sample(solver, s, grad, Vec3(row[3], 0.5, 0.0)).y();
      const double d = std::abs(v - row[static_cast<std::size_t>(v_column)]);
      e.max_error = std::max(e.max_error, d);
      e.rms_error += d * d;
      ++count;
    }
  }
  e.rms_error = std::sqrt(e.rms_error / count);
  return e;
}

TEST(FlowValidation, LidDrivenCavityRe100MatchesGhiaCentrelines) {
  const CavityErrors e = cavity_against_ghia(64, 100.0, 1, 4);
  RecordProperty("max_error", std::to_string(e.max_error));
  RecordProperty("rms_error", std::to_string(e.rms_error));
  std::cout << "Re 100, 64x64: max |error| " << e.max_error << ", rms " << e.rms_error << " (lid speeds)\n";
  EXPECT_LT(e.max_error, 0.012);  // 0.0092 and 0.0037 measured (docs/theory/fvm.md)
  EXPECT_LT(e.rms_error, 0.005);
}

TEST(FlowValidation, LidDrivenCavityRe1000MatchesGhiaCentrelines) {
  const CavityErrors e = cavity_against_ghia(128, 1000.0, 2, 5);
  RecordProperty("max_error", std::to_string(e.max_error));
  RecordProperty("rms_error", std::to_string(e.rms_error));
  std::cout << "Re 1000, 128x128: max |error| " << e.max_error << ", rms " << e.rms_error << " (lid speeds)\n";
  EXPECT_LT(e.max_error, 0.01);  // 0.0076 and 0.0046 measured (docs/theory/fvm.md)
  EXPECT_LT(e.rms_error, 0.006);
}

// Benchmark 2D-1: steady flow past the cylinder at Re = 20; c_D, c_L and delta_p against the
// published reference intervals.
TEST(FlowValidation, SchaeferTurek2D1DragLiftAndPressureDropAreInThePublishedIntervals) {
  std::map<std::string, std::vector<double>> ref;
  {
    std::ifstream in(std::string(FLAPSIM_TEST_DATA) + "/schaefer_turek_1996_2d1.csv");
    std::string line;
    while (std::getline(in, line)) {
      if (line.empty() || line[0] == '#') continue;
      std::stringstream ss(line);
      std::string key, item;
      std::getline(ss, key, ',');
      std::vector<double> v;
      while (std::getline(ss, item, ',')) {
        try {
          v.push_back(item.empty() ? NAN : std::stod(item));
        } catch (const std::exception&) {
          v.push_back(NAN);
        }
      }
      ref[key] = v;
    }
  }
  ASSERT_TRUE(ref.count("drag_coefficient") && ref.count("lift_coefficient") && ref.count("pressure_difference"));
  generate::ChannelCylinderParams params;
  params.n_around = 128;
  params.n_radial = 24;
  params.growth = 1.08;
  const Mesh m = Mesh::from_elements(generate::channel_cylinder(params));
  const double h = 0.41, u_m = 0.3, d = 0.1;
  FlowModel model;
  model.fluid = {1.0, 1e-3};
  model.discretisation.time = TimeScheme::steady;
  model.discretisation.gradient = GradientScheme::least_squares;
  model.coupling.max_outer_iterations = 4000;
  model.coupling.tolerance = 1e-7;
  model.boundaries = by_name(
      m, {{"inlet", {BcType::velocity_inlet,
                     [=](const Vec3& x, double) { return parabolic_profile(u_m, x.y(), h, Vec3::UnitX()); }, 0.0, ""}},
          {"outlet", {BcType::pressure_outlet, {}, 0.0, ""}}, {"walls", {}}, {"cylinder", {}}});
  FlowSolver solver(m, model);
  FlowState s = solver.initial_state(Vec3::Zero(), 0.0);
  const IterationReport r = solver.solve_steady(s);
  EXPECT_TRUE(r.converged) << r.outer_iterations;
  const PatchForces f = patch_forces(m, solver.geometry(), model.fluid, s, m.find_patch("cylinder"), Vec3(0.2, 0.2, 0));
  const double u_mean = 2.0 / 3.0 * u_m;
  const double cd = force_coefficient(f.total().x(), 1.0, u_mean, d);
  const double cl = force_coefficient(f.total().y(), 1.0, u_mean, d);
  const auto gp = solver.pressure_gradient(s);
  auto p_at = [&](const Vec3& x) {
    const Index c = mesh::nearest_cell(m, x);
    return s.pressure[c] + gp[c].dot(x - m.cell_centroid(c));
  };
  // The two points lie on the cylinder: the wall pressure there, inverse-distance weighted from
  // the two nearest wall faces.
  const mesh::Patch& cyl = m.patches()[static_cast<std::size_t>(m.find_patch("cylinder"))];
  auto p_wall = [&](const Vec3& x) {
    Index f1 = -1, f2 = -1;
    double d1 = 1e300, d2 = 1e300;
    for (Index f = cyl.start; f < cyl.start + cyl.size; ++f) {
      const double d = (m.face_centroid(f) - x).norm();
      if (d < d1) {
        f2 = f1, d2 = d1, f1 = f, d1 = d;
      } else if (d < d2) {
        f2 = f, d2 = d;
      }
    }
    const Index ni = m.n_internal_faces();
    return (s.boundary_pressure[f1 - ni] / d1 + s.boundary_pressure[f2 - ni] / d2) / (1.0 / d1 + 1.0 / d2);
  };
  const double dp = p_wall(Vec3(0.15, 0.2, 0)) - p_wall(Vec3(0.25, 0.2, 0));
  std::cout << "delta_p from the nearest cells " << p_at(Vec3(0.15, 0.2, 0)) - p_at(Vec3(0.25, 0.2, 0)) << "\n";
  std::cout << m.n_cells() << " cells: c_D " << cd << ", c_L " << cl << ", delta_p " << dp << "\n";
  RecordProperty("cd", std::to_string(cd));
  RecordProperty("cl", std::to_string(cl));
  RecordProperty("dp", std::to_string(dp));
  EXPECT_GE(cd, ref["drag_coefficient"][1]);
  EXPECT_LE(cd, ref["drag_coefficient"][2]);
  EXPECT_GE(cl, ref["lift_coefficient"][1]);
  EXPECT_LE(cl, ref["lift_coefficient"][2]);
  EXPECT_GE(dp, ref["pressure_difference"][1]);
  EXPECT_LE(dp, ref["pressure_difference"][2]);
}

}  // namespace

namespace {

// C_a and k' of F = -rho pi a^2 (C_a du/dt + k' omega u), fitted over the last period of a run of
// cases/cfd/oscillating_cylinder_stokes.yaml (x = A (1 - cos omega t)).
std::pair<double, double> oscillating_cylinder_coefficients(const std::map<std::string, std::string>& overrides) {
  const FlowCase c = load_flow_case(std::string(FLAPSIM_SOURCE_DIR) + "/cases/cfd/oscillating_cylinder_stokes.yaml",
                                    overrides);
  const double a = 0.01, amplitude = c.blocks[0].motion.harmonic()->translation[0].amplitude;
  const double omega = 2 * M_PI * c.blocks[0].motion.harmonic()->translation[0].frequency, rho = c.model.fluid.density;
  FlowSimulation sim(c);
  const long n = std::lround((c.end_time - c.start_time) / c.time_step);
  const long per_period = std::lround(2 * M_PI / omega / c.time_step);
  double fu = 0, fa = 0, uu = 0, aa = 0;
  for (long k = 1; k <= n; ++k) {
    sim.advance(c.start_time + static_cast<double>(k) * c.time_step, c.time_step);
    if (k <= n - per_period) continue;
    const double t = sim.time();
    const double u = amplitude * omega * std::sin(omega * t), du = amplitude * omega * omega * std::cos(omega * t);
    const double f = sim.loads("cylinder/wall", Vec3::Zero()).total().x();
    fu += f * u, fa += f * du, uu += u * u, aa += du * du;
  }
  const double m = rho * M_PI * a * a;
  return {-fa / aa / m, -fu / uu / (m * omega)};
}

}  // namespace

TEST(FlowValidation, OscillatingCylinderForceMatchesStokesAndWang) {
  // beta = 1000, KC = 0.157, 64 x 73 cells to 40 radii, T/100, every step converged.
  const auto [c_a, k] = oscillating_cylinder_coefficients({});
  const auto wang = analytic::oscillating_cylinder_wang(1000.0);
  std::printf("oscillating cylinder, beta 1000: C_a = %.4f (Wang %.4f, %+.2f %%), k' = %.4f (Wang %.4f, %+.1f %%)\n",
              c_a, wang.added_mass, 100 * (c_a / wang.added_mass - 1), k, wang.damping, 100 * (k / wang.damping - 1));
  // Achieved: C_a +0.01 %, k' +7 % (the wall shear's one-sided gradient, first order; it falls to
  // +3.5 % on a grid twice as fine: docs/theory/fvm.md).
  EXPECT_NEAR(c_a, wang.added_mass, 0.005 * wang.added_mass);
  EXPECT_NEAR(k, wang.damping, 0.10 * wang.damping);
  // Without the viscous terms the force would be potential flow's: C_a = 1, k' = 0.
  EXPECT_GT(c_a - 1.0, 0.8 * (wang.added_mass - 1.0));
}

namespace time_order {

// Taylor-Green vortices on [0, pi]^2 (tests/cfd/fvm/fixtures.hpp), each step's outer iterations to
// `tolerance` (at most `outer`; 0: the solver's defaults): the velocity field at t = end.
std::vector<Vec3> taylor_green(int n, TimeScheme scheme, double dt, double viscosity, double end, int outer,
                               double tolerance) {
  FlowModel model;
  model.discretisation.time = scheme;
  if (outer > 0) model.coupling.max_outer_iterations = outer;
  if (tolerance > 0) model.coupling.tolerance = tolerance;
  return flapsim::cfd::fvm::testing::taylor_green_velocity(analytic::TaylorGreen{1.0, viscosity}, n, model, dt, end);
}

double max_norm_difference(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  double d = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, (a[i] - b[i]).norm());
  return d;
}

}  // namespace time_order

// Order p from the differences e_k = |u(dt_k) - u(dt_ref)| of two steps against one reference:
// e ~ C (dt^p - dt_ref^p), solved for p by bisection (the reference's own error taken out).
double observed_order(double e0, double e1, double dt0, double dt1, double dt_ref) {
  const auto f = [&](double p) {
    return std::log(e0 / e1) - std::log((std::pow(dt0, p) - std::pow(dt_ref, p)) / (std::pow(dt1, p) - std::pow(dt_ref, p)));
  };
  double lo = 0.1, hi = 6.0;
  for (int it = 0; it < 100; ++it) {
    const double mid = 0.5 * (lo + hi);
    (f(lo) * f(mid) <= 0.0 ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

TEST(FlowValidation, TimeSchemesReachTheirOrderOnTaylorGreenVortices) {
  // Viscous Taylor-Green vortices (nu = 0.25 m^2/s, velocity decay 2 nu = 0.5 /s) to t = 2 s on
  // 32^2 cells, each step's outer iterations converged (tolerance 1e-10): the difference from a
  // run with dt_ref = 6.25 ms on the same grid falls at the time scheme's order (the spatial
  // error, 1.3e-3 of the velocity, cancels; its dependence on dt through Rhie-Chow is far below).
  // TG_OUTER=0 TG_TOL=0 runs the solver's default outer iterations instead (docs/theory/fvm.md).
  const int outer = std::getenv("TG_OUTER") ? std::atoi(std::getenv("TG_OUTER")) : 150;
  const double tol = std::getenv("TG_TOL") ? std::atof(std::getenv("TG_TOL")) : 1e-10;
  const int n = 32;
  const double nu = 0.25, end = 2.0, dt_ref = 0.00625;
  const std::vector<double> dts = {0.2, 0.1, 0.05, 0.025};
  for (TimeScheme scheme : {TimeScheme::euler, TimeScheme::bdf2}) {
    const auto ref = time_order::taylor_green(n, scheme, dt_ref, nu, end, outer, tol);
    double scale = 0;
    for (const Vec3& u : ref) scale = std::max(scale, u.norm());
    std::vector<double> e;
    for (double dt : dts)
      e.push_back(time_order::max_norm_difference(time_order::taylor_green(n, scheme, dt, nu, end, outer, tol), ref) /
                  scale);
    const bool bdf2 = scheme == TimeScheme::bdf2;
    for (std::size_t k = 0; k + 1 < dts.size(); ++k) {
      const double p = observed_order(e[k], e[k + 1], dts[k], dts[k + 1], dt_ref);
      std::cout << (bdf2 ? "bdf2" : "euler") << " dt " << dts[k] << " -> " << dts[k + 1] << ": difference " << e[k]
                << " -> " << e[k + 1] << ", order " << p << "\n";
      RecordProperty(fmt::format("{}_order_{}", bdf2 ? "bdf2" : "euler", k), std::to_string(p));
      if (outer == 150 && tol == 1e-10) {
        EXPECT_NEAR(p, bdf2 ? 2.0 : 1.0, bdf2 ? 0.2 : 0.1) << dts[k];
      }
    }
  }
}
