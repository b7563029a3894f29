// QS blade-element loads (Eqs. 2.12–2.21) against closed-form span integrals and identities.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "flapsim/aero/analytic.hpp"
#include "flapsim/aero/blade_elements.hpp"
#include "flapsim/aero/qs_wing.hpp"
#include "flapsim/core/constants.hpp"
#include "flapsim/wing/pitch_dynamics.hpp"

namespace flapsim::aero {
namespace {

constexpr double pi = constants::pi;
constexpr double R = 15e-3, c = 4e-3, dh = 0.8e-3;

QsModel model_p2() {
  QsModel m;
  m.density = 1.2;
  m.coefficients.CL1 = 1.17;
  m.coefficients.CL2 = 0.25;
  m.coefficients.CL3 = 0.1;  // non-zero to exercise every term of (2.17)
  return m;
}

// A motion at a fixed angle of attack with pitch and flap rates and accelerations.
WingMotion hover_motion(double theta) {
  control::AngleSample phi{0.3, 600.0, -4.0e5};
  return wing::wing_motion(phi, theta, -900.0, 2.0e5);
}

double rel(double a, double b) { return std::abs(a - b) / std::max(std::abs(b), 1e-300); }

TEST(QsWing, RectangularWingEachComponentEqualsClosedFormSpanIntegrals) {
  const Planform p = Planform::analytic(Planform::Shape::kRectangle, R, c, dh);
  const BladeElements e = make_blade_elements(p, 4000);
  QsModel m = model_p2();
  // Every centre-of-pressure law (Eqs. 2.20, 2.21, quarter chord, linear), each evaluated by
  // the closed form on its own.
  for (const CopModel cop : {CopModel::kQuarterChord, CopModel::kClassic, CopModel::kRevised, CopModel::kLinear})
  for (double theta : {-1.0, -0.4, 0.3, 1.2}) {
    m.coefficients.cop = cop;
    m.coefficients.cop_offset = 0.18;
    m.coefficients.cop_slope = 0.55;
    const WingMotion w = hover_motion(theta);
    const QsLoads exact = rectangular_wing_loads(R, c, dh, m, w);
    const QsLoads num = qs_loads_elementwise(e, m, w);
    for (int k = 0; k < kComponents; ++k) {
      SCOPED_TRACE(std::string(kComponentNames[k]) + " cop law " + std::to_string(static_cast<int>(cop)));
      // Midpoint rule: O(1/N²) error in the r² and r³ moments.
      EXPECT_LT(rel(num.force[k], exact.force[k]), 1e-7);
      EXPECT_LT(rel(num.moment_w[k].x(), exact.moment_w[k].x()), 1e-7);
      EXPECT_LT(rel(num.moment_w[k].y(), exact.moment_w[k].y()), 1e-7);
      EXPECT_EQ(num.moment_w[k].z(), 0.0);
    }
  }
}

TEST(QsWing, BladeElementSumConvergesAtSecondOrder) {
  const Planform p = Planform::analytic(Planform::Shape::kRectangle, R, c, dh);
  const QsModel m = model_p2();
  const WingMotion w = hover_motion(-0.5);
  const double exact = rectangular_wing_loads(R, c, dh, m, w).force[kTrans];
  const double e1 = std::abs(qs_loads(make_blade_elements(p, 20), m, w).force[kTrans] - exact);
  const double e2 = std::abs(qs_loads(make_blade_elements(p, 40), m, w).force[kTrans] - exact);
  EXPECT_NEAR(std::log2(e1 / e2), 2.0, 0.05);
}

TEST(QsWing, UniformIncidenceSumsEqualElementLoopForEveryPlanform) {
  const QsModel m = model_p2();
  for (auto shape : {Planform::Shape::kRectangle, Planform::Shape::kSemiEllipse,
                     Planform::Shape::kEllipse, Planform::Shape::kBio}) {
    const BladeElements e = make_blade_elements(Planform::analytic(shape, R, c, dh), 37);
    for (double theta : {-1.3, -0.2, 0.7}) {
      WingMotion w = hover_motion(theta);
      w.a_root_w = {0.5, -0.2, 3.0};  // root acceleration enters the added mass only
      const QsLoads a = qs_loads_uniform(e, m, w), b = qs_loads_elementwise(e, m, w);
      EXPECT_NEAR(a.alpha, b.alpha, 1e-14);
      for (int k = 0; k < kComponents; ++k) {
        EXPECT_LT(rel(a.force[k], b.force[k]), 1e-12) << kComponentNames[k];
        EXPECT_LT((a.moment_w[k] - b.moment_w[k]).norm(), 1e-12 * b.moment_w[k].norm() + 1e-300);
      }
    }
  }
}

TEST(QsWing, PureTranslationGivesNormalForceCoefficientTimesDynamicPressure) {
  // Root translating at speed U in the plate's x–z plane at angle α to e_x, no rotation.
  const Planform p = Planform::analytic(Planform::Shape::kSemiEllipse, R, c, dh);
  const BladeElements e = make_blade_elements(p, 200);
  const QsModel m = model_p2();
  const double S = [&] {
    double s = 0;
    for (int i = 0; i < e.size(); ++i) s += e.chord[i] * e.dr[i];
    return s;
  }();
  const double U = 2.0;
  for (double alpha : {0.2, 0.8, pi / 2, 2.0}) {
    WingMotion w;
    w.v_root_w = {U * std::cos(alpha), 0.0, U * std::sin(alpha)};
    const QsLoads L = qs_loads(e, m, w);
    const LiftDrag ld = lift_drag_coefficients(m.coefficients, std::cos(alpha), std::sin(alpha));
    const double CN = ld.CL * std::cos(alpha) + ld.CD * std::sin(alpha);
    EXPECT_NEAR(L.alpha, alpha, 1e-12);
    EXPECT_LT(rel(L.force[kTrans], -CN * 0.5 * m.density * U * U * S), 1e-12);
    EXPECT_EQ(L.force[kRot1], 0.0);
    EXPECT_EQ(L.force[kRot2], 0.0);
    EXPECT_EQ(L.force[kAdd], 0.0);
  }
}

// Eqs. (2.13)-(2.19) integrated along the span in the test, from the spec's formulas, for a
// rectangle whose root moves while it flaps and pitches: the incident velocity then changes
// magnitude and direction along the span (issue 13: root motion had no independent check).
// Gauss-Legendre on [0, R] in 200 panels of 4 points.
TEST(QsWing, LoadsWithRootMotionEqualAnIndependentSpanIntegration) {
  QsModel m = model_p2();
  m.coefficients.cop = CopModel::kRevised;
  const QsCoefficients& k = m.coefficients;
  const Planform p = Planform::analytic(Planform::Shape::kRectangle, R, c, dh);
  const BladeElements e = make_blade_elements(p, 4000);
  WingMotion w = hover_motion(-0.4);
  w.v_root_w = {0.7, -0.3, -1.1};  // m/s: comparable to the flapping speed at mid-span
  w.a_root_w = {2.0, 1.0, -40.0};
  const double wx = w.omega_w.x(), wy = w.omega_w.y(), wz = w.omega_w.z();
  const double xd = c / 2 - dh, xle = -dh, xte = c - dh;
  const double gl_x[4] = {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563, 0.8611363115940526};
  const double gl_w[4] = {0.3478548451374538, 0.6521451548625461, 0.6521451548625461, 0.3478548451374538};
  double F[4] = {0, 0, 0, 0}, My[4] = {0, 0, 0, 0}, Mx = 0;
  const int panels = 200;
  for (int j = 0; j < panels; ++j)
    for (int g = 0; g < 4; ++g) {
      const double h = R / panels, r = (j + 0.5) * h + 0.5 * h * gl_x[g], dr = 0.5 * h * gl_w[g];
      // [2.14] velocity of the pitch-axis point v_root + ω × [0, r, 0], spanwise part dropped.
      const double vx = w.v_root_w.x() - wz * r, vz = w.v_root_w.z() + wx * r;
      const double vn = std::hypot(vx, vz);
      const double alpha = std::acos(vx / vn);  // [2.15]: the angle to e_x, in [0, π]
      const double CL = k.CL1 * std::sin(2 * alpha) + k.CL2 * std::sin(2 * alpha) * std::cos(alpha) +
                        k.CL3 * std::sin(2 * alpha) * std::sin(alpha);                 // [2.17]
      const double CD = 0.5 * (k.CD_max + k.CD0) - 0.5 * (k.CD_max - k.CD0) * std::cos(2 * alpha);  // [2.16b]
      const double CN = CL * std::cos(alpha) + CD * std::sin(alpha);
      const double f_tr = -(vz > 0 ? 1.0 : -1.0) * CN * 0.5 * m.density * vn * vn * c * dr;  // [2.13a]
      const double f_r1 = -k.C_rot * m.density * vn * wy * c * c * dr;                     // [2.13b]
      const auto xi_int = [&](int pow_) {  // ∫ ξ^pow |ξ| dξ over the chord
        return (std::pow(xte, pow_ + 1) * std::abs(xte) - std::pow(xle, pow_ + 1) * std::abs(xle)) / (pow_ + 2);
      };
      const double f_r2 = -0.5 * m.density * k.C_rd * wy * std::abs(wy) * xi_int(1) * dr;  // [2.13c]
      // Normal acceleration of the section midpoint [-x_d, r, 0]: a_root + ω̇ × p + ω × (ω × p), z.
      const Vec3 pt(-xd, r, 0.0);
      const double a_n = (w.a_root_w + w.omega_dot_w.cross(pt) + w.omega_w.cross(w.omega_w.cross(pt))).z();
      const double f_ad = -k.C_add * 0.25 * std::numbers::pi * m.density * c * c * dr * a_n;  // [2.13d]
      const double xcp = 0.25 + 0.4 / std::numbers::pi * alpha;  // [2.21]
      const double f[4] = {f_tr, f_r1, f_r2, f_ad};
      const double arm[4] = {xcp * c - dh, k.x_rot * c - dh, 0.0, xd};  // [2.19b]
      for (int q = 0; q < 4; ++q) {
        F[q] += f[q];
        My[q] += arm[q] * f[q];
        Mx += k.C_nc * r * f[q];  // [2.19a]
      }
      My[2] += -0.5 * m.density * k.C_rd * wy * std::abs(wy) * xi_int(2) * dr;
    }
  const QsLoads L = qs_loads(e, m, w);
  double mx = 0;
  for (int q = 0; q < kComponents; ++q) {
    SCOPED_TRACE(kComponentNames[q]);
    EXPECT_LT(rel(L.force[q], F[q]), 1e-6);
    EXPECT_LT(rel(L.moment_w[q].y(), My[q]), 1e-6);
    mx += L.moment_w[q].x();
  }
  EXPECT_LT(rel(mx, Mx), 1e-6);
  // Root motion is not a uniform shift here: the normal velocity changes sign along the span
  // (the strips near the root meet the flow from the other side).
  EXPECT_LT(w.v_root_w.z(), 0.0);
  EXPECT_GT(w.v_root_w.z() + wx * R, 0.0);
}

TEST(QsWing, LiftAndDragCoefficientsMatchDickinsonForms) {
  QsCoefficients k;  // classic: CL = 1.35 sin 2α (2.16a)
  k.CL2 = k.CL3 = 0;
  for (double a : {0.1, 0.6, 1.2, 2.5}) {
    const LiftDrag ld = lift_drag_coefficients(k, std::cos(a), std::sin(a));
    EXPECT_NEAR(ld.CL, 1.35 * std::sin(2 * a), 1e-14);
    EXPECT_NEAR(ld.CD, 0.5 * (2.38 + 0.29) - 0.5 * (2.38 - 0.29) * std::cos(2 * a), 1e-14);
  }
  // Drag extremes: CD0 at 0, CD_max at π/2.
  EXPECT_NEAR(lift_drag_coefficients(k, 1, 0).CD, k.CD0, 1e-15);
  EXPECT_NEAR(lift_drag_coefficients(k, 0, 1).CD, k.CD_max, 1e-15);
}

TEST(QsWing, CentreOfPressureLawsAtReferenceAngles) {
  EXPECT_NEAR(centre_of_pressure(CopModel::kRevised, pi / 2), 0.45, 1e-15);  // Eq. (2.21)
  EXPECT_NEAR(centre_of_pressure(CopModel::kClassic, pi / 2), 0.46, 1e-15);  // Eq. (2.20)
  EXPECT_EQ(centre_of_pressure(CopModel::kQuarterChord, 1.0), 0.25);
}

TEST(QsWing, HoverAngleOfAttackIsHalfPiPlusThetaSignPhiDot) {
  // Eq. (2.15) in hover: α = π/2 + θ sgn(φ̇) for |θ| < π/2 (spec §1.7).
  const BladeElements e =
      make_blade_elements(Planform::analytic(Planform::Shape::kBio, R, c, dh), 20);
  for (double theta : {-1.2, -0.3, 0.5})
    for (double phid : {-500.0, 700.0}) {
      const WingMotion w = wing::wing_motion({0, phid, 0}, theta, 0, 0);
      EXPECT_NEAR(qs_loads(e, model_p2(), w).alpha, pi / 2 + theta * (phid > 0 ? 1 : -1), 1e-12);
    }
}

TEST(QsWing, AddedMassFromRigidKinematicsEqualsHoverFormula218) {
  const Planform p = Planform::analytic(Planform::Shape::kBio, R, c, dh);
  const BladeElements e = make_blade_elements(p, 60);
  const QsModel m = model_p2();
  const control::AngleSample phi{0.2, 650.0, -3.0e5};
  const double th = -0.8, thd = 1100.0, thdd = -5.0e5;
  const QsLoads L = qs_loads_elementwise(e, m, wing::wing_motion(phi, th, thd, thdd));
  double f = 0, tau = 0;
  for (int i = 0; i < e.size(); ++i) {
    // Eq. (2.18) with x_d on the centripetal term (spec §1.7).
    const double an = e.r[i] * phi.accel * std::cos(th) +
                      e.x_d[i] * (thdd - phi.rate * phi.rate * std::sin(th) * std::cos(th));
    const double df = -m.coefficients.C_add * pi / 4 * m.density * e.chord[i] * e.chord[i] * e.dr[i] * an;
    f += df;
    tau += e.x_d[i] * df;
  }
  EXPECT_LT(rel(L.force[kAdd], f), 1e-12);
  EXPECT_LT(rel(L.moment_w[kAdd].y(), tau), 1e-12);
}

TEST(QsWing, AddedMassIncrementIsTheThetaDdotPartAndDefinesJadd) {
  const BladeElements e =
      make_blade_elements(Planform::analytic(Planform::Shape::kBio, R, c, dh), 50);
  const QsModel m = model_p2();
  const control::AngleSample phi{0.1, 400.0, 1e5};
  const QsLoads a = qs_loads(e, m, wing::wing_motion(phi, 0.4, 300.0, 0.0));
  const QsLoads b = qs_loads(e, m, wing::wing_motion(phi, 0.4, 300.0, 7.0e4));
  const QsLoads d = qs_added_mass_increment(e, m, {0, 7.0e4, 0});
  EXPECT_LT(rel(b.force[kAdd] - a.force[kAdd], d.force[kAdd]), 1e-10);
  EXPECT_LT(rel(b.moment_w[kAdd].x() - a.moment_w[kAdd].x(), d.moment_w[kAdd].x()), 1e-10);
  // Eq. (2.24): the θ̈ part of the pitching moment is -J_add θ̈.
  EXPECT_LT(rel(d.moment_w[kAdd].y(), -added_pitch_inertia(e, m) * 7.0e4), 1e-12);
}

TEST(QsWing, RotationalForceOpposesTrailingEdgeNormalVelocity) {
  // Nose-up pitch rate ω_y > 0 moves the TE (ξ > 0) along +z; the force (2.13b) is along -z.
  const BladeElements e =
      make_blade_elements(Planform::analytic(Planform::Shape::kRectangle, R, c, dh), 10);
  const QsLoads L = qs_loads(e, model_p2(), wing::wing_motion({0, 500, 0}, 0.0, 800.0, 0));
  EXPECT_LT(L.force[kRot1], 0.0);
  EXPECT_LT(L.force[kRot2], 0.0);  // TE-heavy chord: rotational damping along -z too
}

}  // namespace
}  // namespace flapsim::aero
