#pragma once
/// @file
/// Closed-form solutions the single-wing model must reproduce (verification as code).

namespace flapsim::wing {

/// Pitch of an undamped wing on its hinge spring with no flapping and no fluid:
/// J_y θ̈ + k_h θ = 0, so θ = θ0 cos ωt + (θ̇0/ω) sin ωt with ω = sqrt(k_h/J_y).
struct FreeOscillation {
  double theta = 0, theta_dot = 0;
};
FreeOscillation free_pitch_oscillation(double Jy, double kh, double theta0, double theta_dot0,
                                       double t);

}  // namespace flapsim::wing
