// The incompressible finite-volume solver (src/flapsim/cfd/fvm/) against exact solutions:
// Poiseuille flow, free-stream preservation on moving and deforming meshes (GCL), a manufactured
// solution's convergence order, and the smoothness fixes of Eqs. (4.17) and (4.19).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "fixtures.hpp"
#include "flapsim/cfd/fvm/analytic.hpp"
#include "flapsim/cfd/generate/distorted_channel.hpp"
#include "flapsim/cfd/fvm/forces.hpp"
#include "flapsim/cfd/fvm/gradient.hpp"
#include "flapsim/cfd/mesh/motion.hpp"
#include "flapsim/core/error.hpp"

namespace {

using namespace flapsim::cfd;
using namespace flapsim::cfd::fvm;
using namespace flapsim::cfd::fvm::testing;
using mesh::Index;
constexpr double pi = std::numbers::pi;

// ---- gradients and face values -------------------------------------------------------------

TEST(Gradient, LeastSquaresIsExactForLinearFieldsOnDistortedMeshes) {
  const Mesh m = rectangle(12, 9, 0.0, 0.0, 1.2, 0.9, 0.3);
  const FvGeometry g = FvGeometry::build(m);
  const Vec3 a(2.0, -3.0, 0.0);
  auto phi_of = [&](const Vec3& x) { return 1.5 + a.dot(x); };
  std::vector<double> phi, bnd;
  for (Index c = 0; c < m.n_cells(); ++c) phi.push_back(phi_of(m.cell_centroid(c)));
  for (Index f = m.n_internal_faces(); f < m.n_faces(); ++f) bnd.push_back(phi_of(m.face_centroid(f)));
  std::vector<Vec3> grad;
  least_squares_gradient(m, g, phi, bnd, grad);
  for (Index c = 0; c < m.n_cells(); ++c) EXPECT_NEAR((grad[c] - a).norm(), 0.0, 1e-10) << c;
}

TEST(Gradient, GaussWithHighOrderFaceValuesConvergesToExactForLinearFields) {
  // Eq. (4.17) face values carry the (previous) gradient correction: iterating the Gauss
  // gradient converges to the exact gradient of a linear field on a skewed mesh; the midpoint
  // rule of Eq. (4.16) does not.
  const Mesh m = rectangle(10, 10, 0.0, 0.0, 1.0, 1.0, 0.25);
  const FvGeometry g = FvGeometry::build(m);
  const Vec3 a(1.0, 2.0, 0.0);
  std::vector<double> phi, bnd;
  for (Index c = 0; c < m.n_cells(); ++c) phi.push_back(a.dot(m.cell_centroid(c)));
  for (Index f = m.n_internal_faces(); f < m.n_faces(); ++f) bnd.push_back(a.dot(m.face_centroid(f)));
  auto worst_error = [&](bool high_order) {
    std::vector<Vec3> grad(phi.size(), Vec3::Zero()), prev;
    for (int it = 0; it < 30; ++it) {
      prev = grad;
      gauss_gradient(m, g, phi, bnd, prev, high_order, grad);
    }
    double e = 0.0;
    for (const auto& v : grad) e = std::max(e, (v - a).norm());
    return e;
  };
  EXPECT_LT(worst_error(true), 1e-8);
  EXPECT_GT(worst_error(false), 1e-2);
}

TEST(FaceValue, HighOrderInterpolationIsExactForLinearFieldsAtSkewedFaces) {
  const Mesh m = rectangle(6, 5, 0.0, 0.0, 1.0, 1.0, 0.3);
  const FvGeometry g = FvGeometry::build(m);
  EXPECT_GT(max_skewness(m, g), 0.01);
  const Vec3 a(-0.7, 1.9, 0.0);
  for (Index f = 0; f < m.n_internal_faces(); ++f) {
    const Index p = m.face_owner(f), n = m.face_neighbour(f);
    const double v = face_value(g, f, a.dot(m.cell_centroid(p)), a.dot(m.cell_centroid(n)), a, a, true);
    EXPECT_NEAR(v, a.dot(m.face_centroid(f)), 1e-12);
  }
}

// ---- steady flows ---------------------------------------------------------------------------

FlowModel steady_model(const Mesh& m, const std::map<std::string, BoundaryCondition>& bcs,
                       double rho, double mu) {
  FlowModel model;
  model.fluid = {rho, mu};
  model.discretisation.time = TimeScheme::steady;
  model.coupling.max_outer_iterations = 3000;
  model.coupling.tolerance = 1e-9;
  model.boundaries = conditions(m, bcs);
  tight_linear_solvers(model);
  return model;
}

TEST(FlowSolver, PoiseuilleChannelHasTheParabolicProfilePressureGradientAndWallShear) {
  const double h = 0.3, l = 1.2;
  const analytic::Poiseuille exact{0.01, h, 1.7894e-5};
  const Mesh m = rectangle(24, 16, 0.0, 0.0, l, h);
  FlowModel model = steady_model(
      m, {{"imin", inlet([&](const Vec3& x, double) { return exact.velocity(x); })},
          {"imax", outlet()}, {"jmin", wall()}, {"jmax", wall()}},
      1.225, exact.viscosity);
  FlowSolver solver(m, model);
  FlowState s = solver.initial_state(Vec3::Zero(), 0.0);
  const IterationReport r = solver.solve_steady(s);
  EXPECT_TRUE(r.converged) << r.outer_iterations;
  // Velocity: exact for a parabola with the second-order scheme, up to the boundary closures.
  double worst = 0.0;
  for (Index c = 0; c < m.n_cells(); ++c)
    worst = std::max(worst, (s.velocity[c] - exact.velocity(m.cell_centroid(c))).norm());
  EXPECT_LT(worst / exact.u_max, 5e-3);
  // Pressure gradient away from inlet and outlet.
  const auto gp = solver.pressure_gradient(s);
  for (Index c = 0; c < m.n_cells(); ++c) {
    const double x = m.cell_centroid(c).x();
    if (x > 0.3 * l && x < 0.7 * l) {
      EXPECT_NEAR(gp[c].x() / exact.pressure_gradient(), 1.0, 0.02) << c;
    }
  }
  // Wall shear force on each wall: tau_w times the length (the fluid drags the wall along +x).
  const PatchForces fb = patch_forces(m, solver.geometry(), model.fluid, s, m.find_patch("jmin"), Vec3::Zero());
  EXPECT_NEAR(fb.viscous.x() / (exact.wall_shear_stress() * l), 1.0, 0.03);
  EXPECT_NEAR(fb.pressure.x(), 0.0, 1e-12);
}

// Shared: steady SIMPLE on the manufactured vortex; returns the L2 velocity error.
double manufactured_error(int n, double perturb, ConvectionScheme conv, GradientScheme grad) {
  const analytic::ManufacturedVortex ex;
  const Mesh m = rectangle(n, n, 0.0, 0.0, 1.0, 1.0, perturb);
  const auto wall_velocity = [ex](const Vec3& x, double) { return ex.velocity(x); };
  FlowModel model = steady_model(m, {{"imin", wall(wall_velocity)}, {"imax", wall(wall_velocity)},
                                     {"jmin", wall(wall_velocity)}, {"jmax", wall(wall_velocity)}},
                                 ex.density, ex.viscosity);
  model.discretisation.convection = conv;
  model.discretisation.gradient = grad;
  model.body_force = [ex](const Vec3& x, double) { return ex.body_force(x); };
  FlowSolver solver(m, model);
  FlowState s = solver.initial_state(Vec3::Zero(), 0.0);
  const IterationReport r = solver.solve_steady(s);
  EXPECT_TRUE(r.converged) << "n = " << n;
  double e2 = 0.0, vol = 0.0;
  for (Index c = 0; c < m.n_cells(); ++c) {
    e2 += (s.velocity[c] - ex.velocity(m.cell_centroid(c))).squaredNorm() * m.cell_volume(c);
    vol += m.cell_volume(c);
  }
  return std::sqrt(e2 / vol);
}

TEST(FlowSolver, ManufacturedSolutionConvergesAtSecondOrderWithCentralConvection) {
  const double e1 = manufactured_error(16, 0.0, ConvectionScheme::central, GradientScheme::gauss);
  const double e2 = manufactured_error(32, 0.0, ConvectionScheme::central, GradientScheme::gauss);
  const double order = std::log2(e1 / e2);
  RecordProperty("order", std::to_string(order));
  EXPECT_GT(order, 1.8) << e1 << " " << e2;
}

TEST(FlowSolver, ManufacturedSolutionConvergesAtSecondOrderOnPerturbedMeshes) {
  const double e1 = manufactured_error(16, 0.2, ConvectionScheme::central, GradientScheme::least_squares);
  const double e2 = manufactured_error(32, 0.2, ConvectionScheme::central, GradientScheme::least_squares);
  const double order = std::log2(e1 / e2);
  RecordProperty("order", std::to_string(order));
  EXPECT_GT(order, 1.7) << e1 << " " << e2;
}

TEST(FlowSolver, UpwindConvectionIsFirstOrderAndLimitedLinearUpwindNearlySecond) {
  const double u1 = manufactured_error(16, 0.0, ConvectionScheme::upwind, GradientScheme::gauss);
  const double u2 = manufactured_error(32, 0.0, ConvectionScheme::upwind, GradientScheme::gauss);
  const double l1 = manufactured_error(16, 0.0, ConvectionScheme::linear_upwind, GradientScheme::gauss);
  const double l2 = manufactured_error(32, 0.0, ConvectionScheme::linear_upwind, GradientScheme::gauss);
  EXPECT_LT(std::log2(u1 / u2), 1.4);
  EXPECT_GT(std::log2(l1 / l2), 1.5);
  EXPECT_LT(l2, u2);
}

// ---- unsteady flows on moving meshes --------------------------------------------------------

// Uniform flow through a block whose nodes move; every boundary but the outlet is an inlet with
// the free-stream velocity, so uniform flow is an exact solution whatever the motion.
double free_stream_error(TimeScheme scheme, const std::function<Vec3(const Vec3&, double)>& position) {
  Mesh m = rectangle(12, 10, 0.0, 0.0, 1.2, 1.0);
  const std::vector<Vec3> reference = m.points();
  const Vec3 u_inf(0.3, -0.1, 0.0);
  FlowModel model;
  model.fluid = {1.0, 1e-3};
  model.discretisation.time = scheme;
  model.coupling.max_outer_iterations = 5;
  model.coupling.first_step_outer_iterations = 5;
  model.boundaries = conditions(m, {{"imin", uniform_inlet(u_inf)}, {"jmin", uniform_inlet(u_inf)},
                                    {"jmax", uniform_inlet(u_inf)}, {"imax", outlet()}});
  tight_linear_solvers(model);
  FlowSolver solver(m, model);
  FlowState s = solver.initial_state(u_inf, 0.0);
  const double dt = 0.05;
  double worst = 0.0, moved = 0.0;
  const std::vector<Vec3> start = m.cell_centroids();
  for (int step = 1; step <= 12; ++step) {
    const double t = step * dt;
    std::vector<Vec3> pts;
    for (const auto& x : reference) pts.push_back(position(x, t));
    const GridMotion motion = move_mesh(m, pts, dt);
    solver.advance(s, dt, &motion);
    for (Index c = 0; c < m.n_cells(); ++c) moved = std::max(moved, (m.cell_centroid(c) - start[c]).norm());
    for (Index c = 0; c < m.n_cells(); ++c) worst = std::max(worst, (s.velocity[c] - u_inf).norm());
    for (Index c = 0; c < m.n_cells(); ++c) worst = std::max(worst, std::abs(s.pressure[c]));
  }
  EXPECT_GT(moved, 0.01);  // the cells did move (a tenth of a cell or more)
  return worst;
}

Vec3 deformed(const Vec3& x, double t) {
  // Interior nodes move, boundary nodes stay: cells change volume and shape (warping the faces).
  const double bump = std::sin(pi * x.x() / 1.2) * std::sin(pi * x.y());
  return x + 0.08 * bump * std::sin(4.0 * t) * Vec3(1.0, 0.7, 0.0);
}

Vec3 rigidly_moved(const Vec3& x, double t) {
  const double a = 0.3 * std::sin(3.0 * t);
  const Eigen::Matrix3d r = Eigen::AngleAxisd(a, Vec3::UnitZ()).toRotationMatrix();
  return Vec3(0.05 * t, 0.02 * std::sin(5.0 * t), 0.0) + r * (x - Vec3(0.6, 0.5, 0.0)) + Vec3(0.6, 0.5, 0.0);
}

TEST(FlowSolver, UniformFlowStaysUniformOnDeformingMeshesWithEuler) {
  EXPECT_LT(free_stream_error(TimeScheme::euler, deformed), 1e-10);
}
TEST(FlowSolver, UniformFlowStaysUniformOnDeformingMeshesWithBdf2) {
  EXPECT_LT(free_stream_error(TimeScheme::bdf2, deformed), 1e-10);
}
TEST(FlowSolver, UniformFlowStaysUniformOnRotatingTranslatingMeshes) {
  EXPECT_LT(free_stream_error(TimeScheme::bdf2, rigidly_moved), 1e-10);
}

// ---- small time steps (Sec. 4.3.2) -----------------------------------------------------------

// Developed channel flow on a skewed mesh, solved steady, then continued with `steps` time
// steps of size dt. Physically nothing changes; the pressure may not either.
struct SmallStepResult {
  double checkerboard_steady = 0.0;
  double checkerboard = 0.0;
  std::vector<double> divergence;  // per step
};

SmallStepResult channel_continued(double dt, int steps, bool fix) {
  const double h = 0.3, l = 0.9;
  const analytic::Poiseuille exact{0.01, h, 1.7894e-5};
  const Mesh m = rectangle(30, 10, 0.0, 0.0, l, h, 0.2);
  FlowModel model;
  model.discretisation.time = TimeScheme::steady;
  model.coupling.small_time_step_fix = fix;
  model.coupling.max_outer_iterations = 3000;
  model.coupling.first_step_outer_iterations = 50;
  model.coupling.tolerance = 1e-9;
  model.boundaries = conditions(m, {{"imin", inlet([&](const Vec3& x, double) { return exact.velocity(x); })},
                                    {"imax", outlet()}, {"jmin", wall()}, {"jmax", wall()}});
  tight_linear_solvers(model);
  SmallStepResult out;
  FlowState s;
  {
    FlowSolver steady(m, model);
    s = steady.initial_state(Vec3::Zero(), 0.0);
    EXPECT_TRUE(steady.solve_steady(s).converged);
    out.checkerboard_steady = checkerboard(m, s.pressure);
  }
  model.discretisation.time = TimeScheme::euler;
  model.coupling.max_outer_iterations = 10;
  FlowSolver solver(m, model);
  for (int k = 0; k < steps; ++k) {
    const IterationReport r = solver.advance(s, dt, nullptr);
    out.divergence.push_back(r.divergence_rms);
  }
  out.checkerboard = checkerboard(m, s.pressure);
  return out;
}

TEST(FlowSolver, SmallTimeStepFixKeepsThePressureFreeOfCheckerboard) {
  // Sec. 4.3.2: at dt = 0.1 ms the Rhie-Chow pressure term fades (a_P ~ rho V / dt) and the
  // pressure develops a checkerboard within a few steps; Eq. (4.19) removes it.
  const SmallStepResult with_fix = channel_continued(1e-4, 3, true);
  const SmallStepResult without = channel_continued(1e-4, 3, false);
  RecordProperty("checkerboard_steady", std::to_string(with_fix.checkerboard_steady));
  RecordProperty("checkerboard_with_fix", std::to_string(with_fix.checkerboard));
  RecordProperty("checkerboard_without_fix", std::to_string(without.checkerboard));
  std::cout << "checkerboard: steady " << with_fix.checkerboard_steady << ", dt 0.1 ms with (4.19) "
            << with_fix.checkerboard << ", without " << without.checkerboard << "\n";
  EXPECT_LT(with_fix.checkerboard, 2.0 * with_fix.checkerboard_steady + 1e-3);
  EXPECT_GT(without.checkerboard, 5.0 * with_fix.checkerboard);
}

TEST(FlowSolver, ContinuityResidualDoesNotGrowOverManySmallSteps) {
  // Sec. 4.3.2 / Eq. (4.20): with the fix, the divergence of the cell velocity stays at its
  // first-step level.
  const SmallStepResult r = channel_continued(1e-4, 30, true);
  const double first = r.divergence.front();
  for (std::size_t k = 1; k < r.divergence.size(); ++k) EXPECT_LT(r.divergence[k], 1.5 * first + 1e-12) << k;
}

// ---- robustness -----------------------------------------------------------------------------

TEST(FlowSolver, NonFiniteFieldsStopTheStepAndKeepTheLastFiniteState) {
  const Mesh m = rectangle(8, 8, 0.0, 0.0, 1.0, 1.0);
  FlowModel model;
  model.boundaries = conditions(m, {{"imin", wall()}, {"imax", wall()}, {"jmin", wall()}, {"jmax", wall()}});
  model.body_force = [](const Vec3&, double t) {
    return t > 0.25 ? Vec3(std::nan(""), 0.0, 0.0) : Vec3(1e-3, 0.0, 0.0);
  };
  FlowSolver solver(m, model);
  FlowState s = solver.initial_state(Vec3::Zero(), 0.0);
  solver.advance(s, 0.1, nullptr);
  solver.advance(s, 0.1, nullptr);
  const FlowState before = s;
  EXPECT_THROW(solver.advance(s, 0.1, nullptr), flapsim::SimulationError);
  EXPECT_EQ(s.step, before.step);
  EXPECT_DOUBLE_EQ(s.time, before.time);
  for (Index c = 0; c < m.n_cells(); ++c) EXPECT_TRUE(s.velocity[c].allFinite());
}

TEST(FlowSolver, MissingConditionsAndOversetPatchesAreRefused) {
  const Mesh m = rectangle(4, 4, 0.0, 0.0, 1.0, 1.0);
  FlowModel model;
  model.boundaries = {BoundaryCondition{}};
  EXPECT_THROW(FlowSolver(m, model), flapsim::ConfigError);
  // An overset boundary needs the overset coupling before anything is solved.
  model.boundaries = conditions(m, {{"imin", {BcType::overset, {}, 0.0, ""}}});
  FlowSolver solver(m, model);
  FlowState s = solver.initial_state(Vec3::Zero(), 0.0);
  EXPECT_THROW(solver.advance(s, 0.1), flapsim::ConfigError);
  EXPECT_THROW(solver.solve_steady(s), flapsim::ConfigError);
}

}  // namespace

