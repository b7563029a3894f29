// Vehicle free flight with QS loads: the single-wing tier as a limit, added-mass coupling under
// water, and the shipped vehicle cases.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <filesystem>

#include "flapsim/config/mav_case.hpp"
#include "flapsim/config/wing_case.hpp"
#include "flapsim/config/vehicle_file.hpp"
#include "flapsim/core/constants.hpp"
#include "flapsim/core/error.hpp"
#include "flapsim/mav/flight.hpp"
#include "flapsim/wing/simulate.hpp"

namespace flapsim::mav {
namespace {

constexpr double pi = constants::pi;
const std::string kCases = std::string(FLAPSIM_SOURCE_DIR) + "/cases/";

// The vehicle of the underwater case with its body made 1e9 times heavier and without gravity:
// the wings then flap about a fixed root, which is the single-wing problem of Chapter 2.
TEST(Flight, HeavyBodyLimitReproducesTheSingleWingTier) {
  config::MavCase mc = config::load_mav_case(
      kCases + "mav/mav2_underwater_test1.yaml",
      {{"kinematics.flap.bias", "0"}, {"kinematics.flap.drift_rate", "0"},
       {"kinematics.flap.amplitude", "0.4436 rad"}, {"gravity", "0"}, {"time.end", "0.2 s"},
       {"aero.body.model", "none"}, {"aero.wing.alpha_v", "1"}, {"aero.wing.alpha_a", "1"},
       {"aero.wing.elements", "50"}, {"aero.buoyancy.volume", "1 mm^3"}});
  mc.model.aero.buoyancy = false;
  mc.model.bending.kind = wing::HingeLimit::Kind::kNone;
  mc.model.vehicle.body.mass *= 1e9;
  mc.model.vehicle.body.inertia *= 1e9;
  std::vector<double> theta_mav;
  double mirror = 0;  // the left wing is evaluated through the mirror: θ_1 must equal θ_2
  simulate_flight(mc.model, mc.q0, mc.qd0, mc.t_end, mc.steps, [&](const FlightSample& s) {
    theta_mav.push_back(s.q[kTheta2]);
    mirror = std::max(mirror, std::abs(s.q[kTheta1] - s.q[kTheta2]));
  });
  EXPECT_LT(mirror, 1e-9);

  // The same right wing in the single-wing tier: inertia moved to the root (parallel axis).
  const WingParams& w = mc.model.vehicle.wings[1];
  const double xc = w.com_i.x(), yc = w.com_i.y();
  wing::WingModel single;
  single.planform = aero::Planform::analytic(aero::Planform::Shape::kBio, 15.4e-3, 5.7e-3, 0.64e-3, 1.23);
  single.elements = aero::make_blade_elements(single.planform, 50);
  single.qs = mc.model.aero.wing_qs;
  single.inertia = {w.inertia(0, 0) + w.mass * yc * yc, w.inertia(1, 1) + w.mass * xc * xc,
                    w.inertia(2, 2) + w.mass * (xc * xc + yc * yc),
                    w.inertia(0, 1) - w.mass * xc * yc, {}, 0, 0};
  single.hinge.stiffness = w.hinge_stiffness;
  single.flap = mc.model.flap[0];
  wing::RunSettings rs;
  rs.t_end = mc.t_end;
  rs.steps = mc.steps;
  std::vector<double> theta_wing;
  wing::simulate(single, rs, [&](const wing::WingSample& s) { theta_wing.push_back(s.theta.value); });
  ASSERT_EQ(theta_wing.size(), theta_mav.size());
  double worst = 0, amp = 0;
  for (std::size_t n = 0; n < theta_wing.size(); ++n) {
    worst = std::max(worst, std::abs(theta_wing[n] - theta_mav[n]));
    amp = std::max(amp, std::abs(theta_wing[n]));
  }
  EXPECT_GT(amp, 0.3);
  EXPECT_LT(worst, 1e-6 * amp);
}

TEST(Flight, UnderWaterLaggedAddedMassDivergesAndStrongCouplingDoesNot) {
  const std::string file = kCases + "mav/mav2_underwater_test1.yaml";
  const config::MavCase strong = config::load_mav_case(file, {{"time.end", "0.3 s"}});
  const config::MavCase lagged =
      config::load_mav_case(file, {{"time.end", "0.3 s"}, {"aero.added_mass", "lagged"}});
  EXPECT_THROW(simulate_flight(lagged.model, lagged.q0, lagged.qd0, lagged.t_end, lagged.steps, {}),
               SimulationError);
  double max_speed = 0;
  simulate_flight(strong.model, strong.q0, strong.qd0, strong.t_end, strong.steps,
                  [&](const FlightSample& s) { max_speed = std::max(max_speed, s.qd.head<3>().norm()); });
  EXPECT_LT(max_speed, 0.5);  // m/s: a 70 mg vehicle in water moves slowly
  EXPECT_GT(max_speed, 1e-3);
}

TEST(Flight, EveryShippedVehicleCaseLoadsAndRunsBriefly) {
  int count = 0;
  for (const auto& e : std::filesystem::directory_iterator(kCases + "mav")) {
    if (e.path().extension() != ".yaml") continue;
    SCOPED_TRACE(e.path().string());
    const config::MavCase full = config::load_mav_case(e.path().string());
    const double two_cycles = 2.0 / flap_frequency(full.model);
    const bool by_cycles = full.resolved.values["time"].contains("cycles");
    const config::MavCase mc = config::load_mav_case(
        e.path().string(), {{by_cycles ? "time.cycles" : "time.end", by_cycles ? "2" : std::to_string(two_cycles)}});
    EXPECT_TRUE(full.warnings.empty());
    int samples = 0;
    simulate_flight(mc.model, mc.q0, mc.qd0, mc.t_end, mc.steps, [&](const FlightSample& s) {
      EXPECT_TRUE(s.q.allFinite());
      ++samples;
    });
    // The time-averaged model writes one sample per period (both ends included).
    EXPECT_GT(samples, mc.model.reduction == Reduction::kTimeAveraged ? 2 : 10);
    ++count;
  }
  EXPECT_GE(count, 4);
}

}  // namespace
}  // namespace flapsim::mav

