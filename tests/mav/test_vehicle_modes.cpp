// The vehicle tier's load-study modes (issue 13): separate flap profiles per wing, a uniform
// incoming flow U∞, the clamped (body-fixed) vehicle with its balance reading, and the named
// body and correction sets P6-P13.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "flapsim/config/mav_case.hpp"
#include "flapsim/config/wing_case.hpp"
#include "flapsim/core/constants.hpp"
#include "flapsim/core/error.hpp"
#include "flapsim/mav/body_presets.hpp"
#include "flapsim/mav/flight.hpp"

namespace flapsim::mav {
namespace {

const std::string kCases = std::string(FLAPSIM_SOURCE_DIR) + "/cases/";
const std::string kOpenLoop = kCases + "mav/mav1_open_loop.yaml";
const std::string kClamped = kCases + "mav/mav1_clamped_mixed_frequency.yaml";

std::vector<FlightSample> fly(const config::MavCase& mc) {
  std::vector<FlightSample> out;
  simulate_flight(mc.model, mc.q0, mc.qd0, mc.t_end, mc.steps,
                  [&](const FlightSample& s) { out.push_back(s); });
  return out;
}

std::string error_of(const std::string& file, const std::map<std::string, std::string>& o) {
  try {
    config::load_mav_case(file, o);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

TEST(PerWingFlap, EqualLeftAndRightProfilesFlyAsTheSharedOne) {
  const config::MavCase shared = config::load_mav_case(kOpenLoop, {{"time.end", "20 ms"}});
  std::ifstream in(kOpenLoop);
  std::stringstream text;
  text << in.rdbuf();
  std::string t = text.str();
  const std::string one = "kinematics:\n  flap:\n    type: sinusoid\n    amplitude: 60 deg\n"
                          "    frequency: 100 Hz\n    bias: 0 deg\n";
  const std::string flap = "    flap: {type: sinusoid, amplitude: 60 deg, frequency: 100 Hz, bias: 0 deg}\n";
  ASSERT_NE(t.find(one), std::string::npos);
  t.replace(t.find(one), one.size(), "kinematics:\n  left:\n" + flap + "  right:\n" + flap);
  const std::string file = std::filesystem::temp_directory_path() / "flapsim_split_flap.yaml";
  std::ofstream(file) << t;
  const config::MavCase split = config::load_mav_case(file, {{"time.end", "20 ms"}});
  std::filesystem::remove(file);
  const auto a = fly(shared), b = fly(split);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(a.back().q, b.back().q);  // bit for bit: the same equations
  EXPECT_EQ(flap_frequency(split.model), 100.0);
}

TEST(PerWingFlap, MixedFrequenciesRepeatAtTheirCommonPeriodAndRollTheVehicle) {
  const config::MavCase mc = config::load_mav_case(kClamped);
  EXPECT_DOUBLE_EQ(flap_frequency(mc.model), 50.0);
  EXPECT_NEAR(mc.t_end, 4 / 50.0, 1e-12);  // time.cycles counts the common period
  const auto s = fly(mc);
  // Each wing follows its own profile (φ_1 = -φ̂_1 at 100 Hz, φ_2 = +φ̂_2 at 50 Hz).
  for (const FlightSample& x : s) {
    EXPECT_NEAR(x.q[kPhi1], -mc.model.flap[0].evaluate(x.t).value, 1e-12);
    EXPECT_NEAR(x.q[kPhi2], mc.model.flap[1].evaluate(x.t).value, 1e-12);
  }
  // The faster (left, y_b < 0) wing lifts more: the balance holds a rolling moment about z_b
  // (r × f with r_y < 0 and f_x > 0 gives τ_z > 0 on the body; the clamp's is opposite).
  double roll = 0;
  for (const FlightSample& x : s) roll += x.clamp_moment_b.z();
  EXPECT_LT(roll / static_cast<double>(s.size()), -1e-8);
  // Another frequency pair without a common period below 64 cycles is not periodic.
  FlightModel m = mc.model;
  m.flap[1] = control::Profile(control::Sinusoid{1.0, 100.0 * std::sqrt(2.0), 0, 0});
  EXPECT_EQ(flap_frequency(m), 0.0);
}

TEST(PerWingFlap, FlapAndLeftRightTogetherAndAControllerOnSplitFlapsAreErrors) {
  EXPECT_NE(error_of(kClamped, {{"kinematics.flap.type", "sinusoid"}})
                .find("give either flap (both wings) or left.flap and right.flap"),
            std::string::npos);
  EXPECT_NE(error_of(kClamped, {{"clamped", "false"}, {"control.sampling_period", "1 ms"}})
                .find("control needs one kinematics.flap for both wings"),
            std::string::npos);
}

// Galilean invariance: a vehicle moving at V through air at rest has the loads of the same
// vehicle at rest in a flow of -V (the QS wings, the Morison body, and both together).
TEST(IncomingFlow, LoadsDependOnlyOnTheVelocityRelativeToTheAir) {
  const config::MavCase mc = config::load_mav_case(kOpenLoop);
  const Vec3 V(0.3, -0.7, 0.4);
  FullState s;
  s.q.setZero();
  s.qd.setZero();
  s.q << 0.01, 0.02, -0.01, 0.2, 0.3, -0.1, 0.5, 0.2, -0.4, -0.3;
  s.qd << 0, 0, 0, 1.0, -2.0, 0.5, 300, 40, -250, -30;
  s.chart = euler_chart(s.q.segment<3>(kPhiB), s.qd.segment<3>(kPhiB));
  FullState moving = s;
  moving.qd.head<3>() = V;
  FlightModel still_air = mc.model, wind = mc.model;
  wind.aero.freestream_0 = -V;
  const auto loads = [&](const FlightModel& m, const FullState& x) {
    return loads_at(m, x, kinematics(m.vehicle, x.q, x.qd, x.chart), 0.013).loads;
  };
  const ExternalLoads a = loads(still_air, moving), b = loads(wind, s);
  const double scale = a.f_wing_0[0].norm() + a.f_body_0.norm();
  ASSERT_GT(a.f_body_0.norm(), 0.0);
  for (int i = 0; i < 2; ++i) {
    EXPECT_LT((a.f_wing_0[i] - b.f_wing_0[i]).norm(), 1e-12 * scale);
    EXPECT_LT((a.tau_wing_i[i] - b.tau_wing_i[i]).norm(), 1e-12 * scale * 0.01);
  }
  EXPECT_LT((a.f_body_0 - b.f_body_0).norm(), 1e-12 * scale);
  EXPECT_LT((a.tau_body_b - b.tau_body_b).norm(), 1e-12 * scale * 0.01);
}

// A body at rest, wings still, in a flow U across it: the Morison drag (3.50) of a cylinder,
// F = ½ ρ C_d U² d_e l_b along the flow.
TEST(IncomingFlow, BodyAtRestInACrossFlowFeelsTheCylinderDrag) {
  const double U = 0.8;
  config::MavCase mc = config::load_mav_case(
      kOpenLoop, {{"fluid.velocity", "[0 m/s, 0 m/s, 0.8 m/s]"}, {"aero.body.induced_flow", "none"}});
  mc.model.aero.wings_enabled = false;
  FullState s;
  s.q.setZero();
  s.qd.setZero();
  s.chart = euler_chart(Vec3::Zero(), Vec3::Zero());
  const FlightModel& m = mc.model;
  const ExternalLoads L = loads_at(m, s, kinematics(m.vehicle, s.q, s.qd, s.chart), 0.0).loads;
  const BodyAero& b = m.aero.body;
  const double F = 0.5 * m.aero.density * b.C_d * U * U * b.diameter * b.length;
  EXPECT_NEAR(L.f_body_0.z(), F, 1e-12 * F);  // z_b = z0 at zero attitude: drag along the flow
  EXPECT_NEAR(L.f_body_0.x(), 0.0, 1e-15);
  // The wing tier has no incoming flow: the key is an error there, not ignored.
  try {
    config::load_wing_case(kCases + "wing/mav1_passive_p4.yaml", {{"fluid.velocity", "[1 m/s, 0 m/s, 0 m/s]"}});
    ADD_FAILURE();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("vehicle-case (flapsim mav) setting"), std::string::npos);
  }
}

// Newton on the whole vehicle: over a clamped run, the clamp's impulse plus the loads' and
// gravity's equals the change of the vehicle's linear momentum (the wings' inertial loads
// included), and the body never moves.
TEST(Clamped, ClampReactionClosesTheMomentumBalanceAndTheBodyStaysPut) {
  config::MavCase mc = config::load_mav_case(kClamped, {{"time.cycles", "1"}});
  mc.steps.output_dt = 0;  // every step, for the trapezoidal impulse
  const auto s = fly(mc);
  const MavModel& v = mc.model.vehicle;
  const double mass = v.body.mass + v.wings[0].mass + v.wings[1].mass;
  Vec3 impulse = Vec3::Zero();
  double peak = 0;
  for (std::size_t n = 1; n < s.size(); ++n) {
    const auto force = [&](const FlightSample& x) {
      const ExternalLoads& L = x.total;
      return Vec3(x.clamp_force_0 + L.f_wing_0[0] + L.f_wing_0[1] + L.f_body_0 +
                  Vec3(-mass * v.gravity, 0, 0));
    };
    impulse += 0.5 * (s[n].t - s[n - 1].t) * (force(s[n]) + force(s[n - 1]));
    peak = std::max(peak, s[n].clamp_force_0.norm());
    EXPECT_EQ(s[n].q.head<6>(), s[0].q.head<6>());
  }
  const Vec3 dp = s.back().momenta.linear - s.front().momenta.linear;
  const double T = s.back().t - s.front().t;
  EXPECT_LT((impulse - dp).norm(), 1e-4 * peak * T) << impulse.transpose() << " vs " << dp.transpose();
  EXPECT_GT(peak, 1e-4);  // the balance carries about a weight and the wings' inertia
}

// A tilted stroke plane turns the wings' loads with it. With the body clamped, no gravity and no
// body aerodynamics nothing else tells the root frame F_r from F_b, so turning both roots by β
// about y_b (stroke axis [cos β, 0, sin β]) leaves the wing pitch as it was and turns the clamp
// force by β: F_b = R_rbᵀ F_r. Checks the root frame through the kinematics, the QS strip
// velocities and the added mass together (the MuJoCo reference checks the inertia alone).
TEST(TiltedRoots, StrokePlaneTiltTurnsTheClampForceAndKeepsThePitch) {
  config::MavCase level = config::load_mav_case(kClamped, {{"time.cycles", "1"}, {"gravity", "0"}});
  level.model.aero.body.enabled = false;
  config::MavCase tilted = level;
  const double beta = 25 * constants::pi / 180;
  const Mat3 R_rb = mav::root_frame(Vec3(std::cos(beta), 0, std::sin(beta)), Vec3::UnitY(), false);
  tilted.model.vehicle.wings[1].R_rb = R_rb;
  tilted.model.vehicle.wings[0].R_rb = mirrored(tilted.model.vehicle.wings[1]).R_rb;
  EXPECT_TRUE(tilted.model.vehicle.wings[0].R_rb.isApprox(R_rb, 1e-15));  // M R_y M = R_y
  const auto a = fly(level), b = fly(tilted);
  ASSERT_EQ(a.size(), b.size());
  double peak = 0, force_err = 0, pitch_err = 0;
  for (std::size_t n = 0; n < a.size(); ++n) {
    peak = std::max(peak, a[n].clamp_force_0.norm());
    force_err = std::max(force_err, (b[n].clamp_force_0 - R_rb.transpose() * a[n].clamp_force_0).norm());
    for (int k : {kTheta1, kTheta2}) pitch_err = std::max(pitch_err, std::abs(b[n].q[k] - a[n].q[k]));
  }
  std::printf("  tilted 25 deg: clamp force %.2e of its peak %.3g N, pitch %.2e rad\n",
              force_err / peak, peak, pitch_err);
  EXPECT_GT(peak, 1e-4);
  EXPECT_LT(force_err, 1e-10 * peak);
  EXPECT_LT(pitch_err, 1e-10);
  // And the force did turn: the level run's is not the tilted one's.
  double turned = 0;
  for (std::size_t n = 0; n < a.size(); ++n)
    turned = std::max(turned, (b[n].clamp_force_0 - a[n].clamp_force_0).norm());
  EXPECT_GT(turned, 0.1 * peak);
}

TEST(Clamped, AMovingOrGroundedOrReducedClampedVehicleIsAnError) {
  EXPECT_NE(error_of(kClamped, {{"initial.velocity", "[0 m/s, 1 m/s, 0 m/s]"}}).find("a clamped body is at rest"),
            std::string::npos);
  EXPECT_NE(error_of(kClamped, {{"dynamics.model", "massless-wing"}}).find("full model's wing rows"),
            std::string::npos);
  EXPECT_NE(error_of(kClamped, {{"attitude", "quaternion"}}).find("Euler or dual Euler"), std::string::npos);
}

// Tables 3.1, 3.3 and 3.4 (spec/cases.md §2).
TEST(NamedSets, BodyAndCorrectionSetsHoldTheTablesValues) {
  const double pi = constants::pi;
  struct Row { const char* name; double r_c, phase, theta_c; };
  for (const Row& r : {Row{"P6", 1.13e-3, 0.25 * pi, 0.995}, Row{"P7", 1.25e-3, 0.25 * pi, 0.995},
                       Row{"P8", 1.13e-3, 0.0, 0.0}, Row{"P9", 1.25e-3, 0.0, 0.0},
                       Row{"P10", 1.25e-3, 0.15 * pi, 0.704}}) {
    SCOPED_TRACE(r.name);
    const BodyQsPreset& p = body_qs_preset(r.name);
    EXPECT_EQ(p.diameter, 3e-3);
    EXPECT_EQ(p.C_d, 1.0);
    EXPECT_EQ(p.C_a, 1.0);
    ASSERT_TRUE(p.induced);
    EXPECT_DOUBLE_EQ(p.induced->r_c, r.r_c);
    EXPECT_EQ(p.induced->c_loc, 1.8);
    EXPECT_DOUBLE_EQ(p.induced->phase_lag, r.phase);
    EXPECT_DOUBLE_EQ(p.induced->theta_c, r.theta_c);
  }
  const BodyQsPreset& p12 = body_qs_preset("P12");
  EXPECT_EQ(p12.diameter, 1.6e-3);
  EXPECT_EQ(p12.C_d, 2.0);
  EXPECT_EQ(p12.C_a, 2.5);
  EXPECT_FALSE(p12.induced);
  const CorrectionPreset& p13 = correction_preset("P13");
  EXPECT_EQ(p13.alpha_v, 1.3);
  EXPECT_EQ(p13.alpha_a, 0.63);
  EXPECT_EQ(p13.hinge_limit.theta_limit, 0.55);
  EXPECT_DOUBLE_EQ(p13.hinge_limit.k_c, 10e-6);
  EXPECT_DOUBLE_EQ(p13.hinge_limit.c_c, 0.01e-6);
  EXPECT_EQ(p13.leg_stiffness, 1.0);
  EXPECT_THROW(body_qs_preset("P11"), ConfigError);  // a wing set
  // A case's keys refine a set; `induced_flow: none` drops its induced flow.
  const config::MavCase mc = config::load_mav_case(
      kOpenLoop, {{"aero.body.preset", "P10"}, {"aero.body.induced_flow.r_c", "2 mm"}});
  EXPECT_DOUBLE_EQ(mc.model.aero.body.induced->r_c, 2e-3);
  EXPECT_DOUBLE_EQ(mc.model.aero.body.induced->theta_c, 0.704);
  EXPECT_NE(error_of(kOpenLoop, {{"aero.body.preset", "P99"}}).find("'P99' is not one of"), std::string::npos);
  EXPECT_NE(error_of(kOpenLoop, {{"corrections", "P12"}}).find("corrections: 'P12' is not one of"),
            std::string::npos);
}

}  // namespace
}  // namespace flapsim::mav

namespace flapsim::mav {
namespace {

// The adaptive scheme on the dual Euler sets: it starts again after each switch of sets, so an
// error-controlled flight passes pitch 45 deg (a switch) and 90 deg (where one Euler set alone
// fails) and agrees with RK4 at a quarter of the default step.
TEST(AdaptiveFlight, DormandPrinceRestartsAtTheEulerSetSwitchesAndMatchesFineRk4) {
  const std::map<std::string, std::string> o = {{"time.end", "0.3 s"}};
  config::MavCase rk = config::load_mav_case(kOpenLoop, o);
  rk.steps.dt = 2.5e-6;
  config::MavCase dp = config::load_mav_case(
      kOpenLoop, {{"time.end", "0.3 s"}, {"time.integrator", "dopri5"}, {"time.rtol", "1e-10"},
                  {"time.atol", "1e-12"}});
  ASSERT_EQ(dp.model.attitude, Attitude::kDualEuler);
  const auto a = fly(rk), b = fly(dp);
  ASSERT_EQ(a.size(), b.size());
  double max_pitch = 0, err = 0;
  for (std::size_t n = 0; n < a.size(); ++n) {
    max_pitch = std::max(max_pitch, std::abs(a[n].q[kThetaB]));
    err = std::max(err, (a[n].q.head<3>() - b[n].q.head<3>()).norm());
    // The attitude through the rotation (the Euler angles wrap).
    const Mat3 Ra = euler_chart(a[n].q.segment<3>(kPhiB), Vec3::Zero()).R_b;
    const Mat3 Rb = euler_chart(b[n].q.segment<3>(kPhiB), Vec3::Zero()).R_b;
    EXPECT_LT((Ra - Rb).norm(), 1e-6) << "t = " << a[n].t;
  }
  EXPECT_GT(max_pitch, constants::pi / 4);  // the sets switched at least once
  EXPECT_LT(err, 1e-8);                     // [m]
  // One Euler set alone stops at its singularity.
  config::MavCase single = config::load_mav_case(
      kOpenLoop, {{"time.end", "0.4 s"}, {"time.integrator", "dopri5"}, {"attitude", "euler"}});
  EXPECT_THROW(fly(single), SimulationError);
}

}  // namespace
}  // namespace flapsim::mav
