// load_wing_case: the shipped case resolves to the expected SI values, --set overrides apply and
// are named in messages, and every kind of bad input gives a ConfigError naming file, line and key.
//
// The bad cases live in tests/cli/bad/ (shared with the CLI tests); line numbers are looked up in
// the files themselves, so a comment added on top of a file does not break the tests.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>

#include <unistd.h>

#include "flapsim/config/node.hpp"
#include "flapsim/config/wing_case.hpp"
#include "flapsim/core/error.hpp"

namespace {

namespace fs = std::filesystem;
using flapsim::ConfigError;
using flapsim::config::load_wing_case;
using flapsim::config::WingCase;
using Overrides = std::map<std::string, std::string>;

constexpr double kPi = 3.14159265358979323846;
const std::string kShipped = std::string(FLAPSIM_SOURCE_DIR) + "/cases/wing/mav1_passive_p4.yaml";
const std::string kBad = std::string(FLAPSIM_SOURCE_DIR) + "/tests/cli/bad/";

#define EXPECT_REL(actual, expected, rel) \
  EXPECT_NEAR((actual), (expected), (rel) * std::abs(static_cast<double>(expected)))

::testing::AssertionResult Contains(const std::string& haystack, const std::string& needle) {
  if (haystack.find(needle) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "message\n  " << haystack << "\nlacks\n  " << needle;
}

// The ConfigError message of loading `file` (a failure is recorded if it loads, or throws
// something else).
std::string config_error(const std::string& file, const Overrides& overrides = {}) {
  try {
    load_wing_case(file, overrides);
    ADD_FAILURE() << file << " loaded without a ConfigError";
  } catch (const ConfigError& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << file << ": expected a ConfigError, got: " << e.what();
  }
  return {};
}

// 1-based number of the first line of `file` that contains `needle` (0 if none).
int line_of(const std::string& file, const std::string& needle) {
  std::ifstream in(file);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n)
    if (line.find(needle) != std::string::npos) return n;
  ADD_FAILURE() << file << " has no line containing '" << needle << "'";
  return 0;
}

// "file:line: key", the prefix the project promises for a bad value.
std::string at(const std::string& file, int line, const std::string& key) {
  return file + ":" + std::to_string(line) + ": " + key;
}

// A fresh directory for case files written by a test, removed afterwards.
class WrittenCase : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           (std::string("flapsim_config_") + info->name() + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) const {
    const std::string path = (dir_ / name).string();
    std::ofstream(path) << text;
    return path;
  }
  fs::path dir_;
};

// A compact valid passive case: the shipped wing without comments or preset.
const char* const kMinimalPassive = R"(name: minimal
wing:
  planform:
    shape: rectangle
    span: 10 mm
    max_chord: 3 mm
    le_offset: 1 mm
  elements: 10
  inertia:
    Jx: 70 mg*mm^2
    Jy: 1 mg*mm^2
    Jz: 71 mg*mm^2
    Jxy: 0
hinge:
  stiffness: 1.5 uN*m/rad
kinematics:
  flap:
    type: sinusoid
    amplitude: 60 deg
    frequency: 100 Hz
time:
  cycles: 2
)";

// ---------------------------------------------------------------------------------------------
// The shipped case

TEST(ShippedCase, LoadsPlanformInSi) {
  const WingCase wc = load_wing_case(kShipped);
  EXPECT_EQ(wc.name, "mav1-passive-p4");
  EXPECT_REL(wc.model.planform.span(), 0.0153, 1e-12);
  EXPECT_EQ(wc.model.planform.shape_name(), "bio");
  EXPECT_EQ(wc.model.elements.size(), 50);
}

