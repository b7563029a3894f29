// Whole-vehicle equations of motion against MuJoCo's mj_forward on the same vehicle, side by side
// (issue 3: one right-hand side, target <= 2x MuJoCo), and whole flights (target: 1 s of MAV I
// flight with QS loads at dt = 10 us, RK4, faster than real time).

#include <benchmark/benchmark.h>

#include <random>

#include "flapsim/config/mav_case.hpp"
#include "flapsim/config/vehicle_file.hpp"
#include "flapsim/mav/flight.hpp"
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
  const MavModel m = flapsim::config::vehicle_preset("MAV_I").model;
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
  const MavModel m = flapsim::config::vehicle_preset("MAV_I").model;
  Vec10 q, qd;
  state(q, qd);
  for (auto _ : s) {
    const Kinematics k = kinematics(m, q, qd);
    benchmark::DoNotOptimize(free_dynamics(m, k, q, {}, {0, 0}));
  }
}
BENCHMARK(BM_FlapsimFreeRhs);

// One right-hand side of the QS flight: kinematics, wing (2 x 20 strips) and body QS loads,
// added-mass matrix, M, C q̇, ∂V/∂q and the 8x8 solve.
void BM_FlightRhsWithQs(benchmark::State& s) {
  const flapsim::config::MavCase mc =
      flapsim::config::load_mav_case(std::string(FLAPSIM_SOURCE_DIR) + "/cases/mav/mav1_open_loop.yaml");
  const FlightDynamics dyn(mc.model);
  FlightDynamics::State y = initial_state(mc.q0, mc.qd0);
  y[4] = 0.3, y[12] = 2.0, y[6] = 0.4;
  for (auto _ : s) benchmark::DoNotOptimize(dyn.rhs(1e-3, y));
}
BENCHMARK(BM_FlightRhsWithQs);

// 1 s of MAV I open-loop flight (100 cycles), dt = 10 us, RK4, samples every 0.1 ms.
void BM_Mav1OneSecondFlight(benchmark::State& s) {
  const flapsim::config::MavCase mc = flapsim::config::load_mav_case(
      std::string(FLAPSIM_SOURCE_DIR) + "/cases/mav/mav1_open_loop.yaml", {{"time.end", "1 s"}});
  for (auto _ : s)
    simulate_flight(mc.model, mc.q0, mc.qd0, mc.t_end, mc.steps,
                    [](const FlightSample& f) { benchmark::DoNotOptimize(f.q[0]); });
}
BENCHMARK(BM_Mav1OneSecondFlight)->Unit(benchmark::kMillisecond)->Iterations(1);

// The same flight with a reduced model (issue 3: the time-averaged model >= 50x faster than the
// full one). Arguments: 0 massless-wing Model 2 (dt = 10 us), 1 time-averaged with the default
// inner loop (100 RK4 steps per period), 2 time-averaged with 50 RK4 steps per period.
void BM_Mav1OneSecondFlightReduced(benchmark::State& s) {
  std::map<std::string, std::string> o = {{"time.end", "1 s"}};
  if (s.range(0) == 0) o["dynamics.model"] = "massless-wing";
  else o["dynamics.model"] = "time-averaged";
  if (s.range(0) == 2) o["dynamics.inner_steps"] = "50";
  const flapsim::config::MavCase mc = flapsim::config::load_mav_case(
      std::string(FLAPSIM_SOURCE_DIR) + "/cases/mav/mav1_open_loop.yaml", o);
  for (auto _ : s)
    simulate_flight(mc.model, mc.q0, mc.qd0, mc.t_end, mc.steps,
                    [](const FlightSample& f) { benchmark::DoNotOptimize(f.q[0]); });
}
BENCHMARK(BM_Mav1OneSecondFlightReduced)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_MujocoForward(benchmark::State& s) {
  const MavModel m = flapsim::config::vehicle_preset("MAV_I").model;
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
