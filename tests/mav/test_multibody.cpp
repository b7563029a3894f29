// The 10-coordinate vehicle equations (3.21) against MuJoCo, conservation laws, the single-wing
// tier and mirror symmetry.

#include <gtest/gtest.h>

#include <algorithm>

#include <cmath>
#include <random>

#include "flapsim/config/vehicle_file.hpp"
#include "flapsim/core/constants.hpp"
#include "flapsim/core/error.hpp"
#include "flapsim/integrate/schemes.hpp"
#include "flapsim/mav/multibody.hpp"
#include "flapsim/wing/pitch_dynamics.hpp"
#include "mujoco_model.hpp"

namespace flapsim::mav {
namespace {

constexpr double pi = constants::pi;

// Random state away from the Euler singularity θ_b = ±π/2.
void random_state(std::mt19937& rng, Vec10& q, Vec10& qd) {
  std::uniform_real_distribution<double> u(-1, 1);
  for (int a = 0; a < 10; ++a) {
    q[a] = u(rng);
    qd[a] = 50 * u(rng);
  }
  q.head<3>() *= 0.05;     // m
  q[kThetaB] *= 1.2;       // rad
  qd.head<3>() *= 0.01;    // m/s
  qd.segment<3>(kPhiB) *= 0.5;
  for (int i = 0; i < 2; ++i) qd[flap_index(i)] *= 20;  // flapping at ~1000 rad/s
}

// ‖W A W‖ with W = diag(M_ii^-1/2): a unit-consistent norm for 10x10 matrices and forces.
double scaled_norm(const Mat10& A, const Vec10& w) { return (w.asDiagonal() * A * w.asDiagonal()).norm(); }
double scaled_norm(const Vec10& h, const Vec10& w) { return (w.asDiagonal() * h).norm(); }

class MujocoReference : public ::testing::TestWithParam<const char*> {};

// A preset, or a vehicle file of tests/data/vehicles/ (by its stem).
MavModel reference_vehicle(const std::string& name) {
  const auto presets = config::vehicle_preset_names();
  if (std::find(presets.begin(), presets.end(), name) != presets.end())
    return config::vehicle_preset(name).model;
  return config::read_vehicle_file(std::string(FLAPSIM_TEST_DATA) + "/vehicles/" + name + ".yaml").model;
}

TEST_P(MujocoReference, MassMatrixAndBiasForcesAgreeAtRandomStates) {
  const MavModel m = reference_vehicle(GetParam());
  testing::MujocoMav mj(m);
  std::mt19937 rng(7);
  double worst_M = 0, worst_h = 0;
  for (int n = 0; n < 50; ++n) {
    Vec10 q, qd;
    random_state(rng, q, qd);
    const Kinematics k = kinematics(m, q, qd);
    const Mat10 M = mass_matrix(m, k);
    const Vec10 h = velocity_forces(m, k) + potential_forces(m, k, q);
    mj.set_state(q, qd);
    // flapsim's q̇ maps to MuJoCo's as ν = G q̇, so M = Gᵀ M_mj G and h = Gᵀ (M_mj Ġ q̇ + bias_mj).
    const Mat10 G = testing::MujocoMav::velocity_map(q);
    Vec10 Gdot_qd = Vec10::Zero();
    Gdot_qd.segment<3>(kPhiB) = k.alpha0_b;  // Ṫ_b Θ̇_b
    const Mat10 M_ref = G.transpose() * mj.mass_matrix_native() * G;
    const Vec10 h_ref = G.transpose() * (mj.mass_matrix_native() * Gdot_qd + mj.bias_native());
    const Vec10 w = M_ref.diagonal().cwiseSqrt().cwiseInverse();
    worst_M = std::max(worst_M, scaled_norm(Mat10(M - M_ref), w) / scaled_norm(M_ref, w));
    worst_h = std::max(worst_h, scaled_norm(Vec10(h - h_ref), w) / scaled_norm(h_ref, w));
  }
  RecordProperty("worst_M", std::to_string(worst_M));
  RecordProperty("worst_h", std::to_string(worst_h));
  std::printf("worst relative error: M %.3g, bias %.3g\n", worst_M, worst_h);
  EXPECT_LT(worst_M, 1e-11);  // issue 3 asks for 1e-9; round-off level is ~1e-14
  EXPECT_LT(worst_h, 1e-11);
}

TEST_P(MujocoReference, DriveTorquesOfEquation326EqualMujocoInverseDynamics) {
  // Solve the reduced model (3.27) for given flap accelerations, hand the full q̈ to MuJoCo's
  // inverse dynamics: the force it needs is the drive torque on the flap joints and nothing else.
  const MavModel m = reference_vehicle(GetParam());
  testing::MujocoMav mj(m);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int n = 0; n < 20; ++n) {
    Vec10 q, qd;
    random_state(rng, q, qd);
    const std::array<double, 2> phidd{2e5 * u(rng), 2e5 * u(rng)};
    const Kinematics k = kinematics(m, q, qd);
    const PrescribedFlapAccel acc = prescribed_flap_dynamics(m, k, q, phidd, {});
    mj.set_state(q, qd);
    Vec10 nu_dot = testing::MujocoMav::velocity_map(q) * acc.qdd;
    nu_dot.segment<3>(kPhiB) += k.alpha0_b;  // Ġ q̇
    for (int a = 0; a < 10; ++a) mj.data()->qacc[a] = nu_dot[a] * (a < 3 ? 1e3 : 1.0);
    mj_inverse(mj.model(), mj.data());
    const double* f = mj.data()->qfrc_inverse;
    for (int i = 0; i < 2; ++i)
      EXPECT_NEAR(f[flap_index(i)] * 1e-12, acc.drive_torque[i], 1e-9 * std::abs(acc.drive_torque[i]));
    const double scale = std::abs(acc.drive_torque[0]) + std::abs(acc.drive_torque[1]);
    for (int a : {3, 4, 5, 7, 9}) EXPECT_LT(std::abs(f[a] * 1e-12), 1e-9 * scale) << a;
    for (int a : {0, 1, 2}) EXPECT_LT(std::abs(f[a] * 1e-9), 1e-9 * scale / 1e-2) << a;  // N vs N*m over 1 cm
  }
}

INSTANTIATE_TEST_SUITE_P(AppendixB, MujocoReference, ::testing::Values("MAV_I", "MAV_II"));
// Any vehicle definition: asymmetric body inertia, two different wings, roots off-plane.
INSTANTIATE_TEST_SUITE_P(DefinedFromParts, MujocoReference, ::testing::Values("asymmetric"));

TEST(Multibody, MassMatrixIsSymmetricPositiveDefinite) {
  const MavModel m = config::vehicle_preset("MAV_II").model;
  std::mt19937 rng(3);
  for (int n = 0; n < 20; ++n) {
    Vec10 q, qd;
    random_state(rng, q, qd);
    const Mat10 M = mass_matrix(m, kinematics(m, q, qd));
    EXPECT_LT((M - M.transpose()).norm(), 1e-15 * M.norm());
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<Mat10>(M).eigenvalues().minCoeff(), 0.0);
  }
}