namespace flapsim::mav {
namespace {

TEST(Flight, AddedMassMatrixIsTheGeneralizedForceOfTheReportedAddedMassLoads) {
  const config::MavCase mc = config::load_mav_case(kCases + "mav/mav2_underwater_test1.yaml");
  Vec10 q, qd, qdd;
  q << 0.01, 0.002, -0.003, 0.1, 0.4, -0.2, -0.3, 0.5, 0.25, 0.45;
  qd << 0.05, 0.01, -0.02, 1, -2, 0.5, 30, -80, -30, -70;
  qdd << 2, -1, 3, 50, -30, 20, 4000, 9000, -4000, 7000;
  const Kinematics k = kinematics(mc.model.vehicle, q, qd);
  const FlightLoads L = flight_loads(mc.model.vehicle, mc.model.aero, k, qd, {&mc.model.flap, 13}, 0.1);
  const Vec10 p = generalized_forces(k, L.total(qdd)) - generalized_forces(k, L.loads);
  const Vec10 expected = -L.added_mass * qdd;
  EXPECT_LT((p - expected).norm(), 1e-12 * expected.norm());
  // With α_a = 1 and C_nc = 1 the added mass is a symmetric positive semi-definite matrix.
  FlightAero a = mc.model.aero;
  a.alpha_a = 1;
  a.wing_qs.coefficients.C_nc = 1;
  const Mat10 Ma = flight_loads(mc.model.vehicle, a, k, qd, {&mc.model.flap, 13}, 0.1).added_mass;
  EXPECT_LT((Ma - Ma.transpose()).norm(), 1e-12 * Ma.norm());
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Mat10>(Ma).eigenvalues().minCoeff(), -1e-12 * Ma.norm());
}

}  // namespace
}  // namespace flapsim::mav

