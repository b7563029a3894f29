// The integration driver: output times, run end, refusal of projections with dense output.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "flapsim/core/constants.hpp"
#include "flapsim/core/error.hpp"
#include "flapsim/integrate/driver.hpp"
#include "flapsim/wing/pitch_dynamics.hpp"

namespace flapsim::integrate {
namespace {

wing::WingModel oscillator() {
  wing::WingModel m;
  m.planform = aero::Planform::analytic(aero::Planform::Shape::kRectangle, 0.015, 0.004, 0.001);
  m.elements = aero::make_blade_elements(m.planform, 4);
  m.aero = wing::AeroModel::kNone;
  m.inertia = {40e-12, 1.7e-12, 41.7e-12, 3.5e-12, {}, 0, 0};
  m.hinge.stiffness = 2e-6;
  m.flap = control::Profile(control::Sinusoid{1.0, 100.0, 0, 0});
  return m;
}

std::vector<double> output_times(Scheme scheme, double t_end, double dt, double out_dt,
                                 const wing::WingModel& m = oscillator()) {
  wing::PitchDynamics dyn(m);
  StepSettings s;
  s.scheme = scheme;
  s.dt = dt;
  s.output_dt = out_dt;
  std::vector<double> t;
  run(dyn, wing::PitchDynamics::State{0.1, 0, 0}, 0.0, t_end, s,
      [&](double tt, const wing::PitchDynamics::State&) { t.push_back(tt); });
  return t;
}

TEST(Driver, RunEndsExactlyAtTheEndTimeWhenItIsNotOnTheOutputGrid) {
  for (Scheme s : {Scheme::kRk4, Scheme::kModifiedEuler, Scheme::kDormandPrince}) {
    const auto t = output_times(s, 0.0123, 1e-5, 1e-3);
    ASSERT_EQ(t.size(), 14u);  // t0, 12 whole intervals, the short last one
    EXPECT_DOUBLE_EQ(t[12], 0.012);
    EXPECT_DOUBLE_EQ(t.back(), 0.0123);
  }
}

TEST(Driver, OutputSpacingLongerThanTheRunStillIntegratesToTheEnd) {
  const auto t = output_times(Scheme::kRk4, 0.002, 1e-5, 0.01);
  ASSERT_EQ(t.size(), 2u);
  EXPECT_DOUBLE_EQ(t.back(), 0.002);
}

TEST(Driver, AdaptiveSchemeRefusesAPostStepProjection) {
  wing::WingModel m = oscillator();
  m.hinge.limit = {wing::HingeLimit::Kind::kGeometric, 0.3, 0.01, 0, 0};
  wing::PitchDynamics dyn(m);
  StepSettings s;
  s.scheme = Scheme::kDormandPrince;
  EXPECT_THROW(run(dyn, wing::PitchDynamics::State{0.1, 0, 0}, 0.0, 0.01, s,
                   [](double, const wing::PitchDynamics::State&) {}),
               SimulationError);
}

TEST(Driver, NonPeriodicTableCanBeIntegratedToItsLastSample) {
  // Rounding of t + h must not step "past" the end of a non-periodic table.
  std::vector<double> t, a;
  for (int i = 0; i <= 300; ++i) {
    t.push_back(1e-4 * i);
    a.push_back(0.5 * std::sin(2 * constants::pi * 100 * t.back()) + 0.01 * i * 1e-2);
  }
  wing::WingModel m = oscillator();
  m.flap = control::Profile(control::TabulatedProfile(t, a, false));
  for (int n : {299, 270, 300})
    EXPECT_NO_THROW(output_times(Scheme::kRk4, 1e-4 * n, 1e-4, 1e-4, m)) << n;
  // Beyond the table is still an error, not an extrapolation.
  EXPECT_THROW(output_times(Scheme::kRk4, 0.0301, 1e-4, 1e-4, m), SimulationError);
}

}  // namespace
}  // namespace flapsim::integrate
