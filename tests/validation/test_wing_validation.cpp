// Single-wing physics against the dissertation's reported numbers (tests/data/, cited there).
// The planforms are only drawn in the dissertation, so the shipped cases approximate them; the
// bounds below say how close that approximation is expected to come.

#include <gtest/gtest.h>

#include <array>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "flapsim/aero/qs_wing.hpp"
#include "flapsim/config/wing_case.hpp"
#include "flapsim/core/constants.hpp"
#include "flapsim/wing/simulate.hpp"

namespace flapsim {
namespace {

std::map<std::string, double> reference() {
  std::ifstream in(std::string(FLAPSIM_TEST_DATA) + "/chang2019_wing_results.csv");
  std::map<std::string, double> m;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::stringstream ss(line);
    std::string key, value;
    std::getline(ss, key, ',');
    std::getline(ss, value, ',');
    m[key] = std::stod(value);
  }
  return m;
}

std::string case_path(const std::string& name) {
  return std::string(FLAPSIM_SOURCE_DIR) + "/cases/wing/" + name;
}

// Each test asserts what the code achieves (to 0.5 %: a change of the QS model, the planform or
// the integration moves it) and prints the difference to the dissertation's number; the
// differences are explained in docs/theory/wing.md ("Against the dissertation's numbers").

TEST(WingValidation, PassiveP4MeanLiftIs73_7mgAgainstTheReported63_5CfdAnd64_1Qs) {
  const auto ref = reference();
  const config::WingCase wc = config::load_wing_case(case_path("mav1_passive_p4.yaml"));
  const wing::WingResults r = wing::simulate(wc.model, wc.run, nullptr);
  const double lift_mg = r.values.at("mean_lift[mg]"), amplitude = r.values.at("pitch_amplitude[rad]");
  std::printf("P4 passive wing: %.2f mg (%+.1f %% of the reported CFD %.1f mg, %+.1f %% of its QS %.1f mg), pitch "
              "amplitude %.4f rad\n",
              lift_mg, 100 * (lift_mg / ref.at("r4_mean_lift_cfd_mg") - 1), ref.at("r4_mean_lift_cfd_mg"),
              100 * (lift_mg / ref.at("r4_mean_lift_qs_mg") - 1), ref.at("r4_mean_lift_qs_mg"), amplitude);
  EXPECT_NEAR(lift_mg, 73.73, 0.005 * 73.73);
  EXPECT_NEAR(amplitude, 1.3071, 0.005 * 1.3071);
  // The dissertation's own agreement band, kept as the outer bound.
  EXPECT_NEAR(lift_mg, ref.at("r4_mean_lift_qs_mg"), 0.2 * ref.at("r4_mean_lift_qs_mg"));
}

TEST(WingValidation, BenchmarkWingMeanLiftIs64_9mgAgainstTheMeasured71_6) {
  // Sec. 2.3.1: measured 71.6 mg, CFD-integrated 69.1 mg. The case replaces the measured
  // (non-sinusoidal) flap profile and the drawn planform by approximations (see the case file).
  const auto ref = reference();
  const config::WingCase wc = config::load_wing_case(case_path("whitney_wood_benchmark.yaml"));
  const wing::WingResults r = wing::simulate(wc.model, wc.run, nullptr);
  const double lift_mg = r.values.at("mean_lift[mg]");
  std::printf("benchmark wing: %.2f mg (%+.1f %% of the measured %.1f mg, %+.1f %% of the CFD-integrated %.1f mg)\n",
              lift_mg, 100 * (lift_mg / ref.at("r1_mean_lift_measured_mg") - 1), ref.at("r1_mean_lift_measured_mg"),
              100 * (lift_mg / ref.at("r1_mean_lift_simulated_mg") - 1), ref.at("r1_mean_lift_simulated_mg"));
  EXPECT_NEAR(lift_mg, 64.88, 0.005 * 64.88);
  EXPECT_NEAR(lift_mg, ref.at("r1_mean_lift_measured_mg"), 0.15 * ref.at("r1_mean_lift_measured_mg"));
}

TEST(WingValidation, AddedPitchInertiaIs609And0_73AgainstTheReportedAbout640And0_8) {
  const auto ref = reference();
  config::WingCase wc = config::load_wing_case(case_path("underwater_13hz.yaml"));
  const double j_water = wc.model.added_inertia_value() * 1e12;  // mg*mm^2
  aero::QsModel air = wc.model.qs;
  air.density = constants::rho_air;
  const double j_air = aero::added_pitch_inertia(wc.model.elements, air) * 1e12;
  std::printf("added pitch inertia: water %.1f mg*mm^2 (%+.1f %% of about %.0f), air %.4f (%+.1f %% of about %.1f)\n",
              j_water, 100 * (j_water / ref.at("r6_added_pitch_inertia_water") - 1), ref.at("r6_added_pitch_inertia_water"),
              j_air, 100 * (j_air / ref.at("r6_added_pitch_inertia_air") - 1), ref.at("r6_added_pitch_inertia_air"));
  EXPECT_NEAR(j_water, 608.9, 0.005 * 608.9);
  EXPECT_NEAR(j_air, 0.7307, 0.005 * 0.7307);
  // The ratio is the density ratio (Eq. 2.24 is linear in ρ): an independent check of both.
  EXPECT_NEAR(j_water / j_air, wc.model.qs.density / constants::rho_air, 1e-9 * j_water / j_air);
  EXPECT_NEAR(j_water, ref.at("r6_added_pitch_inertia_water"), 0.25 * ref.at("r6_added_pitch_inertia_water"));
}

TEST(WingValidation, SofterHingeGivesLargerPitchAmplitudeAsInTable22Study) {
  // Sec. 2.3.2: lowering k_h increases the pitch amplitude and delays the pitch.
  double prev_amp = 1e9;
  for (const char* k : {"1 uN*m/rad", "2 uN*m/rad", "3 uN*m/rad", "4 uN*m/rad"}) {
    const config::WingCase wc =
        config::load_wing_case(case_path("hinge_stiffness_study.yaml"), {{"hinge.stiffness", k}});
    const wing::WingResults r = wing::simulate(wc.model, wc.run, nullptr);
    const double amp = r.values.at("pitch_amplitude[rad]");
    EXPECT_LT(amp, prev_amp) << k;
    prev_amp = amp;
  }
}

TEST(WingValidation, Table22HingeStiffnessStudyAgreesAtTheSoftEndAndLosesTheCfdRiseBeyondIt) {
  // Table 2.2 (tests/data/chang2019_table2_2.csv, CFD-integrated lift of the benchmark wing) and
  // the QS P4 model of the case at the same points (issue 13). What both show: lift rises from
  // k_h = 1 to 2 uN*m/rad at both frequencies, the 120 Hz column is the more sensitive, and at
  // the softest hinge 120 Hz lifts less than 100 Hz. What QS does not: the table's lift keeps
  // rising to k_h = 4, the QS lift peaks at 2 (100 Hz) and 3 (120 Hz) uN*m/rad
  // (docs/theory/wing.md: the calibration gap issue 12 closes with CFD-calibrated presets).
  std::ifstream in(std::string(FLAPSIM_TEST_DATA) + "/chang2019_table2_2.csv");
  std::map<int, std::array<double, 2>> table;  // k_h -> lift [mg] at 100, 120 Hz
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::stringstream ss(line);
    std::string f[5];
    for (auto& x : f) std::getline(ss, x, ',');
    table[std::stoi(f[0])] = {std::stod(f[2]), std::stod(f[4])};
  }
  ASSERT_EQ(table.size(), 4U);
  // What the code achieves (mg), k_h = 1..4 at 100 and 120 Hz.
  const double achieved[4][2] = {{44.48, 21.15}, {67.27, 89.59}, {58.55, 96.44}, {47.84, 87.87}};
  std::map<int, std::array<double, 2>> qs;
  for (int k = 1; k <= 4; ++k)
    for (int j = 0; j < 2; ++j) {
      const config::WingCase wc = config::load_wing_case(
          case_path("hinge_stiffness_study.yaml"),
          {{"hinge.stiffness", std::to_string(k) + " uN*m/rad"}, {"kinematics.flap.frequency", j == 0 ? "100 Hz" : "120 Hz"}});
      qs[k][j] = wing::simulate(wc.model, wc.run, nullptr).values.at("mean_lift[mg]");
      std::printf("k_h = %d uN*m/rad, %d Hz: QS %.2f mg, Table 2.2 %.1f mg (%+.1f %%)\n", k, j == 0 ? 100 : 120, qs[k][j],
                  table[k][j], 100 * (qs[k][j] / table[k][j] - 1));
      EXPECT_NEAR(qs[k][j], achieved[k - 1][j], 0.005 * achieved[k - 1][j]);
    }
  for (const auto* t : {&table, &qs}) {
    const auto& m = *t;
    for (int j = 0; j < 2; ++j) EXPECT_GT(m.at(2)[j], m.at(1)[j]);  // rising at the soft end
    EXPECT_LT(m.at(1)[1], m.at(1)[0]);                              // 120 Hz lower at k_h = 1
    const auto range = [&](int j) {
      double lo = 1e300, hi = 0;
      for (const auto& [k, v] : m) lo = std::min(lo, v[j]), hi = std::max(hi, v[j]);
      return hi - lo;
    };
    EXPECT_GT(range(1), range(0));  // 120 Hz the more sensitive
  }
  for (int k = 2; k <= 4; ++k) EXPECT_GT(table[k][0], table[k - 1][0]);  // the table's CFD keeps rising
  EXPECT_LT(qs[4][0], qs[2][0]);                                         // QS P4's falls: the gap
}