namespace flapsim::mav {
namespace {

// MAV II without aerodynamics, at rest with the wings at full flapping speed: it tumbles nose
// down through pitch -π/2 at t ≈ 0.036 s (spec/dynamics.md §4, from an independent reference).
std::vector<FlightSample> tumble(Attitude attitude, double t_end) {
  FlightModel fm;
  fm.vehicle = config::vehicle_preset("MAV_II").model;
  fm.aero.wings_enabled = false;
  fm.flap.fill(control::Profile(control::Sinusoid{pi / 3, 100, 0, 0}));
  fm.attitude = attitude;
  integrate::StepSettings st;
  st.dt = 1e-6;
  st.output_dt = 1e-4;
  std::vector<FlightSample> out;
  simulate_flight(fm, Vec10::Zero(), Vec10::Zero(), t_end, st,
                  [&](const FlightSample& s) { out.push_back(s); });
  return out;
}

Mat3 attitude_of(const FlightSample& s) {
  return euler_chart(s.q.segment<3>(kPhiB), Vec3::Zero()).R_b;
}

TEST(Attitude, DualEulerAndQuaternionAgreeThroughPitchMinusHalfPi) {
  const auto dual = tumble(Attitude::kDualEuler, 0.05);
  const auto quat = tumble(Attitude::kQuaternion, 0.05);
  ASSERT_EQ(dual.size(), quat.size());
  double worst_R = 0, worst_x = 0, min_pitch = 0, t_cross = -1;
  for (std::size_t n = 0; n < dual.size(); ++n) {
    worst_R = std::max(worst_R, (attitude_of(dual[n]) - attitude_of(quat[n])).norm());
    worst_x = std::max(worst_x, (dual[n].q.head<3>() - quat[n].q.head<3>()).norm());
    // The body axis x_b tilts past horizontal: x0 component of x_b = cos θ_b cos ψ_b turns < 0.
    const double up = attitude_of(quat[n]).row(0).x();
    if (t_cross < 0 && up < 0) t_cross = quat[n].t;
    min_pitch = std::min(min_pitch, quat[n].q[kThetaB]);
  }
  EXPECT_LT(worst_R, 1e-8);
  EXPECT_LT(worst_x, 1e-8);
  EXPECT_NEAR(t_cross, 0.036, 0.002);
  EXPECT_LT(min_pitch, -1.5);
}

TEST(Attitude, SingleEulerSetAgreesAwayFromTheSingularity) {
  const auto euler = tumble(Attitude::kEuler, 0.02);
  const auto quat = tumble(Attitude::kQuaternion, 0.02);
  double worst = 0;
  for (std::size_t n = 0; n < euler.size(); ++n)
    if (std::abs(quat[n].q[kThetaB]) < 1.2) worst = std::max(worst, (attitude_of(euler[n]) - attitude_of(quat[n])).norm());
  EXPECT_LT(worst, 1e-8);
}

// The extrapolated-load RK4 (3.43) across dual-Euler chart switches (issue 13, defect 2): the
// load samples hold M_a in the chart's coordinates, so samples from before a switch must not be
// extrapolated after it. A tumbling underwater flight through |θ_b| = 45° (three axes) is the
// same motion in one Euler set and in the dual set: with RK4 the two agree to 1.2e-10 rad;
// with the stale samples extrapolated they differed by 9.1e-3 rad.
TEST(Attitude, ExtrapolatedLoadsDoNotCrossAChartSwitch) {
  const auto fly = [](const std::string& attitude, const std::string& integrator) {
    const config::MavCase mc = config::load_mav_case(
        kCases + "mav/mav2_underwater_test1.yaml",
        {{"attitude", attitude}, {"time.integrator", integrator}, {"time.end", "0.05 s"},
         {"initial.attitude", "[10 deg, 40 deg, 20 deg]"}, {"initial.attitude_rate", "[5 rad/s, 30 rad/s, 10 rad/s]"}});
    std::vector<FlightSample> out;
    simulate_flight(mc.model, mc.q0, mc.qd0, mc.t_end, mc.steps, [&](const FlightSample& s) { out.push_back(s); });
    return out;
  };
  const auto one_set = fly("euler", "extrapolated-rk4"), dual = fly("dual-euler", "extrapolated-rk4");
  const auto one_set_rk4 = fly("euler", "rk4");
  ASSERT_EQ(one_set.size(), dual.size());
  double charts = 0.0, extrapolation = 0.0, max_pitch = 0.0;
  for (std::size_t n = 0; n < dual.size(); ++n) {
    charts = std::max(charts, (attitude_of(one_set[n]) - attitude_of(dual[n])).norm());
    extrapolation = std::max(extrapolation, (attitude_of(one_set[n]) - attitude_of(one_set_rk4[n])).norm());
    max_pitch = std::max(max_pitch, std::abs(dual[n].q[kThetaB]));
  }
  std::printf("extrapolated RK4: one Euler set - dual set %.3g; extrapolated - plain RK4 %.3g (Frobenius of R_b)\n",
              charts, extrapolation);
  EXPECT_GT(max_pitch, 0.9);  // well past the 45° switch, and back
  // After a switch the extrapolation restarts at low order for a few steps: the two charts then
  // differ by about the extrapolation's own error, not by the stale samples' 9e-3.
  EXPECT_LT(charts, 3.0 * extrapolation);
  EXPECT_LT(charts, 2e-4);
}

TEST(Attitude, DualEulerSwitchReproducesEquations331To334) {
  // Angles of the second set from the first by the dissertation's relations (spec §2.8) equal
  // those read off the rotation matrix, R(Θ') = R_b R_y(π/2)ᵀ.
  for (const Vec3& Th : {Vec3(0.3, 1.1, -0.4), Vec3(-1.2, -0.9, 0.7), Vec3(2.0, 0.2, 1.4)}) {
    const double ph = Th[0], th = Th[1], ps = Th[2];
    const double th_p = std::asin(-std::cos(th) * std::cos(ps));                       // (3.31)
    const double ps_p = std::atan2(std::cos(th) * std::sin(ps) / std::cos(th_p),
                                   std::sin(th) / std::cos(th_p));
    const double dphi = std::atan2(-std::sin(ps) / std::cos(th_p), std::cos(ps) * std::cos(ps_p));  // (3.34)
    const double ph_p = ph + dphi;                                                      // (3.32)
    const Mat3 R_b = euler_chart(Th, Vec3::Zero()).R_b;
    const Vec3 from_matrix = euler_angles(R_b * rot_y(pi / 2).transpose());
    EXPECT_NEAR(std::remainder(from_matrix[0] - ph_p, 2 * pi), 0.0, 1e-12);
    EXPECT_NEAR(from_matrix[1], th_p, 1e-12);
    EXPECT_NEAR(std::remainder(from_matrix[2] - ps_p, 2 * pi), 0.0, 1e-12);
  }
}

}  // namespace
}  // namespace flapsim::mav