namespace {

using namespace flapsim::cfd;
using namespace flapsim::cfd::fvm;
using namespace flapsim::cfd::fvm::testing;

// Fig. 4.11: developing channel flow through a partially distorted mesh; roughness of u_x
// across the distorted section (mean |second difference| along each column, relative to the
// mean velocity), with the face interpolation of Eq. (4.16) or (4.17).
// The Fig. 4.11 channel of these tests: 60 x 12 cells, the middle third zig-zagged by 0.3 dy.
generate::DistortedChannelParams test_channel() {
  generate::DistortedChannelParams p;
  p.nx = 60;
  p.ny = 12;
  p.amplitude = 0.3;
  return p;
}

double channel_roughness(bool high_order) {
  const generate::DistortedChannelParams p = test_channel();
  const Mesh m = Mesh::from_elements(generate::distorted_channel(p));
  FlowModel model;  // Fluent's default air, Re_h = 205 (spec/cfd.md §8 case 1)
  model.discretisation.time = TimeScheme::euler;
  model.coupling.high_order_face_interpolation = high_order;
  model.coupling.max_outer_iterations = 20;
  model.coupling.tolerance = 1e-7;
  model.boundaries = conditions(m, {{"inlet", uniform_inlet(Vec3(0.01, 0, 0))}, {"outlet", outlet()},
                                    {"bottom", wall()}, {"top", wall()}});
  tight_linear_solvers(model);
  FlowSolver solver(m, model);
  FlowState s = solver.initial_state(Vec3::Zero(), 0.0);
  for (int k = 0; k < 20; ++k) solver.advance(s, 0.1, nullptr);
  // Cells of the distorted middle third, by column (the grid is structured: cell = i + nx j).
  double rough = 0.0;
  int count = 0;
  for (int i = p.nx / 3 + 1; i < 2 * p.nx / 3 - 1; ++i)
    for (int j = 1; j + 1 < p.ny; ++j) {
      const auto ul = [&](int ii) { return s.velocity[static_cast<std::size_t>(ii + p.nx * j)].x(); };
      rough += std::abs(ul(i - 1) - 2.0 * ul(i) + ul(i + 1));
      ++count;
    }
  return rough / count / 0.01;
}

TEST(FlowSolver, DistortedChannelVelocityIsSmoothWithEitherFaceInterpolation) {
  // The dissertation saw a non-smooth u_x in the distorted section with the midpoint faces of
  // Eq. (4.16) and a smooth one with (4.17). On this zig-zag mesh both stay smooth (the
  // measured roughness is within a few per cent of each other, docs/theory/fvm.md); the test
  // bounds both, so a discretisation that breaks on skewed faces fails it.
  const double midpoint = channel_roughness(false);
  const double high_order = channel_roughness(true);
  RecordProperty("roughness_midpoint", std::to_string(midpoint));
  RecordProperty("roughness_high_order", std::to_string(high_order));
  std::cout << "u_x roughness in the distorted section: midpoint (4.16) " << midpoint
            << ", high order (4.17) " << high_order << "\n";
  EXPECT_LT(high_order, 0.003);  // 0.0020 and 0.0021 measured
  EXPECT_LT(midpoint, 0.003);
}

// Fully developed Poiseuille flow through the distorted channel (the exact parabola at the
// inlet, so the exact solution is that parabola everywhere): the largest velocity error in the
// distorted section [u_max], with the face values of Eq. (4.16) or (4.17). Unlike the roughness
// above, this measures the face interpolation itself: the zig-zag centroids make a second
// difference of the exact u_x non-zero, while the error against the parabola is zero for a
// scheme exact on quadratics.
double distorted_poiseuille_error(bool high_order) {
  const generate::DistortedChannelParams p = test_channel();
  const Mesh m = Mesh::from_elements(generate::distorted_channel(p));
  const analytic::Poiseuille exact{0.01, p.height, 1.7894e-5};
  FlowModel model = steady_model(
      m, {{"inlet", inlet([&](const Vec3& x, double) { return exact.velocity(x); })},
          {"outlet", outlet()}, {"bottom", wall()}, {"top", wall()}},
      1.225, exact.viscosity);
  model.coupling.high_order_face_interpolation = high_order;
  FlowSolver solver(m, model);
  FlowState s = solver.initial_state(Vec3::Zero(), 0.0);
  const IterationReport r = solver.solve_steady(s);
  EXPECT_TRUE(r.converged) << r.outer_iterations;
  double worst = 0.0;
  for (Index c = 0; c < m.n_cells(); ++c) {
    const Vec3 x = m.cell_centroid(c);
    if (x.x() < p.section_start * p.length || x.x() > p.section_end * p.length) continue;
    worst = std::max(worst, (s.velocity[c] - exact.velocity(x)).norm() / exact.u_max);
  }
  return worst;
}

TEST(FlowSolver, HighOrderFaceValuesOfEq417KeepPoiseuilleFlowExactOnTheDistortedSection) {
  const double midpoint = distorted_poiseuille_error(false);
  const double high_order = distorted_poiseuille_error(true);
  RecordProperty("error_midpoint", std::to_string(midpoint));
  RecordProperty("error_high_order", std::to_string(high_order));
  std::cout << "Poiseuille in the distorted section, max |u - u_exact| / u_max: midpoint (4.16) "
            << midpoint << ", high order (4.17) " << high_order << "\n";
  EXPECT_LT(high_order, 0.025);        // 0.018 measured
  EXPECT_GT(midpoint, 4.0 * high_order);  // 10x measured: the test tells the two apart
}

}  // namespace

