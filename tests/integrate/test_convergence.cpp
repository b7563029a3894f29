// Measured convergence orders of the three integrators on the pitching equation.

#include <gtest/gtest.h>

#include <cmath>

#include "flapsim/aero/planform.hpp"
#include "flapsim/core/constants.hpp"
#include "flapsim/integrate/driver.hpp"
#include "flapsim/wing/pitch_dynamics.hpp"

namespace flapsim::integrate {
namespace {

using wing::PitchDynamics;
constexpr double pi = constants::pi;

wing::WingModel test_model(bool with_aero) {
  wing::WingModel m;
  m.planform = aero::Planform::analytic(aero::Planform::Shape::kBio, 15.3e-3, 4e-3, 0.8e-3);
  m.elements = aero::make_blade_elements(m.planform, 30);
  m.aero = with_aero ? wing::AeroModel::kQs : wing::AeroModel::kNone;
  m.qs.density = 1.2;
  m.inertia = {73.77e-12, 1.365e-12, 75.135e-12, 2.599e-12, {}, 0, 0};
  m.hinge.stiffness = 1.5e-6;
  m.flap = control::Profile(control::Sinusoid{pi / 3, 100.0, 0, 0});
  return m;
}

// θ at t_end after integration with n steps per cycle.
double theta_end(const wing::WingModel& model, Scheme s, int steps_per_cycle, double cycles) {
  PitchDynamics dyn(model);
  StepSettings st;
  st.scheme = s;
  st.dt = 0.01 / steps_per_cycle;
  st.output_dt = cycles * 0.01;
  const auto y = run(dyn, PitchDynamics::State{0.2, 0, 0}, 0.0, cycles * 0.01, st,
                     [](double, const PitchDynamics::State&) {});
  return y[0];
}

double observed_order(const wing::WingModel& m, Scheme s, int n, double cycles) {
  const double ref = theta_end(m, Scheme::kRk4, 16 * n * 4, cycles);
  const double e1 = std::abs(theta_end(m, s, n, cycles) - ref);
  const double e2 = std::abs(theta_end(m, s, 2 * n, cycles) - ref);
  return std::log2(e1 / e2);
}

TEST(Convergence, ModifiedEulerIsSecondOrderWithoutAerodynamics) {
  EXPECT_NEAR(observed_order(test_model(false), Scheme::kModifiedEuler, 400, 0.5), 2.0, 0.15);
}

TEST(Convergence, Rk4IsFourthOrder) {
  EXPECT_NEAR(observed_order(test_model(false), Scheme::kRk4, 100, 0.5), 4.0, 0.2);
}

TEST(Convergence, FixedStepDormandPrinceIsAtLeastFifthOrder) {
  const wing::WingModel m = test_model(false);
  PitchDynamics dyn(m);
  const auto solve = [&](int n) {
    PitchDynamics::State y{0.2, 0, 0};
    const double h = 0.005 / n;
    for (int i = 0; i < n; ++i) dopri5_step(dyn, i * h, y, h);
    return y[0];
  };
  const double ref = solve(1600);
  const double e1 = std::abs(solve(50) - ref), e2 = std::abs(solve(100) - ref);
  // Measured 5.75 here: the order-5 error constant of this nearly linear oscillator is small, so
  // the order-6 term still shows at these steps.
  EXPECT_GT(std::log2(e1 / e2), 4.7) << e1 << " " << e2;
  EXPECT_LT(std::log2(e1 / e2), 6.3) << e1 << " " << e2;
}

TEST(Convergence, AdaptiveDormandPrinceErrorFollowsTolerance) {
  const wing::WingModel m = test_model(true);
  const double ref = theta_end(m, Scheme::kRk4, 16000, 1.0);
  double prev = 1;
  for (double tol : {1e-6, 1e-8, 1e-10}) {
    PitchDynamics dyn(m);
    StepSettings st;
    st.scheme = Scheme::kDormandPrince;
    st.rtol = st.atol = tol;
    st.dt = 1e-6;
    st.output_dt = 0.01;
    const auto y = run(dyn, PitchDynamics::State{0.2, 0, 0}, 0.0, 0.01, st,
                       [](double, const PitchDynamics::State&) {});
    const double err = std::abs(y[0] - ref);
    EXPECT_LT(err, 1e3 * tol) << "tol " << tol;
    EXPECT_LT(err, prev);
    prev = err;
  }
}

TEST(Convergence, WithQsAerodynamicsOrdersAreLimitedByTheModelNotTheSchemes) {
  // Measured, not assumed: the frozen aerodynamic load of Eq. (2.11) is explicit Euler in the
  // aerodynamic part, so that scheme is first order with aerodynamics; and the rotational force
  // (2.13b) ∝ |v_n| θ̇ has a kink at each stroke reversal (|φ̇| is not differentiable at 0), which
  // caps every fixed-step scheme near order 1.5 (docs/theory/wing.md).
  const wing::WingModel m = test_model(true);
  const double euler = observed_order(m, Scheme::kModifiedEuler, 400, 1.0);
  const double rk4 = observed_order(m, Scheme::kRk4, 200, 1.0);
  EXPECT_GT(euler, 0.9);
  EXPECT_LT(euler, 1.6);
  EXPECT_GT(rk4, 1.3);
}

TEST(Convergence, WithoutTheRotationalKinkRk4RecoversHighOrderWithAerodynamics) {
  wing::WingModel m = test_model(true);
  m.qs.coefficients.C_rot = 0;  // the only C0 term; the others are C1 or smoother
  EXPECT_GT(observed_order(m, Scheme::kRk4, 200, 1.0), 1.9);
}

}  // namespace
}  // namespace flapsim::integrate
