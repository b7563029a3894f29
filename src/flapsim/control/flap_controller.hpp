#pragma once
/// @file
/// PID control of the flapping amplitude and bias, Eqs. (3.44)-(3.46): the commanded flap angle
/// of wing i is φ̂_i(t) = â_i(t) sin(2π f t) + b̂_i(t), with a_i, b_i updated from the body-state
/// error every sampling period T_s.

#include <array>
#include <vector>

#include <Eigen/Core>

#include "flapsim/control/profile.hpp"

namespace flapsim::control {

using Vec6 = Eigen::Matrix<double, 6, 1>;
using Row6 = Eigen::Matrix<double, 1, 6>;

/// PID gains on the six body coordinates [x_b, y_b, z_b, φ_b, θ_b, ψ_b] (one row each).
struct PidGains {
  Row6 P = Row6::Zero(), I = Row6::Zero(), D = Row6::Zero();
};

/// Immutable controller parameters, per wing (roll needs opposite-signed amplitude gains).
struct FlapControllerParams {
  double amplitude = 0;   ///< Φ_0 [rad]
  double bias = 0;        ///< β_0 [rad]
  double frequency = 0;   ///< f [Hz]
  double sampling_period = 0;  ///< T_s [s] (> time step)
  Vec6 reference = Vec6::Zero();  ///< q_b,ref
  std::array<PidGains, 2> amplitude_gains, bias_gains;  ///< K_a^(i), K_b^(i)
};

/// The controller's state: integral of the error and the history of updates.
///
/// Between updates the stored a_i, b_i are joined by a C² quintic transition over one sampling
/// period (the dissertation fits splines to the history, Eq. 3.46, without giving their order):
/// the commanded angle then has continuous rate and acceleration, which the prescribed-flap
/// equations of motion need, at the price of one period of delay.
class FlapController {
 public:
  explicit FlapController(const FlapControllerParams& p);
  /// Updates a_i, b_i at time t from the body state (q_b, q̇_b) when a sampling instant is due;
  /// returns true if it updated.
  bool update(double t, const Vec6& q_b, const Vec6& qd_b);
  /// Commanded flap angle of wing i (0 = left) at time t, with rate and acceleration (3.46).
  AngleSample command(int wing, double t) const;
  /// Latest amplitude and bias of wing i.
  double amplitude(int wing) const { return a_[wing]; }
  double bias(int wing) const { return b_[wing]; }
  const FlapControllerParams& params() const { return p_; }

 private:
  FlapControllerParams p_;
  double next_update_ = 0, last_update_ = 0;
  Vec6 integral_ = Vec6::Zero();
  bool started_ = false;
  std::array<double, 2> a_{}, b_{}, a_prev_{}, b_prev_{};
};

}  // namespace flapsim::control
