// Single-wing passive pitching: analytic solution, energy balance, Lagrange equations by finite
// differences, inertial force, hinge limits, added-inertia form.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "flapsim/core/constants.hpp"
#include "flapsim/core/error.hpp"
#include "flapsim/wing/analytic.hpp"
#include "flapsim/wing/pitch_dynamics.hpp"
#include "flapsim/wing/simulate.hpp"

namespace flapsim::wing {
namespace {

constexpr double pi = constants::pi;

// MAV I-like wing of the shipped case (Table A.2 at the root, P4 hinge).
WingModel mav1_wing(AeroModel aero, double flap_amplitude = pi / 3) {
  WingModel m;
  m.planform = aero::Planform::analytic(aero::Planform::Shape::kBio, 15.3e-3, 4e-3, 0.8e-3);
  m.elements = aero::make_blade_elements(m.planform, 50);
  m.aero = aero;
  m.qs.density = 1.2;
  m.qs.coefficients = aero::qs_preset("P4").coefficients;
  m.inertia = {73.77e-12, 1.365e-12, 75.135e-12, 2.599e-12, 1.192e-6, -0.2841e-3, 6.902e-3};
  m.hinge.stiffness = 1.5e-6;
  m.flap = control::Profile(control::Sinusoid{flap_amplitude, 100.0, 0, 0});
  return m;
}

RunSettings settings(double t_end, double dt, double theta0 = 0.0, double theta_dot0 = 0.0) {
  RunSettings s;
  s.t_end = t_end;
  s.steps.dt = dt;
  s.steps.output_dt = dt;
  s.theta0 = theta0;
  s.theta_dot0 = theta_dot0;
  return s;
}

std::vector<WingSample> run(const WingModel& m, const RunSettings& s, WingResults* r = nullptr) {
  std::vector<WingSample> out;
  const WingResults res = simulate(m, s, [&](const WingSample& x) { out.push_back(x); });
  if (r != nullptr) *r = res;
  return out;
}

TEST(PitchDynamics, NoFluidNoFlappingFollowsAnalyticOscillator) {
  const WingModel m = mav1_wing(AeroModel::kNone, 0.0);
  const auto samples = run(m, settings(0.03, 2e-6, 0.4, -150.0));
  double worst = 0;
  for (const auto& s : samples) {
    const FreeOscillation ex = free_pitch_oscillation(m.inertia.Jy, m.hinge.stiffness, 0.4, -150.0, s.t);
    worst = std::max(worst, std::abs(s.theta.value - ex.theta));
  }
  EXPECT_LT(worst, 1e-9);
  EXPECT_GT(samples.size(), 1000u);
}

TEST(PitchDynamics, NoFluidDrivingWorkEqualsChangeOfKineticPlusSpringEnergy) {
  const WingModel m = mav1_wing(AeroModel::kNone);
  const auto samples = run(m, settings(0.03, 1e-6, 0.1, 0.0));
  double scale = 0, worst = 0;
  for (const auto& s : samples) scale = std::max(scale, std::abs(s.energy));
  for (const auto& s : samples)
    worst = std::max(worst, std::abs(s.energy - samples.front().energy - s.work_drive));
  EXPECT_GT(scale, 0.0);
  EXPECT_LT(worst / scale, 1e-9);
}

TEST(PitchDynamics, EquationsOfMotionEqualLagrangeEquationsByFiniteDifferences) {
  // d/dt ∂T/∂q̇ - ∂T/∂q + ∂V/∂q = Q for q = (φ, θ), with ∂T/∂q̇ and its time derivative
  // (chain rule) by central differences of the kinetic energy (2.5); no fluid.
  WingModel m = mav1_wing(AeroModel::kNone);
  m.inertia.Jz *= 1.3;  // off the thin-plate relation: checks the general J_z form as well
  const PitchDynamics dyn(m);
  const WingInertia& J = m.inertia;
  for (double t : {0.0011, 0.0047}) {
    const control::AngleSample phi = m.flap.evaluate(t);
    const PitchDynamics::State y{0.7, -420.0, 0};
    const double thdd = dyn.theta_ddot(t, y, {});
    // T(θ, θ̇, φ̇); partial derivatives by central differences.
    const auto T = [&](double th, double thd, double phd) { return kinetic_energy(J, phd, th, thd); };
    // T is quadratic in the rates, so central differences in them are exact for any step: a large
    // step keeps the nested differences clear of round-off. The angle step trades truncation
    // (h²) against round-off.
    const double h = 1e-4, hr = 10.0;
    const auto d = [&](auto f, double x, double hx) { return (f(x + hx) - f(x - hx)) / (2 * hx); };
    const auto p_th = [&](double th, double thd, double phd) {  // ∂T/∂θ̇
      return d([&](double v) { return T(th, v, phd); }, thd, hr);
    };
    const auto p_ph = [&](double th, double thd, double phd) {  // ∂T/∂φ̇
      return d([&](double v) { return T(th, thd, v); }, phd, hr);
    };
    const double th = y[0], thd = y[1], phd = phi.rate;
    const auto ddt = [&](auto p) {  // total time derivative along (θ̇, θ̈, φ̈)
      return d([&](double v) { return p(v, thd, phd); }, th, h) * thd +
             d([&](double v) { return p(th, v, phd); }, thd, hr) * thdd +
             d([&](double v) { return p(th, thd, v); }, phd, hr) * phi.accel;
    };
    const double dT_dth = d([&](double v) { return T(v, thd, phd); }, th, h);
    const double residual_theta = ddt(p_th) - dT_dth + m.hinge.stiffness * th;
    const double scale = J.Jy * std::abs(thdd);
    EXPECT_LT(std::abs(residual_theta), 1e-6 * scale);
    const double tau_drive = dyn.drive_torque(phi, y, thdd, {});
    EXPECT_NEAR(tau_drive, ddt(p_ph), 1e-6 * std::abs(tau_drive));
  }
}

TEST(PitchDynamics, CycleAverageOfInertialForceVanishesForPeriodicMotion) {
  // Active mode: the motion is exactly periodic, so the mean of -m a_c over whole cycles is zero.
  WingModel m = mav1_wing(AeroModel::kQs);
  m.pitch = control::Profile(control::Sinusoid{-0.995, 100.0, pi / 2, 0});
  WingResults r;
  const auto samples = run(m, settings(0.05, 1e-5), &r);
  double amp = 0;
  for (const auto& s : samples) amp = std::max(amp, std::abs(*s.lift_inertial));
  EXPECT_GT(amp, 1e-5);
  EXPECT_LT(std::abs(r.values.at("mean_lift_inertial[N]")), 1e-9 * amp);
  // Passive: periodic after the start-up cycles, so the mean tends to zero with more cycles.
  const WingModel pm = mav1_wing(AeroModel::kQs);
  RunSettings s = settings(0.2, 1e-5);
  s.skip_cycles = 10;
  WingResults rp;
  run(pm, s, &rp);
  EXPECT_LT(std::abs(rp.values.at("mean_lift_inertial[N]")), 1e-3 * amp);
}

TEST(PitchDynamics, GeometricLimiterBoundsThePitchAngle) {
  WingModel m = mav1_wing(AeroModel::kQs);
  m.hinge.limit = {HingeLimit::Kind::kGeometric, pi / 6, 0.01, 0, 0};
  const auto samples = run(m, settings(0.05, 1e-5));
  double worst = 0;
  for (const auto& s : samples) worst = std::max(worst, std::abs(s.theta.value));
  EXPECT_LT(worst, pi / 6 + 0.01 + 0.01);  // band plus the travel of the last steps
  EXPECT_GT(worst, pi / 6);                 // the unlimited wing pitches far beyond (≈75°)
}

TEST(PitchDynamics, EnlargedStiffnessLimitReducesPitchAmplitude) {
  WingModel free_wing = mav1_wing(AeroModel::kQs);
  WingModel limited = free_wing;
  limited.hinge.limit = {HingeLimit::Kind::kStiffness, pi / 6, 0, 20e-6, 0.01e-6};
  WingResults a, b;
  run(free_wing, settings(0.06, 1e-5), &a);
  run(limited, settings(0.06, 1e-5), &b);
  EXPECT_LT(b.values.at("pitch_amplitude[rad]"), 0.85 * a.values.at("pitch_amplitude[rad]"));
  EXPECT_GT(b.values.at("pitch_amplitude[rad]"), pi / 6);
}

TEST(PitchDynamics, LimitTorqueIsOddSpringPlusDamperBeyondTheLimit) {
  const HingeLimit lim{HingeLimit::Kind::kStiffness, 0.5, 0, 10.0, 0.1};
  EXPECT_EQ(limit_torque(lim, 0.3, 5.0), 0.0);
  EXPECT_NEAR(limit_torque(lim, 0.7, 2.0), 10.0 * 0.2 + 0.1 * 2.0, 1e-14);
  EXPECT_NEAR(limit_torque(lim, -0.7, -2.0), -limit_torque(lim, 0.7, 2.0), 1e-14);
}

// MAV II-like wing under water at 13 Hz (Sec. 2.3.6, spec R6).
WingModel underwater_wing(AddedInertia form) {
  WingModel m;
  m.planform = aero::Planform::analytic(aero::Planform::Shape::kBio, 15.4e-3, 5.7e-3, 0.64e-3, 0.6);
  m.elements = aero::make_blade_elements(m.planform, 50);
  m.qs.density = constants::rho_water;
  m.qs.coefficients = aero::qs_preset("P11").coefficients;
  m.added_inertia = form;
  m.inertia = {60e-12, 2.882e-12, 62.882e-12, 5.84e-12, {}, 0, 0};
  m.hinge.stiffness = 2.44e-6;
  m.flap = control::Profile(control::Sinusoid{0.4436, 13.0, 0, 0});
  return m;
}

TEST(PitchDynamics, UnderWaterLaggedAddedMassDivergesAndImplicitFormIsStable) {
  // The dissertation: without the amendment (2.25) no run converges in water.
  RunSettings s = settings(5.0 / 13.0, 1e-5);
  s.steps.output_dt = 1e-4;
  EXPECT_THROW(run(underwater_wing(AddedInertia::kLagged), s), SimulationError);
  WingResults r;
  run(underwater_wing(AddedInertia::kImplicit), s, &r);
  EXPECT_LT(r.values.at("pitch_amplitude[rad]"), pi / 2);
  EXPECT_GT(r.values.at("pitch_amplitude[rad]"), 0.05);
}

TEST(PitchDynamics, ActiveModeReportsPitchActuatorTorqueOfEquation27) {
  WingModel m = mav1_wing(AeroModel::kQs);
  m.pitch = control::Profile(control::Sinusoid{-0.995, 100.0, pi / 2, 0});
  const auto samples = run(m, settings(0.01, 1e-5));
  const WingInertia& J = m.inertia;
  for (std::size_t i = 0; i < samples.size(); i += 97) {
    const auto& s = samples[i];
    const double lhs = J.Jy * s.theta.accel + J.Jxy * std::cos(s.theta.value) * s.phi.accel -
                       0.5 * J.Jy * s.phi.rate * s.phi.rate * std::sin(2 * s.theta.value);
    EXPECT_NEAR(lhs, s.loads.moment_total().y() + s.tau_hinge + s.tau_pitch_drive, 1e-18);
  }
}

}  // namespace
}  // namespace flapsim::wing