namespace {

using namespace flapsim::cfd;
using namespace flapsim::cfd::fvm;
using namespace flapsim::cfd::fvm::testing;
using mesh::Index;

Mesh box3(int nx, int ny, int nz, const Vec3& lo, const Vec3& hi) {
  return Mesh::from_elements(mesh::structured_block("box", nx + 1, ny + 1, nz + 1, [&](int i, int j, int k) {
    return Vec3(lo.x() + (hi.x() - lo.x()) * i / nx, lo.y() + (hi.y() - lo.y()) * j / ny,
                lo.z() + (hi.z() - lo.z()) * k / nz);
  }));
}

TEST(FlowSolver3D, PlanePoiseuilleInAHexBlockWithSlipSides) {
  const double h = 0.3, l = 0.9;
  const analytic::Poiseuille exact{0.01, h, 1.7894e-5};
  const Mesh m = box3(18, 12, 3, Vec3(0, 0, 0), Vec3(l, h, 0.1));
  FlowModel model;
  model.discretisation.time = TimeScheme::steady;
  model.coupling.max_outer_iterations = 3000;
  model.coupling.tolerance = 1e-8;
  const BoundaryCondition slip{BcType::slip, {}, 0.0, "slip"};
  model.boundaries = conditions(m, {{"imin", inlet([&](const Vec3& x, double) { return exact.velocity(x); })},
                                    {"imax", outlet()}, {"jmin", wall()}, {"jmax", wall()},
                                    {"kmin", slip}, {"kmax", slip}});
  tight_linear_solvers(model);
  FlowSolver solver(m, model);
  FlowState s = solver.initial_state(Vec3::Zero(), 0.0);
  EXPECT_TRUE(solver.solve_steady(s).converged);
  double worst = 0.0;
  for (Index c = 0; c < m.n_cells(); ++c)
    worst = std::max(worst, (s.velocity[c] - exact.velocity(m.cell_centroid(c))).norm());
  EXPECT_LT(worst / exact.u_max, 1e-2);
}

TEST(FlowSolver3D, UniformFlowStaysUniformOnADeformingHexBlock) {
  Mesh m = box3(8, 6, 5, Vec3(0, 0, 0), Vec3(1.0, 0.8, 0.6));
  const std::vector<Vec3> reference = m.points();
  const Vec3 u_inf(0.2, -0.05, 0.1);
  FlowModel model;
  model.fluid = {1.0, 1e-3};
  model.discretisation.time = TimeScheme::bdf2;
  model.coupling.max_outer_iterations = 4;
  model.coupling.first_step_outer_iterations = 4;
  model.boundaries = conditions(m, {{"imin", uniform_inlet(u_inf)}, {"jmin", uniform_inlet(u_inf)},
                                    {"jmax", uniform_inlet(u_inf)}, {"kmin", uniform_inlet(u_inf)},
                                    {"kmax", uniform_inlet(u_inf)}, {"imax", outlet()}});
  tight_linear_solvers(model);
  FlowSolver solver(m, model);
  FlowState s = solver.initial_state(u_inf, 0.0);
  const double dt = 0.05;
  double worst = 0.0;
  for (int step = 1; step <= 8; ++step) {
    std::vector<Vec3> pts;
    for (const auto& x : reference) {
      const double bump = std::sin(pi * x.x()) * std::sin(pi * x.y() / 0.8) * std::sin(pi * x.z() / 0.6);
      pts.push_back(x + 0.05 * bump * std::sin(3.0 * step * dt) * Vec3(1.0, 0.6, -0.8));
    }
    const GridMotion motion = move_mesh(m, pts, dt);
    solver.advance(s, dt, &motion);
    for (Index c = 0; c < m.n_cells(); ++c) worst = std::max(worst, (s.velocity[c] - u_inf).norm());
  }
  EXPECT_LT(worst, 1e-10);
}

}  // namespace

