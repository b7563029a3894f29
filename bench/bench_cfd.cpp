// Cost of the flow solver (issue 5), per time step and per cell:
//  - the lid-driven cavity at the sizes of the OpenFOAM comparison (128^2 and 256^2 quads; the
//    icoFoam cavity tutorial scaled: L = 0.1 m, lid 1 m/s, nu = 0.01 m^2/s, Courant 0.5), with
//    2 and 3 SIMPLE outer iterations per step, with and without a shared AMG hierarchy, and
//    PISO (one momentum predictor and 2 pressure correctors, as icoFoam);
//    bench/openfoam_cavity.sh runs icoFoam on the same mesh and step;
//  - a moving overset step (the cylinder of Fig. 4.20), split into grid motion + overset
//    assembly and the flow solve.
// Counters: us_per_cell_step, and for the overset run the motion+assembly share.
#include <benchmark/benchmark.h>

#include <memory>

#include "flapsim/cfd/flow_case.hpp"
#include "flapsim/cfd/flow_simulation.hpp"
#include "flapsim/cfd/fvm/flow_solver.hpp"
#include "flapsim/cfd/mesh/structured.hpp"

using namespace flapsim::cfd;
using namespace flapsim::cfd::fvm;
using mesh::Mesh;

namespace {

Mesh cavity_mesh(int n) {
  const double l = 0.1;
  return Mesh::from_elements(mesh::structured_block(
      "cavity", n + 1, n + 1, 1, [=](int i, int j, int) { return Vec3(l * i / n, l * j / n, 0.0); }));
}

FlowModel cavity_model(const Mesh& m, int outer) {
  FlowModel model;
  model.fluid = {1.0, 0.01};
  model.discretisation.time = TimeScheme::euler;
  model.coupling.max_outer_iterations = outer;
  model.coupling.first_step_outer_iterations = outer;
  model.coupling.tolerance = 1e-12;  // always the full count of outer iterations
  model.coupling.momentum_solver.relative_tolerance = 1e-5;  // icoFoam's U tolerance
  model.coupling.pressure_solver.relative_tolerance = 1e-6;  // icoFoam's p tolerance
  for (const auto& p : m.patches()) {
    BoundaryCondition bc;
    if (p.name == "jmax") bc.velocity = [](const Vec3&, double) { return Vec3(1.0, 0.0, 0.0); };
    model.boundaries.push_back(bc);
  }
  return model;
}

// 0: the agglomeration multigrid; k >= 1: BoomerAMG, k solves per hierarchy.
void use_pressure_solver(FlowModel& model, int boomeramg_reuse) {
  if (boomeramg_reuse == 0) {
    model.coupling.pressure_solver.preconditioner = flapsim::cfd::linear::Preconditioner::multigrid;
    model.coupling.pressure_solver.setup_reuse = 1;
    return;
  }
  model.coupling.pressure_solver.preconditioner = flapsim::cfd::linear::Preconditioner::amg;
  model.coupling.pressure_solver.setup_reuse = boomeramg_reuse;
}

void CavityStep(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const int outer = static_cast<int>(state.range(1));
  const Mesh m = cavity_mesh(n);
  FlowModel model = cavity_model(m, outer);
  // Third argument: 0 for the agglomeration multigrid (the default pressure preconditioner),
  // else BoomerAMG with that many pressure solves per hierarchy (1: rebuilt for every solve);
  // fourth: pressure correctors per outer iteration (2: PISO as icoFoam runs it, unrelaxed).
  use_pressure_solver(model, static_cast<int>(state.range(2)));
  model.coupling.pressure_correctors = static_cast<int>(state.range(3));
  if (model.coupling.pressure_correctors > 1)
    model.coupling.velocity_relaxation = model.coupling.pressure_relaxation = 1.0;
  FlowSolver solver(m, model);
  FlowState s = solver.initial_state(Vec3::Zero(), 0.0);
  const double dt = 0.5 * (0.1 / n) / 1.0;  // Courant 0.5 at the lid speed
  for (int k = 0; k < 20; ++k) solver.advance(s, dt);  // past the start-up
  for (auto _ : state) solver.advance(s, dt);
  state.counters["us_per_cell_step"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * m.n_cells(),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert, benchmark::Counter::kIs1000);
  state.counters["bytes_per_cell"] =
      static_cast<double>(solver.memory_bytes() + m.memory_bytes()) / m.n_cells();
}
BENCHMARK(CavityStep)->Args({128, 2, 1, 1})->Args({128, 3, 1, 1})->Args({256, 2, 1, 1})->Args({256, 3, 1, 1})
    ->Args({128, 2, 2, 1})->Args({128, 3, 3, 1})->Args({256, 2, 2, 1})->Args({256, 3, 3, 1})
    ->Args({128, 1, 2, 2})->Args({256, 1, 2, 2})
    ->Args({128, 2, 0, 1})->Args({128, 3, 0, 1})->Args({256, 2, 0, 1})->Args({256, 3, 0, 1})
    ->Args({128, 1, 0, 2})->Args({256, 1, 0, 2})
    ->Unit(benchmark::kMillisecond)->MinTime(3.0);

// One step of the moving cylinder on overset grids through the simulation `flapsim cfd` steps
// (cfd/flow_simulation): move the block, assemble, advance.
void MovingOversetStep(benchmark::State& state) {
  FlowCase c = load_flow_case(FLAPSIM_SOURCE_DIR "/cases/cfd/moving_cylinder.yaml", {});
  c.model.coupling.first_step_outer_iterations = c.model.coupling.max_outer_iterations;
  use_pressure_solver(c.model, static_cast<int>(state.range(0)));  // as in CavityStep
  const double dt = c.time_step;
  const int outer = c.model.coupling.max_outer_iterations;
  FlowSimulation sim(std::move(c));
  double motion_s = 0.0, flow_s = 0.0;
  for (auto _ : state) {
    const StepReport r = sim.advance(sim.time() + dt, dt);
    motion_s += r.motion_assembly_seconds;
    flow_s += r.flow_seconds;
  }
  state.counters["motion_assembly_share"] = motion_s / (motion_s + flow_s);
  state.counters["cells"] = sim.mesh().n_cells();
  state.counters["outer_iterations"] = outer;
  state.counters["us_per_cell_step"] = 1e6 * (motion_s + flow_s) / static_cast<double>(state.iterations()) /
                                       static_cast<double>(sim.mesh().n_cells());
}
BENCHMARK(MovingOversetStep)->Arg(2)->Arg(0)->Unit(benchmark::kMillisecond)->Iterations(20);

}  // namespace

BENCHMARK_MAIN();