// Reduced model (3.27) with prescribed flap angles, as a split system for the integrators.
struct PrescribedFlight {
  using State = std::array<double, 20>;
  using Load = int;
  const MavModel* m;
  // φ_i(t) = σ_i a sin(2π f t): mirror-symmetric (spec §0.3), or frozen if a = 0.
  double amplitude = 0, frequency = 100;
  ExternalLoads loads;
  Load load(double, const State&) const { return 0; }
  State derivative(double t, const State& y, Load) const {
    Vec10 q, qd;
    for (int a = 0; a < 10; ++a) q[a] = y[a], qd[a] = y[10 + a];
    std::array<double, 2> phidd{};
    const double w = 2 * pi * frequency;
    for (int i = 0; i < 2; ++i) {
      const double sigma = i == 0 ? -1 : 1;
      q[flap_index(i)] = sigma * amplitude * std::sin(w * t);
      qd[flap_index(i)] = sigma * amplitude * w * std::cos(w * t);
      phidd[i] = -sigma * amplitude * w * w * std::sin(w * t);
    }
    const Kinematics k = kinematics(*m, q, qd);
    const PrescribedFlapAccel acc = prescribed_flap_dynamics(*m, k, q, phidd, loads);
    State d;
    for (int a = 0; a < 10; ++a) d[a] = qd[a], d[10 + a] = acc.qdd[a];
    return d;
  }
};

Momenta momenta(const MavModel& m, const Vec10& q, const Vec10& qd) {
  return mav::momenta(m, kinematics(m, q, qd), q, qd);
}

