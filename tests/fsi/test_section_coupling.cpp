// The pitching section driven by the flow's hinge moment: free decay in water against the
// potential-flow added inertia (Lamb 1932), the added-mass instability of the staggered scheme
// (Sec. 2.3.6) that the strong scheme removes, and weak against strong coupling in air.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "flapsim/cfd/flow_case.hpp"
#include "flapsim/core/error.hpp"
#include "flapsim/fsi/fsi_case.hpp"
#include "flapsim/fsi/pitch_coupling.hpp"

namespace flapsim::fsi {
namespace {

const std::string kCases = std::string(FLAPSIM_SOURCE_DIR) + "/cases/fsi/";

struct History {
  std::vector<double> t, theta, subiterations, moment;
};

// Runs a case's coupled section for `steps` steps (all of them if 0).
History run(const FsiCase& c, long steps = 0) {
  const int block = c.wing_block_index;
  PitchState init = c.initial;
  if (c.section.pitch) init = {c.section.pitch->evaluate(0.0).value, c.section.pitch->evaluate(0.0).rate};
  const cfd::BlockPose pose{block, section_pose(c.section, c.flow.start_time, init.theta)};
  cfd::FlowSimulation sim(c.flow, {c.wing_block}, std::span<const cfd::BlockPose>(&pose, 1));
  const SectionBody body(c.section);
  PitchCoupling coupling(body, c.coupling, sim, block, c.wing_parts, init);
  if (steps == 0) steps = std::lround((c.end_time - c.flow.start_time) / c.time_step);
  History h;
  for (long k = 0; k < steps; ++k) {
    const CoupledStep& s = coupling.step(c.time_step);
    h.t.push_back(s.time);
    h.theta.push_back(s.state.theta);
    h.subiterations.push_back(s.subiterations);
    h.moment.push_back(s.moment_fluid);
  }
  return h;
}

// Frequency from the mean spacing of the zero crossings (linear interpolation between samples).
double crossing_frequency(const History& h) {
  std::vector<double> crossings;
  for (std::size_t i = 1; i < h.t.size(); ++i)
    if (h.theta[i - 1] * h.theta[i] < 0.0)
      crossings.push_back(h.t[i - 1] + (h.t[i] - h.t[i - 1]) * h.theta[i - 1] / (h.theta[i - 1] - h.theta[i]));
  if (crossings.size() < 2) return 0.0;
  return 0.5 * static_cast<double>(crossings.size() - 1) / (crossings.back() - crossings.front());
}

TEST(PitchCoupling, FreeDecayInWaterOscillatesWithThePotentialFlowAddedInertia) {
  const FsiCase c = load_fsi_case(kCases + "ellipse_free_decay.yaml", {});
  const History h = run(c);
  const double a = 0.01, b = 0.005;  // the case's ellipse
  const double i_add = ellipse_added_inertia(c.flow.model.fluid.density, a, b, 0.0);
  const double f_potential = std::sqrt(c.section.stiffness / (c.section.inertia + i_add)) / (2 * std::numbers::pi);
  const double f_vacuum = std::sqrt(c.section.stiffness / c.section.inertia) / (2 * std::numbers::pi);
  const double f = crossing_frequency(h);
  std::printf("free decay: %.4f Hz (potential flow %.4f Hz, in vacuo %.4f Hz): %+.2f %%\n", f, f_potential, f_vacuum,
              100.0 * (f / f_potential - 1.0));
  EXPECT_NEAR(f, f_potential, 0.05 * f_potential);
  EXPECT_NEAR(f, f_potential, 0.01 * f_potential);  // what the code achieves: -0.36 %
  // It decays (viscosity) but keeps oscillating.
  double late = 0.0;
  for (std::size_t i = h.t.size() / 2; i < h.t.size(); ++i) late = std::max(late, std::abs(h.theta[i]));
  EXPECT_LT(late, c.initial.theta);
  EXPECT_GT(late, 0.5 * c.initial.theta);
  // Bounded by its start, with a few sub-iterations a step (Aitken; 3 measured).
  double max_sub = 0;
  for (double s : h.subiterations) max_sub = std::max(max_sub, s);
  EXPECT_LE(max_sub, 6);
  for (double th : h.theta) ASSERT_LT(std::abs(th), 1.01 * c.initial.theta);
}

TEST(PitchCoupling, StaggeredSchemeDivergesInWaterWhereTheStrongOneConverges) {
  // The strong scheme on this case: FreeDecayInWater... (bounded, a few sub-iterations a step).
  const FsiCase weak = load_fsi_case(kCases + "ellipse_free_decay.yaml", {{"coupling.scheme", "staggered"}});
  try {
    run(weak);
    FAIL() << "the staggered scheme stayed bounded at an added inertia equal to the section's";
  } catch (const SimulationError& e) {
    EXPECT_NE(std::string(e.what()).find("coupled pitch diverged at t = "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("coupling.scheme: strong"), std::string::npos) << e.what();
  }
}

// The shipped air section on a coarse grid, half a cycle from the stroke reversal.
FsiCase coarse_air(const std::string& scheme) {
  return load_fsi_case(kCases + "passive_section_air.yaml",
                       {{"coupling.scheme", scheme},
                        {"time.cycles", "0.5"},
                        {"time.steps_per_cycle", "200"},
                        {"flow.blocks.wing.generate.n_around", "48"},
                        {"flow.blocks.wing.generate.n_radial", "24"},
                        {"flow.blocks.wing.generate.growth", "1.2"}});
}

TEST(PitchCoupling, WeakAndStrongCouplingAgreeInAir) {
  const History weak = run(coarse_air("staggered")), strong = run(coarse_air("strong"));
  ASSERT_EQ(weak.t.size(), strong.t.size());
  double amplitude = 0.0, diff = 0.0;
  for (std::size_t i = 0; i < weak.t.size(); ++i) {
    amplitude = std::max(amplitude, std::abs(strong.theta[i]));
    diff = std::max(diff, std::abs(weak.theta[i] - strong.theta[i]));
  }
  std::printf("air, half a cycle: pitch up to %.2f deg; weak - strong at most %.3g deg (%.2f %%)\n",
              amplitude * 180 / std::numbers::pi, diff * 180 / std::numbers::pi, 100 * diff / amplitude);
  EXPECT_GT(amplitude, 0.3);  // the flow pitches the wing
  EXPECT_LT(diff, 0.02 * amplitude);  // achieved: 0.9 % (the staggered scheme's extrapolation)
}

TEST(PitchCoupling, SubiterationsThatDoNotConvergeStopNamingTheTime) {
  const FsiCase c = load_fsi_case(kCases + "ellipse_free_decay.yaml",
                                  {{"coupling.max_subiterations", "1"}, {"coupling.tolerance", "1e-12"}});
  try {
    run(c, 2);
    FAIL() << "one sub-iteration met a 1e-12 rad tolerance";
  } catch (const SimulationError& e) {
    EXPECT_NE(std::string(e.what()).find("did not converge at t = 0.00125 s"), std::string::npos) << e.what();
  }
}

TEST(PitchCoupling, PrescribedPitchMovesTheSectionAsTheProfileSays) {
  FsiCase c = load_fsi_case(kCases + "ellipse_free_decay.yaml",
                            {{"kinematics", "{pitch: {type: sinusoid, amplitude: 5 deg, frequency: 20 Hz}}"}});
  const History h = run(c, 8);
  for (std::size_t i = 0; i < h.t.size(); ++i)
    EXPECT_NEAR(h.theta[i], 5 * std::numbers::pi / 180 * std::sin(2 * std::numbers::pi * 20 * h.t[i]), 1e-14);
}

TEST(PitchCoupling, ActiveSectionAndPrescribedPlungePitchFlowAreOneMotion) {
  // The same kinematics written twice: as a coupled section with its pitch prescribed, and as a
  // flow case whose block moves with `type: plunge-pitch` (cfd/block_motion). One profile code.
  const std::string kinematics =
      "{stroke: {radius: 10 mm}, flap: {type: sinusoid, amplitude: 30 deg, frequency: 20 Hz}, "
      "pitch: {type: sinusoid, amplitude: 10 deg, frequency: 20 Hz, phase: 90 deg}}";
  const FsiCase active = load_fsi_case(kCases + "ellipse_free_decay.yaml", {{"kinematics", kinematics}});
  const History h = run(active, 6);
  cfd::FlowCase flow = cfd::load_flow_case(
      kCases + "ellipse_section_flow.yaml",
      {{"time.step", "1.25 ms"},
       {"blocks.wing.motion", "{type: plunge-pitch, pivot: [0, 0], stroke: {radius: 10 mm}, flap: {type: sinusoid, "
                              "amplitude: 30 deg, frequency: 20 Hz}, pitch: {type: sinusoid, amplitude: 10 deg, "
                              "frequency: 20 Hz, phase: 90 deg}}"}});
  cfd::FlowSimulation sim(flow);
  for (int k = 1; k <= 6; ++k) sim.advance(k * 1.25e-3, 1.25e-3);
  // Pitch from the pose, and the hinge moment, agree with the coupled run's.
  const auto pose = sim.pose(0);
  EXPECT_NEAR(std::atan2(pose.rotation(1, 0), pose.rotation(0, 0)), h.theta.back(), 1e-12);
  const Vec3 hinge = hinge_motion(active.section, sim.time()).position;
  const double m_flow = sim.loads("wing/wall", hinge).moment.z();
  EXPECT_NEAR(h.moment.back(), m_flow, 1e-9 * std::abs(m_flow));
  EXPECT_GT(std::abs(m_flow), 0.0);
}

}  // namespace
}  // namespace flapsim::fsi
