#pragma once
/// @file
/// Free flight of the vehicle with prescribed flapping and passive pitching (Chapter 3): the
/// reduced model (3.27) on q_r = [x_b, y_b, z_b, φ_b, θ_b, ψ_b, θ_1, θ_2] with QS loads, the
/// strongly coupled added mass (3.54) and the extra bending torque (3.59).

#include <array>
#include <functional>
#include <optional>
#include <vector>
#include <string>

#include "flapsim/control/flap_controller.hpp"
#include "flapsim/control/profile.hpp"
#include "flapsim/integrate/driver.hpp"
#include "flapsim/mav/flight_aero.hpp"
#include "flapsim/mav/multibody.hpp"
#include "flapsim/wing/wing_model.hpp"

namespace flapsim::mav {

/// How the added-mass force enters the equations.
enum class AddedMassCoupling {
  kStrong,  ///< Eq. (3.54): M_a on the left-hand side (stable under water)
  kLagged,  ///< explicit: -M_a q̈ of the previous step as a load (diverges under water)
};

/// Body-attitude formulation (spec §2.8).
enum class Attitude {
  kEuler,       ///< z-y-x Euler angles (3.11): singular at pitch ±π/2
  kDualEuler,   ///< two Euler sets with switching (3.28)-(3.34)
  kQuaternion,  ///< unit quaternion with the constraint-force treatment of |u| = 1 (3.36), (3.37)
};

/// Which equations move the vehicle (spec §2.9).
enum class Reduction {
  kFull,          ///< the reduced model (3.27) with wing inertia
  kMasslessWing,  ///< the 6-DOF body of (3.38) with wing pitch from Model 1, 2 or 3
  kTimeAveraged,  ///< (3.41): the massless-wing body under loads averaged over an inner loop
};

/// How a massless-wing model updates the wing pitch (spec §2.9).
enum class WingUpdate {
  kModel1 = 1,  ///< the wing rows of the full coupled model (3.27)
  kModel2 = 2,  ///< (3.39): the full wing row with the body's accelerations as given
  kModel3 = 3,  ///< (3.40): a single wing on a body at rest (body inertial effects dropped)
};

/// The two loops of the time-averaged model (Fig. 3.3c). The dissertation gives no values; the
/// defaults are one flapping period per outer step and 100 RK4 inner steps per period, from the
/// accuracy study in docs/theory/mav.md (the mean pitch moment is a small residual of a large
/// oscillating one: on a fixed body 100 predictor–corrector steps of Eq. 2.11 miss it 4-fold, 50
/// RK4 steps by 14 %, 100 by 2 %, 200 by 0.5 %).
struct TimeAveraging {
  int outer_periods = 1;      ///< Δt_out in flapping periods
  int inner_steps = 100;      ///< Δt_out / Δt_in
  integrate::Scheme inner_scheme = integrate::Scheme::kRk4;  ///< or kModifiedEuler (Eq. 2.11)
  WingUpdate wing_update = WingUpdate::kModel2;  ///< Model 2 (frozen body) or Model 3
};

/// Leg–ground bounce (3.60): each leg tip is pushed up by k (x_0 - x) while it is below the
/// height x_0 it had at t = 0 (the ground).
struct GroundContact {
  double stiffness = 0;        ///< k_leg [N/m]
  std::vector<Vec3> legs_b;    ///< leg-tip positions in F_b, from the body CoM [m]
  std::vector<double> ground;  ///< ground height under each leg (its initial x0 coordinate) [m]
};

/// Force (F0) and moment about the CoM (F_b) of the ground on the body.
std::pair<Vec3, Vec3> ground_loads(const GroundContact& g, const Vec3& r_b, const Mat3& R_b);

/// Everything that defines a flight; immutable.
struct FlightModel {
  MavModel vehicle;
  FlightAero aero;
  /// Commanded flap angle φ̂_i(t) of each wing, [0] = wing 1 (left) (kinematic φ_1 = -φ̂_1,
  /// φ_2 = +φ̂_2, spec §0.3); the same profile twice for symmetric flapping.
  std::array<control::Profile, 2> flap{control::Profile{control::Sinusoid{}},
                                       control::Profile{control::Sinusoid{}}};
  wing::HingeLimit bending;  ///< extra bending torque (3.59) on both pitch rows (kStiffness or kNone)
  AddedMassCoupling coupling = AddedMassCoupling::kStrong;
  Attitude attitude = Attitude::kDualEuler;
  std::optional<GroundContact> ground;  ///< (3.60), jumps from the ground
  /// PID control of amplitude and bias (3.44)-(3.46); replaces `flap` when set.
  std::optional<control::FlapControllerParams> controller;
  Reduction reduction = Reduction::kFull;
  WingUpdate wing_update = WingUpdate::kModel2;  ///< for kMasslessWing
  TimeAveraging averaging;                       ///< for kTimeAveraged
  /// The body held at its initial pose (a load balance): the wings flap and pitch on the full
  /// model's wing rows with q̈_b = 0; the body rows give the clamp's reaction. kFull only.
  bool clamped = false;
};

/// The frequency at which the flapping as a whole repeats [Hz]: the wings' common frequency, or
/// for different ones their greatest common divisor (100 and 50 Hz: 50 Hz) where their ratio is
/// a fraction p/q with p, q <= 64; 0 where the flapping is not periodic.
double flap_frequency(const FlightModel& m);

/// The commanded flap angles of both wings: the model's profile, or its controller's output.
class FlapCommander {
 public:
  explicit FlapCommander(const FlightModel& m);
  control::AngleSample command(int wing, double t) const;
  /// Feeds the controller the body state (first Euler set) after a step; no-op without one.
  void observe(double t, const Vec3& position, const Mat3& R_b, const Vec3& velocity,
               const Vec3& omega_b);
  bool active() const { return ctrl_.has_value(); }
  /// True when both wings follow one profile (no controller, equal profiles).
  bool shared() const { return shared_; }
  const std::optional<control::FlapController>& controller() const { return ctrl_; }

