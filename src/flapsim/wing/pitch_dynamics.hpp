#pragma once
/// @file
/// Passive pitching of a wing on a prescribed flapping profile: Eqs. (2.7), (2.8), (2.10),
/// the hinge-limit models (2.22)/(2.23) and the added-inertia form (2.25).
///
/// State y = [θ, θ̇, W_drive]: pitch angle, its rate, and the work done by the flapping drive
/// (integrated alongside so that energy balances hold to integrator accuracy).

#include <array>

#include "flapsim/aero/qs_wing.hpp"
#include "flapsim/control/profile.hpp"
#include "flapsim/wing/wing_model.hpp"

namespace flapsim::wing {

/// Angular velocity and acceleration of the wing frame for flap φ and pitch θ, Eq. (2.4):
/// ω = [φ̇ cos θ, θ̇, φ̇ sin θ] in F_w, ω̇ its component-wise derivative (root at rest).
aero::WingMotion wing_motion(const control::AngleSample& phi, double theta, double theta_dot,
                             double theta_ddot);
/// The same with cos θ and sin θ already known.
aero::WingMotion wing_motion(const control::AngleSample& phi, double cos_theta, double sin_theta,
                             double theta_dot, double theta_ddot);

/// Extra hinge torque of the enlarged stiffness–damping limit, Eq. (2.23) (0 inside the limit).
double limit_torque(const HingeLimit& limit, double theta, double theta_dot);

/// Rate scale of the geometric limiter, Eq. (2.22): 1 inside θ_limit, falling linearly to 0
/// across the band Δθ_limit.
double limiter_scale(const HingeLimit& limit, double theta);

/// Strain energy of the hinge spring, ½ k_h θ², plus that of the enlarged-stiffness limit (2.23)
/// beyond θ_limit.
double strain_energy(const Hinge& hinge, double theta);

/// Kinetic energy of the wing, Eq. (2.5) (with J_z in place of J_x + J_y when not a thin plate).
double kinetic_energy(const WingInertia& J, double phi_dot, double theta, double theta_dot);

/// The pitching ODE as a split system for the integrators of integrate/schemes.hpp.
class PitchDynamics {
 public:
  using State = std::array<double, 3>;
  using Load = aero::QsLoads;

  explicit PitchDynamics(const WingModel& model);

  /// QS loads at (t, y) without the θ̈ part of the added-mass term (implicit form) or with the
  /// previous step's θ̈ (lagged form). This is what a flow solver would return at t_n.
  Load load(double t, const State& y) const;
  /// ẏ for the given (possibly frozen) load: Eq. (2.10) / (2.25) and Ẇ = τ_drive φ̇.
  State derivative(double t, const State& y, const Load& load) const;
  /// derivative(t, y, load(t, y)) in one pass: the profile and the trigonometry of θ once.
  State rhs(double t, const State& y) const;
  /// Post-step hook: geometric limiter (2.22) and the lagged θ̈ of the explicit form.
  void after_step(double t, State& y);
  /// Whether after_step() changes anything for this model.
  bool projects_after_step() const {
    return model_.hinge.limit.kind == HingeLimit::Kind::kGeometric ||
           model_.added_inertia == AddedInertia::kLagged;
  }

  /// Pitch acceleration for a load (the second component of derivative()).
  double theta_ddot(double t, const State& y, const Load& load) const;
  /// Adds the θ̈ part of the added-mass term to a load from load() (for output). Exact: that
  /// term is linear in θ̈.
  Load full_load(Load load, double theta_ddot) const;
  /// Flap driving torque of Eq. (2.8) for full loads.
  double drive_torque(const control::AngleSample& phi, const State& y, double theta_ddot,
                      const Load& full) const;

  const WingModel& model() const { return model_; }
  double lagged_theta_ddot() const { return theta_ddot_lag_; }

 private:
  double theta_ddot(const control::AngleSample& phi, const State& y, const Load& load) const;
  // Eq. (2.7)/(2.25) and Eq. (2.8) with cos θ and sin θ known.
  double pitch_accel(const control::AngleSample& phi, double c, double s, double th, double thd,
                     double tau_ae_y) const;
  double drive_torque(const control::AngleSample& phi, double c, double s, double thd,
                      double th_dd, const aero::Vec3& tau_ae) const;
  // Shared core of derivative() and rhs().
  State derivative(const control::AngleSample& phi, double c, double s, const State& y,
                   const Load& load) const;

  const WingModel& model_;
  double j_add_implicit_ = 0;  // J_add on the left-hand side (Eq. 2.25), else 0
  aero::Vec3 dtau_dthdd_ = aero::Vec3::Zero();  // ∂τ_ae/∂θ̈ of the added-mass term (implicit form)
  double theta_ddot_lag_ = 0;  // θ̈ of the last step, lagged form only
};

}  // namespace flapsim::wing
