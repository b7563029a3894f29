// The wing tier's 3D wing driven by the flow (issue 12, Eq. 2.7 with the CFD hinge moment): the
// structure path against the wing tier's own run without aerodynamics (a flow of vanishing
// density), and the CFD hinge moment against the QS one where both should agree (the stroke
// reversal, where the flow starts from rest). Minutes of 3D flow: label cfd_validation.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "flapsim/fsi/fsi_case.hpp"
#include "flapsim/fsi/pitch_coupling.hpp"
#include "flapsim/fsi/pitching_wing.hpp"
#include "flapsim/wing/pitch_dynamics.hpp"
#include "flapsim/wing/simulate.hpp"

namespace flapsim::fsi {
namespace {

const std::string kCases = std::string(FLAPSIM_SOURCE_DIR) + "/cases/fsi/";

// The shipped 3D passive wing on a coarse wing block in a small background: enough for a few
// steps near the start.
FsiCase coarse_wing(std::map<std::string, std::string> o) {
  o.insert({{"flow.blocks.wing.generate.cells_per_chord", "3"},
            {"flow.blocks.wing.generate.margin", "5 mm"},
            {"flow.blocks.background.generate.lo", "[-10 mm, -8 mm, -8 mm]"},
            {"flow.blocks.background.generate.hi", "[8 mm, 24 mm, 24 mm]"},
            {"flow.blocks.background.generate.cells", "[18, 32, 32]"}});
  return load_fsi_case(kCases + "mav1_wing_passive_3d.yaml", o);
}

struct History {
  std::vector<double> t, theta, moment, qs_moment;
};

History run(const FsiCase& c, int steps) {
  const WingBody body(c.wing->model, c.placement);
  const int block = c.wing_block_index;
  const double t0 = c.flow.start_time;
  const cfd::BlockPose pose{block, body.pose(t0, c.initial.theta)};
  cfd::FlowSimulation sim(c.flow, {c.wing_block}, std::span<const cfd::BlockPose>(&pose, 1));
  PitchCoupling coupling(body, c.coupling, sim, block, c.wing_parts, c.initial);
  const wing::WingModel& m = c.wing->model;
  History h;
  for (int k = 0; k < steps; ++k) {
    const CoupledStep& s = coupling.step(c.time_step);
    h.t.push_back(s.time);
    h.theta.push_back(s.state.theta);
    h.moment.push_back(s.moment_fluid);
    const auto q = aero::qs_loads(
        m.elements, m.qs, wing::wing_motion(m.flap.evaluate(s.time), s.state.theta, s.state.theta_dot, s.theta_ddot));
    h.qs_moment.push_back(q.moment_total().y());
  }
  return h;
}

TEST(PitchingWing, InAFluidOfVanishingDensityThePitchIsTheWingTiersWithoutAerodynamics) {
  // ρ → 0 at a fixed kinematic viscosity: the same flow, loads scaled by ρ. The coupled pitch
  // must then be the wing tier's Eq. (2.7) with τ_ae = 0, integrated by its own RK4.
  const int steps = 8;
  // The flow's loads do not matter here: a few outer iterations a step.
  const FsiCase c = coarse_wing({{"flow.fluid.density", "1.2e-9 kg/m^3"},
                                 {"time.start", "0 s"},
                                 {"flow.solver.outer_iterations", "3"},
                                 {"flow.solver.first_step_outer_iterations", "3"}});
  const History h = run(c, steps);
  wing::WingModel vacuum = c.wing->model;
  vacuum.aero = wing::AeroModel::kNone;
  wing::RunSettings rs;
  rs.t_end = steps * c.time_step;
  rs.steps.dt = c.time_step;
  std::vector<double> theta_tier;
  wing::simulate(vacuum, rs, [&](const wing::WingSample& s) { theta_tier.push_back(s.theta.value); });
  ASSERT_EQ(theta_tier.size(), h.theta.size() + 1);  // the tier also reports t = 0
  double amplitude = 0.0, diff = 0.0;
  for (int k = 0; k < steps; ++k) {
    EXPECT_NEAR(h.theta[k], theta_tier[k + 1], 1e-9 + 1e-6 * std::abs(theta_tier[k + 1])) << "step " << k + 1;
    amplitude = std::max(amplitude, std::abs(h.theta[k]));
    diff = std::max(diff, std::abs(h.theta[k] - theta_tier[k + 1]));
  }
  std::printf("vanishing density: pitch up to %.4g rad, coupled - wing tier at most %.3g rad\n", amplitude, diff);
  EXPECT_GT(amplitude, 2e-3);  // the wing's own inertia pitches it (J_xy φ̈ and the flap's centrifugal term)
}

TEST(PitchingWing, CfdHingeMomentAgreesWithTheQsOneAsTheStrokeReverses) {
  // From the stroke reversal (φ̇ = 0), the flow starts from rest; over the first 0.5 ms the
  // hinge moment is the rotational and added-mass moment QS models well.
  const int steps = 10;
  const History h = run(coarse_wing({}), steps);
  double cfd = 0.0, qs = 0.0;
  for (int k = 2; k < steps; ++k) cfd += h.moment[k], qs += h.qs_moment[k];
  std::printf("mean hinge moment over steps 3-%d: CFD %.4g N*m, QS %.4g N*m (%+.1f %%); pitch %.3f deg\n", steps, cfd / 8,
              qs / 8, 100.0 * (cfd / qs - 1.0), h.theta.back() * 180 / std::numbers::pi);
  EXPECT_GT(qs, 0.0);
  EXPECT_NEAR(cfd, qs, 0.25 * qs);  // measured on this mesh: see docs/theory/fsi.md
  // The moment pitches the wing one way, steadily.
  for (int k = 3; k < steps; ++k) EXPECT_GT(h.theta[k], h.theta[k - 1]) << "step " << k + 1;
}

}  // namespace
}  // namespace flapsim::fsi
