// Calibration input and output files: preset files read back exactly what was written; histories
// from run directories and measured CSV files (rates by finite differences, units converted);
// bad data named by file, line and column.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "flapsim/calibrate/calibration_case.hpp"
#include "flapsim/config/mav_case.hpp"
#include "flapsim/config/qs_preset_file.hpp"
#include "flapsim/config/wing_case.hpp"
#include "flapsim/fsi/fsi_case.hpp"
#include "flapsim/io/csv_table.hpp"
#include "flapsim/io/wing_run.hpp"

namespace flapsim::calibrate {
namespace {

namespace fs = std::filesystem;

const std::string kP4Case = std::string(FLAPSIM_SOURCE_DIR) + "/cases/wing/mav1_passive_p4.yaml";

struct TempDir {
  fs::path path;
  TempDir() {
    path = fs::temp_directory_path() / ("flapsim_calib_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
  std::string operator/(const std::string& f) const { return (path / f).string(); }
};

void write(const std::string& file, const std::string& text) { std::ofstream(file) << text; }

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(QsPresetFile, ReadsBackExactlyWhatWasWritten) {
  TempDir d;
  aero::QsPreset p;
  p.name = "fit-1";
  p.source = "a test";
  p.coefficients.CL1 = 1.0 / 3.0;
  p.coefficients.CD_max = 3.141592653589793;
  p.coefficients.cop = aero::CopModel::kLinear;
  p.coefficients.cop_offset = 0.123456789012345678;
  p.coefficients.cop_slope = 1e-17;
  p.coefficients.rotational = aero::RotationalForm::kSin2Alpha;
  p.hinge_stiffness = 1.5e-6;
  config::write_qs_preset_file(d / "p.yaml", p, "two\nlines");
  const aero::QsPreset q = config::read_qs_preset_file(d / "p.yaml");
  EXPECT_EQ(q.name, p.name);
  EXPECT_EQ(q.source, p.source);
  EXPECT_EQ(q.coefficients.CL1, p.coefficients.CL1);
  EXPECT_EQ(q.coefficients.CD_max, p.coefficients.CD_max);
  EXPECT_EQ(q.coefficients.cop, aero::CopModel::kLinear);
  EXPECT_EQ(q.coefficients.cop_offset, p.coefficients.cop_offset);
  EXPECT_EQ(q.coefficients.cop_slope, p.coefficients.cop_slope);
  EXPECT_EQ(q.coefficients.rotational, aero::RotationalForm::kSin2Alpha);
  EXPECT_EQ(q.hinge_stiffness, p.hinge_stiffness);
  EXPECT_FALSE(q.le_offset.has_value());
}

TEST(QsPresetFile, WingVehicleAndCoupledCasesNameAPresetFileLikeABuiltInPreset) {
  TempDir d;
  aero::QsPreset p = aero::qs_preset("P5");
  p.name = "P5-copy";
  p.coefficients.C_rot = 1.234;
  config::write_qs_preset_file(d / "p.yaml", p, "");
  const config::WingCase w = config::load_wing_case(kP4Case, {{"aero.preset", d / "p.yaml"}});
  EXPECT_EQ(w.model.qs.coefficients.C_rot, 1.234);
  EXPECT_EQ(w.model.qs.coefficients.CL1, p.coefficients.CL1);
  const config::MavCase m = config::load_mav_case(std::string(FLAPSIM_SOURCE_DIR) + "/cases/mav/mav1_open_loop.yaml",
                                                  {{"aero.wing.preset", d / "p.yaml"}});
  EXPECT_EQ(m.model.aero.wing_qs.coefficients.C_rot, 1.234);
  const fsi::FsiCase f = fsi::load_fsi_case(std::string(FLAPSIM_SOURCE_DIR) + "/cases/fsi/passive_section_air.yaml",
                                            {{"qs.preset", d / "p.yaml"}});
  EXPECT_EQ(f.qs->model.coefficients.C_rot, 1.234);
}

TEST(QsPresetFile, UnknownKeyAndBadValueAreNamed) {
  TempDir d;
  write(d / "p.yaml", "kind: qs-preset\nname: x\ncoefficients: {CL1: 1, CLx: 2}\n");
  EXPECT_NE(error_of([&] { config::read_qs_preset_file(d / "p.yaml"); }).find("CLx"), std::string::npos);
  write(d / "q.yaml", "kind: qs-preset\nname: x\ncoefficients: {C_add: -1}\n");
  EXPECT_NE(error_of([&] { config::read_qs_preset_file(d / "q.yaml"); }).find("q.yaml:3"), std::string::npos);
}

TEST(CsvTable, NonNumberAndShortRowAreNamedByLineAndColumn) {
  TempDir d;
  write(d / "a.csv", "t[s],lift[N]\n0,1\n0.1,nan\n");
  EXPECT_NE(error_of([&] { io::CsvTable::read(d / "a.csv"); }).find("a.csv:3: column 'lift[N]': 'nan' is not a finite number"),
            std::string::npos);
  write(d / "b.csv", "t[s],lift[N]\n0,1\n0.1\n");
  EXPECT_NE(error_of([&] { io::CsvTable::read(d / "b.csv"); }).find("b.csv:3: 1 values for 2 columns"), std::string::npos);
  write(d / "c.csv", "t[ms],lift[mN]\n1,2\n");
  const io::CsvTable t = io::CsvTable::read(d / "c.csv");
  EXPECT_NEAR(t.column("t", "s")[0], 1e-3, 1e-18);
  EXPECT_NEAR(t.column("lift", "N")[0], 2e-3, 1e-18);
  EXPECT_NE(error_of([&] { t.column("drag", "N"); }).find("no column 'drag'"), std::string::npos);
  EXPECT_NE(error_of([&] { t.column("lift", "s"); }).find("unit 'mN' is not a s"), std::string::npos);
}

// A wing run's timeseries rewritten as a "measured" file: t, phi and theta only (rates from
// finite differences), the loads in mN and uN*m.
void write_measured_csv(const std::string& run_dir, const std::string& out, std::size_t every) {
  const io::CsvTable t = io::CsvTable::read(run_dir + "/timeseries.csv");
  const auto time = t.column("t", "s"), phi = t.column("phi", "rad"), theta = t.column("theta", "rad");
  const auto lift = t.column("lift", "N"), drag = t.column("drag", "N"), mom = t.column("tau_aero_pitch", "N*m");
  std::ofstream f(out);
  f << "t[s],phi[rad],theta[deg],lift[mN],drag[mN],hinge_moment[uN*m]\n";
  f.precision(17);
  for (std::size_t i = 0; i < time.size(); i += every)
    f << time[i] << "," << phi[i] << "," << theta[i] * 180.0 / 3.141592653589793 << "," << lift[i] * 1e3 << ","
      << drag[i] * 1e3 << "," << mom[i] * 1e6 << "\n";
}

TEST(CalibrationCase, WingRunAndMeasuredCsvGiveTheSameHistory) {
  TempDir d;
  const config::WingCase wc = config::load_wing_case(kP4Case, {{"time.cycles", "3"}});
  io::run_wing_case(wc, d / "run");
  HistorySource run;
  run.name = "run";
  run.run = d / "run";
  const QsHistory a = read_history(run);
  // The run's averaging window (cycles 3...) is the default.
  EXPECT_NEAR(a.t.front(), 0.02, 1e-9);
  ASSERT_EQ(a.channels.size(), 3u);
  write_measured_csv(d / "run", d / "m.csv", 1);
  HistorySource csv;
  csv.name = "m";
  csv.data = d / "m.csv";
  csv.wing_case = kP4Case;
  csv.from = 0.02;
  const QsHistory b = read_history(csv);
  ASSERT_EQ(a.size(), b.size());
  double worst = 0;
  const auto pa = predict(a, wc.model.qs.coefficients), pb = predict(b, wc.model.qs.coefficients);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(a.channels[k].name, b.channels[k].name);
    for (std::size_t i = 0; i < a.size(); ++i) {
      EXPECT_NEAR(b.channels[k].measured[i], a.channels[k].measured[i], 1e-12 * std::abs(a.channels[k].measured[i]) + 1e-18);
      worst = std::max(worst, std::abs(pb[k][i] - pa[k][i]) / 1e-3);
    }
  }
  // Finite-difference rates at 100 samples per cycle against the exact ones: the loads differ by
  // the O(h²) error of the rates only.
  EXPECT_LT(worst, 1e-2);
}

TEST(CalibrationCase, BadHistoriesAreNamed) {
  TempDir d;
  write(d / "short.csv", "t[s],phi[rad],theta[rad],lift[N]\n0,0,0,1\n0.001,0.1,0.1,2\n");
  HistorySource s;
  s.name = "short";
  s.where = "case.yaml:4: histories.short";
  s.data = d / "short.csv";
  s.wing_case = kP4Case;
  EXPECT_NE(error_of([&] { read_history(s); }).find("2 samples in the window: need at least 10"), std::string::npos);
  write(d / "cols.csv", "t[s],phi[rad],pitch[rad],lift[N]\n0,0,0,1\n");
  s.data = d / "cols.csv";
  EXPECT_NE(error_of([&] { read_history(s); }).find("no column 'theta'"), std::string::npos);
  s.data = d / "short.csv";
  s.channels = {"drag"};
  EXPECT_NE(error_of([&] { read_history(s); }).find("no column for channel 'drag'"), std::string::npos);
  HistorySource r;
  r.where = "x";
  r.run = d / "nothing";
  EXPECT_NE(error_of([&] { read_history(r); }).find("not a flapsim run directory"), std::string::npos);
}

TEST(CalibrationCase, EveryShippedCaseLoadsAndNamesItsFreeCoefficients) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(fs::path(FLAPSIM_SOURCE_DIR) / "cases" / "calibrate")) {
    if (e.path().extension() != ".yaml") continue;
    const CalibrationCase c = load_calibration_case(e.path().string(), {}, {"runs/some_run"});
    EXPECT_FALSE(c.settings.free.empty()) << e.path();
    ASSERT_EQ(c.sources.size(), 1u) << e.path();
    EXPECT_EQ(c.sources[0].name, "some_run");
    // CD0 is never fitted beside CL1 (only 2 CL1 + CD0 is observable).
    const auto& f = c.settings.free;
    EXPECT_FALSE(std::find(f.begin(), f.end(), "CL1") != f.end() && std::find(f.begin(), f.end(), "CD0") != f.end());
    ++n;
  }
  EXPECT_GE(n, 2);
}

}  // namespace
}  // namespace flapsim::calibrate
