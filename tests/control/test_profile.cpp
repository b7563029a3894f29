// Flapping profiles: values and derivatives against finite differences.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "flapsim/control/profile.hpp"
#include "flapsim/core/constants.hpp"
#include "flapsim/core/error.hpp"

namespace flapsim::control {
namespace {

constexpr double pi = constants::pi;

// Central differences of value (for rate) and of rate (for accel).
void expect_derivatives_match_fd(const Profile& p, double t, double tol) {
  const double h = 1e-7;
  const AngleSample a = p.evaluate(t), m = p.evaluate(t - h), q = p.evaluate(t + h);
  EXPECT_NEAR(a.rate, (q.value - m.value) / (2 * h), tol * (1 + std::abs(a.rate)));
  EXPECT_NEAR(a.accel, (q.rate - m.rate) / (2 * h), tol * (1 + std::abs(a.accel)));
}

TEST(Profile, SinusoidWithBiasAndPhase) {
  const Profile p(Sinusoid{pi / 3, 100.0, 0.4, 0.1});
  const AngleSample s = p.evaluate(1.3e-3);
  EXPECT_NEAR(s.value, 0.1 + pi / 3 * std::sin(2 * pi * 100 * 1.3e-3 + 0.4), 1e-15);
  EXPECT_DOUBLE_EQ(p.frequency(), 100.0);
  for (double t : {0.0, 1e-3, 7.7e-3}) expect_derivatives_match_fd(p, t, 1e-6);
}

TEST(Profile, DriftingBiasRisesLinearlyUntilTcThenHolds) {
  // Eqs. (3.57), (3.58): φ̂ = Φ0 sin 2πft + β0(t), β0 = a0 t + b0 up to t_c, a0 t_c + b0 after
  // (issue 13: the drifting bias had no check of its own).
  const double A = 0.9, f = 13.0, a0 = -0.25, b0 = 0.05, tc = 0.1;
  const Profile p(Sinusoid{A, f, 0.0, b0, a0, tc});
  const auto expected = [&](double t) { return A * std::sin(2 * pi * f * t) + b0 + a0 * std::min(t, tc); };
  for (double t : {0.0, 0.031, 0.0999, 0.1, 0.1001, 0.37, 2.0}) EXPECT_NEAR(p.evaluate(t).value, expected(t), 1e-15) << t;
  // Before t_c the rate carries a0; after it, only the sinusoid's; the value is continuous at t_c.
  EXPECT_NEAR(p.evaluate(0.05).rate, A * 2 * pi * f * std::cos(2 * pi * f * 0.05) + a0, 1e-12);
  EXPECT_NEAR(p.evaluate(0.2).rate, A * 2 * pi * f * std::cos(2 * pi * f * 0.2), 1e-12);
  EXPECT_NEAR(p.evaluate(tc - 1e-12).value, p.evaluate(tc + 1e-12).value, 1e-10);
  for (double t : {0.02, 0.07, 0.15, 0.5}) expect_derivatives_match_fd(p, t, 1e-6);
  // Its mean over a period after t_c is the held bias.
  double mean = 0.0;
  const int n = 1000;
  for (int k = 0; k < n; ++k) mean += p.evaluate(0.5 + k / (f * n)).value / n;
  EXPECT_NEAR(mean, b0 + a0 * tc, 1e-12);
}

TEST(Profile, FourierSeriesDerivativesMatchFiniteDifferences) {
  const Profile p(FourierSeries{120.0, 0.05, {0.9, 0.0, 0.05}, {0.1, 0.02}});
  EXPECT_NEAR(p.evaluate(0).value, 0.05 + 0.9 + 0.05, 1e-15);
  for (double t : {0.0, 2e-3, 5.1e-3}) expect_derivatives_match_fd(p, t, 1e-6);
}

TEST(Profile, PeriodicTableReproducesSampledSinusoidWithSmoothDerivatives) {
  const double f = 100, T = 1 / f;
  std::vector<double> t, a;
  const int n = 200;
  for (int i = 0; i <= n; ++i) {
    t.push_back(T * i / n);
    a.push_back(std::sin(2 * pi * f * t.back()));
  }
  const Profile p{TabulatedProfile(t, a, true)};
  EXPECT_NEAR(p.frequency(), f, 1e-9);
  const double w = 2 * pi * f;
  for (double tt : {0.0013, 0.0061, 0.0137 /* next period */}) {
    const AngleSample s = p.evaluate(tt);
    EXPECT_NEAR(s.value, std::sin(w * tt), 1e-7);
    EXPECT_NEAR(s.rate, w * std::cos(w * tt), 1e-4 * w);
    EXPECT_NEAR(s.accel, -w * w * std::sin(w * tt), 2e-3 * w * w);
  }
  // Periodic spline: rate continuous across the period boundary.
  EXPECT_NEAR(p.evaluate(T - 1e-9).rate, p.evaluate(T + 1e-9).rate, 1e-3 * w);
}

TEST(Profile, CsvTableConvertsHeaderUnitsAndRejectsBadRows) {
  const auto dir = std::filesystem::temp_directory_path() / "flapsim_profile_test";
  std::filesystem::create_directories(dir);
  const auto good = (dir / "good.csv").string();
  {
    std::ofstream o(good);
    o << "t[ms],phi[deg]\n";
    for (int i = 0; i <= 40; ++i) o << 10.0 * i / 40 << "," << 60 * std::sin(2 * pi * i / 40) << "\n";
  }
  const TabulatedProfile tp = read_profile_csv(good);
  EXPECT_TRUE(tp.periodic());
  EXPECT_NEAR(tp.period(), 0.01, 1e-15);
  EXPECT_NEAR(tp.evaluate(0.0025).value, pi / 3, 1e-12);  // a sample point, in rad
  const auto bad = (dir / "bad.csv").string();
  std::ofstream(bad) << "t[s],phi[rad]\n0,0\n0.001,zz\n";
  try {
    read_profile_csv(bad);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.csv:3"), std::string::npos) << e.what();
  }
}

TEST(Profile, NonPeriodicTableRefusesExtrapolation) {
  const TabulatedProfile p({0, 1e-3, 2e-3, 3e-3}, {0, 0.1, 0.3, 0.2}, false);
  EXPECT_THROW(p.evaluate(4e-3), SimulationError);
}

}  // namespace
}  // namespace flapsim::control
