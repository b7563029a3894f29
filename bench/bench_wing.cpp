// Speed of the single-wing tier (issue 2 targets): 100 cycles at 100 Hz, 1000 steps per cycle,
// 50 blade elements, RK4, under 50 ms on one core; a 16-case sweep uses both cores.
// Run: build/bench/flapsim_bench_wing (Release build).

#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>

#include "flapsim/aero/qs_wing.hpp"
#include "flapsim/config/wing_case.hpp"
#include "flapsim/io/csv_recorder.hpp"
#include "flapsim/wing/pitch_dynamics.hpp"
#include "flapsim/wing/simulate.hpp"
#include "flapsim/io/sweep.hpp"

namespace {

using namespace flapsim;
const std::string kCase = std::string(FLAPSIM_SOURCE_DIR) + "/cases/wing/mav1_passive_p4.yaml";

config::WingCase target_case(const std::string& integrator, const std::string& output_dt) {
  return config::load_wing_case(kCase, {{"time.cycles", "100"},
                                        {"time.dt", "0.01 ms"},
                                        {"time.integrator", integrator},
                                        {"time.output_dt", output_dt},
                                        {"wing.elements", "50"}});
}

// The target: the whole run (integration, sampling, cycle statistics), no file output.
void BM_Wing100CyclesRk4(benchmark::State& state) {
  const config::WingCase wc = target_case("rk4", "0.1 ms");
  double lift = 0;
  for (auto _ : state) {
    const wing::WingResults r = wing::simulate(wc.model, wc.run, nullptr);
    lift = r.values.at("mean_lift[N]");
    benchmark::DoNotOptimize(lift);
  }
  state.counters["steps"] = 100000;
  state.counters["mean_lift_mg"] = lift / 9.81e-6;
}
BENCHMARK(BM_Wing100CyclesRk4)->Unit(benchmark::kMillisecond);

// Same run with every step sampled and written to timeseries.csv (what `flapsim wing` does).
void BM_Wing100CyclesRk4WithCsv(benchmark::State& state) {
  const config::WingCase wc = target_case("rk4", "0.01 ms");
  const std::string path = (std::filesystem::temp_directory_path() / "flapsim_bench.csv").string();
  for (auto _ : state) {
    io::CsvRecorder csv(path, wing::sample_columns(wc.model));
    std::vector<double> row;
    wing::simulate(wc.model, wc.run, [&](const wing::WingSample& s) {
      wing::sample_values(wc.model, s, row);
      csv.write(row);
    });
  }
  std::filesystem::remove(path);
}
BENCHMARK(BM_Wing100CyclesRk4WithCsv)->Unit(benchmark::kMillisecond);

void BM_Wing100CyclesModifiedEuler(benchmark::State& state) {
  const config::WingCase wc = target_case("modified-euler", "0.1 ms");
  for (auto _ : state) benchmark::DoNotOptimize(wing::simulate(wc.model, wc.run, nullptr));
}
BENCHMARK(BM_Wing100CyclesModifiedEuler)->Unit(benchmark::kMillisecond);

// One QS evaluation, 50 elements: span-sum form (root at rest) against the element loop (the
// general form a moving root needs). Their ratio is what the uniform form saves.
void BM_QsLoads(benchmark::State& state, bool elementwise) {
  const config::WingCase wc = target_case("rk4", "0.1 ms");
  const aero::WingMotion w = wing::wing_motion({0.3, 600, -4e5}, -0.8, 900, 2e5);
  for (auto _ : state) {
    const aero::QsLoads L = elementwise ? aero::qs_loads_elementwise(wc.model.elements, wc.model.qs, w)
                                        : aero::qs_loads_uniform(wc.model.elements, wc.model.qs, w);
    benchmark::DoNotOptimize(L.force[0]);
  }
}
BENCHMARK_CAPTURE(BM_QsLoads, uniform, false);
BENCHMARK_CAPTURE(BM_QsLoads, elementwise, true);

// A 16-case sweep (4 stiffnesses x 4 frequencies, 20 cycles each) on 1 and 2 threads.
void BM_Sweep16(benchmark::State& state) {
  const std::vector<flapsim::io::SweepAxis> axes = {
      flapsim::io::parse_sweep_axis("hinge.stiffness=1 uN*m/rad,2 uN*m/rad,3 uN*m/rad,4 uN*m/rad"),
      flapsim::io::parse_sweep_axis("kinematics.flap.frequency=90 Hz,100 Hz,110 Hz,120 Hz")};
  for (auto _ : state)
    benchmark::DoNotOptimize(
        flapsim::io::run_sweep(kCase, {{"time.cycles", "20"}}, axes, static_cast<int>(state.range(0))));
}
BENCHMARK(BM_Sweep16)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
