#pragma once
/// @file
/// The time-averaged model (spec §2.9, Eq. 3.41, Fig. 3.3c): the body of the massless-wing model
/// (3.38) moves under loads averaged over one outer step Δt_out, and an inner loop of
/// Δt_out / Δt_in steps integrates the wing pitch with the body frozen to produce the averages.
///
/// Conventions (not reported in the dissertation, recorded in docs/theory/mav.md):
///  * the frozen body keeps its position, attitude, velocity and angular velocity from the start
///    of the outer step, and its acceleration from the previous one (as in Model 2);
///  * averages are trapezoidal over the inner steps (spectrally accurate for periodic loads);
///    the wing moments are averaged in F_b, ⟨R_iᵀ τ_i⟩, forces in F0;
///  * the averaged loads are held fixed over the outer step, which is one classic RK4 step of the
///    body equations; gravity, gyroscopic terms and ground contact are evaluated at every stage.

#include <array>
#include <functional>
#include <utility>

#include "flapsim/mav/flight.hpp"

namespace flapsim::mav {

/// The wings alone on a frozen body: state [θ_1, θ_2, θ̇_1, θ̇_2], a split system for the
/// integrators of integrate/schemes.hpp. Loads are the QS loads without ground contact.
class FrozenBodyWings {
 public:
  using State = std::array<double, 4>;
  using Load = FlightLoads;

  /// `body` holds the body entries of q, q̇ and the chart; `qdd_body` the body accelerations
  /// used by Model 2 (ignored by Model 3).
  FrozenBodyWings(const FlightModel& model, const FlapCommander& cmd, const FullState& body,
                  const Vec10& qdd_body, WingUpdate update);
  FullState full_state(double t, const State& w) const;
  Load load(double t, const State& w) const;
  State derivative(double t, const State& w, const Load& L) const;
  /// q̈ of the full state: body entries as given, flaps prescribed, wings from their rows.
  Vec10 accelerations(double t, const State& w, const Load& L) const;
  /// load() and accelerations() with one evaluation of the kinematics (report_rows: see
  /// flight_loads; the stages that only advance the state do not need them); with
  /// `drive_power`, also Σ τ_i φ̇_i of the flap rows (3.26) for those accelerations.
  std::pair<Load, Vec10> evaluate(double t, const State& w, bool report_rows = true,
                                  double* drive_power = nullptr) const;
  const FlightModel& model() const { return model_; }

 private:
  Load loads(double t, const FullState& s, const Kinematics& k, bool report_rows = true) const;
  Vec10 accelerations(const FullState& s, const Kinematics& k, const Load& L) const;

  const FlightModel& model_;
  const FlapCommander& cmd_;
  FullState body_;
  Vec10 qdd_body_;
  WingUpdate update_;
};

/// Loads averaged over one inner loop, in the form the body equations take them.
struct AveragedLoads {
  Vec3 force_0 = Vec3::Zero();   ///< Σ ⟨f_ae⟩ of wings and body, buoyancy, F0 [N]
  Vec3 moment_b = Vec3::Zero();  ///< ⟨τ_b + Σ r_r,i × R_b f_i + R_iᵀ τ_i⟩ about the CoM, F_b [N*m]
  Eigen::Matrix<double, 6, 6> added_mass = Eigen::Matrix<double, 6, 6>::Zero();  ///< ⟨M_a⟩ body block
  FlightLoads loads;             ///< every load averaged, for output
  double drive_power = 0.0;      ///< ⟨Σ τ_i φ̇_i⟩ over the inner loop [W]
};

/// Runs one inner loop from t over `span` seconds with `steps` steps of `scheme`, starting from
/// (and advancing) the wing state w; returns the averages.
AveragedLoads inner_loop(const FrozenBodyWings& wings, double t, double span, int steps,
                         integrate::Scheme scheme, FrozenBodyWings::State& w);

/// Body accelerations [r̈_b, ρ̈] of the massless-wing body (3.38) under averaged loads (3.41) and
/// the ground contact, at the body state of `s` (chart included).
Eigen::Matrix<double, 6, 1> averaged_body_accelerations(const FlightModel& fm, const FullState& s,
                                                        const AveragedLoads& avg);

/// Integrates the time-averaged model from (q0, q̇0) to the last whole outer step at or before
/// t_end; one sample per outer step (the state at its start and the averages over it).
void simulate_time_averaged(const FlightModel& model, const Vec10& q0, const Vec10& qd0,
                            double t_end, const std::function<void(const FlightSample&)>& sink,
                            const integrate::ProgressFn& progress = {});

}  // namespace flapsim::mav