// Linear momentum = total mass × the rate of the system CoM, by central differences of positions
// alone (independent of the velocity Jacobians the library uses).
TEST(Multibody, LinearMomentumIsTotalMassTimesTheCentreOfMassRate) {
  const MavModel m = config::vehicle_preset("MAV_II").model;
  const Vec10 q = (Vec10() << 0.01, -0.02, 0.03, 0.2, 0.4, -0.3, 0.5, 0.3, -0.6, -0.2).finished();
  const Vec10 qd = (Vec10() << 0.1, -0.05, 0.02, 3, -2, 1, 150, 80, -140, -60).finished();
  const auto com = [&](const Vec10& x) {
    const Kinematics k = kinematics(m, x, Vec10::Zero());
    Vec3 c = m.body.mass * x.head<3>();
    for (int i = 0; i < 2; ++i) c += m.wings[i].mass * k.r_com_w[i];
    return c;
  };
  const double h = 1e-6;
  const Vec3 fd = (com(q + h * qd) - com(q - h * qd)) / (2 * h);
  const Vec3 P = momenta(m, q, qd).linear;
  EXPECT_LT((P - fd).norm(), 1e-7 * P.norm());
}

TEST(Multibody, FrozenFlappingWithoutGravityConservesMomentaAndEnergy) {
  MavModel m = config::vehicle_preset("MAV_I").model;
  m.gravity = 0;
  PrescribedFlight sys{&m, 0.0, 100, {}};  // φ frozen at 0: the drive torque does no work
  PrescribedFlight::State y{};
  const Vec10 q0 = (Vec10() << 0, 0, 0, 0.2, 0.3, -0.1, 0, 0.4, 0, -0.3).finished();
  const Vec10 qd0 = (Vec10() << 0.1, -0.05, 0.02, 3, -2, 1, 0, 80, 0, -60).finished();
  for (int a = 0; a < 10; ++a) y[a] = q0[a], y[10 + a] = qd0[a];
  const auto energy = [&](const PrescribedFlight::State& s) {
    Vec10 q, qd;
    for (int a = 0; a < 10; ++a) q[a] = s[a], qd[a] = s[10 + a];
    const Kinematics k = kinematics(m, q, qd);
    return kinetic_energy(m, k, qd) + potential_energy(m, k, q);
  };
  const auto mom = [&](const PrescribedFlight::State& s) {
    Vec10 q, qd;
    for (int a = 0; a < 10; ++a) q[a] = s[a], qd[a] = s[10 + a];
    return momenta(m, q, qd);
  };
  const double E0 = energy(y);
  const Momenta M0 = mom(y);
  const double h = 2e-6;
  for (int n = 0; n < 10000; ++n) integrate::rk4_step(sys, n * h, y, h);
  const Momenta M1 = mom(y);
  EXPECT_NEAR(energy(y), E0, 1e-9 * E0);
  EXPECT_LT((M1.linear - M0.linear).norm(), 1e-10 * M0.linear.norm());
  EXPECT_LT((M1.angular - M0.angular).norm(), 1e-9 * M0.angular.norm());
}

TEST(Multibody, AllTenCoordinatesFreeConserveEnergyWithGravityAndSprings) {
  const MavModel m = config::vehicle_preset("MAV_II").model;
  struct Free {
    using State = std::array<double, 20>;
    using Load = int;
    const MavModel* m;
    Load load(double, const State&) const { return 0; }
    State derivative(double, const State& y, Load) const {
      Vec10 q, qd;
      for (int a = 0; a < 10; ++a) q[a] = y[a], qd[a] = y[10 + a];
      const Vec10 qdd = free_dynamics(*m, kinematics(*m, q, qd), q, {}, {0, 0});
      State d;
      for (int a = 0; a < 10; ++a) d[a] = qd[a], d[10 + a] = qdd[a];
      return d;
    }
  } sys{&m};
  Free::State y{};
  const Vec10 q0 = (Vec10() << 0, 0, 0, 0.1, -0.4, 0.2, 0.5, 0.3, -0.5, 0.2).finished();
  const Vec10 qd0 = (Vec10() << 0.2, 0, -0.1, 2, 5, -1, 300, 40, -300, -40).finished();
  for (int a = 0; a < 10; ++a) y[a] = q0[a], y[10 + a] = qd0[a];
  const auto energy = [&](const Free::State& s) {
    Vec10 q, qd;
    for (int a = 0; a < 10; ++a) q[a] = s[a], qd[a] = s[10 + a];
    const Kinematics k = kinematics(m, q, qd);
    return std::array<double, 2>{kinetic_energy(m, k, qd), potential_energy(m, k, q)};
  };
  const auto e0 = energy(y);
  double worst = 0, swing = 0;
  const double h = 1e-6;
  for (int n = 0; n < 20000; ++n) {
    integrate::rk4_step(sys, n * h, y, h);
    const auto e = energy(y);
    worst = std::max(worst, std::abs(e[0] + e[1] - e0[0] - e0[1]));
    swing = std::max(swing, std::abs(e[0] - e0[0]));  // energy really moves between T and V
  }
  EXPECT_GT(swing, 1e-3 * (e0[0] + std::abs(e0[1])));
  EXPECT_LT(worst, 1e-9 * e0[0]);
}