// Extremes of a run's lift [mN], drag [mN] and pitching moment [uN*m] over 0-40 ms (the plotted
// span of Sec. 2.3.3), from its samples.
struct Extremes {
  double lift_lo = 1e300, lift_hi = -1e300, drag = 0, moment = 0;
};
Extremes active_run(const std::string& file, const std::string& preset) {
  const config::WingCase wc = config::load_wing_case(case_path(file), {{"aero.preset", preset}});
  Extremes e;
  wing::simulate(wc.model, wc.run, [&](const wing::WingSample& s) {
    if (s.t > 0.04 + 1e-12) return;
    e.lift_lo = std::min(e.lift_lo, 1e3 * s.lift), e.lift_hi = std::max(e.lift_hi, 1e3 * s.lift);
    e.drag = std::max(e.drag, 1e3 * std::abs(s.drag));
    e.moment = std::max(e.moment, 1e6 * std::abs(s.loads.moment_total().y()));
  });
  return e;
}

TEST(WingValidation, ActiveKinematicsP1ToP3ShowTheFindingsOfSec233) {
  // Sec. 2.3.3 (spec/cases.md R3): phi = (pi/3) sin 2 pi f t, theta0 = 0.995 rad, dtheta = 0.5 pi
  // and pi. Reported: the plotted ranges (lift 0..2 / -1..2 mN, drag +-2 / +-4 mN, moment +-1 /
  // +-4 uN*m); P1 ~ P2 at 0.5 pi; P3 (classic CoP) under-predicts the moment at 0.5 pi.
  const Extremes p1 = active_run("active_half_pi.yaml", "P1"), p2 = active_run("active_half_pi.yaml", "P2"),
                 p3 = active_run("active_half_pi.yaml", "P3"), q2 = active_run("active_pi.yaml", "P2");
  std::printf("0.5 pi: lift %.3f..%.3f mN (P2), drag %.3f mN, moment P1 %.3f P2 %.3f P3 %.3f uN*m; pi: lift %.3f..%.3f "
              "mN, drag %.3f mN, moment %.3f uN*m\n",
              p2.lift_lo, p2.lift_hi, p2.drag, p1.moment, p2.moment, p3.moment, q2.lift_lo, q2.lift_hi, q2.drag, q2.moment);
  // Within the plotted ranges.
  EXPECT_GT(p2.lift_lo, -0.1);
  EXPECT_LT(p2.lift_hi, 2.0);
  EXPECT_LT(p2.drag, 2.0);
  EXPECT_LT(p2.moment, 1.0);
  EXPECT_GT(q2.lift_lo, -1.0);
  EXPECT_LT(q2.lift_hi, 2.0);
  EXPECT_LT(q2.drag, 4.0);
  EXPECT_LT(q2.moment, 4.0);
  // Reported findings.
  EXPECT_NEAR(p1.lift_hi, p2.lift_hi, 0.02 * p2.lift_hi);  // P1 ~ P2 at 0.5 pi (0.9 %)
  EXPECT_LT(p3.moment, 0.9 * p2.moment);                   // P3 under-predicts the moment (-17 %)
  // What the code achieves.
  EXPECT_NEAR(p2.lift_hi, 1.337, 0.005 * 1.337);
  EXPECT_NEAR(p2.moment, 0.764, 0.005 * 0.764);
  EXPECT_NEAR(p3.moment, 0.636, 0.005 * 0.636);
  EXPECT_NEAR(q2.drag, 3.456, 0.005 * 3.456);
}