namespace flapsim::mav {
namespace {

TEST(Control, PitchControllerConfinesPitchAndReducesDriftComparedWithOpenLoop) {
  // Sec. 3.8.1: P-only control of body pitch through the stroke bias.
  double open_pitch = 0, open_drift = 0, closed_pitch = 0, closed_drift = 0;
  const auto run = [](const std::string& file, double& pitch, double& drift) {
    const config::MavCase mc = config::load_mav_case(kCases + "mav/" + file, {{"time.end", "0.15 s"}});
    simulate_flight(mc.model, mc.q0, mc.qd0, mc.t_end, mc.steps, [&](const FlightSample& s) {
      pitch = std::max(pitch, std::abs(s.q[kThetaB]));
      drift = std::max(drift, std::abs(s.q[kZb]));
    });
  };
  run("mav1_open_loop.yaml", open_pitch, open_drift);
  run("mav1_pitch_control.yaml", closed_pitch, closed_drift);
  EXPECT_LT(closed_pitch, 0.3 * open_pitch);
  EXPECT_LT(closed_drift, 0.3 * open_drift);
  EXPECT_GT(open_pitch, 0.5);
}

TEST(Control, IntegralTermSumsTheErrorOverTheSamplingPeriods) {
  // (3.45): the I term acts on ∫ e dt, accumulated at each update as e(t_k) (t_k - t_{k-1}).
  // A constant error gives the exact integral; a ramp e = r t the right-endpoint sum
  // r T² n(n+1)/2, which differs from r t²/2 by r T t / 2 (issue 13: the I term had no check).
  control::FlapControllerParams p;
  p.amplitude = 1.0;
  p.bias = 0.1;
  p.frequency = 100;
  p.sampling_period = 1e-3;
  p.bias_gains[0].I << 0, 0, 0, 0, 3.0, 0;       // on θ_b
  p.amplitude_gains[1].I << 0, 0, -2.0, 0, 0, 0;  // on z_b
  control::FlapController c(p);
  const control::Vec6 qd = control::Vec6::Zero();
  control::Vec6 q = control::Vec6::Zero();
  q[4] = 0.05;
  for (int n = 0; n <= 20; ++n) {
    ASSERT_TRUE(c.update(n * p.sampling_period, q, qd));
    EXPECT_NEAR(c.bias(0), 0.1 + 3.0 * 0.05 * n * p.sampling_period, 1e-14) << n;
    EXPECT_NEAR(c.amplitude(1), 1.0, 1e-15);
  }
  control::FlapController ramp(p);
  const double r = 4.0, T = p.sampling_period;  // z_b error growing at r m/s
  for (int n = 0; n <= 20; ++n) {
    q = control::Vec6::Zero();
    q[2] = r * n * T;
    ASSERT_TRUE(ramp.update(n * T, q, qd));
    EXPECT_NEAR(ramp.amplitude(1), 1.0 - 2.0 * r * T * T * n * (n + 1) / 2.0, 1e-14) << n;
  }
}

TEST(Control, CommandIsSmoothAcrossUpdatesAndFollowsThePidLaw) {
  control::FlapControllerParams p;
  p.amplitude = 1.0;
  p.bias = 0.1;
  p.frequency = 100;
  p.sampling_period = 1e-3;
  p.bias_gains[0].P << 0, 0, 0, 0, -5, 0;
  p.amplitude_gains[1].D << 2, 0, 0, 0, 0, 0;
  control::FlapController c(p);
  control::Vec6 q = control::Vec6::Zero(), qd = control::Vec6::Zero();
  q[4] = 0.02;
  qd[0] = 0.3;
  ASSERT_TRUE(c.update(0.0, q, qd));
  EXPECT_FALSE(c.update(0.5e-3, q, qd));  // not yet due
  EXPECT_NEAR(c.bias(0), 0.1 - 5 * 0.02, 1e-15);
  EXPECT_NEAR(c.amplitude(1), 1.0 + 2 * 0.3, 1e-15);
  EXPECT_NEAR(c.bias(1), 0.1, 1e-15);
  // Rate and acceleration of the command equal finite differences (C² transition).
  for (double t : {0.2e-3, 0.5e-3, 0.9e-3}) {
    const double h = 1e-8;
    const auto a = c.command(0, t), m = c.command(0, t - h), pl = c.command(0, t + h);
    EXPECT_NEAR(a.rate, (pl.value - m.value) / (2 * h), 1e-5 * (1 + std::abs(a.rate)));
    EXPECT_NEAR(a.accel, (pl.rate - m.rate) / (2 * h), 1e-4 * (1 + std::abs(a.accel)));
  }
}

}  // namespace
}  // namespace flapsim::mav

