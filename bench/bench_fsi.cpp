// Cost of the coupled wing section (issue 12), per coupled time step:
//  - the shipped air section (cases/fsi/passive_section_air.yaml), staggered, on its own grid
//    (96 x 40 = 3840 cells) and on ~20 k cells (256 x 80), 400 and 2000 steps a cycle: the
//    issue's target is one cycle at 2000 steps on ~20 k cells in 60 s on one core;
//  - the same, strongly coupled (sub-iterations with Aitken relaxation);
//  - the water free decay (cases/fsi/ellipse_free_decay.yaml), strongly coupled.
// Counters: ms_per_step, us_per_cell_step (per flow step, sub-iterations counted), the
// coupling's own share of the step (structure, motion, load integration, save/restore) and the
// mean sub-iterations. Each benchmark starts its case from rest and times the steps after 20.
#include <benchmark/benchmark.h>

#include <chrono>
#include <memory>
#include <string>

#include "flapsim/fsi/fsi_case.hpp"
#include "flapsim/fsi/pitch_coupling.hpp"

using namespace flapsim;
using namespace flapsim::fsi;

namespace {

const std::string kCases = std::string(FLAPSIM_SOURCE_DIR) + "/cases/fsi/";

void CoupledSection(benchmark::State& state, const std::string& file, std::map<std::string, std::string> o) {
  const FsiCase c = load_fsi_case(kCases + file, o);
  const cfd::BlockPose pose{c.wing_block_index, section_pose(c.section, c.flow.start_time, c.initial.theta)};
  cfd::FlowSimulation sim(c.flow, {c.wing_block}, std::span<const cfd::BlockPose>(&pose, 1));
  const SectionBody body(c.section);
  PitchCoupling coupling(body, c.coupling, sim, c.wing_block_index, c.wing_parts, c.initial);
  for (int k = 0; k < 20; ++k) coupling.step(c.time_step);
  double flow = 0.0, own = 0.0;
  long flow_steps = 0, steps = 0;
  for (auto _ : state) {
    const CoupledStep& s = coupling.step(c.time_step);
    flow += s.flow.flow_seconds;
    own += s.coupling_seconds;
    flow_steps += s.subiterations;
    ++steps;
  }
  const double cells = static_cast<double>(sim.mesh().n_cells());
  state.counters["cells"] = cells;
  state.counters["ms_per_step"] = 1e3 * (flow + own) / static_cast<double>(steps);
  state.counters["us_per_cell_step"] = 1e6 * (flow + own) / (cells * static_cast<double>(flow_steps));
  state.counters["coupling_share_pct"] = 100.0 * own / (flow + own);
  state.counters["subiterations"] = static_cast<double>(flow_steps) / static_cast<double>(steps);
}

const std::map<std::string, std::string> k20k = {{"flow.blocks.wing.generate.n_around", "256"},
                                                 {"flow.blocks.wing.generate.n_radial", "80"},
                                                 {"flow.blocks.wing.generate.growth", "1.05"}};

void AirStaggered(benchmark::State& s) { CoupledSection(s, "passive_section_air.yaml", {}); }
void AirStrong(benchmark::State& s) { CoupledSection(s, "passive_section_air.yaml", {{"coupling.scheme", "strong"}}); }
// (emplace, not operator[] = "...": GCC 12 reports a false -Wrestrict for the string assignment.)
void Air20kStaggered2000(benchmark::State& s) {
  auto o = k20k;
  o.emplace("time.steps_per_cycle", "2000");
  CoupledSection(s, "passive_section_air.yaml", o);
}
void Air20kStaggered2000TwoOuter(benchmark::State& s) {
  auto o = k20k;
  o.emplace("time.steps_per_cycle", "2000");
  o.emplace("flow.solver.outer_iterations", "2");
  CoupledSection(s, "passive_section_air.yaml", o);
}
void WaterFreeDecayStrong(benchmark::State& s) { CoupledSection(s, "ellipse_free_decay.yaml", {}); }

}  // namespace

BENCHMARK(AirStaggered)->Unit(benchmark::kMillisecond)->Iterations(100);
BENCHMARK(AirStrong)->Unit(benchmark::kMillisecond)->Iterations(50);
BENCHMARK(Air20kStaggered2000)->Unit(benchmark::kMillisecond)->Iterations(20);
BENCHMARK(Air20kStaggered2000TwoOuter)->Unit(benchmark::kMillisecond)->Iterations(20);
BENCHMARK(WaterFreeDecayStrong)->Unit(benchmark::kMillisecond)->Iterations(30);
BENCHMARK_MAIN();