TEST(ShippedCase, LoadsInertiaInSi) {
  const WingCase wc = load_wing_case(kShipped);
  const auto& J = wc.model.inertia;
  EXPECT_REL(J.Jx, 73.77e-12, 1e-12);
  EXPECT_REL(J.Jy, 1.365e-12, 1e-12);
  EXPECT_REL(J.Jz, 75.135e-12, 1e-12);
  EXPECT_REL(J.Jxy, 2.599e-12, 1e-12);
  ASSERT_TRUE(J.mass.has_value());
  EXPECT_REL(*J.mass, 1.192e-6, 1e-12);
  EXPECT_REL(J.x_c, -0.2841e-3, 1e-12);
  EXPECT_REL(J.y_c, 6.902e-3, 1e-12);
}

TEST(ShippedCase, LoadsHingeFluidKinematicsAndTimeInSi) {
  const WingCase wc = load_wing_case(kShipped);
  EXPECT_REL(wc.model.hinge.stiffness, 1.5e-6, 1e-12);
  EXPECT_REL(wc.model.qs.density, 1.2, 1e-12);
  EXPECT_REL(wc.model.flap.frequency(), 100.0, 1e-12);
  // phi = (pi/3) sin(2 pi f t): peak at a quarter period.
  EXPECT_REL(wc.model.flap.evaluate(0.0025).value, kPi / 3, 1e-9);
  EXPECT_FALSE(wc.model.pitch.has_value());
  EXPECT_REL(wc.run.t_end, 0.1, 1e-12);  // 10 cycles at 100 Hz
  EXPECT_REL(wc.run.steps.dt, 1e-5, 1e-12);
  EXPECT_EQ(wc.run.steps.scheme, flapsim::integrate::Scheme::kRk4);
  EXPECT_EQ(wc.run.skip_cycles, 2.0);
}

TEST(ShippedCase, ResolvedJsonHoldsSiValues) {
  const WingCase wc = load_wing_case(kShipped);
  const auto& v = wc.resolved.values;
  EXPECT_REL(v.at("wing").at("planform").at("span").get<double>(), 0.0153, 1e-12);
  EXPECT_REL(v.at("wing").at("inertia").at("Jy").get<double>(), 1.365e-12, 1e-12);
  EXPECT_REL(v.at("hinge").at("stiffness").get<double>(), 1.5e-6, 1e-12);
  EXPECT_REL(v.at("kinematics").at("flap").at("frequency").get<double>(), 100.0, 1e-12);
  EXPECT_REL(v.at("kinematics").at("flap").at("amplitude").get<double>(), kPi / 3, 1e-12);
  EXPECT_EQ(v.at("aero").at("preset").get<std::string>(), "P4");
  EXPECT_EQ(v.at("time").at("integrator").get<std::string>(), "rk4");
}

TEST(ShippedCase, ResolvedJsonRecordsDefaultsToo) {
  const WingCase wc = load_wing_case(kShipped);
  const auto& v = wc.resolved.values;
  // Not in the file: output_dt defaults to ~200 samples per cycle (5 steps of 0.01 ms), phase to 0.
  EXPECT_REL(v.at("time").at("output_dt").get<double>(), 5e-5, 1e-12);
  EXPECT_EQ(v.at("kinematics").at("flap").at("phase").get<double>(), 0.0);
  EXPECT_REL(v.at("derived").at("t_end[s]").get<double>(), 0.1, 1e-12);
}

TEST(ShippedCase, ResolvedUnitsNameTheSiUnitOfEachQuantity) {
  const WingCase wc = load_wing_case(kShipped);
  const auto& u = wc.resolved.units;
  const std::map<std::string, std::string> expected = {
      {"wing.planform.span", "m"},       {"wing.planform.max_chord", "m"},
      {"wing.inertia.Jy", "kg*m^2"},     {"wing.inertia.mass", "kg"},
      {"hinge.stiffness", "N*m/rad"},    {"kinematics.flap.frequency", "1/s"},
      {"kinematics.flap.amplitude", "rad"}, {"fluid.density", "kg/m^3"},
      {"time.dt", "s"}};
  for (const auto& [key, unit] : expected) {
    ASSERT_EQ(u.count(key), 1u) << key << " has no unit recorded";
    EXPECT_EQ(u.at(key), unit) << key;
  }
}

