// The run directory: CsvRecorder (exact rows, no silent NaN, what was computed stays on disk),
// summary.json, and run_wing_case on a healthy and on a diverging case.

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "flapsim/config/wing_case.hpp"
#include "flapsim/core/error.hpp"
#include "flapsim/io/csv_recorder.hpp"
#include "flapsim/io/run_directory.hpp"
#include "flapsim/io/wing_run.hpp"
#include "flapsim/wing/wing_sample.hpp"

namespace {

namespace fs = std::filesystem;
using flapsim::IoError;
using flapsim::SimulationError;
using flapsim::io::CsvRecorder;

const std::string kShipped = std::string(FLAPSIM_SOURCE_DIR) + "/cases/wing/mav1_passive_p4.yaml";

::testing::AssertionResult Contains(const std::string& haystack, const std::string& needle) {
  if (haystack.find(needle) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "message\n  " << haystack << "\nlacks\n  " << needle;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string item;
  std::stringstream ss(s);
  while (std::getline(ss, item, sep)) out.push_back(item);
  return out;
}

std::vector<std::string> lines_of(const fs::path& p) { return split(slurp(p), '\n'); }

// A fresh directory per test, removed afterwards.
class IoDir : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / (std::string("flapsim_io_") + info->test_suite_name() +
                                        "_" + info->name() + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

using CsvRecorderTest = IoDir;
using RunDirectoryTest = IoDir;
using RunWingCaseTest = IoDir;

// ---------------------------------------------------------------------------------------------
// CsvRecorder

TEST_F(CsvRecorderTest, WritesHeaderAndRowsThatRoundTripExactly) {
  const fs::path file = dir_ / "t.csv";
  const std::vector<std::vector<double>> rows = {
      {0.0, 0.1, 1.0 / 3.0},
      {3.14159265358979323846, -2.5e-300, 1.7976931348623157e308},
      {std::nextafter(1.0, 2.0), -0.0, 6.02214076e23},
      {1e-5 * 7, 123456789.123456789, -std::numeric_limits<double>::min()}};
  {
    CsvRecorder csv(file.string(), {"t[s]", "theta[rad]", "lift[N]"});
    for (const auto& r : rows) csv.write(r);
    EXPECT_EQ(csv.rows(), 4);
  }
  const auto lines = lines_of(file);
  ASSERT_EQ(lines.size(), rows.size() + 1);
  EXPECT_EQ(lines[0], "t[s],theta[rad],lift[N]");
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto cells = split(lines[i + 1], ',');
    ASSERT_EQ(cells.size(), rows[i].size()) << "row " << i + 1 << ": " << lines[i + 1];
    for (std::size_t k = 0; k < cells.size(); ++k) {
      const double back = std::stod(cells[k]);
      EXPECT_EQ(back, rows[i][k]) << "row " << i + 1 << " column " << k << ": '" << cells[k] << "'";
      EXPECT_EQ(std::signbit(back), std::signbit(rows[i][k])) << cells[k];
    }
  }
}

TEST_F(CsvRecorderTest, HeaderIsOnDiskAsSoonAsTheRecorderIsOpen) {
  const fs::path file = dir_ / "t.csv";
  CsvRecorder csv(file.string(), {"a", "b"});
  EXPECT_EQ(slurp(file), "a,b\n");
}

TEST_F(CsvRecorderTest, FlushPutsEveryRowOnDisk) {
  const fs::path file = dir_ / "t.csv";
  CsvRecorder csv(file.string(), {"a", "b"});
  csv.write({1, 2});
  csv.write({3, 4});
  csv.flush();
  EXPECT_EQ(slurp(file), "a,b\n1,2\n3,4\n");
}

// A restarted run continues its files from a checkpoint: what was written after it is dropped,
// the rows go on from there, and a file of other columns or cut shorter is refused.
TEST_F(CsvRecorderTest, ResumedFileDropsWhatFollowedTheCheckpointAndContinues) {
  const fs::path file = dir_ / "t.csv";
  CsvRecorder::Resume at;
  {
    CsvRecorder csv(file.string(), {"a", "b"});
    csv.write({1, 2});
    csv.flush();
    at = csv.position();
    EXPECT_EQ(at.rows, 1);
    EXPECT_EQ(at.bytes, static_cast<long>(std::string("a,b\n1,2\n").size()));
    csv.write({3, 4});  // after the checkpoint: lost with the run
  }
  {
    CsvRecorder csv(file.string(), {"a", "b"}, at);
    csv.write({5, 6});
    EXPECT_EQ(csv.rows(), 2);
    csv.flush();
    EXPECT_EQ(csv.position().bytes, static_cast<long>(slurp(file).size()));
  }
  EXPECT_EQ(slurp(file), "a,b\n1,2\n5,6\n");
  EXPECT_THROW(CsvRecorder(file.string(), {"a", "c"}, at), IoError);  // other columns
  EXPECT_THROW(CsvRecorder(file.string(), {"a", "b"}, {1000, 9}), IoError);  // longer than the file
  EXPECT_EQ(slurp(file), "a,b\n1,2\n5,6\n");  // a refused resume changes nothing
}

TEST_F(CsvRecorderTest, ASlowWritersRowsReachTheDiskWithinASecond) {
  // One row per flow step (seconds apart): each is on disk without waiting for 256 more (a CFD
  // run once kept 167 steps in memory, lost had it been killed).
  const fs::path file = dir_ / "t.csv";
  CsvRecorder csv(file.string(), {"a", "b"});
  csv.write({1, 2});
  std::this_thread::sleep_for(std::chrono::milliseconds(600));
  csv.write({3, 4});
  EXPECT_EQ(slurp(file), "a,b\n1,2\n3,4\n");
}

TEST_F(CsvRecorderTest, NonFiniteValueThrowsSimulationErrorNamingTheColumn) {
  const fs::path file = dir_ / "t.csv";
  CsvRecorder csv(file.string(), {"t[s]", "theta[rad]", "lift[N]"});
  csv.write({0, 0, 0});
  csv.write({1, 1, 1});
  try {
    csv.write({2, std::nan(""), 2});
    FAIL() << "a NaN was accepted";
  } catch (const SimulationError& e) {
    EXPECT_TRUE(Contains(e.what(), "theta[rad]"));
    EXPECT_TRUE(Contains(e.what(), "non-finite"));
    EXPECT_TRUE(Contains(e.what(), "row 3"));
    EXPECT_TRUE(Contains(e.what(), file.string()));
  }
  EXPECT_EQ(csv.rows(), 2);
}

TEST_F(CsvRecorderTest, InfinityIsRefusedLikeNan) {
  CsvRecorder csv((dir_ / "t.csv").string(), {"a", "b"});
  EXPECT_THROW(csv.write({std::numeric_limits<double>::infinity(), 0}), SimulationError);
  EXPECT_THROW(csv.write({0, -std::numeric_limits<double>::infinity()}), SimulationError);
}

TEST_F(CsvRecorderTest, RowsBeforeANonFiniteValueAreOnDisk) {
  const fs::path file = dir_ / "t.csv";
  CsvRecorder csv(file.string(), {"a", "b", "c"});
  csv.write({1, 2, 3});
  csv.write({4, 5, 6});
  EXPECT_THROW(csv.write({std::nan(""), 8, 9}), SimulationError);
  // Read while the recorder is still open: the rows must already be flushed.
  const auto lines = lines_of(file);
  ASSERT_GE(lines.size(), 3u) << slurp(file);
  EXPECT_EQ(lines[0], "a,b,c");
  EXPECT_EQ(lines[1], "1,2,3");
  EXPECT_EQ(lines[2], "4,5,6");
}

TEST_F(CsvRecorderTest, NoPartialRowIsLeftWhenALaterColumnIsNonFinite) {
  const fs::path file = dir_ / "t.csv";
  {
    CsvRecorder csv(file.string(), {"a", "b", "c"});
    csv.write({1, 2, 3});
    EXPECT_THROW(csv.write({4, 5, std::nan("")}), SimulationError);
  }
  // Only complete rows: "4,5" of the refused row must not reach the file.
  EXPECT_EQ(slurp(file), "a,b,c\n1,2,3\n");
}

TEST_F(CsvRecorderTest, RecorderStillWorksAfterARefusedRow) {
  const fs::path file = dir_ / "t.csv";
  {
    CsvRecorder csv(file.string(), {"a", "b"});
    EXPECT_THROW(csv.write({std::nan(""), 1}), SimulationError);
    EXPECT_THROW(csv.write({1, std::nan("")}), SimulationError);
    csv.write({7, 8});
    EXPECT_EQ(csv.rows(), 1);
  }
  // The refused rows leave nothing behind, so the next row stands on a line of its own.
  EXPECT_EQ(slurp(file), "a,b\n7,8\n");
}

TEST_F(CsvRecorderTest, MissingDirectoryThrowsIoErrorNamingThePath) {
  const std::string path = (dir_ / "no" / "such" / "dir" / "t.csv").string();
  try {
    CsvRecorder csv(path, {"a"});
    FAIL() << "opened " << path;
  } catch (const IoError& e) {
    EXPECT_TRUE(Contains(e.what(), path));
    EXPECT_TRUE(Contains(e.what(), "cannot write"));
  }
}

// ---------------------------------------------------------------------------------------------
// summary.json and case.yaml

TEST_F(RunDirectoryTest, WriteSummaryWritesValidJsonThatReadsBackEqual) {
  const nlohmann::json summary = {{"status", "ok"},
                                  {"results", {{"mean_lift[N]", 6.2e-4}, {"cycles", 8}}},
                                  {"name", "wing \"quoted\" \\ name"},
                                  {"list", {1.5, -2, 3e-300}}};
  flapsim::io::write_summary(dir_.string(), summary);
  const std::string text = slurp(dir_ / "summary.json");
  nlohmann::json back;
  ASSERT_NO_THROW(back = nlohmann::json::parse(text)) << text;
  EXPECT_EQ(back, summary);
  EXPECT_FALSE(fs::exists(dir_ / "summary.json.tmp")) << "the temporary file was left behind";
}

TEST_F(RunDirectoryTest, WriteSummaryReplacesAnOlderSummary) {
  flapsim::io::write_summary(dir_.string(), {{"status", "running"}});
  flapsim::io::write_summary(dir_.string(), {{"status", "ok"}});
  EXPECT_EQ(nlohmann::json::parse(slurp(dir_ / "summary.json")).at("status"), "ok");
}

TEST_F(RunDirectoryTest, WriteSummaryIntoMissingDirectoryThrowsIoErrorNamingThePath) {
  const std::string missing = (dir_ / "absent").string();
  try {
    flapsim::io::write_summary(missing, {{"status", "ok"}});
    FAIL() << "wrote into " << missing;
  } catch (const IoError& e) {
    EXPECT_TRUE(Contains(e.what(), missing));
  }
}

TEST_F(RunDirectoryTest, PrepareCreatesNestedDirectoryAndCopiesTheCase) {
  const fs::path run = dir_ / "a" / "b";
  flapsim::io::prepare_run_directory(run.string(), kShipped);
  ASSERT_TRUE(fs::is_regular_file(run / "case.yaml"));
  EXPECT_EQ(slurp(run / "case.yaml"), slurp(kShipped));
}

TEST_F(RunDirectoryTest, PrepareWithMissingCaseFileThrowsIoErrorNamingIt) {
  const std::string missing = (dir_ / "nope.yaml").string();
  try {
    flapsim::io::prepare_run_directory((dir_ / "run").string(), missing);
    FAIL() << "copied a case file that does not exist";
  } catch (const IoError& e) {
    EXPECT_TRUE(Contains(e.what(), missing));
  }
}

// ---------------------------------------------------------------------------------------------
// run_wing_case

TEST_F(RunWingCaseTest, ShippedCaseWritesTimeseriesSummaryAndCase) {
  const auto wc = flapsim::config::load_wing_case(kShipped, {{"time.cycles", "3"}});
  const fs::path run = dir_ / "run";
  const auto results = flapsim::io::run_wing_case(wc, run.string());
  ASSERT_TRUE(results.values.count("mean_lift[N]"));
  EXPECT_TRUE(std::isfinite(results.values.at("mean_lift[N]")));
  EXPECT_GT(results.values.at("mean_lift[N]"), 0.0);

  const auto lines = lines_of(run / "timeseries.csv");
  const auto columns = flapsim::wing::sample_columns(wc.model);
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(split(lines[0], ','), columns);
  // 3 cycles at 100 Hz, default output every 5 steps of 0.01 ms: 600 samples plus the initial
  // state, plus the header.
  EXPECT_EQ(lines.size(), 602u);
  const auto last = split(lines.back(), ',');
  ASSERT_EQ(last.size(), columns.size());
  EXPECT_NEAR(std::stod(last[0]), 0.03, 1e-12);

  const auto summary = nlohmann::json::parse(slurp(run / "summary.json"));
  EXPECT_EQ(summary.at("status"), "ok");
  EXPECT_EQ(summary.at("kind"), "wing");
  EXPECT_EQ(summary.at("results").at("mean_lift[N]").get<double>(), results.values.at("mean_lift[N]"));
  EXPECT_EQ(summary.at("case").at("name"), "mav1-passive-p4");
  EXPECT_EQ(summary.at("units").at("wing.planform.span"), "m");
  EXPECT_EQ(slurp(run / "case.yaml"), slurp(kShipped));
}

// The lagged added-mass form diverges in water (dissertation Sec. 2.3.6).
TEST_F(RunWingCaseTest, DivergingRunLeavesRowsAndFailedSummaryAndThrows) {
  const auto wc = flapsim::config::load_wing_case(
      kShipped,
      {{"time.cycles", "3"}, {"aero.added_inertia", "lagged"}, {"fluid.medium", "water"}});
  const fs::path run = dir_ / "run";
  std::string what;
  try {
    flapsim::io::run_wing_case(wc, run.string());
    FAIL() << "the lagged added-inertia run in water did not diverge";
  } catch (const SimulationError& e) {
    what = e.what();
  }
  EXPECT_TRUE(Contains(what, "non-finite"));

  const auto lines = lines_of(run / "timeseries.csv");
  const auto columns = flapsim::wing::sample_columns(wc.model);
  ASSERT_GE(lines.size(), 2u) << "no data row before the failure";
  EXPECT_EQ(split(lines[0], ','), columns);
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const auto cells = split(lines[i], ',');
    ASSERT_EQ(cells.size(), columns.size()) << "incomplete row " << i << ": " << lines[i];
    for (const auto& c : cells) EXPECT_TRUE(std::isfinite(std::stod(c))) << "row " << i << ": " << c;
  }

  const auto summary = nlohmann::json::parse(slurp(run / "summary.json"));
  EXPECT_EQ(summary.at("status"), "failed");
  ASSERT_TRUE(summary.contains("message"));
  EXPECT_EQ(summary.at("message").get<std::string>(), what);
  EXPECT_FALSE(summary.contains("results"));
  EXPECT_EQ(summary.at("case").at("fluid").at("medium"), "water");
  EXPECT_TRUE(fs::is_regular_file(run / "case.yaml"));
}

// With a longer step the state stays finite one sample longer, and a derived column
// (theta_ddot) overflows first: the CSV recorder is then what refuses the sample.
TEST_F(RunWingCaseTest, DivergenceCaughtByTheRecorderLeavesOnlyCompleteRows) {
  const auto wc = flapsim::config::load_wing_case(
      kShipped, {{"time.cycles", "3"}, {"time.dt", "0.02 ms"}, {"aero.added_inertia", "lagged"},
                 {"fluid.medium", "water"}});
  const fs::path run = dir_ / "run";
  std::string what;
  try {
    flapsim::io::run_wing_case(wc, run.string());
    FAIL() << "the lagged added-inertia run in water did not diverge";
  } catch (const SimulationError& e) {
    what = e.what();
  }
  EXPECT_TRUE(Contains(what, "non-finite"));
  const auto summary = nlohmann::json::parse(slurp(run / "summary.json"));
  EXPECT_EQ(summary.at("status"), "failed");
  EXPECT_EQ(summary.at("message").get<std::string>(), what);

  const std::string text = slurp(run / "timeseries.csv");
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.back(), '\n') << "timeseries.csv ends inside a row";
  const auto lines = split(text, '\n');
  const std::size_t n_columns = flapsim::wing::sample_columns(wc.model).size();
  ASSERT_GE(lines.size(), 2u) << "no data row before the failure";
  for (std::size_t i = 1; i < lines.size(); ++i)
    EXPECT_EQ(split(lines[i], ',').size(), n_columns) << "incomplete row " << i << ": " << lines[i];
}

TEST_F(RunWingCaseTest, UnwritableRunDirectoryThrowsIoError) {
  const auto wc = flapsim::config::load_wing_case(kShipped, {{"time.cycles", "3"}});
  const fs::path blocker = dir_ / "file";
  std::ofstream(blocker) << "not a directory\n";
  EXPECT_THROW(flapsim::io::run_wing_case(wc, (blocker / "run").string()), IoError);
}

}  // namespace
