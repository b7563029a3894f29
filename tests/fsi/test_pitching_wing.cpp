// The wing tier's 3D wing as a body in the flow: its frames against Eq. (2.4) and the wing
// tier's rotation, and the hinge moment wherever the wing is placed. (The wing in a flow:
// test_wing_coupling.cpp.)
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "flapsim/fsi/fsi_case.hpp"
#include "flapsim/fsi/pitching_wing.hpp"
#include "flapsim/wing/pitch_dynamics.hpp"

namespace flapsim::fsi {
namespace {

const std::string kCases = std::string(FLAPSIM_SOURCE_DIR) + "/cases/fsi/";

Mat3 rx(double a) { return Eigen::AngleAxisd(a, Vec3::UnitX()).toRotationMatrix(); }
Mat3 ry(double a) { return Eigen::AngleAxisd(a, Vec3::UnitY()).toRotationMatrix(); }

// ω of a rotation history R(t) from central differences: [ω]× = Ṙ Rᵀ, F0 components.
Vec3 angular_velocity(const std::function<Mat3(double)>& R, double t, double h) {
  const Mat3 W = (R(t + h) - R(t - h)) / (2 * h) * R(t).transpose();
  return 0.5 * Vec3(W(2, 1) - W(1, 2), W(0, 2) - W(2, 0), W(1, 0) - W(0, 1));
}

wing::WingModel mav1_model() {
  return config::load_wing_case(std::string(FLAPSIM_SOURCE_DIR) + "/cases/wing/mav1_passive_p4.yaml").model;
}

TEST(PitchingWing, WingAxesAreTheWingTiersRotationAndTurnAtTheRateOfEq2_4) {
  const wing::WingModel m = mav1_model();
  const WingBody body(m, WingPlacement{});
  const double theta0 = 0.3, theta_dot = 400.0;  // a pitch history θ(t) = θ0 + θ̇ (t - t0)
  for (double t : {0.0, 1.3e-3, 4.1e-3, 7.7e-3}) {
    const control::AngleSample phi = m.flap.evaluate(t);
    const double th = theta0;
    EXPECT_LT((body.wing_axes(t, th) - rx(phi.value) * ry(th)).norm(), 1e-14) << t;  // R_0w = A_x(φ) A_y(θ)
    const auto R = [&](double s) { return body.wing_axes(s, theta0 + theta_dot * (s - t)); };
    const Vec3 omega_w = body.wing_axes(t, th).transpose() * angular_velocity(R, t, 1e-7);
    const Vec3 eq_2_4 = wing::wing_motion(phi, th, theta_dot, 0.0).omega_w;
    EXPECT_LT((omega_w - eq_2_4).norm(), 1e-6 * eq_2_4.norm()) << t;
  }
}

TEST(PitchingWing, HingeMomentIsTheMomentAboutThePitchAxisWhereverTheWingIsPlaced) {
  const wing::WingModel m = mav1_model();
  // The same wing meshed with other axes: stroke about z, span along -x, root elsewhere.
  const WingPlacement p{Vec3(0.01, -0.02, 0.003), Vec3::UnitZ(), -Vec3::UnitX()};
  const WingBody body(m, p), reference(m, WingPlacement{});
  const double t = 3.3e-3, th = -0.7;
  const Mat3 R = body.wing_axes(t, th);
  EXPECT_NEAR(body.hinge_moment(t, th, 2.5e-6 * R.col(1) + 7e-6 * R.col(0) - 3e-6 * R.col(2)), 2.5e-6, 1e-18);
  // The wing axes differ from the default placement's by the fixed rotation B (columns e_s, e_h, e_s × e_h).
  Mat3 B;
  B << p.stroke_axis, p.hinge_axis, p.stroke_axis.cross(p.hinge_axis);
  EXPECT_LT((R - B * reference.wing_axes(t, th)).norm(), 1e-14);
  // The block pivots about the root.
  EXPECT_LT((body.pose(t, th).apply(p.root) - p.root).norm(), 1e-15);
  EXPECT_THROW(WingBody(m, WingPlacement{Vec3::Zero(), Vec3::UnitX(), Vec3(1, 1, 0).normalized()}), ConfigError);
}

}  // namespace
}  // namespace flapsim::fsi
