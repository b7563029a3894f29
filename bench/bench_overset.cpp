// Overset assembly at the size of the dissertation's Table 4.3 experiment: a 3D background of
// about 1.5 million hexahedra and a body-fitted wing block of about 1.4 million. Reports the
// search-based full (cold) assembly, the warm re-assembly after a small rigid motion of the wing
// block, the motion itself, and the per-cell cost of the distance-based test from which the
// distance-based and box-pruned assembly times are extrapolated (running them in full would take
// minutes to hours; their cost is exactly (cells tested) x (b_out faces)).
#include <benchmark/benchmark.h>

#include <memory>

#include "flapsim/cfd/mesh/structured.hpp"
#include "flapsim/cfd/overset/assembly.hpp"

using namespace flapsim::cfd;
using mesh::Vec3;

namespace {

struct Table43 {
  std::unique_ptr<overset::OversetGrid> grid;
  long cells = 0;
  long in_box = 0;  // background cells inside b_out's bounding box (the box-pruned test set)
  long outer_faces = 0;
};

Table43& case_table43() {
  static Table43 t = [] {
    Table43 c;
    auto background = mesh::structured_block("background", 116, 116, 116, [](int i, int j, int k) {
      return Vec3(-1.0 + 2.0 * i / 115, -1.0 + 2.0 * j / 115, -1.0 + 2.0 * k / 115);
    });
    mesh::rename_patches(background, {"imin", "imax", "jmin", "jmax", "kmin", "kmax"}, "farfield");
    // Wing block: 0.6 m box of 112^3 hexes around a 0.3 x 0.012 x 0.3 m plate.
    const Vec3 plate(0.15, 0.006, 0.15);
    auto wing = mesh::carved_box_block("wing", Vec3::Constant(-0.3), Vec3::Constant(0.3),
                                       {112, 112, 112}, -plate, plate);
    std::vector<mesh::Mesh> meshes;
    meshes.push_back(mesh::Mesh::from_elements(background));
    meshes.push_back(mesh::Mesh::from_elements(wing));
    c.cells = meshes[0].n_cells() + meshes[1].n_cells();
    for (mesh::Index i = 0; i < meshes[0].n_cells(); ++i)
      if ((meshes[0].cell_centroid(i).array().abs() <= 0.3).all()) ++c.in_box;
    const auto& p = meshes[1].patches()[static_cast<std::size_t>(meshes[1].find_patch("outer"))];
    c.outer_faces = p.size;
    overset::BlockSpec wing_spec;
    wing_spec.parent = 0;
    wing_spec.cut.transition_width = 0.03;
    wing_spec.cut.wall_patch = "wall";
    c.grid = std::make_unique<overset::OversetGrid>(std::move(meshes),
                                                    std::vector<overset::BlockSpec>{{}, wing_spec});
    return c;
  }();
  return t;
}

void report(benchmark::State& state, const overset::Assembly& a, const Table43& c) {
  state.counters["cells"] = static_cast<double>(c.cells);
  state.counters["bout_faces"] = static_cast<double>(c.outer_faces);
  state.counters["hidden_bg"] = a.counts[0].hidden;
  state.counters["fringe"] = static_cast<double>(a.stencils.size());
  state.counters["orphans"] = static_cast<double>(a.orphans.size());
  state.counters["walk_steps"] = static_cast<double>(a.search.steps) / std::max(1L, a.search.walks);
  state.counters["tree_queries"] = static_cast<double>(a.search.tree_queries);
  state.counters["cut_s"] = a.timings.cut;
  state.counters["donor_s"] = a.timings.donors;
  state.counters["fringe_s"] = a.timings.fringe;
  state.counters["bytes_per_cell"] =
      static_cast<double>(c.grid->memory_bytes() + a.memory_bytes()) / static_cast<double>(c.cells);
}

void BM_SearchBasedFullAssembly(benchmark::State& state) {
  auto& c = case_table43();
  c.grid->set_pose(1, mesh::RigidPose{});
  overset::Assembly a;
  for (auto _ : state) {
    state.PauseTiming();
    c.grid->forget_history();
    state.ResumeTiming();
    c.grid->assemble({}, a);
    benchmark::DoNotOptimize(a.stencils.weights.data());
  }
  report(state, a, c);
}
BENCHMARK(BM_SearchBasedFullAssembly)->Unit(benchmark::kMillisecond)->Iterations(5);

mesh::RigidPose step_pose(int step) {
  mesh::PrescribedRigidMotion m;
  m.angle = {0.0, 0.0, 0.0, 0.0, 0.2};            // 0.2 rad/s pitch
  m.translation[0] = {0.0, 0.0, 0.0, 0.0, 0.05};  // 5 cm/s
  return m.pose(0.01 * step);                     // steps of 10 ms: 0.11 deg, 0.5 mm
}

void BM_WarmReassemblyAfterRigidStep(benchmark::State& state) {
  auto& c = case_table43();
  c.grid->set_pose(1, step_pose(0));
  (void)c.grid->assemble({});
  int step = 0;
  overset::Assembly a;
  for (auto _ : state) {
    state.PauseTiming();
    c.grid->set_pose(1, step_pose(++step));
    state.ResumeTiming();
    c.grid->assemble({}, a);
    benchmark::DoNotOptimize(a.stencils.weights.data());
  }
  report(state, a, c);
}
BENCHMARK(BM_WarmReassemblyAfterRigidStep)->Unit(benchmark::kMillisecond)->Iterations(10);

void BM_RigidMotionOfWingBlock(benchmark::State& state) {
  auto& c = case_table43();
  int step = 0;
  for (auto _ : state) c.grid->set_pose(1, step_pose(++step));
  state.counters["cells"] = c.grid->mesh(1).n_cells();
}
BENCHMARK(BM_RigidMotionOfWingBlock)->Unit(benchmark::kMillisecond)->Iterations(5);

void BM_DistanceTestPerBackgroundCell(benchmark::State& state) {
  auto& c = case_table43();
  const auto& wing = c.grid->mesh(1);
  const auto& bg = c.grid->mesh(0);
  const mesh::Index outer = wing.find_patch("outer");
  const mesh::Index stride = bg.n_cells() / 500;
  for (auto _ : state)
    for (mesh::Index i = 0; i < bg.n_cells(); i += stride)
      benchmark::DoNotOptimize(overset::depth_inside(wing, outer, bg.cell_centroid(i)));
  const double tested = static_cast<double>((bg.n_cells() + stride - 1) / stride);
  state.SetItemsProcessed(static_cast<long>(state.iterations() * tested));
  state.counters["bg_cells"] = bg.n_cells();
  state.counters["in_box"] = static_cast<double>(c.in_box);
  state.counters["per_cell_s"] = benchmark::Counter(tested, benchmark::Counter::kIsIterationInvariantRate |
                                                                benchmark::Counter::kInvert);
}
BENCHMARK(BM_DistanceTestPerBackgroundCell)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