// ---------------------------------------------------------------------------------------------
// --set overrides

TEST(Overrides, ChangeTheValue) {
  const WingCase wc =
      load_wing_case(kShipped, {{"hinge.stiffness", "3 uN*m/rad"}, {"time.cycles", "3"}});
  EXPECT_REL(wc.model.hinge.stiffness, 3e-6, 1e-12);
  EXPECT_REL(wc.run.t_end, 0.03, 1e-12);
  EXPECT_REL(wc.resolved.values.at("hinge").at("stiffness").get<double>(), 3e-6, 1e-12);
}

TEST(Overrides, PlainNumberIsSi) {
  const WingCase wc = load_wing_case(kShipped, {{"wing.planform.span", "0.02"}});
  EXPECT_REL(wc.model.planform.span(), 0.02, 1e-12);
}

TEST(Overrides, CanAddAKeyAndASectionTheFileLacks) {
  const WingCase wc = load_wing_case(kShipped, {{"fluid.density", "1000 kg/m^3"},
                                                {"hinge.limit.model", "stiffness"},
                                                {"hinge.limit.theta_limit", "70 deg"},
                                                {"hinge.limit.k_c", "10 uN*m/rad"}});
  EXPECT_REL(wc.model.qs.density, 1000.0, 1e-12);
  EXPECT_EQ(wc.model.hinge.limit.kind, flapsim::wing::HingeLimit::Kind::kStiffness);
  EXPECT_REL(wc.model.hinge.limit.theta_limit, 70 * kPi / 180, 1e-12);
  EXPECT_REL(wc.model.hinge.limit.k_c, 1e-5, 1e-12);
}

TEST(Overrides, NonPhysicalValueIsNamedAsSetKeyEqualsValue) {
  const std::string msg = config_error(kShipped, {{"wing.planform.span", "-1 mm"}});
  EXPECT_TRUE(Contains(msg, "--set wing.planform.span=-1 mm"));
  EXPECT_TRUE(Contains(msg, "non-physical"));
}

TEST(Overrides, WrongDimensionIsNamedAsSetKeyEqualsValue) {
  const std::string msg = config_error(kShipped, {{"hinge.stiffness", "3 mm"}});
  EXPECT_TRUE(Contains(msg, "--set hinge.stiffness=3 mm"));
  EXPECT_TRUE(Contains(msg, "wrong dimension"));
}

TEST(Overrides, UnknownChoiceIsNamedAsSetKeyEqualsValue) {
  const std::string msg = config_error(kShipped, {{"time.integrator", "euler"}});
  EXPECT_TRUE(Contains(msg, "--set time.integrator=euler"));
  EXPECT_TRUE(Contains(msg, "'euler' is not one of"));
}

TEST(Overrides, UnknownKeyIsNamedAsSetKeyEqualsValue) {
  const std::string msg = config_error(kShipped, {{"hinge.stiffnes", "1"}});
  EXPECT_TRUE(Contains(msg, "unknown key 'hinge.stiffnes'"));
  EXPECT_TRUE(Contains(msg, "--set hinge.stiffnes=1"));
}

TEST(Overrides, UnknownTopLevelSectionIsNamedAsSetKeyEqualsValue) {
  const std::string msg = config_error(kShipped, {{"foo.bar", "1"}});
  EXPECT_TRUE(Contains(msg, "unknown key 'foo'"));
  EXPECT_TRUE(Contains(msg, "--set foo.bar=1"));
  EXPECT_FALSE(Contains(msg, ":0:")) << "a key that came from --set has no line 0 in the file";
}

TEST(Overrides, IntoAValueThatIsNotASectionIsRejected) {
  const std::string msg = config_error(kShipped, {{"name.first", "x"}});
  EXPECT_TRUE(Contains(msg, "--set name.first"));
  EXPECT_TRUE(Contains(msg, "not a section"));
}

TEST(Overrides, MalformedKeyIsRejected) {
  EXPECT_TRUE(Contains(config_error(kShipped, {{"hinge..stiffness", "1"}}), "malformed key"));
}

