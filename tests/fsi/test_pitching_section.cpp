// The pitching section's equations against an independent derivation: Lagrange's equation
// evaluated by finite differences of the kinetic energy of the section's mass points, Newton's
// law for the hinge force, and the potential-flow added inertia in its limits.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "flapsim/fsi/pitching_section.hpp"

namespace flapsim::fsi {
namespace {

SectionModel plunging_section() {
  SectionModel m;
  m.mass = 3.0e-5;
  m.com_offset_0 = Vec3(0.4e-3, -1.5e-3, 0.0);
  m.inertia = m.mass * m.com_offset_0.squaredNorm() + 2.0e-11;  // I_cm = 2e-11
  m.stiffness = 3e-4;
  m.damping = 1e-8;
  m.rest_angle = 0.1;
  m.hinge_0 = Vec3(0.0, 1.5e-3, 0.0);
  m.stroke_radius = 0.01;
  m.stroke_direction = Vec3(std::cos(0.3), std::sin(0.3), 0.0);
  m.flap = control::Profile(control::Sinusoid{1.0, 100.0, 0.4, 0.05});
  return m;
}

// Kinetic energy of the section: the CoM's translation plus I_cm about it.
double kinetic_energy(const SectionModel& m, double t, double th, double thd) {
  const double i_cm = m.inertia - m.mass * m.com_offset_0.squaredNorm();
  const HingeMotion h = hinge_motion(m, t);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(th, Vec3::UnitZ()).toRotationMatrix();
  const Vec3 v_com = h.velocity + thd * Vec3::UnitZ().cross(R * m.com_offset_0);
  return 0.5 * m.mass * v_com.squaredNorm() + 0.5 * i_cm * thd * thd;
}

TEST(PitchingSection, PitchEquationIsLagrangesEquationOfTheSectionsKineticEnergy) {
  const SectionModel m = plunging_section();
  const double moment = 2.0e-5;
  for (double t : {0.0013, 0.0042, 0.0077}) {
    const PitchState y{0.6, -150.0};
    const double thdd = pitch_acceleration(m, t, y, moment);
    // d/dt dT/dθ̇ - dT/dθ along the trajectory θ(t) = θ + θ̇ τ + θ̈ τ²/2, central differences
    // (T is quadratic in θ̇: a unit step differentiates it exactly).
    const double e = 1.0, h = 1e-6;
    auto dT_dthd = [&](double tau) {
      const double th = y.theta + y.theta_dot * tau + 0.5 * thdd * tau * tau;
      const double thd = y.theta_dot + thdd * tau;
      return (kinetic_energy(m, t + tau, th, thd + e) - kinetic_energy(m, t + tau, th, thd - e)) / (2 * e);
    };
    const double ddt = (dT_dthd(h) - dT_dthd(-h)) / (2 * h);
    const double e_th = 1e-6;
    const double dT_dth = (kinetic_energy(m, t, y.theta + e_th, y.theta_dot) -
                           kinetic_energy(m, t, y.theta - e_th, y.theta_dot)) / (2 * e_th);
    const double generalized = moment - m.damping * y.theta_dot - m.stiffness * (y.theta - m.rest_angle);
    EXPECT_NEAR(ddt - dT_dth, generalized, 1e-6 * std::abs(generalized) + 1e-12) << "t = " << t;
  }
}

TEST(PitchingSection, HingeForceIsNewtonsLawForTheCentreOfMass) {
  const SectionModel m = plunging_section();
  const double t = 0.0031, h = 1e-6;
  const PitchState y{0.4, 80.0};
  const double thdd = -3.0e4;
  auto com = [&](double tau) {
    const double th = y.theta + y.theta_dot * tau + 0.5 * thdd * tau * tau;
    const Eigen::Matrix3d R = Eigen::AngleAxisd(th, Vec3::UnitZ()).toRotationMatrix();
    return Vec3(hinge_motion(m, t + tau).position + R * m.com_offset_0);
  };
  const Vec3 a_com = (com(h) - 2.0 * com(0.0) + com(-h)) / (h * h);
  const Vec3 f_fluid(0.02, -0.01, 0.0);
  const Vec3 f = hinge_force(m, t, y, thdd, f_fluid);
  EXPECT_NEAR((f - (m.mass * a_com - f_fluid)).norm(), 0.0, 1e-4 * f.norm());
}

TEST(PitchingSection, PoseRotatesAboutTheHingeAndFollowsTheStroke) {
  const SectionModel m = plunging_section();
  const double t = 0.002, th = 0.7;
  const auto pose = section_pose(m, t, th);
  const HingeMotion h = hinge_motion(m, t);
  EXPECT_NEAR((pose.apply(m.hinge_0) - h.position).norm(), 0.0, 1e-15);
  const Vec3 tip = m.hinge_0 + Vec3(0.0, -3e-3, 0.0);
  const Vec3 moved = pose.apply(tip) - h.position;
  EXPECT_NEAR(moved.x(), 3e-3 * std::sin(th), 1e-15);
  EXPECT_NEAR(moved.y(), -3e-3 * std::cos(th), 1e-15);
  // Hinge velocity and acceleration are the derivatives of its position.
  const double e = 1e-7;
  const Vec3 v_fd = (hinge_motion(m, t + e).position - hinge_motion(m, t - e).position) / (2 * e);
  const Vec3 a_fd = (hinge_motion(m, t + e).velocity - hinge_motion(m, t - e).velocity) / (2 * e);
  EXPECT_NEAR((v_fd - h.velocity).norm(), 0.0, 1e-6 * h.velocity.norm());
  EXPECT_NEAR((a_fd - h.acceleration).norm(), 0.0, 1e-5 * h.acceleration.norm());
}

TEST(PitchingSection, EllipseAddedInertiaLimits) {
  const double rho = 1000.0, a = 0.01;
  // A circle about its centre displaces no fluid: no added inertia.
  EXPECT_DOUBLE_EQ(ellipse_added_inertia(rho, a, a, 0.0), 0.0);
  // A flat plate about its mid-chord: pi rho a^4 / 8 (Lamb 1932 §72, b = 0).
  EXPECT_NEAR(ellipse_added_inertia(rho, a, 0.0, 0.0), std::numbers::pi * rho * std::pow(a, 4) / 8.0, 1e-18);
  // About its leading edge: pi rho a^4 (1/8 + 1) = 9/8 pi rho a^4.
  EXPECT_NEAR(ellipse_added_inertia(rho, a, 0.0, a), 9.0 / 8.0 * std::numbers::pi * rho * std::pow(a, 4), 1e-18);
}

TEST(PitchingSection, ActuatorMomentHoldsAPrescribedPitch) {
  SectionModel m = plunging_section();
  EXPECT_EQ(pitch_actuator_moment(m, 0.001, {0.2, 3.0}, 10.0, 1e-5), 0.0);  // passive: none
  m.pitch = control::Profile(control::Sinusoid{0.5, 100.0, 0.0, 0.0});
  const PitchState y{0.2, 3.0};
  const double thdd = 1.0e4, moment = 1e-5;
  const double tau = pitch_actuator_moment(m, 0.001, y, thdd, moment);
  // With the actuator's moment added to the fluid's, the free equation gives the prescribed θ̈.
  EXPECT_NEAR(pitch_acceleration(m, 0.001, y, moment + tau), thdd, 1e-9 * thdd);
}

}  // namespace
}  // namespace flapsim::fsi
