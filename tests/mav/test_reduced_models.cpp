// Massless-wing Models 1-3 (3.38)-(3.40) and the time-averaged model (3.41).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "flapsim/config/mav_case.hpp"
#include "flapsim/core/error.hpp"
#include "flapsim/io/mav_run.hpp"
#include "flapsim/mav/flight.hpp"
#include "flapsim/mav/massless_wing.hpp"
#include "flapsim/mav/time_averaged.hpp"

namespace flapsim::mav {
namespace {

using Vec6 = Eigen::Matrix<double, 6, 1>;
const std::string kMav1 = std::string(FLAPSIM_SOURCE_DIR) + "/cases/mav/mav1_open_loop.yaml";

// A moving, tilted, spinning state of MAV I with pitching wings.
FlightDynamics::State test_state(const config::MavCase& mc) {
  FlightDynamics::State y = initial_state(mc.q0, mc.qd0);
  const double v[16] = {0.01, -0.02, 0.005, 0.3, 0.4, -0.2, 0.6, -0.5,
                        0.3,  0.1,   -0.2,  4.0, -3.0, 2.0, 80, -60};
  for (int a = 0; a < 16; ++a) y[a] = v[a];
  return y;
}

Vec10 accelerations_of(const FlightModel& m, const FlightDynamics::State& y, double t = 2.3e-3) {
  const FlightDynamics dyn(m);
  return dyn.accelerations(t, y, dyn.load(t, y)).qdd;
}

TEST(MasslessWing, BodyAndWingAccelerationsApproachTheFullModelLinearlyAsWingInertiaVanishes) {
  const config::MavCase mc = config::load_mav_case(kMav1);
  const FlightDynamics::State y = test_state(mc);
  std::array<double, 2> body_err{}, wing_err{};
  const double eps[2] = {1e-2, 1e-3};
  for (int e = 0; e < 2; ++e) {
    FlightModel full = mc.model;
    for (WingParams& w : full.vehicle.wings) {
      w.mass *= eps[e];
      w.inertia *= eps[e];
    }
    FlightModel massless = full;
    massless.reduction = Reduction::kMasslessWing;
    massless.wing_update = WingUpdate::kModel2;
    const Vec10 a_full = accelerations_of(full, y), a_ml = accelerations_of(massless, y);
    body_err[e] = (a_full.head<6>() - a_ml.head<6>()).norm() / a_full.head<6>().norm();
    wing_err[e] = std::abs(a_full[kTheta2] - a_ml[kTheta2]) / std::abs(a_full[kTheta2]);
  }
  std::printf("wing inertia x 1e-2, 1e-3: body %.3g, %.3g; wing pitch %.3g, %.3g\n", body_err[0],
              body_err[1], wing_err[0], wing_err[1]);
  EXPECT_LT(body_err[1], 5e-3);
  EXPECT_LT(wing_err[1], 5e-3);
  // First order in the wing inertia: ten times less inertia, about ten times less error.
  EXPECT_NEAR(body_err[0] / body_err[1], 10.0, 2.0);
}

TEST(MasslessWing, EachModelSatisfiesItsOwnRowsAndDiffersFromTheOthers) {
  const config::MavCase mc = config::load_mav_case(kMav1);
  const FlightDynamics::State y = test_state(mc);
  const double t = 2.3e-3;
  const MavModel massless_vehicle = without_wing_inertia(mc.model.vehicle);
  std::array<Vec10, 3> qdd;
  for (int model = 1; model <= 3; ++model) {
    FlightModel fm = mc.model;
    fm.reduction = Reduction::kMasslessWing;
    fm.wing_update = static_cast<WingUpdate>(model);
    const FlightDynamics dyn(fm);
    const FullState s = dyn.full_state(t, y);
    const Kinematics k = kinematics(fm.vehicle, s.q, s.qd, s.chart);
    const FlightLoads L = dyn.load(t, y);
    const Vec10 a = dyn.accelerations(t, y, L).qdd;
    qdd[model - 1] = a;
    // Body rows: (3.38) with the added mass, M_b q̈ + C_b q̇ + D_b = 0.
    const Mat10 Mb = mass_matrix(massless_vehicle, k) + L.added_mass;
    const Vec10 hb = velocity_forces(massless_vehicle, k) +
                     potential_forces(massless_vehicle, k, s.q) - generalized_forces(k, L.loads);
    const Vec10 rb = Mb * a + hb;
    EXPECT_LT(rb.head<6>().norm(), 1e-10 * hb.head<6>().norm()) << "model " << model;
    // Wing rows: the full row (Models 1, 2 through the solve of 3.27 / 3.39).
    Mat10 M;
    Vec10 h;
    total_equations(fm, s, k, L, Vec10::Zero(), M, h);
    if (model == 2) {
      const Vec10 r = M * a + h;
      EXPECT_LT(std::abs(r[kTheta1]) + std::abs(r[kTheta2]), 1e-10 * std::abs(h[kTheta1]));
    }
    if (model == 1) {
      const Vec10 a_full = solve_prescribed_flaps(M, h, s.phi_ddot).qdd;
      EXPECT_NEAR(a[kTheta1], a_full[kTheta1], 1e-9 * std::abs(a_full[kTheta1]));
    }
  }
  // The three updates differ at a moving state (Model 3 drops the body's inertial terms).
  EXPECT_GT(std::abs(qdd[1][kTheta2] - qdd[2][kTheta2]), 1e-3 * std::abs(qdd[1][kTheta2]));
  EXPECT_GT(std::abs(qdd[0][kTheta2] - qdd[1][kTheta2]), 1e-6 * std::abs(qdd[1][kTheta2]));
}

// Without aerodynamics and gravity, Model 3's wing pitch cannot feel the body: a spinning,
// drifting body leaves the pitch history unchanged; Model 2's pitch does change.
TEST(MasslessWing, Model3WingPitchIgnoresBodyMotionAndModel2DoesNot) {
  const auto pitch_history = [](int model, bool moving) {
    std::map<std::string, std::string> o = {{"aero.model", "none"}, {"gravity", "0"},
                                            {"time.end", "0.02 s"},
                                            {"dynamics.model", "massless-wing"},
                                            {"dynamics.wing_update", std::to_string(model)}};
    if (moving) {
      o["initial.velocity"] = "[0.1, 0.2, -0.1]";
      o["initial.attitude_rate"] = "[5, -3, 2]";
    }
    const config::MavCase mc = config::load_mav_case(kMav1, o);
    std::vector<double> th;
    simulate_flight(mc.model, mc.q0, mc.qd0, mc.t_end, mc.steps,
                    [&](const FlightSample& s) { th.push_back(s.q[kTheta2]); });
    return th;
  };
  const auto diff = [](const std::vector<double>& a, const std::vector<double>& b) {
    double d = 0, amp = 0;
    for (std::size_t n = 0; n < a.size(); ++n) {
      d = std::max(d, std::abs(a[n] - b[n]));
      amp = std::max(amp, std::abs(a[n]));
    }
    EXPECT_GT(amp, 0.1);  // the inertial pitching of a flapping wing
    return d / amp;
  };
  EXPECT_LT(diff(pitch_history(3, false), pitch_history(3, true)), 1e-12);
  EXPECT_GT(diff(pitch_history(2, false), pitch_history(2, true)), 1e-3);
}

TEST(TimeAveraged, FreeFallWithoutAerodynamicsIsExact) {
  const config::MavCase mc = config::load_mav_case(
      kMav1, {{"aero.model", "none"}, {"dynamics.model", "time-averaged"}, {"time.end", "0.1 s"},
              {"initial.velocity", "[0.3, 0.1, 0]"}});
  int samples = 0;
  double worst = 0;
  simulate_flight(mc.model, mc.q0, mc.qd0, mc.t_end, mc.steps, [&](const FlightSample& s) {
    const double g = mc.model.vehicle.gravity;
    worst = std::max({worst, std::abs(s.q[kXb] - (0.3 * s.t - 0.5 * g * s.t * s.t)),
                      std::abs(s.q[kYb] - 0.1 * s.t), std::abs(s.qd[kXb] - (0.3 - g * s.t))});
    EXPECT_NEAR(s.qdd[kXb], -g, 1e-12);
    ++samples;
  });
  EXPECT_EQ(samples, 11);  // one per outer step (a flapping period), both ends included
  EXPECT_LT(worst, 1e-12);
}

// With an immovable body the inner loop integrates exactly what the full model does, so its
// period averages must equal the full model's period means.
TEST(TimeAveraged, InnerLoopAveragesAndDrivePowerEqualTheFullModelsPeriodMeansOnAnImmovableBody) {
  std::map<std::string, std::string> o = {{"gravity", "0"}, {"time.end", "0.05 s"},
                                          {"time.output_dt", "10 us"}};
  config::MavCase full = config::load_mav_case(kMav1, o);
  o["dynamics.model"] = "time-averaged";
  o["dynamics.inner_steps"] = "1000";
  o["dynamics.inner_integrator"] = "rk4";
  config::MavCase ta = config::load_mav_case(kMav1, o);
  for (config::MavCase* c : {&full, &ta}) {
    c->model.vehicle.body.mass *= 1e9;
    c->model.vehicle.body.inertia *= 1e9;
  }
  const double T = 0.01;
  std::vector<FlightSample> fs, as;
  simulate_flight(full.model, full.q0, full.qd0, full.t_end, full.steps,
                  [&](const FlightSample& s) { fs.push_back(s); });
  simulate_flight(ta.model, ta.q0, ta.qd0, ta.t_end, ta.steps,
                  [&](const FlightSample& s) { as.push_back(s); });
  ASSERT_EQ(as.size(), 6U);
  for (int period = 0; period < 5; ++period) {
    // Trapezoidal mean of the full model's lift (x0) and drag (z0) force of the right wing.
    Vec3 mean = Vec3::Zero();
    double power = 0.0;  // and of the drive power Σ τ_i φ̇_i (issue 13: once one sample a period)
    for (int j = 0; j <= 1000; ++j) {
      const FlightSample& s = fs[static_cast<std::size_t>(period * 1000 + j)];
      ASSERT_NEAR(s.t, period * T + j * 1e-5, 1e-12);
      const double w = (j == 0 || j == 1000 ? 0.5 : 1.0) / 1000.0;
      mean += w * s.total.f_wing_0[1];
      power += w * (s.drive_torque[0] * s.qd[kPhi1] + s.drive_torque[1] * s.qd[kPhi2]);
    }
    const FlightSample& a = as[static_cast<std::size_t>(period)];
    const Vec3 avg = a.loads.loads.f_wing_0[1];
    EXPECT_LT((avg - mean).norm(), 1e-6 * mean.norm()) << "period " << period;
    EXPECT_GT(std::abs(mean.x()), 1e-5);  // N: lift of the order of the weight (~1 mN)
    ASSERT_TRUE(a.mean_drive_power.has_value());
    EXPECT_NEAR(*a.mean_drive_power, power, 1e-6 * std::abs(power)) << "period " << period;
    EXPECT_GT(power, 1e-3);  // W: a few mW
  }
  // The run summary's mean drive power: the time-averaged flight's equals the full one's.
  io::FlightStatistics full_stats(full.model.vehicle), ta_stats(ta.model.vehicle);
  for (const auto& s : fs) full_stats.add(s);
  for (const auto& s : as) ta_stats.add(s);
  const double p_full = full_stats.finish().at("mean_drive_power[W]");
  EXPECT_NEAR(ta_stats.finish().at("mean_drive_power[W]"), p_full, 1e-6 * p_full);
}

// Runs the open-loop MAV I case (no gravity, body mass and inertia scaled) and returns samples
// every 10 us (massless-wing) or once per cycle (time-averaged).
std::vector<FlightSample> slowed_flight(const std::string& model, double scale, const std::string& end) {
  config::MavCase mc = config::load_mav_case(
      kMav1, {{"time.end", end}, {"time.output_dt", "10 us"}, {"gravity", "0"}, {"dynamics.model", model}});
  mc.model.vehicle.body.mass *= scale;
  mc.model.vehicle.body.inertia *= scale;
  std::vector<FlightSample> out;
  simulate_flight(mc.model, mc.q0, mc.qd0, mc.t_end, mc.steps, [&](const FlightSample& s) { out.push_back(s); });
  return out;
}

// Trapezoidal mean over cycle j of 1000 samples of a field.
template <class F>
Vec6 cycle_mean(const std::vector<FlightSample>& s, int j, F field) {
  Vec6 m = Vec6::Zero();
  for (int k = 0; k <= 1000; ++k)
    m += (k == 0 || k == 1000 ? 0.5 : 1.0) / 1000.0 * field(s[static_cast<std::size_t>(j * 1000 + k)]);
  return m;
}

// On a body that cannot move within a cycle, the averaged model's body accelerations (forces,
// moments in F_b, added mass of the wings' own accelerations) must be the cycle means of the
// instantaneous massless-wing model's.
TEST(TimeAveraged, BodyAccelerationsAreTheCycleMeansOfTheMasslessWingModelOnAHeavyBody) {
  const auto ml = slowed_flight("massless-wing", 1e6, "0.03 s");
  const auto ta = slowed_flight("time-averaged", 1e6, "0.03 s");
  for (int j = 0; j < 3; ++j) {
    const Vec6 m = cycle_mean(ml, j, [](const FlightSample& s) { return Vec6(s.qdd.head<6>()); });
    const Vec6 a = ta[static_cast<std::size_t>(j)].qdd.head<6>();
    // Inner loop: 100 RK4 steps against the 1000 of the reference (measured 0.2 % and 2 %).
    EXPECT_LT((a.head<3>() - m.head<3>()).norm(), 2e-3 * m.head<3>().norm()) << "cycle " << j;
    EXPECT_LT((a.tail<3>() - m.tail<3>()).norm(), 4e-2 * m.tail<3>().norm()) << "cycle " << j;
  }
}

// With the real body the vertical (x0) velocity gained per cycle, the dominant effect of the
// mean lift, matches the instantaneous massless-wing model's change of its cycle-mean velocity
// (the mean itself differs by the offset that starting the oscillation from rest leaves, the
// initial-condition effect of Sec. 3.8.6). Pitch and drift are small residuals of large
// oscillating loads and are not asserted (docs/theory/mav.md gives the measured values).
TEST(TimeAveraged, ReproducesTheLiftDrivenVelocityChangeOfTheMasslessWingModel) {
  const auto ml = slowed_flight("massless-wing", 1.0, "0.06 s");
  const auto ta = slowed_flight("time-averaged", 1.0, "0.06 s");
  const auto v = [](const FlightSample& s) { return Vec6(s.qd.head<6>()); };
  const double dv_ml = (cycle_mean(ml, 4, v) - cycle_mean(ml, 1, v))[kXb];
  const auto mid = [&](int j) { return 0.5 * (ta[j].qd[kXb] + ta[j + 1].qd[kXb]); };
  const double dv_ta = mid(4) - mid(1);
  std::printf("x_b velocity change, cycles 1 to 4: time-averaged %.5g m/s, massless-wing %.5g m/s\n",
              dv_ta, dv_ml);
  EXPECT_NEAR(dv_ta, dv_ml, 0.02 * std::abs(dv_ml));
  EXPECT_GT(dv_ml, 0.1);  // m/s: the MAV I climbs (lift ~2x weight, no gravity here)
}

std::string case_error(const std::map<std::string, std::string>& o) {
  try {
    config::load_mav_case(kMav1, o);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ReducedModelCase, BadChoicesAreRefusedWithTheKey) {
  EXPECT_NE(case_error({{"dynamics.model", "rigid"}}).find("dynamics.model"), std::string::npos);
  EXPECT_NE(case_error({{"dynamics.model", "massless-wing"}, {"dynamics.wing_update", "4"}})
                .find("dynamics.wing_update"), std::string::npos);
  EXPECT_NE(case_error({{"dynamics.model", "time-averaged"}, {"dynamics.wing_update", "1"}})
                .find("dynamics.wing_update"), std::string::npos);
  EXPECT_NE(case_error({{"dynamics.model", "massless-wing"}, {"attitude", "quaternion"}})
                .find("dual Euler"), std::string::npos);
  EXPECT_NE(case_error({{"dynamics.model", "time-averaged"}, {"time.end", "5 ms"}})
                .find("shorter than one outer step"), std::string::npos);
  EXPECT_NE(case_error({{"dynamics.model", "full"}, {"dynamics.inner_step", "10"}})
                .find("unknown key 'dynamics.inner_step'"), std::string::npos);
  EXPECT_NE(case_error({{"dynamics.model", "time-averaged"}, {"dynamics.inner_steps", "0"}})
                .find("dynamics.inner_steps"), std::string::npos);
}

}  // namespace
}  // namespace flapsim::mav

namespace flapsim::mav {
namespace {

// The averaged-load form of (3.41), [Σ f; T_bᵀ(τ_b + Σ r_r,i × R_b f_i + R_iᵀ τ_i)], is the body
// part of the generalized forces (3.20) at any state.
TEST(TimeAveraged, BodyLoadFormEqualsTheGeneralizedForcesOfTheLoads) {
  const config::MavCase mc = config::load_mav_case(kMav1);
  const FlightDynamics::State y = test_state(mc);
  const double t = 2.3e-3;
  const FlightDynamics dyn(mc.model);
  const FullState s = dyn.full_state(t, y);
  const Kinematics k = kinematics(mc.model.vehicle, s.q, s.qd, s.chart);
  FrozenBodyWings wings(mc.model, dyn.commander(), s, Vec10::Zero(), WingUpdate::kModel2);
  FrozenBodyWings::State w = {y[6], y[7], y[14], y[15]};
  // The loads with the added-mass part of the wings' own accelerations (as the inner loop takes).
  const FlightLoads FL = wings.load(t, w);
  Vec10 qdd = wings.accelerations(t, w, FL);
  qdd.head<6>().setZero();
  const ExternalLoads L = FL.total(qdd);
  const AveragedLoads avg = inner_loop(wings, t, 1e-9, 1, integrate::Scheme::kModifiedEuler, w);
  const Vec10 p = generalized_forces(k, L);
  EXPECT_LT((avg.force_0 - p.head<3>()).norm(), 1e-6 * p.head<3>().norm());
  const Vec3 p_rot = k.T_b.transpose() * avg.moment_b;
  EXPECT_LT((p_rot - p.segment<3>(3)).norm(), 1e-5 * p.segment<3>(3).norm());
}

}  // namespace
}  // namespace flapsim::mav

namespace flapsim::mav {
namespace {

TEST(MasslessWing, WingEquationRowsEqualTheRowsOfTheTotalEquations) {
  config::MavCase mc = config::load_mav_case(
      std::string(FLAPSIM_SOURCE_DIR) + "/cases/mav/mav2_underwater_test1.yaml");  // added mass, bending
  const FlightDynamics::State y = test_state(mc);
  const FlightDynamics dyn(mc.model);
  const double t = 0.013;
  const FullState s = dyn.full_state(t, y);
  const Kinematics k = kinematics(mc.model.vehicle, s.q, s.qd, s.chart);
  const FlightLoads L = dyn.load(t, y);
  Mat10 M;
  Vec10 h;
  total_equations(mc.model, s, k, L, Vec10::Zero(), M, h);
  for (int i = 0; i < 2; ++i)
    for (const WingCoordinate c : {WingCoordinate::pitch, WingCoordinate::flap}) {
      const WingRow row = wing_equation_row(mc.model, s, k, L, i, c);
      const int r = c == WingCoordinate::pitch ? pitch_index(i) : flap_index(i);
      EXPECT_LT((row.M - M.row(r)).norm(), 1e-12 * M.row(r).norm()) << "wing " << i << " row " << r;
      EXPECT_NEAR(row.h, h[r], 1e-12 * std::abs(h[r])) << "wing " << i << " row " << r;
    }
}

}  // namespace
}  // namespace flapsim::mav