TEST(Overrides, SplitOverrideWithoutEqualsSignThrows) {
  try {
    flapsim::config::split_override("hinge.stiffness");
    ADD_FAILURE() << "accepted an override without '='";
  } catch (const ConfigError& e) {
    EXPECT_TRUE(Contains(e.what(), "--set hinge.stiffness"));
    EXPECT_TRUE(Contains(e.what(), "key=value"));
  }
  const auto [k, v] = flapsim::config::split_override("a.b=1=2");
  EXPECT_EQ(k, "a.b");
  EXPECT_EQ(v, "1=2");
}

// ---------------------------------------------------------------------------------------------
// Bad input: each message names the file, the line and the key, and says why.

TEST(BadCase, MissingFileIsNamed) {
  const std::string file = kBad + "does_not_exist.yaml";
  const std::string msg = config_error(file);
  EXPECT_TRUE(Contains(msg, file));
  EXPECT_TRUE(Contains(msg, "cannot open"));
}

TEST(BadCase, MalformedYamlNamesFileLineAndColumn) {
  const std::string file = kBad + "malformed_yaml.yaml";
  const std::string msg = config_error(file);
  const int line = line_of(file, "span: 15.3 mm: 3");
  EXPECT_TRUE(Contains(msg, file + ":" + std::to_string(line) + ":"));
  EXPECT_TRUE(Contains(msg, "malformed YAML"));
  std::smatch m;
  const std::string rest = msg.substr(std::min(msg.size(), file.size()));
  ASSERT_TRUE(std::regex_search(rest, m, std::regex("^:([0-9]+):([0-9]+): ")))
      << "no line:column after the file name in: " << msg;
  EXPECT_EQ(std::stoi(m[1]), line);
  EXPECT_GT(std::stoi(m[2]), 0);
}

TEST(BadCase, UnknownTopLevelKeyNamesKeyAndLine) {
  const std::string file = kBad + "unknown_top_key.yaml";
  const std::string msg = config_error(file);
  EXPECT_TRUE(Contains(msg, file + ":" + std::to_string(line_of(file, "colour:")) + ":"));
  EXPECT_TRUE(Contains(msg, "unknown key 'colour'"));
  EXPECT_TRUE(Contains(msg, "known here:"));
  EXPECT_TRUE(Contains(msg, "wing"));  // the known keys are listed
}

TEST(BadCase, UnknownNestedKeyNamesFullKeySectionAndLine) {
  const std::string file = kBad + "unknown_nested_key.yaml";
  const std::string msg = config_error(file);
  EXPECT_TRUE(Contains(msg, file + ":" + std::to_string(line_of(file, "spam:")) + ":"));
  EXPECT_TRUE(Contains(msg, "unknown key 'wing.planform.spam'"));
  EXPECT_TRUE(Contains(msg, "section wing.planform"));
  EXPECT_TRUE(Contains(msg, "max_chord"));
}

TEST(BadCase, MissingHingeStiffnessWithoutPresetNamesKey) {
  const std::string file = kBad + "missing_stiffness.yaml";
  const std::string msg = config_error(file);
  // The value is absent, so the message points into the hinge section.
  const int section = line_of(file, "hinge:");
  EXPECT_TRUE(Contains(msg, at(file, section + 1, "hinge.stiffness")) ||
              Contains(msg, at(file, section, "hinge.stiffness")))
      << msg;
  EXPECT_TRUE(Contains(msg, "required value"));
  EXPECT_TRUE(Contains(msg, "N*m/rad"));
}

TEST_F(WrittenCase, MissingHingeSectionOfAPassiveWingNamesTheFile) {
  std::string text = kMinimalPassive;
  text.replace(text.find("hinge:\n  stiffness: 1.5 uN*m/rad\n"),
               std::string("hinge:\n  stiffness: 1.5 uN*m/rad\n").size(), "");
  const std::string file = write("no_hinge.yaml", text);
  const std::string msg = config_error(file);
  EXPECT_TRUE(Contains(msg, "hinge"));
  EXPECT_TRUE(Contains(msg, "stiffness"));
  EXPECT_TRUE(Contains(msg, file)) << "the message must name the case file";
}

