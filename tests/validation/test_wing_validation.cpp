// Single-wing physics against the dissertation's reported numbers (tests/data/, cited there).
// The planforms are only drawn in the dissertation, so the shipped cases approximate them; the
// bounds below say how close that approximation is expected to come.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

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

TEST(WingValidation, PassiveP4MeanLiftWithinTwentyPercentOfReportedCfdAndQs) {
  const auto ref = reference();
  const config::WingCase wc = config::load_wing_case(case_path("mav1_passive_p4.yaml"));
  const wing::WingResults r = wing::simulate(wc.model, wc.run, nullptr);
  const double lift_mg = r.values.at("mean_lift[mg]");
  EXPECT_NEAR(lift_mg, ref.at("r4_mean_lift_cfd_mg"), 0.2 * ref.at("r4_mean_lift_cfd_mg"));
  EXPECT_NEAR(lift_mg, ref.at("r4_mean_lift_qs_mg"), 0.2 * ref.at("r4_mean_lift_qs_mg"));
  // LE-leading passive pitch of large amplitude (the dissertation's plots reach ±2 rad scale).
  EXPECT_GT(r.values.at("pitch_amplitude[rad]"), 0.9);
  EXPECT_LT(r.values.at("pitch_amplitude[rad]"), 1.6);
}

TEST(WingValidation, BenchmarkWingMeanLiftWithinFifteenPercentOfMeasurement) {
  // Sec. 2.3.1: measured 71.6 mg, CFD-integrated 69.1 mg. The case replaces the measured
  // (non-sinusoidal) flap profile and the drawn planform by approximations (see the case file).
  const auto ref = reference();
  const config::WingCase wc = config::load_wing_case(case_path("whitney_wood_benchmark.yaml"));
  const wing::WingResults r = wing::simulate(wc.model, wc.run, nullptr);
  EXPECT_NEAR(r.values.at("mean_lift[mg]"), ref.at("r1_mean_lift_measured_mg"),
              0.15 * ref.at("r1_mean_lift_measured_mg"));
}

TEST(WingValidation, AddedPitchInertiaMatchesReportedMagnitudesInAirAndWater) {
  const auto ref = reference();
  config::WingCase wc = config::load_wing_case(case_path("underwater_13hz.yaml"));
  const double j_water = wc.model.added_inertia_value() * 1e12;  // mg*mm^2
  aero::QsModel air = wc.model.qs;
  air.density = constants::rho_air;
  const double j_air = aero::added_pitch_inertia(wc.model.elements, air) * 1e12;
  EXPECT_NEAR(j_water, ref.at("r6_added_pitch_inertia_water"),
              0.25 * ref.at("r6_added_pitch_inertia_water"));
  EXPECT_NEAR(j_air, ref.at("r6_added_pitch_inertia_air"), 0.25 * ref.at("r6_added_pitch_inertia_air"));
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

}  // namespace
}  // namespace flapsim
