// Design optimisation (issue 13, `flapsim optimize`): the optimiser against a fine sweep of the
// same case, constraints met and active where they bind, the run directory, and bad studies.

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "flapsim/core/error.hpp"
#include "flapsim/io/optimize.hpp"
#include "flapsim/io/sweep.hpp"

namespace flapsim::io {
namespace {

namespace fs = std::filesystem;
const std::string kSource = FLAPSIM_SOURCE_DIR;
const std::string kWingCase = kSource + "/cases/wing/mav1_passive_p4.yaml";

class Optimize : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("flapsim_optimize_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& text) const {
    const std::string f = (dir_ / "study.yaml").string();
    std::ofstream(f) << "case: " << kWingCase << "\n" << text;
    return f;
  }
  std::string error_of(const std::string& text) const {
    try {
      const OptimizeStudy st = load_optimize_study(write(text));
      run_optimization(st, (dir_ / "out").string());
    } catch (const Error& e) {
      return e.what();
    }
    return "no error";
  }
  fs::path dir_;
};

const char* kShort = "set: {time.cycles: 4, averaging.skip_cycles: 2}\n";

TEST_F(Optimize, OneVariableFindsTheBestOfAFineSweepOfTheSameCase) {
  const OptimizeStudy st = load_optimize_study(write(std::string(kShort) + R"(
variables:
  hinge.stiffness: {min: 1 uN*m/rad, max: 4 uN*m/rad, start: 3 uN*m/rad}
objective: {maximize: "mean_lift[N]"}
algorithm: nelder-mead
max_evaluations: 40
x_tolerance: 1e-4
)"));
  const OptimizeResult r = run_optimization(st, (dir_ / "out").string());
  ASSERT_GE(r.best, 0);
  const OptimizeEvaluation& best = r.evaluations[static_cast<std::size_t>(r.best)];
  // The sweep: 61 points, 0.05 uN*m/rad apart, the same fixed overrides.
  SweepAxis axis{"hinge.stiffness", {}};
  for (int i = 0; i <= 60; ++i) axis.values.push_back(fmt::format("{:.17g}", 1e-6 + i * 0.05e-6));
  const auto cells = run_sweep(kWingCase, st.fixed, {axis}, 2);
  double sweep_best = -1, k_sweep = 0;
  for (const auto& c : cells)
    if (c.results.at("mean_lift[N]") > sweep_best) sweep_best = c.results.at("mean_lift[N]"), k_sweep = c.si[0];
  EXPECT_GE(best.objective, sweep_best * (1 - 1e-6));  // at least as good as every grid point
  EXPECT_NEAR(best.x[0], k_sweep, 0.05e-6);            // within a grid spacing of the grid's best
  EXPECT_GT(k_sweep, 1.05e-6);                          // an interior optimum, not a bound
  EXPECT_LT(k_sweep, 3.95e-6);
  // The run directory: one row per evaluation and one run directory each.
  std::ifstream log(dir_ / "out" / "optimize.csv");
  const auto rows = std::count(std::istreambuf_iterator<char>(log), {}, '\n');
  EXPECT_EQ(rows, static_cast<long>(r.evaluations.size()) + 1);
  EXPECT_TRUE(fs::exists(dir_ / "out" / "evaluations" / "eval-0001" / "summary.json"));
  EXPECT_TRUE(fs::exists(dir_ / "out" / "summary.json"));
}

TEST_F(Optimize, TheShippedStudyEndsFeasibleWithItsLiftConstraintActive) {
  const OptimizeStudy st = load_optimize_study(kSource + "/cases/optimize/mav1_wing_lift_per_power.yaml");
  const OptimizeResult r = run_optimization(st, (dir_ / "out").string());
  ASSERT_GE(r.best, 0);
  const OptimizeEvaluation& best = r.evaluations[static_cast<std::size_t>(r.best)];
  const OptimizeEvaluation& start = r.evaluations.front();
  EXPECT_TRUE(best.feasible);
  EXPECT_GE(best.results.at("mean_lift[mg]"), 55.0 * (1 - 1e-3));  // constraint_tolerance
  EXPECT_LT(best.results.at("mean_lift[mg]"), 55.0 * 1.02);  // the constraint binds
  EXPECT_LE(best.results.at("pitch_amplitude[rad]"), 80.0 * 3.14159265358979 / 180 * (1 + 1e-3));
  EXPECT_GT(best.objective, start.objective);                 // better than the start
  EXPECT_LT(best.x[1], 60.0 * 3.14159265358979 / 180);        // a smaller stroke than the start
}

TEST_F(Optimize, BadStudiesAreErrorsNamingTheKey) {
  const std::string var = "variables:\n  hinge.stiffness: {min: 1 uN*m/rad, max: 4 uN*m/rad, start: 2 uN*m/rad}\n";
  EXPECT_NE(error_of(std::string(kShort) + var + "objective: {maximize: \"mean_lyft[N]\"}\n")
                .find("'mean_lyft[N]' is not a summary value of this case (there are: "),
            std::string::npos);
  EXPECT_NE(error_of(var + "objective: {maximize: \"mean_lift[N]\"}\nconstraints: {\"mean_power[W]\": {max: 1 mW}}\n"
                     "algorithm: nelder-mead\n")
                .find("algorithm: nelder-mead takes bounds only; constraints need cobyla"),
            std::string::npos);
  EXPECT_NE(error_of("variables:\n  hinge.stiffness: {min: 1 uN*m/rad, max: 4 uN*m/rad, start: 5 uN*m/rad}\n"
                     "objective: {maximize: \"mean_lift[N]\"}\n")
                .find("variables.hinge.stiffness.start"),
            std::string::npos);
  EXPECT_NE(error_of("variables:\n  hinge.stiffness: {min: 4 uN*m/rad, max: 1 uN*m/rad, start: 2 uN*m/rad}\n"
                     "objective: {maximize: \"mean_lift[N]\"}\n")
                .find("variables.hinge.stiffness"),
            std::string::npos);
  EXPECT_NE(error_of("variables:\n  hinge.stifness: {min: 1, max: 4, start: 2}\nobjective: {maximize: \"mean_lift[N]\"}\n")
                .find("the case at the start point"),
            std::string::npos);
  EXPECT_NE(error_of(var + "objective: {maximize: \"mean_lift[N]\"}\nalgorithm: bobyqa\n").find("bobyqa needs two"),
            std::string::npos);
  EXPECT_NE(error_of(var + "objective: {maximize: \"mean_lift[N]\", minimize: \"mean_power[W]\"}\n").find("either maximize or minimize"),
            std::string::npos);
  EXPECT_NE(error_of(var + "objective: {maximize: \"mean_lift[N]\"}\nconstraints: {\"mean_lift[mg]\": {min: 40 mN}}\n")
                .find("wrong dimension"),
            std::string::npos);
  EXPECT_NE(error_of(var + "objective: {maximize: \"mean_lift[N]\"}\nspam: 1\n").find("unknown key 'spam'"),
            std::string::npos);
}

}  // namespace
}  // namespace flapsim::io