TEST(BadCase, MissingSpanNamesKey) {
  const std::string file = kBad + "missing_span.yaml";
  const std::string msg = config_error(file);
  const int section = line_of(file, "planform:");
  EXPECT_TRUE(Contains(msg, at(file, section + 1, "wing.planform.span")) ||
              Contains(msg, at(file, section, "wing.planform.span")))
      << msg;
  EXPECT_TRUE(Contains(msg, "required value [m] is missing"));
}

TEST(BadCase, NegativeSpanIsNonPhysical) {
  const std::string file = kBad + "negative_span.yaml";
  const std::string msg = config_error(file);
  EXPECT_TRUE(Contains(msg, at(file, line_of(file, "span:"), "wing.planform.span")));
  EXPECT_TRUE(Contains(msg, "non-physical value -0.0153 m"));
  EXPECT_TRUE(Contains(msg, "must be > 0"));
}

TEST(BadCase, ZeroJyWithUnitIsNonPhysical) {
  const std::string file = kBad + "zero_jy.yaml";
  const std::string msg = config_error(file);
  EXPECT_TRUE(Contains(msg, at(file, line_of(file, "Jy:"), "wing.inertia.Jy")));
  EXPECT_TRUE(Contains(msg, "must be > 0")) << "the reason is that Jy must be positive";
}

TEST(BadCase, ZeroJyPlainNumberIsNonPhysical) {
  const std::string msg = config_error(kShipped, {{"wing.inertia.Jy", "0"}});
  EXPECT_TRUE(Contains(msg, "--set wing.inertia.Jy=0: wing.inertia.Jy"));
  EXPECT_TRUE(Contains(msg, "non-physical value 0"));
  EXPECT_TRUE(Contains(msg, "must be > 0"));
}

TEST(BadCase, NegativeStiffnessIsNonPhysical) {
  const std::string file = kBad + "negative_stiffness.yaml";
  const std::string msg = config_error(file);
  EXPECT_TRUE(Contains(msg, at(file, line_of(file, "stiffness:"), "hinge.stiffness")));
  EXPECT_TRUE(Contains(msg, "non-physical value -1.5e-06 N*m/rad"));
}

TEST(BadCase, NegativeDensityIsNonPhysical) {
  const std::string file = kBad + "negative_density.yaml";
  const std::string msg = config_error(file);
  EXPECT_TRUE(Contains(msg, at(file, line_of(file, "density:"), "fluid.density")));
  EXPECT_TRUE(Contains(msg, "non-physical value -1.2 kg/m^3"));
}

TEST(BadCase, ZeroFrequencyWithUnitIsNonPhysical) {
  const std::string file = kBad + "zero_frequency.yaml";
  const std::string msg = config_error(file);
  EXPECT_TRUE(Contains(msg, at(file, line_of(file, "frequency:"), "kinematics.flap.frequency")));
  EXPECT_TRUE(Contains(msg, "must be > 0")) << "the reason is that the frequency must be positive";
}

TEST(BadCase, ZeroFrequencyPlainNumberIsNonPhysical) {
  const std::string msg = config_error(kShipped, {{"kinematics.flap.frequency", "0"}});
  EXPECT_TRUE(Contains(msg, "--set kinematics.flap.frequency=0: kinematics.flap.frequency"));
  EXPECT_TRUE(Contains(msg, "must be > 0"));
}

TEST(BadCase, TimeStepLongerThanRunIsRejected) {
  const std::string file = kBad + "dt_longer_than_run.yaml";
  const std::string msg = config_error(file);
  EXPECT_TRUE(Contains(msg, at(file, line_of(file, "dt:"), "time.dt")));
  EXPECT_TRUE(Contains(msg, "longer than the run"));
}