namespace flapsim::mav {
namespace {

TEST(Ground, VehicleDroppedOnItsLegsOscillatesAboutTheStaticDeflection) {
  // At rest on two leg springs, released: x_b oscillates between 0 and -2δ, δ = m g / (2 k).
  const config::MavCase mc = config::load_mav_case(
      kCases + "mav/mav2_jump.yaml",
      {{"aero.model", "none"}, {"kinematics.flap.amplitude", "0"}, {"time.end", "0.1 s"}});
  double lowest = 0;
  simulate_flight(mc.model, mc.q0, mc.qd0, mc.t_end, mc.steps,
                  [&](const FlightSample& s) { lowest = std::min(lowest, s.q[kXb]); });
  const MavModel& v = mc.model.vehicle;
  const double m = v.body.mass + v.wings[0].mass + v.wings[1].mass;
  const double delta = m * v.gravity / (2 * mc.model.ground->stiffness);
  EXPECT_NEAR(lowest, -2 * delta, 0.02 * delta);
}

TEST(Ground, GroundPushesOnlyLegsBelowTheirInitialHeight) {
  GroundContact g{2.0, {Vec3(-5e-3, 0, 3e-3), Vec3(-5e-3, 0, -3e-3)}, {-5e-3, -5e-3}};
  const auto [f0, t0] = ground_loads(g, Vec3(1e-3, 0, 0), Mat3::Identity());  // lifted: no force
  EXPECT_EQ(f0.norm(), 0.0);
  const auto [f1, t1] = ground_loads(g, Vec3(-1e-3, 0, 0), Mat3::Identity());
  EXPECT_NEAR(f1.x(), 2 * 2.0 * 1e-3, 1e-15);  // both legs 1 mm in
  EXPECT_NEAR(t1.norm(), 0.0, 1e-18);           // symmetric: no moment
}

}  // namespace
}  // namespace flapsim::mav

