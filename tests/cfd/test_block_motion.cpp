// Prescribed block motion (cfd/block_motion): flapping wings and plunging-pitching sections with
// the wing tier's profiles; their angular velocity and acceleration against finite differences of
// the pose, and the case-file errors.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "flapsim/cfd/block_motion.hpp"
#include "flapsim/cfd/flow_case.hpp"
#include "flapsim/core/error.hpp"

namespace flapsim::cfd {
namespace {

using control::Profile;
using control::Sinusoid;
constexpr double kDeg = std::numbers::pi / 180.0;

FlappingMotion robobee_like() {
  FlappingMotion m;
  m.root = Vec3(0.001, -0.002, 0.0005);
  m.stroke_axis = Vec3(0.0, 0.0, 1.0);
  m.hinge_axis = Vec3(1.0, 0.0, 0.0);
  m.flap = Profile(Sinusoid{60 * kDeg, 100.0, 0.3, 5 * kDeg});
  m.pitch = Profile(Sinusoid{45 * kDeg, 100.0, 1.9, 0.0});
  m.deviation = Profile(Sinusoid{8 * kDeg, 200.0, 0.2, 0.0});
  return m;
}

Vec3 vee(const Mat3& w) { return Vec3(w(2, 1), w(0, 2), w(1, 0)); }

TEST(BlockMotion, FlappingAngularVelocityAndAccelerationAreThePosesDerivatives) {
  const BlockMotion motion(robobee_like());
  const double h = 1e-7;
  for (double t : {0.0011, 0.0042, 0.0087}) {
    const Mat3 R = motion.pose(t).rotation;
    const Mat3 R_dot = (motion.pose(t + h).rotation - motion.pose(t - h).rotation) / (2 * h);
    const Vec3 w_fd = vee(R_dot * R.transpose());
    const Vec3 w = motion.angular_velocity(t);
    EXPECT_NEAR((w - w_fd).norm(), 0.0, 1e-6 * w.norm()) << t;
    const Vec3 wd_fd = (motion.angular_velocity(t + 1e-6) - motion.angular_velocity(t - 1e-6)) / 2e-6;
    EXPECT_NEAR((motion.angular_acceleration(t) - wd_fd).norm(), 0.0, 1e-5 * wd_fd.norm()) << t;
  }
}

TEST(BlockMotion, FlappingRotatesAboutTheRootStrokeFirstPitchLast) {
  FlappingMotion m = robobee_like();
  // φ = 90 deg: the hinge (span) axis x turns to y about the stroke axis z; the root stays.
  const auto p = flapping_pose(m, 90 * kDeg, 0.0, 0.0);
  EXPECT_NEAR((p.apply(m.root) - m.root).norm(), 0.0, 1e-15);
  EXPECT_NEAR((p.apply(m.root + Vec3(0.01, 0, 0)) - (m.root + Vec3(0, 0.01, 0))).norm(), 0.0, 1e-15);
  // θ = 90 deg alone: a chord point behind the hinge (-y) turns about the span axis x, to -z.
  const auto q = flapping_pose(m, 0.0, 0.0, 90 * kDeg);
  EXPECT_NEAR((q.apply(m.root + Vec3(0, -0.003, 0)) - (m.root + Vec3(0, 0, -0.003))).norm(), 0.0, 1e-15);
  // Deviation about e_s x e_h = y: lifts the span axis out of the stroke plane.
  const auto d = flapping_pose(m, 0.0, -10 * kDeg, 0.0);
  EXPECT_NEAR((d.apply(m.root + Vec3(0.01, 0, 0)) - m.root).z(), 0.01 * std::sin(10 * kDeg), 1e-15);
  EXPECT_FALSE(BlockMotion(m).is_static());
  EXPECT_TRUE(BlockMotion().is_static());
}

TEST(BlockMotion, PlungePitchTranslatesThePivotAlongTheStrokeAndPitchesAboutIt) {
  PlungePitchMotion s;
  s.pivot = Vec3(0.0, 0.0015, 0.0);
  s.stroke_radius = 0.01;
  s.flap = Profile(Sinusoid{60 * kDeg, 100.0, 0.0, 0.0});
  s.pitch = Profile(Sinusoid{40 * kDeg, 100.0, 0.5 * std::numbers::pi, 0.0});
  const BlockMotion motion(s);
  const double t = 0.0013;
  const auto p = motion.pose(t);
  const double phi = 60 * kDeg * std::sin(2 * std::numbers::pi * 100 * t);
  EXPECT_NEAR((p.apply(s.pivot) - (s.pivot + Vec3(0.01 * phi, 0, 0))).norm(), 0.0, 1e-15);
  const double th = 40 * kDeg * std::cos(2 * std::numbers::pi * 100 * t);
  EXPECT_NEAR(motion.angular_velocity(t).z(), -40 * kDeg * 2 * std::numbers::pi * 100 * std::sin(2 * std::numbers::pi * 100 * t), 1e-9);
  const Vec3 tip = p.apply(s.pivot + Vec3(0, -0.003, 0)) - p.apply(s.pivot);
  EXPECT_NEAR(tip.x(), 0.003 * std::sin(th), 1e-15);
}

TEST(BlockMotion, CaseFilesNameTheirErrors) {
  const std::string flow = std::string(FLAPSIM_SOURCE_DIR) + "/cases/fsi/ellipse_section_flow.yaml";
  auto message = [&](const std::string& motion) {
    try {
      load_flow_case(flow, {{"blocks.wing.motion", motion}});
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message("{type: flapping, flap: {type: sinusoid, amplitude: 1 deg, frequency: 1 Hz}}").find("is 3D"),
            std::string::npos);
  EXPECT_NE(message("{type: plunge-pitch, flap: {type: sinusoid, amplitude: 1 deg, frequency: 1 Hz}}").find("needs 'stroke'"),
            std::string::npos);
  EXPECT_NE(message("{type: plunge-pitch, pitch: {type: sinus, amplitude: 1 deg}}").find("sinus"), std::string::npos);
  const FlowCase c = load_flow_case(
      flow, {{"blocks.wing.motion", "{type: plunge-pitch, stroke: {radius: 10 mm}, flap: {type: sinusoid, "
                                    "amplitude: 60 deg, frequency: 20 Hz}, pitch: {type: fourier, frequency: 20 Hz, "
                                    "a0: 0.1, cos: [0.2], sin: [0.05]}}"}});
  EXPECT_FALSE(c.blocks[0].motion.is_static());
}

}  // namespace
}  // namespace flapsim::cfd