TEST(BadCase, MassForALengthIsAWrongDimension) {
  const std::string file = kBad + "wrong_dimension.yaml";
  const std::string msg = config_error(file);
  EXPECT_TRUE(Contains(msg, at(file, line_of(file, "span:"), "wing.planform.span")));
  EXPECT_TRUE(Contains(msg, "'15 mg'"));
  EXPECT_TRUE(Contains(msg, "wrong dimension"));
}

TEST(BadCase, UnknownPresetListsTheKnownOnes) {
  const std::string file = kBad + "unknown_preset.yaml";
  const std::string msg = config_error(file);
  EXPECT_TRUE(Contains(msg, at(file, line_of(file, "preset:"), "aero.preset")));
  EXPECT_TRUE(Contains(msg, "'P9'"));
  EXPECT_TRUE(Contains(msg, "known:"));
  EXPECT_TRUE(Contains(msg, "P1"));
  EXPECT_TRUE(Contains(msg, "P4"));
}

TEST(BadCase, UnknownIntegratorListsTheChoices) {
  const std::string file = kBad + "unknown_integrator.yaml";
  const std::string msg = config_error(file);
  EXPECT_TRUE(Contains(msg, at(file, line_of(file, "integrator:"), "time.integrator")));
  EXPECT_TRUE(Contains(msg, "'euler' is not one of: rk4, modified-euler, dopri5"));
}

TEST(BadCase, OutputDtNotAMultipleOfDtIsRejected) {
  const std::string file = kBad + "output_dt_not_multiple.yaml";
  const std::string msg = config_error(file);
  EXPECT_TRUE(Contains(msg, at(file, line_of(file, "output_dt:"), "time.output_dt")));
  EXPECT_TRUE(Contains(msg, "whole multiple of dt"));
}

TEST(BadCase, OutputDtShorterThanDtIsRejected) {
  const std::string msg = config_error(kShipped, {{"time.output_dt", "0.005 ms"}});
  EXPECT_TRUE(Contains(msg, "--set time.output_dt=0.005 ms: time.output_dt"));
  EXPECT_TRUE(Contains(msg, "whole multiple of dt"));
}

TEST(BadCase, GeometricLimiterWithDopri5IsRejected) {
  const std::string file = kBad + "geometric_dopri5.yaml";
  const std::string msg = config_error(file);
  EXPECT_TRUE(Contains(msg, at(file, line_of(file, "integrator:"), "time.integrator")));
  EXPECT_TRUE(Contains(msg, "geometric limiter"));
}

TEST(BadCase, LaggedAddedInertiaWithDopri5IsRejected) {
  const std::string msg =
      config_error(kShipped, {{"aero.added_inertia", "lagged"}, {"time.integrator", "dopri5"}});
  EXPECT_TRUE(Contains(msg, "--set time.integrator=dopri5: time.integrator"));
  EXPECT_TRUE(Contains(msg, "fixed-step"));
}

TEST(BadCase, InertiaViolatingTriangleInequalityIsRejected) {
  const std::string file = kBad + "inertia_triangle.yaml";
  const std::string msg = config_error(file);
  EXPECT_TRUE(Contains(msg, at(file, line_of(file, "Jz:"), "wing.inertia.Jz")));
  EXPECT_TRUE(Contains(msg, "triangle inequality"));
}

TEST(BadCase, BothEndAndCyclesIsRejected) {
  const std::string msg = config_error(kShipped, {{"time.end", "30 ms"}});
  EXPECT_TRUE(Contains(msg, "time.end"));
  EXPECT_TRUE(Contains(msg, "exactly one of"));
}

TEST(BadCase, MissingPlanformTableNamesCsvAndKey) {
  const std::string file = kBad + "missing_table.yaml";
  const std::string msg = config_error(file);
  EXPECT_TRUE(Contains(msg, at(file, line_of(file, "file: no_such"), "wing.planform.file")));
  EXPECT_TRUE(Contains(msg, "no_such_planform.csv"));
  EXPECT_TRUE(Contains(msg, "cannot open"));
}

