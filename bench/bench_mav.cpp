// Whole-vehicle equations of motion against MuJoCo's mj_forward on the same vehicle, side by side
// (issue 3: one right-hand side, target <= 2x MuJoCo). The QS loads are not part of this yet.

#include <benchmark/benchmark.h>

#include <random>

#include "flapsim/mav/multibody.hpp"
#include "mujoco_model.hpp"

namespace {

using namespace flapsim::mav;

void state(Vec10& q, Vec10& qd) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int a = 0; a < 10; ++a) q[a] = 0.5 * u(rng), qd[a] = 20 * u(rng);
}

// Kinematics, M, C q̇, ∂V/∂q and the 8x8 solve of the reduced model (3.27).
void BM_FlapsimReducedRhs(benchmark::State& s) {
  const MavModel m = mav_preset("MAV_I");
  Vec10 q, qd;
  state(q, qd);
  for (auto _ : s) {
    const Kinematics k = kinematics(m, q, qd);
    benchmark::DoNotOptimize(prescribed_flap_dynamics(m, k, q, {1e5, -1e5}, {}).qdd);
  }
}
BENCHMARK(BM_FlapsimReducedRhs);

// The same with all 10 coordinates free (10x10 solve): MuJoCo's problem exactly.
void BM_FlapsimFreeRhs(benchmark::State& s) {
  const MavModel m = mav_preset("MAV_I");
  Vec10 q, qd;
  state(q, qd);
  for (auto _ : s) {
    const Kinematics k = kinematics(m, q, qd);
    benchmark::DoNotOptimize(free_dynamics(m, k, q, {}, {0, 0}));
  }
}
BENCHMARK(BM_FlapsimFreeRhs);

void BM_MujocoForward(benchmark::State& s) {
  const MavModel m = mav_preset("MAV_I");
  testing::MujocoMav mj(m);
  Vec10 q, qd;
  state(q, qd);
  mj.set_state(q, qd);
  for (auto _ : s) {
    mj_forward(mj.model(), mj.data());
    benchmark::DoNotOptimize(mj.data()->qacc[0]);
  }
}
BENCHMARK(BM_MujocoForward);

}  // namespace

BENCHMARK_MAIN();
