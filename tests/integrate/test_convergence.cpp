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

// A smooth split system: x'' = -x + L with the state-dependent load L = cos(t) x. (QS wing loads
// have kinks at stroke reversal, which hide the order of any load extrapolation.)
struct ForcedOscillator {
  using State = std::array<double, 2>;
  using Load = double;
  Load load(double t, const State& y) const { return std::cos(t) * y[0]; }
  State derivative(double, const State& y, Load L) const { return {y[1], -y[0] + L}; }
};

double forced_end(Scheme s, int n, int order, int samples) {
  ForcedOscillator sys;
  StepSettings st;
  st.scheme = s;
  st.dt = 2.0 / n;
  st.output_dt = 2.0;
  st.extrapolation_order = order;
  st.extrapolation_samples = samples;
  return run(sys, ForcedOscillator::State{1, 0}, 0.0, 2.0, st, [](double, const auto&) {})[0];
}

TEST(Convergence, ExtrapolatedLoadRk4IsThirdOrder) {
  // Eq. (3.43): with r >= 2 the extrapolated loads are O(h³) accurate once the history is full;
  // the first steps (fewer samples, lower order, as a flow solver has no past) cap the measured
  // global order at 3 ("quasi-4th order" in the dissertation's words). Measured: 2.98 (r = 2 and 3).
  const double ref = forced_end(Scheme::kRk4, 64000, 0, 1);
  for (int r : {2, 3}) {
    const double e1 = std::abs(forced_end(Scheme::kExtrapolatedRk4, 200, r, r + 2) - ref);
    const double e2 = std::abs(forced_end(Scheme::kExtrapolatedRk4, 400, r, r + 2) - ref);
    EXPECT_NEAR(std::log2(e1 / e2), 3.0, 0.3) << "r = " << r;
  }
  // Constant extrapolation (r = 0) is first order in the load: the order drops, as it must.
  const double c1 = std::abs(forced_end(Scheme::kExtrapolatedRk4, 200, 0, 1) - ref);
  const double c2 = std::abs(forced_end(Scheme::kExtrapolatedRk4, 400, 0, 1) - ref);
  EXPECT_LT(std::log2(c1 / c2), 1.5);
}

TEST(Convergence, ExtrapolationWeightsReproducePolynomialsExactly) {
  const std::deque<double> t = {0.0, 0.1, 0.2, 0.3, 0.4};
  const auto f = [](double x) { return 1 - 2 * x + 3 * x * x; };
  const Eigen::VectorXd w = extrapolation_weights(t, 0.45, 2);
  double p = 0;
  for (int j = 0; j < 5; ++j) p += w[j] * f(t[static_cast<std::size_t>(j)]);
  EXPECT_NEAR(p, f(0.45), 1e-12);
  EXPECT_NEAR(w.sum(), 1.0, 1e-12);  // constants are kept
}

TEST(Convergence, WithoutTheRotationalKinkRk4RecoversHighOrderWithAerodynamics) {
  wing::WingModel m = test_model(true);
  m.qs.coefficients.C_rot = 0;  // the only C0 term; the others are C1 or smoother
  EXPECT_GT(observed_order(m, Scheme::kRk4, 200, 1.0), 1.9);
}

}  // namespace
}  // namespace flapsim::integrate