TEST(Multibody, SymmetricFlappingKeepsTheMotionPlanar) {
  const MavModel m = config::vehicle_preset("MAV_II").model;
  PrescribedFlight sys{&m, pi / 3, 100, {}};
  PrescribedFlight::State y{};
  for (int n = 0; n < 2000; ++n) integrate::rk4_step(sys, n * 1e-5, y, 1e-5);
  // y_b, yaw φ_b (about x_b) and roll ψ_b stay at round-off; the body does pitch and move in x-z.
  EXPECT_LT(std::abs(y[kYb]), 1e-14);
  EXPECT_LT(std::abs(y[kPhiB]), 1e-12);
  EXPECT_LT(std::abs(y[kPsiB]), 1e-12);
  EXPECT_GT(std::abs(y[kThetaB]), 1e-3);
  EXPECT_NEAR(y[kTheta1], y[kTheta2], 1e-12);  // θ_1 = θ_2 under the mirror (spec §0.3)
}

TEST(Multibody, ClampedBodyReducesToTheSingleWingEquations27And28) {
  // Body at rest and held: the right wing's pitch row and flap row are Eqs. (2.7), (2.8) with the
  // inertia moved to the root (parallel-axis theorem), computed here by the single-wing tier.
  MavModel m = config::vehicle_preset("MAV_I").model;
  m.gravity = 0;  // Chapter 2 neglects wing gravity
  const WingParams& w = m.wings[1];
  const double xc = w.com_i.x(), yc = w.com_i.y();
  wing::WingModel single;
  single.aero = wing::AeroModel::kNone;
  single.inertia = {w.inertia(0, 0) + w.mass * yc * yc, w.inertia(1, 1) + w.mass * xc * xc,
                    w.inertia(2, 2) + w.mass * (xc * xc + yc * yc), w.inertia(0, 1) - w.mass * xc * yc,
                    {}, 0, 0};
  single.hinge.stiffness = w.hinge_stiffness;
  single.flap = control::Profile(control::Sinusoid{pi / 3, 100, 0.3, 0});
  const wing::PitchDynamics dyn(single);
  for (double t : {0.0007, 0.0031}) {
    const control::AngleSample phi = single.flap.evaluate(t);
    const double th = 0.6, thd = -300;
    Vec10 q = Vec10::Zero(), qd = Vec10::Zero();
    q[kPhi2] = phi.value, qd[kPhi2] = phi.rate;
    q[kTheta2] = th, qd[kTheta2] = thd;
    const Kinematics k = kinematics(m, q, qd);
    const Mat10 M = mass_matrix(m, k);
    const Vec10 h = velocity_forces(m, k) + potential_forces(m, k, q);
    const double thdd = -(M(kTheta2, kPhi2) * phi.accel + h[kTheta2]) / M(kTheta2, kTheta2);
    const wing::PitchDynamics::State y{th, thd, 0};
    EXPECT_NEAR(thdd, dyn.theta_ddot(t, y, {}), 1e-9 * std::abs(thdd));
    const double tau = M(kPhi2, kPhi2) * phi.accel + M(kPhi2, kTheta2) * thdd + h[kPhi2];
    EXPECT_NEAR(tau, dyn.drive_torque(phi, y, thdd, {}), 1e-9 * std::abs(tau));
  }
}

TEST(Multibody, NonPhysicalInertiaIsRejected) {
  MavModel m = config::vehicle_preset("MAV_I").model;
  m.wings[0].inertia(1, 1) = -1e-12;
  EXPECT_THROW(validate(m), ConfigError);
  m = config::vehicle_preset("MAV_I").model;
  m.body.inertia(0, 0) = 1e-6;  // violates the triangle inequality
  EXPECT_THROW(validate(m), ConfigError);
  EXPECT_THROW(config::vehicle_preset("MAV_III"), ConfigError);
}

}  // namespace
}  // namespace flapsim::mav
