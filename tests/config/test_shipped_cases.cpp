// Every shipped case under cases/wing/ loads without warnings and runs (shortened to 2-3 cycles).

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "flapsim/config/wing_case.hpp"
#include "flapsim/wing/simulate.hpp"

namespace flapsim::config {
namespace {

namespace fs = std::filesystem;

TEST(ShippedCases, EveryWingCaseLoadsWithoutWarningsAndRunsAFewCycles) {
  int count = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(FLAPSIM_SOURCE_DIR) / "cases" / "wing")) {
    if (entry.path().extension() != ".yaml") continue;
    const std::string file = entry.path().string();
    SCOPED_TRACE(file);
    const WingCase full = load_wing_case(file);
    EXPECT_TRUE(full.warnings.empty());
    const bool by_cycles = full.resolved.values["time"].contains("cycles");
    const double f = full.model.flap.frequency();
    const WingCase wc = load_wing_case(
        file, {{by_cycles ? "time.cycles" : "time.end", by_cycles ? "2" : std::to_string(3.0 / f)},
               {"averaging.skip_cycles", "1"}});
    const wing::WingResults r = wing::simulate(wc.model, wc.run, nullptr);
    EXPECT_TRUE(std::isfinite(r.values.at("mean_lift[N]")));
    EXPECT_GT(r.values.at("pitch_amplitude[rad]"), 0.05);
    ++count;
  }
  EXPECT_GE(count, 9);
}

}  // namespace
}  // namespace flapsim::config