namespace {

using namespace flapsim::cfd;
using namespace flapsim::cfd::fvm;
using namespace flapsim::cfd::fvm::testing;

TEST(Analytic, StokesBesselFormOfTheOscillatingCylinderAgreesWithWangsExpansion) {
  // Two independent evaluations of the small-amplitude force: Stokes' K_1/K_0 ratio by its
  // asymptotic series, and Wang's three-term expansion in beta.
  for (double beta : {100.0, 1000.0, 8000.0}) {
    const auto s = analytic::oscillating_cylinder_stokes(beta), w = analytic::oscillating_cylinder_wang(beta);
    EXPECT_NEAR(s.added_mass, w.added_mass, 3.0 / (beta * beta)) << beta;
    EXPECT_NEAR(s.damping, w.damping, 3.0 / (beta * beta)) << beta;
  }
  // The potential-flow limit: C_a -> 1, k' -> 0 as beta grows.
  const auto far = analytic::oscillating_cylinder_wang(1e12);
  EXPECT_NEAR(far.added_mass, 1.0, 1e-5);
  EXPECT_NEAR(far.damping, 0.0, 1e-5);
  EXPECT_NEAR(analytic::oscillating_cylinder_wang(1000.0).added_mass, 1.0714, 1e-4);
}

TEST(Analytic, TaylorGreenVorticesSolveTheNavierStokesEquations) {
  // Finite differences of the exact fields: continuity and momentum residuals vanish.
  const analytic::TaylorGreen tg{1.2, 0.03};
  const double h = 1e-4;
  for (const Vec3& x : {Vec3(0.3, 0.7, 0), Vec3(2.1, 1.3, 0), Vec3(-0.4, 2.9, 0)}) {
    const double t = 0.8;
    const Vec3 ex(h, 0, 0), ey(0, h, 0);
    const Vec3 u = tg.velocity(x, t);
    const Vec3 dudt = (tg.velocity(x, t + h) - tg.velocity(x, t - h)) / (2 * h);
    const Vec3 dudx = (tg.velocity(x + ex, t) - tg.velocity(x - ex, t)) / (2 * h);
    const Vec3 dudy = (tg.velocity(x + ey, t) - tg.velocity(x - ey, t)) / (2 * h);
    const Vec3 lap = (tg.velocity(x + ex, t) + tg.velocity(x - ex, t) + tg.velocity(x + ey, t) +
                      tg.velocity(x - ey, t) - 4.0 * u) / (h * h);
    const Vec3 grad_p((tg.pressure(x + ex, t) - tg.pressure(x - ex, t)) / (2 * h),
                      (tg.pressure(x + ey, t) - tg.pressure(x - ey, t)) / (2 * h), 0.0);
    EXPECT_NEAR(dudx.x() + dudy.y(), 0.0, 1e-7);
    const Vec3 r = tg.density * (dudt + u.x() * dudx + u.y() * dudy) + grad_p - tg.viscosity * lap;
    EXPECT_LT(r.norm(), 1e-5);
  }
}

// Taylor-Green vortices in [0, pi]^2 with the exact velocity on the boundary, advanced to t = 2
// from the exact start; the velocity field against a reference run.
std::vector<Vec3> taylor_green_run(int outer, int correctors, double alpha_u, double alpha_p, double dt,
                                   double viscosity = 0.01, double end = 2.0) {
  FlowModel model;
  model.discretisation.time = TimeScheme::euler;
  model.coupling.max_outer_iterations = outer;
  model.coupling.first_step_outer_iterations = outer;
  model.coupling.tolerance = 1e-12;
  model.coupling.pressure_correctors = correctors;
  model.coupling.velocity_relaxation = alpha_u;
  model.coupling.pressure_relaxation = alpha_p;
  tight_linear_solvers(model);
  return taylor_green_velocity(analytic::TaylorGreen{1.0, viscosity}, 24, model, dt, end);
}

double max_difference(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  double d = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, (a[i] - b[i]).norm());
  return d;
}

