// The wing tier's QS loads on a 2D section (fsi/section_qs): the frame mapping against the
// coefficient laws they come from, and the added-mass term against its closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "flapsim/fsi/section_qs.hpp"

namespace flapsim::fsi {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(SectionQs, SteadyTranslationGivesTheNormalForceOfTheLiftAndDragLaws) {
  // The QS model keeps the force normal to the plate: C_N = C_L cos a + C_D sin a (Eq. 2.13a).
  aero::QsModel qs{aero::QsCoefficients{}, 1.2};
  const double c = 3e-3, U = 5.0;
  const SectionQs q = make_section_qs(qs, c, 0.0, Vec3(0.0, 1.0, 0.0));  // LE up, hinge at the LE
  SectionModel m;
  m.stroke_radius = 1.0;
  for (double alpha_deg : {20.0, 45.0, 70.0}) {
    // The hinge moves along -x at U (flap rate -U / radius, at the instant phi = 0 of a sinusoid
    // whose rate there is -U); a pitch of +(90 - alpha) tilts the chord to incidence alpha.
    const double w = 2 * kPi * 10.0;
    m.flap = control::Profile(control::Sinusoid{-U / w, 10.0, 0.0, 0.0});
    const PitchState y{(90.0 - alpha_deg) * kPi / 180, 0.0};
    const SectionQsLoads l = section_qs_loads(q, m, 0.0, y, 0.0);
    EXPECT_NEAR(l.alpha, alpha_deg * kPi / 180, 1e-12);
    const Vec3 v_hat(-1.0, 0.0, 0.0);
    const double a = alpha_deg * kPi / 180;
    const aero::LiftDrag cd = aero::lift_drag_coefficients(qs.coefficients, std::cos(a), std::sin(a));
    const double q_dyn = 0.5 * qs.density * U * U * c;
    const double c_n = cd.CL * std::cos(a) + cd.CD * std::sin(a);
    EXPECT_NEAR(l.force_0.norm(), q_dyn * c_n, 1e-12 * q_dyn) << alpha_deg;
    const Vec3 chord = Eigen::AngleAxisd(y.theta, Vec3::UnitZ()) * Vec3(0.0, 1.0, 0.0);
    EXPECT_NEAR(l.force_0.dot(chord), 0.0, 1e-15);                                   // normal to the plate
    EXPECT_NEAR(-l.force_0.dot(v_hat), q_dyn * c_n * std::sin(a), 1e-12 * q_dyn);   // drag opposes the motion
    EXPECT_NEAR(l.force_0.y(), q_dyn * c_n * std::cos(a), 1e-12 * q_dyn);           // lift up
    EXPECT_EQ(l.force_0.z(), 0.0);
    // Pitch-up moment... the force acts behind the hinge (at the centre of pressure): its moment
    // about the LE hinge turns the trailing edge back, against the motion (+z for motion in -x).
    EXPECT_GT(l.moment_hinge, 0.0) << alpha_deg;
  }
}

TEST(SectionQs, AddedMassMomentAboutTheLeadingEdgeIsTheClosedForm) {
  // At rest, pitch acceleration about the LE: the added-mass term (2.13d) with a_n = x_d θ̈,
  // x_d = c/2, gives M = -C_add pi rho c^4 / 16 θ̈ (potential flow: 9/8 pi rho c^4 / 16 for a flat
  // plate, Lamb 1932 §72; the QS term leaves out the rotation about mid-chord).
  aero::QsModel qs{aero::QsCoefficients{}, 1000.0};
  const double c = 0.02, thdd = 50.0;
  const SectionQs q = make_section_qs(qs, c, 0.0, Vec3(1.0, 0.0, 0.0));
  SectionModel m;
  const SectionQsLoads l = section_qs_loads(q, m, 0.0, PitchState{0.3, 0.0}, thdd);
  EXPECT_NEAR(l.moment_hinge, -qs.coefficients.C_add * kPi * qs.density * std::pow(c, 4) / 16 * thdd,
              1e-12 * std::abs(l.moment_hinge));
  EXPECT_NEAR(l.normal_force[aero::kAdd], l.force_0.norm() * (l.normal_force[aero::kAdd] > 0 ? 1 : -1), 1e-15);
  const double potential = ellipse_added_inertia(qs.density, c / 2, 0.0, c / 2);
  EXPECT_NEAR(potential / (kPi * qs.density * std::pow(c, 4) / 16), 9.0 / 8.0, 1e-12);
}

}  // namespace
}  // namespace flapsim::fsi
