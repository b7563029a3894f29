// Sweeps: each cell equals the single run with the same parameters, bit for bit.

#include <gtest/gtest.h>

#include "flapsim/config/mav_case.hpp"
#include "flapsim/config/wing_case.hpp"
#include "flapsim/io/mav_run.hpp"
#include "flapsim/core/error.hpp"
#include "flapsim/wing/simulate.hpp"
#include "flapsim/io/sweep.hpp"

namespace flapsim::io {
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
    const wing::WingResults single = wing::simulate(wc.model, wc.run, nullptr);
    ASSERT_EQ(single.values.size(), c.results.size());
    for (const auto& [k, v] : single.values) EXPECT_EQ(c.results.at(k), v) << k;
  }
  EXPECT_DOUBLE_EQ(cells[3].si[0], 2.5e-6);
  EXPECT_DOUBLE_EQ(cells[3].si[1], 120.0);
  // Different parameters give different lift (the grid really varies).
  EXPECT_NE(cells[0].results.at("mean_lift[N]"), cells[2].results.at("mean_lift[N]"));
}

// A vehicle sweep: each cell equals the single flight with the same --set values.
TEST(Sweep, VehicleCellsEqualTheSingleFlights) {
  const std::string mav_case = std::string(FLAPSIM_SOURCE_DIR) + "/cases/mav/mav1_open_loop.yaml";
  EXPECT_EQ(sweep_kind(mav_case), SweepKind::kMav);
  EXPECT_EQ(sweep_kind(kCase), SweepKind::kWing);
  const std::map<std::string, std::string> base = {{"time.end", "20 ms"}};
  const std::vector<SweepAxis> axes = {parse_sweep_axis("vehicle.wing.hinge_stiffness=1 uN*m/rad,2 uN*m/rad")};
  const auto cells = run_sweep(mav_case, base, axes, 2);
  ASSERT_EQ(cells.size(), 2u);
  for (const auto& c : cells) {
    ASSERT_EQ(c.status, "ok") << c.message;
    const config::MavCase mc = config::load_mav_case(mav_case, c.overrides);
    FlightStatistics stats(mc.model.vehicle);
    mav::simulate_flight(mc.model, mc.q0, mc.qd0, mc.t_end, mc.steps,
                         [&](const mav::FlightSample& s) { stats.add(s); });
    const auto single = stats.finish();
    ASSERT_EQ(single.size(), c.results.size());
    for (const auto& [k, v] : single) EXPECT_EQ(c.results.at(k), v) << k;
  }
  EXPECT_DOUBLE_EQ(cells[1].si[0], 2e-6);
  EXPECT_NE(cells[0].results.at("final_pitch_b[rad]"), cells[1].results.at("final_pitch_b[rad]"));
}

TEST(Sweep, MalformedAxisAndUnknownKeyAreErrors) {
  EXPECT_THROW(parse_sweep_axis("hinge.stiffness"), ConfigError);
  EXPECT_THROW(run_sweep(kCase, {}, {parse_sweep_axis("hinge.stifness=1,2")}, 1), ConfigError);
}

}  // namespace
}  // namespace flapsim::io
