// The steppable flow simulation (cfd/flow_simulation): a restored snapshot repeats the next steps
// exactly, poses set by a client give the prescribed motion's flow, and misuse is refused.
#include <gtest/gtest.h>

#include <string>

#include "flapsim/cfd/flow_case.hpp"
#include "flapsim/cfd/flow_simulation.hpp"
#include "flapsim/core/error.hpp"

namespace flapsim::cfd {
namespace {

using mesh::Vec3;
const std::string kCases = std::string(FLAPSIM_SOURCE_DIR) + "/cases/cfd/";

// The moving overset cylinder of Fig. 4.20 on coarse grids: a moving child block, reassembled
// every step.
FlowCase coarse_moving_cylinder(std::map<std::string, std::string> extra = {}) {
  std::map<std::string, std::string> o = {{"blocks.background.generate.cells", "[48, 24]"},
                                          {"blocks.cylinder.generate.n_around", "32"},
                                          {"blocks.cylinder.generate.n_radial", "8"},
                                          {"blocks.cylinder.generate.growth", "1.2"},
                                          {"blocks.cylinder.motion.translation.x.amplitude", "0.2 m"},
                                          {"blocks.cylinder.motion.translation.x.frequency", "0.05 Hz"},
                                          {"time.step", "0.5 s"}};
  for (const auto& [k, v] : extra) o[k] = v;
  return load_flow_case(kCases + "moving_cylinder.yaml", o);
}

// Advances `steps` steps of 0.5 s from `sim`'s time, a driven block (if any) rotating about z.
void advance(FlowSimulation& sim, int steps, int driven = -1) {
  for (int k = 0; k < steps; ++k) {
    const double t = sim.time() + 0.5;
    mesh::RigidPose pose;
    pose.rotation = Eigen::AngleAxisd(0.2 * std::sin(t), Vec3::UnitZ()).toRotationMatrix();
    const BlockPose bp{driven, pose};
    if (driven >= 0) sim.advance(t, std::span<const BlockPose>(&bp, 1));
    else sim.advance(t);
  }
}

double max_velocity_difference(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  double d = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, (a[i] - b[i]).norm());
  return d;
}

TEST(FlowSimulation, RestoredSnapshotRepeatsTheNextStepsToTheLastBit) {
  // One moving block (the coupled sections' set-up): fields, history levels, grid and solver
  // memory all come back.
  const FlowCase c = load_flow_case(std::string(FLAPSIM_SOURCE_DIR) + "/cases/fsi/ellipse_section_flow.yaml",
                                    {{"blocks.wing.generate.n_around", "32"}, {"blocks.wing.generate.n_radial", "12"},
                                     {"blocks.wing.generate.growth", "1.25"}, {"time.step", "0.5 s"}});
  FlowSimulation sim(c, {"wing"});
  advance(sim, 3, 0);
  const FlowSimulation::Snapshot snap = sim.save();
  advance(sim, 2, 0);
  const Loads a = sim.loads("wing/wall", Vec3::Zero());
  const std::vector<Vec3> u_a = sim.state().velocity;
  sim.restore(snap);
  EXPECT_DOUBLE_EQ(sim.time(), 1.5);
  advance(sim, 2, 0);
  const Loads b = sim.loads("wing/wall", Vec3::Zero());
  EXPECT_EQ(a.total().x(), b.total().x());
  EXPECT_EQ(a.moment.z(), b.moment.z());
  EXPECT_EQ(max_velocity_difference(u_a, sim.state().velocity), 0.0);
  EXPECT_GT(std::abs(a.moment.z()), 0.0);  // a rotating ellipse feels a moment
}

TEST(FlowSimulation, RestoredOversetSnapshotRepeatsTheNextStepsToTheLastBit) {
  // The overset grid maps a rigid block's geometry from its previous placement (no
  // recomputation), so its round-off depends on the path there: the snapshot keeps that geometry
  // (OversetGrid::RigidPlacement). Without it the restored run differed by 1e-12.
  FlowSimulation sim(coarse_moving_cylinder());
  advance(sim, 3);
  const FlowSimulation::Snapshot snap = sim.save();
  advance(sim, 2);
  const Loads a = sim.loads("cylinder/wall", Vec3::Zero());
  const std::vector<Vec3> u_a = sim.state().velocity;
  sim.restore(snap);
  advance(sim, 2);
  const Loads b = sim.loads("cylinder/wall", Vec3::Zero());
  EXPECT_EQ(a.total().x(), b.total().x());
  EXPECT_EQ(max_velocity_difference(u_a, sim.state().velocity), 0.0);
  EXPECT_GT(std::abs(a.total().x()), 0.0);
}

TEST(FlowSimulation, HoldsOneCopyOfEachMeshAndTheCaseNone) {
  // Overset: the union (the solver's) and the grid's block meshes; the case's meshes moved in.
  FlowSimulation overset(coarse_moving_cylinder());
  for (const auto& b : overset.flow_case().blocks) EXPECT_EQ(b.mesh.n_cells(), 0);
  const std::size_t blocks = overset.block_mesh(0).memory_bytes() + overset.block_mesh(1).memory_bytes();
  EXPECT_NE(&overset.block_mesh(0), &overset.mesh());
  EXPECT_LT(overset.mesh_memory_bytes(), overset.mesh().memory_bytes() + 2 * blocks);
  // A single block is its union: no second copy.
  FlowSimulation single(load_flow_case(kCases + "cavity_re100.yaml", {{"blocks.cavity.generate.cells", "[8, 8]"}}));
  EXPECT_EQ(&single.block_mesh(0), &single.mesh());
  EXPECT_EQ(single.mesh_memory_bytes(), single.mesh().memory_bytes());
}

TEST(FlowSimulation, VorticityIsTheCurlOfTheVelocityGradient) {
  FlowSimulation sim(coarse_moving_cylinder());
  advance(sim, 2);
  const auto grad = sim.solver().velocity_gradient(sim.state());  // row k: grad u_k
  const auto w = sim.solver().vorticity(sim.state());
  ASSERT_EQ(w.size(), grad.size());
  double largest = 0.0;
  for (std::size_t c = 0; c < w.size(); ++c) {
    const auto& g = grad[c];
    EXPECT_EQ(w[c], Vec3(g(2, 1) - g(1, 2), g(0, 2) - g(2, 0), g(1, 0) - g(0, 1))) << "cell " << c;
    largest = std::max(largest, w[c].norm());
  }
  EXPECT_GT(largest, 0.0);
}

TEST(FlowSimulation, DrivenPosesGiveThePrescribedMotionsFlow) {
  const FlowCase prescribed = coarse_moving_cylinder();
  const BlockMotion motion = prescribed.blocks[1].motion;
  FlowSimulation a(prescribed);
  FlowSimulation b(coarse_moving_cylinder({{"blocks.cylinder.motion.translation.x.amplitude", "0 m"}}), {"cylinder"});
  ASSERT_TRUE(b.moving());
  for (int k = 1; k <= 4; ++k) {
    const double t = 0.5 * k;
    a.advance(t);
    const BlockPose pose{1, motion.pose(t)};
    b.advance(t, std::span<const BlockPose>(&pose, 1));
  }
  const Loads la = a.loads("cylinder/wall", Vec3::Zero()), lb = b.loads("cylinder/wall", Vec3::Zero());
  EXPECT_NEAR(la.total().x(), lb.total().x(), 1e-12 * std::abs(la.total().x()));
  EXPECT_NEAR(la.total().y(), lb.total().y(), 1e-12 * std::abs(la.total().x()));
}

TEST(FlowSimulation, LoadsAboutAnotherPointAndInAnotherFrame) {
  FlowSimulation sim(coarse_moving_cylinder());
  sim.advance(0.5);
  sim.advance(1.0);
  const Vec3 p(0.3, -0.1, 0.0);
  const Loads about_0 = sim.loads("cylinder/wall", Vec3::Zero()), about_p = sim.loads("cylinder/wall", p);
  // M_p = M_0 - p x F.
  EXPECT_NEAR(about_p.moment.z(), (about_0.moment - p.cross(about_0.total())).z(), 1e-12 * about_0.total().norm());
  const mesh::Mat3 R_b0 = Eigen::AngleAxisd(0.5, Vec3::UnitZ()).toRotationMatrix().transpose();
  const Loads in_b = express_in(about_0, R_b0);
  EXPECT_NEAR(in_b.total().norm(), about_0.total().norm(), 1e-15);
  EXPECT_NEAR(in_b.total().x(), std::cos(0.5) * about_0.total().x() + std::sin(0.5) * about_0.total().y(), 1e-15);
  const std::string body[] = {"cylinder/wall", "cylinder/wall"};
  EXPECT_NEAR(sim.loads(body, Vec3::Zero()).total().x(), 2.0 * about_0.total().x(), 1e-15);
}

TEST(FlowSimulation, MisuseIsRefusedWithTheBlockNamed) {
  EXPECT_THROW(FlowSimulation(coarse_moving_cylinder(), {"wing"}), ConfigError);  // no such block
  try {
    FlowSimulation(coarse_moving_cylinder(), {"cylinder"});
    FAIL() << "a block with a prescribed motion was accepted as driven";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("'cylinder' has a prescribed motion"), std::string::npos) << e.what();
  }
  EXPECT_THROW(FlowSimulation(coarse_moving_cylinder(), {"background"}), ConfigError);
  FlowSimulation sim(coarse_moving_cylinder({{"blocks.cylinder.motion.translation.x.amplitude", "0 m"}}), {"cylinder"});
  EXPECT_THROW(sim.advance(0.5), ConfigError);  // the driven block needs a pose
  const BlockPose wrong{0, mesh::RigidPose{}};
  EXPECT_THROW(sim.advance(0.5, std::span<const BlockPose>(&wrong, 1)), ConfigError);
  EXPECT_THROW(sim.loads("cylinder/nothing", Vec3::Zero()), ConfigError);
}

}  // namespace
}  // namespace flapsim::cfd
