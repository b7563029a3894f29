#pragma once
/// @file
/// Free flight of the vehicle with prescribed flapping and passive pitching (Chapter 3): the
/// reduced model (3.27) on q_r = [x_b, y_b, z_b, φ_b, θ_b, ψ_b, θ_1, θ_2] with QS loads, the
/// strongly coupled added mass (3.54) and the extra bending torque (3.59).

#include <array>
#include <functional>
#include <string>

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

/// Everything that defines a flight; immutable.
struct FlightModel {
  MavModel vehicle;
  FlightAero aero;
  /// Commanded flap angle φ̂(t) of both wings (kinematic φ_i = σ_i φ̂, spec §0.3).
  control::Profile flap{control::Sinusoid{}};
  wing::HingeLimit bending;  ///< extra bending torque (3.59) on both pitch rows (kStiffness or kNone)
  AddedMassCoupling coupling = AddedMassCoupling::kStrong;
};

/// Full coordinates and rates from the reduced state and the prescribed flaps at t.
struct FullState {
  Vec10 q, qd;
  std::array<double, 2> phi_ddot{};
};

/// The reduced-model ODE as a split system (integrate/schemes.hpp): state [q_r, q̇_r].
class FlightDynamics {
 public:
  using State = std::array<double, 16>;
  using Load = FlightLoads;

  explicit FlightDynamics(const FlightModel& model);

  FullState full_state(double t, const State& y) const;
  Load load(double t, const State& y) const;
  State derivative(double t, const State& y, const Load& load) const;
  /// Lagged coupling: keeps the accelerations of the step just taken.
  void after_step(double t, State& y);
  bool projects_after_step() const { return model_.coupling == AddedMassCoupling::kLagged; }

  /// Accelerations and drive torques at (t, y) for a load.
  PrescribedFlapAccel accelerations(double t, const State& y, const Load& load) const;
  const FlightModel& model() const { return model_; }

 private:
  const FlightModel& model_;
  Vec10 qdd_lag_ = Vec10::Zero();
};

/// Initial reduced state: body position, attitude and wing pitch (rates zero unless given).
FlightDynamics::State initial_state(const Vec10& q0, const Vec10& qd0);

/// One output sample of a flight.
struct FlightSample {
  double t = 0;
  Vec10 q, qd, qdd;
  std::array<double, 2> drive_torque{};
  double kinetic = 0, potential = 0;
  FlightLoads loads;    ///< as used by the equations (q̈ part in the added-mass matrix)
  ExternalLoads total;  ///< the loads with their q̈ part, for output
};

/// Integrates a flight from (q0, q̇0) (flap entries are overwritten by the profile) and streams
/// samples; throws SimulationError if it diverges (samples before the failure delivered).
void simulate_flight(const FlightModel& model, const Vec10& q0, const Vec10& qd0, double t_end,
                     const integrate::StepSettings& steps,
                     const std::function<void(const FlightSample&)>& sink,
                     const integrate::ProgressFn& progress = {});

}  // namespace flapsim::mav
