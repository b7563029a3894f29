// QS calibration (calibrate/): fitting the coefficient set to histories the QS model generated
// itself recovers it; the parameter pair the model cannot separate is refused by name; the
// standard errors match the scatter of fits to noisy data; bounds hold; section histories predict
// what the coupled run reports.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "flapsim/calibrate/qs_fit.hpp"
#include "flapsim/calibrate/qs_history.hpp"
#include "flapsim/config/wing_case.hpp"
#include "flapsim/wing/simulate.hpp"

namespace flapsim::calibrate {
namespace {

// Samples of a shipped wing case over `cycles` cycles (its own coefficients, or `c`).
QsHistory qs_generated(const std::string& case_name, double cycles, const aero::QsCoefficients* c = nullptr) {
  config::WingCase wc =
      config::load_wing_case(std::string(FLAPSIM_SOURCE_DIR) + "/cases/wing/" + case_name + ".yaml",
                             {{"time.cycles", std::to_string(cycles)}});
  if (c != nullptr) wc.model.qs.coefficients = *c;
  std::vector<double> t;
  std::vector<control::AngleSample> phi, theta;
  std::map<std::string, std::vector<double>> m;
  wing::simulate(wc.model, wc.run, [&](const wing::WingSample& s) {
    t.push_back(s.t);
    phi.push_back(s.phi);
    theta.push_back(s.theta);
    m["lift"].push_back(s.lift);
    m["drag"].push_back(s.drag);
    m["hinge_moment"].push_back(s.loads.moment_total().y());
    m["flap_moment"].push_back(s.loads.moment_total().x());
  });
  return wing_history(case_name, wc.model, t, phi, theta, m);
}

const std::vector<std::string> kAllButCD0 = {"CL1",  "CL2",   "CL3",   "CD_max", "C_rot",     "C_rd",
                                             "C_add", "C_nc", "x_rot", "cop_offset", "cop_slope"};

TEST(QsFit, RecoversTheCoefficientsOfQsGeneratedHistoriesTo1e6) {
  // Truth: P4 with a linear CoP law and non-zero CL3, so that every fitted term is exercised.
  aero::QsCoefficients truth = aero::qs_preset("P4").coefficients;
  truth.CL3 = 0.12;
  truth.cop = aero::CopModel::kLinear;
  truth.cop_offset = 0.21;
  truth.cop_slope = 0.47;
  const std::vector<QsHistory> h = {qs_generated("mav1_passive_p4", 3, &truth), qs_generated("active_pi", 2, &truth)};
  // Start from P1; CD0 held at the truth, since only 2 CL1 + CD0 is observable (next test).
  aero::QsCoefficients start = aero::qs_preset("P1").coefficients;
  start.CD0 = truth.CD0;
  const FitResult f = fit_qs(h, start, {kAllButCD0});
  EXPECT_GT(f.objective_start, 1e-2);
  EXPECT_LT(f.objective, 1e-20);
  for (const auto& name : kAllButCD0)
    EXPECT_NEAR(parameter_value(f.coefficients, name), parameter_value(truth, name), 1e-6) << name;
  EXPECT_EQ(f.coefficients.cop, aero::CopModel::kLinear);
  for (const ChannelFit& ch : f.channels) EXPECT_LT(ch.rms_error, 1e-9 * ch.rms_data) << ch.channel;
}

TEST(QsFit, CL1AndCD0EnterTheNormalForceOnlyAs2CL1PlusCD0AndAreRefusedTogether) {
  // C_N = C_L cos a + C_D sin a with (2.16b), (2.17): the CL1 and CD0 terms are both sin a cos² a.
  for (double a = 0.05; a < 3.1; a += 0.3) {
    aero::QsCoefficients c1, c2;
    c2.CL1 = c1.CL1 + 0.1;
    c2.CD0 = c1.CD0 - 0.2;
    const auto n = [a](const aero::QsCoefficients& c) {
      const auto ld = aero::lift_drag_coefficients(c, std::cos(a), std::sin(a));
      return ld.CL * std::cos(a) + ld.CD * std::sin(a);
    };
    EXPECT_NEAR(n(c1), n(c2), 1e-14) << a;
  }
  const std::vector<QsHistory> h = {qs_generated("mav1_passive_p4", 1)};
  try {
    fit_qs(h, aero::qs_preset("P1").coefficients, {{"CL1", "CD0", "C_rot"}});
    FAIL() << "expected CalibrationError";
  } catch (const CalibrationError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot tell CL1, CD0 apart"), std::string::npos) << e.what();
  }
}

TEST(QsFit, StandardErrorsMatchTheScatterOfFitsToNoisyHistories) {
  const aero::QsCoefficients truth = aero::qs_preset("P4").coefficients;
  const QsHistory clean = qs_generated("mav1_passive_p4", 1, &truth);
  const std::vector<std::string> free = {"CL2", "CD_max", "C_rot", "C_add"};
  std::mt19937 rng(12345);
  std::normal_distribution<double> unit(0.0, 1.0);
  // The held coefficients at the truth, the free ones started from P1's values.
  aero::QsCoefficients start = truth;
  for (const auto& name : free) set_parameter(start, name, parameter_value(aero::qs_preset("P1").coefficients, name));
  const int trials = 40;
  std::vector<std::vector<double>> values(free.size());
  std::vector<double> reported(free.size(), 0.0);
  for (int k = 0; k < trials; ++k) {
    QsHistory h = clean;
    // Noise of 5 % of each channel's rms: the weighting the fit assumes.
    for (QsChannel& ch : h.channels) {
      double s2 = 0;
      for (double v : ch.measured) s2 += v * v;
      const double sigma = 0.05 * std::sqrt(s2 / static_cast<double>(ch.measured.size()));
      for (double& v : ch.measured) v += sigma * unit(rng);
    }
    const FitResult f = fit_qs({h}, start, {free});
    for (std::size_t j = 0; j < free.size(); ++j) {
      values[j].push_back(f.values[static_cast<Eigen::Index>(j)]);
      reported[j] += f.std_errors[static_cast<Eigen::Index>(j)] / trials;
    }
  }
  for (std::size_t j = 0; j < free.size(); ++j) {
    double mean = 0, var = 0;
    for (double v : values[j]) mean += v / trials;
    for (double v : values[j]) var += (v - mean) * (v - mean) / (trials - 1);
    const double scatter = std::sqrt(var);
    // 40 trials estimate a standard deviation to about ±11 % (1/sqrt(2·39)); allow 3 of those.
    EXPECT_NEAR(scatter / reported[j], 1.0, 0.35) << free[j] << ": scatter " << scatter << ", reported "
                                                  << reported[j];
    EXPECT_NEAR(mean, parameter_value(truth, free[j]), 4 * reported[j] / std::sqrt(trials)) << free[j];
  }
}

TEST(QsFit, NonNegativeCoefficientsDoNotCrossZero) {
  aero::QsCoefficients truth = aero::qs_preset("P4").coefficients;
  truth.C_rd = 0.0;
  const QsHistory h = qs_generated("mav1_passive_p4", 1, &truth);
  const FitResult f = fit_qs({h}, aero::qs_preset("P4").coefficients, {{"C_rd", "C_rot"}});
  EXPECT_GE(f.coefficients.C_rd, 0.0);
  EXPECT_LT(f.coefficients.C_rd, 1e-6);
  EXPECT_NEAR(f.coefficients.C_rot, truth.C_rot, 1e-6);
}

TEST(QsFit, BadRequestsAreRefusedWithTheReason) {
  const std::vector<QsHistory> h = {qs_generated("mav1_passive_p4", 0.1)};
  const aero::QsCoefficients p1 = aero::qs_preset("P1").coefficients;
  EXPECT_THROW(fit_qs(h, p1, {{}}), CalibrationError);
  EXPECT_THROW(fit_qs(h, p1, {{"CL7"}}), CalibrationError);
  EXPECT_THROW(fit_qs(h, p1, {{"CL1", "CL1"}}), CalibrationError);
  // C_nc scales the flap moment only: without that channel nothing depends on it.
  QsHistory no_flap = h[0];
  no_flap.channels.erase(std::remove_if(no_flap.channels.begin(), no_flap.channels.end(),
                                        [](const QsChannel& c) { return c.name == "flap_moment"; }),
                         no_flap.channels.end());
  try {
    fit_qs({no_flap}, p1, {{"C_nc", "CL2"}});
    FAIL() << "expected CalibrationError";
  } catch (const CalibrationError& e) {
    EXPECT_NE(std::string(e.what()).find("do not depend on 'C_nc'"), std::string::npos) << e.what();
  }
  QsHistory zero = h[0];
  for (double& v : zero.channels[0].measured) v = 0.0;
  EXPECT_THROW(fit_qs({zero}, p1, {{"CL2"}}), CalibrationError);
}

TEST(QsFit, LinearCopParametersStartFromTheLawInUse) {
  aero::QsCoefficients c;  // revised law, Eq. (2.21)
  EXPECT_DOUBLE_EQ(parameter_value(c, "cop_offset"), 0.25);
  EXPECT_DOUBLE_EQ(parameter_value(c, "cop_slope"), 0.4);
  const double before = aero::centre_of_pressure(c, 1.1);
  set_parameter(c, "cop_offset", 0.25);
  EXPECT_EQ(c.cop, aero::CopModel::kLinear);
  EXPECT_NEAR(aero::centre_of_pressure(c, 1.1), before, 1e-15);
  c.cop = aero::CopModel::kClassic;  // Eq. (2.20)
  EXPECT_DOUBLE_EQ(parameter_value(c, "cop_offset"), 0.05);
  EXPECT_DOUBLE_EQ(parameter_value(c, "cop_slope"), 0.82);
}

TEST(QsHistory, SectionChannelsAreTheSectionQsLoadsTheCoupledRunReports) {
  const aero::QsModel qs{aero::qs_preset("P4").coefficients, 1.2};
  const fsi::SectionQs q = fsi::make_section_qs(qs, 3e-3, 0.0, fsi::Vec3(0.0, 1.0, 0.0));
  fsi::SectionModel m;
  m.stroke_radius = 0.01;
  m.flap = control::Profile(control::Sinusoid{1.0, 100.0, 0.3, 0.0});
  std::vector<double> t;
  std::vector<control::AngleSample> theta;
  for (int i = 0; i < 20; ++i) {
    t.push_back(i * 5e-4);
    theta.push_back({0.6 * std::sin(600.0 * t.back()), 360.0 * std::cos(600.0 * t.back()),
                     -2.16e5 * std::sin(600.0 * t.back())});
  }
  // predict() reads only the motion and the channel weights; the measured values are not used
  // here, but each channel needs a column of the history's length.
  std::map<std::string, std::vector<double>> unused_measurements;
  for (const char* n : {"lift", "drag", "hinge_moment"}) unused_measurements[n] = std::vector<double>(t.size(), 1.0);
  const QsHistory h = section_history("s", q, m, t, theta, unused_measurements);
  const auto p = predict(h, qs.coefficients);
  for (std::size_t i = 0; i < t.size(); ++i) {
    const fsi::SectionQsLoads l = fsi::section_qs_loads(q, m, t[i], {theta[i].value, theta[i].rate}, theta[i].accel);
    const fsi::LiftDragAxes ax = fsi::lift_drag_axes(m.stroke_direction, m.flap.evaluate(t[i]).rate);
    for (std::size_t k = 0; k < h.channels.size(); ++k) {
      const std::string& n = h.channels[k].name;
      const double expect = n == "lift" ? l.force_0.dot(ax.lift) : n == "drag" ? l.force_0.dot(ax.drag) : l.moment_hinge;
      EXPECT_NEAR(p[k][i], expect, 1e-14 * (1.0 + std::abs(expect))) << n << " at " << t[i];
    }
  }
}

}  // namespace
}  // namespace flapsim::calibrate