 private:
  const std::array<control::Profile, 2>* profiles_;
  bool shared_ = false;
  std::optional<control::FlapController> ctrl_;
};

/// z-y-x Euler angles [φ_b, θ_b, ψ_b] of a rotation R = R_x(φ) R_y(θ) R_z(ψ) (A.1a), θ in
/// [-π/2, π/2].
Vec3 euler_angles(const Mat3& R);
/// Euler-angle rates from the body angular velocity, Θ̇ = T_b⁻¹ ω_b (|cos θ_b| floored at 1e-9).
Vec3 euler_rates(const Vec3& Theta, const Vec3& omega_b);

/// Full coordinates and rates from the reduced state and the prescribed flaps at t; q[3..5] and
/// q̇[3..5] hold the parameters and rates of `chart`.
struct FullState {
  Vec10 q, qd;
  std::array<double, 2> phi_ddot{};
  BodyChart chart;
};

/// Writes the prescribed flap angles, rates and accelerations at t into s (φ_1 = -φ̂, φ_2 = +φ̂).
void set_flaps(const FlapCommander& cmd, double t, FullState& s);

/// The total equations at a state, M_tot q̈ + h = 0: M_tot = M (+ M_a when strongly coupled) and
/// h = C q̇ + ∂V/∂q − p + the extra bending torque (3.59) (+ M_a q̈_lag when lagged).
void total_equations(const FlightModel& fm, const FullState& s, const Kinematics& k,
                     const FlightLoads& L, const Vec10& qdd_lag, Mat10& M, Vec10& h);

/// Loads on the vehicle at a state: QS wings and body, buoyancy, ground contact (report_rows:
/// see flight_loads).
FlightLoads loads_at(const FlightModel& fm, const FullState& s, const Kinematics& k, double t,
                     bool report_rows = true);

/// The reduced-model ODE as a split system (integrate/schemes.hpp): state [q_r, q̇_r], with the
/// body attitude in Euler angles (one set, or the dual sets switching where |cos θ_b| < 1/√2).
/// With Reduction::kMasslessWing the accelerations are those of massless_wing.hpp.
class FlightDynamics {
 public:
  using State = std::array<double, 16>;
  using Load = FlightLoads;

  explicit FlightDynamics(const FlightModel& model);

  FullState full_state(double t, const State& y) const;
  Load load(double t, const State& y) const;
  State derivative(double t, const State& y, const Load& load) const;
  /// derivative(t, y, load(t, y)) with one evaluation of the kinematics.
  State rhs(double t, const State& y) const;
  /// Switches between the dual Euler sets (converting the state), and for the lagged coupling
  /// keeps the accelerations of the step just taken.
  void after_step(double t, State& y);
  bool projects_after_step() const {
    return model_.coupling == AddedMassCoupling::kLagged ||
           model_.attitude == Attitude::kDualEuler || commander_.active();
  }
  /// Without lagged added mass or a controller the only post-step change is the switch between
  /// the Euler sets: the adaptive scheme may start again after it.
  bool after_step_only_changes_coordinates() const {
    return model_.coupling != AddedMassCoupling::kLagged && !commander_.active();
  }
  const FlapCommander& commander() const { return commander_; }
  /// True while the primed (second) Euler set is in use.
  bool primed() const { return primed_; }
  /// Chart switches so far: the loads' generalized rows (M_a) are in the chart's coordinates.
  long load_epoch() const { return switches_; }