namespace flapsim::mav {
namespace {

std::string mav_error(const std::map<std::string, std::string>& overrides) {
  try {
    config::load_mav_case(kCases + "mav/mav1_open_loop.yaml", overrides);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

TEST(MavCase, BadInputIsReportedWithTheKeyAndReason) {
  EXPECT_NE(mav_error({{"vehicle.preset", "MAV_III"}}).find("vehicle.preset: 'MAV_III' is not one of"),
            std::string::npos);
  EXPECT_NE(mav_error({{"vehicle.wing.hinge_stiffness", "-1 uN*m/rad"}}).find("non-physical"), std::string::npos);
  EXPECT_NE(mav_error({{"aero.wing.spam", "1"}}).find("unknown key 'aero.wing.spam'"), std::string::npos);
  EXPECT_NE(mav_error({{"aero.body.diameter", "3 mg"}}).find("wrong dimension"), std::string::npos);
  EXPECT_NE(mav_error({{"attitude", "matrix"}}).find("attitude: 'matrix' is not one of"), std::string::npos);
  EXPECT_NE(mav_error({{"time.integrator", "dopri5"}, {"aero.added_mass", "lagged"}}).find("adaptive scheme"),
            std::string::npos);
  EXPECT_NE(mav_error({{"time.integrator", "dopri5"}, {"attitude", "quaternion"}}).find("adaptive scheme"),
            std::string::npos);
  EXPECT_NE(mav_error({{"ground.leg_stiffness", "1 N/m"}}).find("ground.legs"), std::string::npos);
  EXPECT_NE(mav_error({{"aero.wing.preset", "P99"}}).find("unknown QS preset"), std::string::npos);
  // The file and line are named for keys in the file.
  EXPECT_NE(mav_error({{"time.dt", "1 s"}}).find("time.dt"), std::string::npos);
}

}  // namespace
}  // namespace flapsim::mav

namespace flapsim::mav {
namespace {

// The body's Morison loads (3.50) and buoyancy (3.53) against closed forms (issue 13: terms
// that had no independent check). Wings off, no induced flow, 4000 body elements: the element
// sums are midpoint rules of the integrals below.
struct BodyOnly {
  config::MavCase mc = config::load_mav_case(kCases + "mav/mav2_underwater_test1.yaml");
  FlightAero a;
  BodyOnly() {
    a = mc.model.aero;
    a.wings_enabled = false;
    a.body.induced.reset();
    a.body.elements = 4000;
  }
  FlightLoads at(const Vec10& q, const Vec10& qd) const {
    return flight_loads(mc.model.vehicle, a, kinematics(mc.model.vehicle, q, qd), qd, {&mc.model.flap, 13}, 0.0);
  }
};

TEST(Flight, MorisonDragOfATranslatingBodyIsHalfRhoCdDLengthVSquared) {
  const BodyOnly b;
  const BodyAero& body = b.a.body;
  Vec10 q = Vec10::Zero(), qd = Vec10::Zero();
  qd[kZb] = 0.3;  // m/s along z0 = z_b at rest: normal to the body axis
  const FlightLoads L = b.at(q, qd);
  const double drag = 0.5 * b.a.density * body.C_d * body.diameter * body.length * 0.3 * 0.3;
  const double buoyancy = b.a.buoyancy ? b.a.density * b.a.displaced_volume * b.mc.model.vehicle.gravity : 0.0;
  EXPECT_NEAR(L.loads.f_body_0.z(), -drag, 1e-12 * drag);
  EXPECT_NEAR(L.loads.f_body_0.x(), buoyancy, 1e-12 * buoyancy);  // (3.53): up, ρ V g
  EXPECT_GT(buoyancy, 0.0);
  EXPECT_NEAR(b.a.displaced_volume, std::numbers::pi / 4 * body.diameter * body.diameter * body.length,
              1e-15);  // the default volume of the case: the cylinder
  // The uniform drag acts at the body's mid-length, l_c - l_b/2 from the CoM along x_b: the
  // moment about the CoM is that arm times the force (sign: l × F about y_b).
  const double mid = body.head_to_com - 0.5 * body.length;
  EXPECT_NEAR(L.loads.tau_body_b.y(), mid * drag, 1e-9 * std::abs(mid * drag) + 1e-18);
}

TEST(Flight, MorisonDragOfAPitchingBodyIsTheIntegralOfItsLocalNormalSpeed) {
  const BodyOnly b;
  const BodyAero& body = b.a.body;
  Vec10 q = Vec10::Zero(), qd = Vec10::Zero();
  const double w = 4.0;  // rad/s pitch rate, body at rest otherwise
  qd[kThetaB] = w;
  const FlightLoads L = b.at(q, qd);
  const Kinematics k = kinematics(b.mc.model.vehicle, q, qd);
  const double wy = k.omega_b.y();  // the body-axis rate this pitch rate is
  ASSERT_GT(std::abs(wy), 0.9 * w);
  // v_n(l) = -ω_y l on [-(l_b - l_c), l_c]: F = -½ρ C_d d ∫ |v_n| v_n dl, τ_y = -∫ l dF.
  const double lo = -(body.length - body.head_to_com), hi = body.head_to_com;
  const double k_d = 0.5 * b.a.density * body.C_d * body.diameter;
  const auto int_l_abs_l = [](double x) { return x * x * std::abs(x) / 3.0; };  // ∫ l|l| dl
  const double F = k_d * wy * std::abs(wy) * (int_l_abs_l(hi) - int_l_abs_l(lo));
  const double tau = -k_d * wy * std::abs(wy) * (std::pow(std::abs(hi), 4) + std::pow(std::abs(lo), 4)) / 4.0;
  EXPECT_NEAR(L.body_normal_force, F, 1e-6 * std::abs(F) + 1e-15);
  EXPECT_NEAR(L.loads.tau_body_b.y(), tau, 1e-6 * std::abs(tau));
  EXPECT_LT(tau * wy, 0.0);  // the drag resists the rotation
}

}  // namespace
}  // namespace flapsim::mav

namespace flapsim::mav {
namespace {

// The lumped corrections (3.49): v̂_r = α_v v_r and â_r = α_a a_r replace the root velocity and
// acceleration in the wings' QS loads (issue 13: α_v, α_a with a moving root had no check).
TEST(Flight, LumpedCorrectionsScaleTheRootVelocityAndTheRootAcceleration) {
  const config::MavCase mc = config::load_mav_case(kCases + "mav/mav1_open_loop.yaml");
  FlightAero a = mc.model.aero;
  a.body.enabled = false;  // the wings' loads alone
  Vec10 q = Vec10::Zero(), qd = Vec10::Zero();
  q[kPhi1] = 0.3, q[kTheta1] = -0.5, q[kPhi2] = -0.3, q[kTheta2] = -0.5;
  qd[kPhi1] = -500, qd[kPhi2] = 500, qd[kTheta1] = 200, qd[kTheta2] = 200;
  const auto loads = [&](double alpha_v, double alpha_a, const Vec3& v_body) {
    FlightAero b = a;
    b.alpha_v = alpha_v, b.alpha_a = alpha_a;
    Vec10 v = qd;
    v.head<3>() = v_body;  // pure translation: the roots move with the body
    return flight_loads(mc.model.vehicle, b, kinematics(mc.model.vehicle, q, v), v, {&mc.model.flap, 100}, 0.0);
  };
  const Vec3 V(0.4, 0.2, -0.6);
  // α_v scales the root velocity: α_v = 2 at V is α_v = 1 at 2V; α_v = 0 at V is the body at rest.
  for (int i = 0; i < 2; ++i) {
    const Vec3 f2 = loads(2.0, 1.0, V).loads.f_wing_0[i], f1 = loads(1.0, 1.0, 2 * V).loads.f_wing_0[i];
    EXPECT_LT((f2 - f1).norm(), 1e-12 * f1.norm()) << "wing " << i;
    const Vec3 f0 = loads(0.0, 1.0, V).loads.f_wing_0[i], rest = loads(1.0, 1.0, Vec3::Zero()).loads.f_wing_0[i];
    EXPECT_LT((f0 - rest).norm(), 1e-12 * rest.norm()) << "wing " << i;
    EXPECT_GT((loads(1.0, 1.0, V).loads.f_wing_0[i] - rest).norm(), 1e-3 * rest.norm());  // V matters
  }
  // α_a scales the root's part of the added mass: the columns of the body translation (the
  // roots' acceleration) vanish with α_a = 0 and double with α_a = 2; the wings' own stay.
  const Mat10 M1 = loads(1.0, 1.0, V).added_mass, M0 = loads(1.0, 0.0, V).added_mass,
              M2 = loads(1.0, 2.0, V).added_mass;
  EXPECT_GT(M1.leftCols<3>().norm(), 0.0);
  EXPECT_LT(M0.leftCols<3>().norm(), 1e-14 * M1.norm());
  EXPECT_LT((M2.leftCols<3>() - 2 * M1.leftCols<3>()).norm(), 1e-12 * M1.norm());
  for (int c : {kTheta1, kTheta2}) EXPECT_GT(M0.col(c).norm(), 0.1 * M1.col(c).norm()) << c;
}

}  // namespace
}  // namespace flapsim::mav

namespace flapsim::mav {
namespace {

// The wing-induced flow on the body (3.51)-(3.52), integrated along the body in the test from
// the spec's formulas with the induced velocity's rate by finite differences in time (issue 13:
// the induced flow had no independent check). Body at rest, flapping: the body's normal force is
// the Morison force (3.50) of the induced flow alone.
TEST(Flight, InducedFlowOnTheBodyEqualsAnIndependentIntegrationOf351And352) {
  const config::MavCase mc = config::load_mav_case(kCases + "mav/mav1_open_loop.yaml");
  FlightAero a = mc.model.aero;
  a.wings_enabled = false;
  a.body.elements = 20000;
  ASSERT_TRUE(a.body.induced.has_value());
  const auto& ind = *a.body.induced;
  const BodyAero& b = a.body;
  const MavModel& v = mc.model.vehicle;
  const double f = mc.model.flap[0].frequency(), dt_phi = ind.phase_lag / (2 * std::numbers::pi * f);
  for (double t : {0.0013, 0.0041, 0.0077}) {
    Vec10 q = Vec10::Zero(), qd = Vec10::Zero();
    const FlightLoads L = flight_loads(v, a, kinematics(v, q, qd), qd, {&mc.model.flap, f}, t);
    // [3.51a] v_c(t) = φ̂'(t - Δt) r_c cos θ_c cos φ̂(t - Δt), its rate by central differences.
    const auto v_c = [&](double s) {
      const control::AngleSample p = mc.model.flap[0].evaluate(s - dt_phi);
      return p.rate * ind.r_c * std::cos(ind.theta_c) * std::cos(p.value);
    };
    const double h = 1e-7, vc = v_c(t), vc_dot = (v_c(t + h) - v_c(t - h)) / (2 * h);
    // [3.51b], [3.52] summed over the wings; Simpson's rule along the body axis.
    const double lo = -(b.length - b.head_to_com), hi = b.head_to_com;
    const int n = 20000;
    double F = 0.0;
    for (int j = 0; j <= n; ++j) {
      const double l = lo + (hi - lo) * j / n, w = (j == 0 || j == n) ? 1.0 : (j % 2 ? 4.0 : 2.0);
      double decay = 0.0;
      for (int i = 0; i < 2; ++i) decay += 1.0 - ind.c_loc * std::abs(l - v.wings[i].root_b.x()) / b.length;
      const double v_n = -vc * decay, a_n = -vc_dot * decay;  // body at rest: the air's motion alone
      const double dF = -(0.5 * a.density * b.C_d * std::abs(v_n) * v_n * b.diameter +
                          0.25 * std::numbers::pi * a.density * b.C_a * a_n * b.diameter * b.diameter);
      F += w * dF * (hi - lo) / (3.0 * n);
    }
    EXPECT_NEAR(L.body_normal_force, F, 1e-5 * std::abs(F)) << "t = " << t;
    EXPECT_GT(std::abs(F), 0.0);
  }
}

}  // namespace
}  // namespace flapsim::mav