TEST(FlowSolver, PisoCorrectorsReachTheCoupledSolutionOfEachStepWhereOneCorrectionFails) {
  // One momentum predictor per step, nu dt / h^2 = 2.9: the neighbours' share of the velocity
  // correction that SIMPLE drops is large. One unrelaxed correction per step drifts away from
  // the coupled solution (SIMPLE iterated to convergence in every step); PISO's correctors
  // stay with it, a third a little closer than the second.
  const double dt = 0.05, nu = 0.5, end = 0.5;
  const auto coupled = taylor_green_run(60, 1, 0.8, 0.5, dt, nu, end);
  double scale = 0.0;
  for (const Vec3& u : coupled) scale = std::max(scale, u.norm());
  const double e2 = max_difference(taylor_green_run(1, 2, 1.0, 1.0, dt, nu, end), coupled) / scale;
  const double e3 = max_difference(taylor_green_run(1, 3, 1.0, 1.0, dt, nu, end), coupled) / scale;
  double e1 = INFINITY;
  try {
    e1 = max_difference(taylor_green_run(1, 1, 1.0, 1.0, dt, nu, end), coupled) / scale;
  } catch (const flapsim::SimulationError&) {
  }
  std::cout << "max |u - u_coupled| / max |u| at t = 0.5 s: 1 correction " << e1 << ", PISO 2 correctors "
            << e2 << ", 3 correctors " << e3 << "\n";
  RecordProperty("piso2_difference", std::to_string(e2));
  RecordProperty("piso3_difference", std::to_string(e3));
  EXPECT_LT(e2, 0.005);
  EXPECT_LE(e3, e2);
  EXPECT_GT(e1, 100.0 * e2);
}

}  // namespace
