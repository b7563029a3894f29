// Sweeps: each cell equals the single run with the same parameters, bit for bit.

#include <gtest/gtest.h>

#include "flapsim/config/wing_case.hpp"
#include "flapsim/core/error.hpp"
#include "flapsim/wing/simulate.hpp"
#include "flapsim/wing/sweep.hpp"

namespace flapsim::wing {
namespace {

const std::string kCase = std::string(FLAPSIM_SOURCE_DIR) + "/cases/wing/mav1_passive_p4.yaml";

TEST(Sweep, EveryCellEqualsTheSingleRunBitForBit) {
  const std::map<std::string, std::string> base = {{"time.cycles", "4"}};
  const std::vector<SweepAxis> axes = {
      parse_sweep_axis("hinge.stiffness=1 uN*m/rad, 2.5 uN*m/rad"),
      parse_sweep_axis("kinematics.flap.frequency=100 Hz,120 Hz")};
  const auto cells = run_sweep(kCase, base, axes, 2);
  ASSERT_EQ(cells.size(), 4u);
  for (const auto& c : cells) {
    ASSERT_EQ(c.status, "ok") << c.message;
    const config::WingCase wc = config::load_wing_case(kCase, c.overrides);
    const WingResults single = simulate(wc.model, wc.run, nullptr);
    ASSERT_EQ(single.values.size(), c.results.values.size());
    for (const auto& [k, v] : single.values) EXPECT_EQ(c.results.values.at(k), v) << k;
  }
  EXPECT_DOUBLE_EQ(cells[3].si[0], 2.5e-6);
  EXPECT_DOUBLE_EQ(cells[3].si[1], 120.0);
  // Different parameters give different lift (the grid really varies).
  EXPECT_NE(cells[0].results.values.at("mean_lift[N]"), cells[2].results.values.at("mean_lift[N]"));
}

TEST(Sweep, MalformedAxisAndUnknownKeyAreErrors) {
  EXPECT_THROW(parse_sweep_axis("hinge.stiffness"), ConfigError);
  EXPECT_THROW(run_sweep(kCase, {}, {parse_sweep_axis("hinge.stifness=1,2")}, 1), ConfigError);
}

}  // namespace
}  // namespace flapsim::wing