TEST(WingValidation, UnderwaterWingSettlesToAPeriodicPitchOfAboutOneRadian) {
  // Sec. 2.3.6 (R6): with the added-inertia form (2.25) the 13 Hz wing in water reaches a
  // periodic pitch within the plotted +-1 rad scale; each cycle's extremes from the samples.
  const config::WingCase wc = config::load_wing_case(case_path("underwater_13hz.yaml"));
  const double T = 1.0 / 13.0;
  std::vector<std::array<double, 2>> cycles(static_cast<std::size_t>(wc.run.t_end / T + 1e-9), {1e300, -1e300});
  wing::simulate(wc.model, wc.run, [&](const wing::WingSample& s) {
    const auto k = static_cast<std::size_t>(s.t / T);
    if (k < cycles.size()) cycles[k] = {std::min(cycles[k][0], s.theta.value), std::max(cycles[k][1], s.theta.value)};
  });
  ASSERT_GE(cycles.size(), 5U);
  const auto& last = cycles.back();
  const auto& before = cycles[cycles.size() - 2];
  std::printf("underwater: cycle 1 %.4f..%.4f rad, last %.4f..%.4f rad\n", cycles[0][0], cycles[0][1], last[0], last[1]);
  EXPECT_NEAR(last[1], before[1], 1e-4);  // periodic (1e-6 measured from cycle 3 on)
  EXPECT_NEAR(last[0], before[0], 1e-4);
  EXPECT_NEAR(last[1], -last[0], 1e-4);   // symmetric about zero
  EXPECT_NEAR(last[1], 1.0211, 0.005 * 1.0211);
  EXPECT_GT(std::abs(cycles[0][1] - last[1]), 0.05);  // the first cycle is the transient
}

}  // namespace
}  // namespace flapsim