TEST(BadCase, MalformedPlanformRowNamesCsvAndRow) {
  const std::string file = kBad + "bad_table_row.yaml";
  const std::string csv = kBad + "bad_planform.csv";
  const std::string msg = config_error(file);
  EXPECT_TRUE(Contains(msg, at(file, line_of(file, "file: bad_planform"), "wing.planform.file")));
  EXPECT_TRUE(Contains(msg, csv + ":" + std::to_string(line_of(csv, "abc")) + ":"));
  EXPECT_TRUE(Contains(msg, "'10,abc,1.0'"));
}

TEST_F(WrittenCase, PlanformTableLoadsAndScalesByHeaderUnit) {
  write("good.csv", "r[mm],chord[mm],le_offset[mm]\n0,1.0,0.3\n5,3.5,0.9\n12,0.5,0.2\n");
  std::string text = kMinimalPassive;
  const std::string analytic =
      "    shape: rectangle\n    span: 10 mm\n    max_chord: 3 mm\n    le_offset: 1 mm\n";
  text.replace(text.find(analytic), analytic.size(), "    shape: table\n    file: good.csv\n");
  const WingCase wc = load_wing_case(write("table.yaml", text));
  EXPECT_EQ(wc.model.planform.shape_name(), "table");
  EXPECT_REL(wc.model.planform.span(), 0.012, 1e-12);
}

TEST_F(WrittenCase, PlanformRowWithTrailingGarbageIsRejected) {
  const std::string csv =
      write("garbage.csv", "r[mm],chord[mm],le_offset[mm]\n0,1.0,0.3\n5,3.5x,0.9\n12,0.5,0.2\n");
  std::string text = kMinimalPassive;
  const std::string analytic =
      "    shape: rectangle\n    span: 10 mm\n    max_chord: 3 mm\n    le_offset: 1 mm\n";
  text.replace(text.find(analytic), analytic.size(), "    shape: table\n    file: garbage.csv\n");
  const std::string msg = config_error(write("table.yaml", text));
  EXPECT_TRUE(Contains(msg, csv + ":3:")) << "row 3 ('5,3.5x,0.9') is not three numbers";
}

TEST_F(WrittenCase, MinimalPassiveCaseLoads) {
  const WingCase wc = load_wing_case(write("minimal.yaml", kMinimalPassive));
  EXPECT_EQ(wc.name, "minimal");
  EXPECT_REL(wc.model.planform.span(), 0.01, 1e-12);
  EXPECT_REL(wc.run.t_end, 0.02, 1e-12);
}

}  // namespace

namespace flapsim::config {
namespace {

// A measured flap record of several strokes: the frequency is cycles_in_table / table span.
TEST_F(WrittenCase, TabulatedRecordOfSeveralStrokesTakesItsFrequencyFromCyclesInTable) {
  std::string csv = "t[ms],phi[deg]\n";
  for (int i = 0; i <= 120; ++i)
    csv += std::to_string(30.0 * i / 120) + "," + std::to_string(60 * std::sin(2 * kPi * 3 * i / 120.0)) + "\n";
  write("record.csv", csv);
  std::string text = kMinimalPassive;
  text.replace(text.find("    type: sinusoid\n    amplitude: 60 deg\n    frequency: 100 Hz\n"),
               std::string("    type: sinusoid\n    amplitude: 60 deg\n    frequency: 100 Hz\n").size(),
               "    type: table\n    file: record.csv\n    cycles_in_table: 3\n");
  const WingCase wc = load_wing_case(write("case.yaml", text));
  EXPECT_NEAR(wc.model.flap.frequency(), 100.0, 1e-9);
  EXPECT_NEAR(wc.run.t_end, 0.02, 1e-12);  // time.cycles: 2
  EXPECT_NEAR(wc.model.flap.evaluate(0.0025).value, kPi / 3, 1e-3);
}

}  // namespace
}  // namespace flapsim::config