  /// Accelerations and drive torques at (t, y) for a load.
  PrescribedFlapAccel accelerations(double t, const State& y, const Load& load) const;
  const FlightModel& model() const { return model_; }

 private:
  PrescribedFlapAccel accelerations(const FullState& s, const Kinematics& k, const Load& L) const;
  State pack(const State& y, const Vec10& qdd) const;

  const FlightModel& model_;
  MavModel massless_;  ///< the vehicle without wing inertia (massless-wing body rows)
  FlapCommander commander_;
  Vec10 qdd_lag_ = Vec10::Zero();
  bool primed_ = false;
  long switches_ = 0;
};

/// The same flight with a unit-quaternion body attitude (3.36), (3.37): state
/// [r_b, u, θ_1, θ_2, ṙ_b, u̇, θ̇_1, θ̇_2]; the unit norm and the prescribed flaps are constraints
/// with Lagrange multipliers (the flap multipliers are the drive torques).
class QuaternionFlightDynamics {
 public:
  using State = std::array<double, 18>;
  using Load = FlightLoads;

  explicit QuaternionFlightDynamics(const FlightModel& model) : model_(model), commander_(model) {}
  /// Quasi-velocity state (ω_b in place of the attitude rates) for the equations and loads.
  FullState full_state(double t, const State& y) const;
  Load load(double t, const State& y) const;
  State derivative(double t, const State& y, const Load& load) const;
  State rhs(double t, const State& y) const;
  /// Renormalises u and removes the part of u̇ along u (the constraint and its rate); feeds the
  /// controller.
  void after_step(double t, State& y);
  bool projects_after_step() const { return true; }
  /// Accelerations (ν̇ = [r̈_b, ω̇_b, wing]) and drive torques.
  PrescribedFlapAccel accelerations(const FullState& s, const Kinematics& k, const Load& L,
                                    const State& y) const;
  const FlightModel& model() const { return model_; }
  const FlapCommander& commander() const { return commander_; }

 private:
  const FlightModel& model_;
  FlapCommander commander_;
};

/// Initial reduced state: body position, attitude and wing pitch (rates zero unless given).
FlightDynamics::State initial_state(const Vec10& q0, const Vec10& qd0);

/// One output sample of a flight: q, q̇ with the body attitude as the first Euler set (whatever
/// formulation integrated it); q̈ in the coordinates of the formulation.
struct FlightSample {
  double t = 0;
  Vec10 q, qd, qdd;
  std::array<double, 2> drive_torque{};
  Vec3 omega_b = Vec3::Zero();  ///< body angular velocity, F_b
  std::array<double, 2> amplitude{}, bias{};  ///< a_i, b_i of the flap command (3.44)
  double kinetic = 0, potential = 0;
  Momenta momenta;  ///< linear (F0) and angular about the F0 origin (F0)
  FlightLoads loads;    ///< as used by the equations (q̈ part in the added-mass matrix)
  ExternalLoads total;  ///< the loads with their q̈ part, for output
  /// Time-averaged model: the drive power averaged over the outer step this sample starts
  /// (its instantaneous power at t says nothing about the period's).
  std::optional<double> mean_drive_power;
  /// Clamped vehicle: the force (F0) and the moment about the CoM (F_b) the clamp applies on
  /// the body; zero in free flight.
  Vec3 clamp_force_0 = Vec3::Zero(), clamp_moment_b = Vec3::Zero();
};

/// Fills the output attitude of a sample (first Euler set and its rates) from R_b and ω_b.
void set_output_attitude(FlightSample& s, const Mat3& R_b, const Vec3& omega_b);

/// Integrates a flight from (q0, q̇0) with the model's reduction (the time-averaged model outputs
/// once per outer step, its loads being the averages over the step's inner loop) (flap entries are overwritten by the profile) and streams
/// samples; throws SimulationError if it diverges (samples before the failure delivered).
void simulate_flight(const FlightModel& model, const Vec10& q0, const Vec10& qd0, double t_end,
                     const integrate::StepSettings& steps,
                     const std::function<void(const FlightSample&)>& sink,
                     const integrate::ProgressFn& progress = {});

}  // namespace flapsim::mav
