#include "flapsim/control/flap_controller.hpp"

#include <algorithm>
#include <cmath>

#include "flapsim/core/constants.hpp"

namespace flapsim::control {

FlapController::FlapController(const FlapControllerParams& p) : p_(p) {
  a_ = a_prev_ = {p.amplitude, p.amplitude};
  b_ = b_prev_ = {p.bias, p.bias};
}

bool FlapController::update(double t, const Vec6& q_b, const Vec6& qd_b) {
  if (started_ && t < next_update_ - 1e-12 * p_.sampling_period) return false;
  const Vec6 e = q_b - p_.reference;  // e_b = q_b - q_b,ref (3.45)
  if (started_) integral_ += e * (t - last_update_);
  for (int i = 0; i < 2; ++i) {
    a_prev_[i] = a_[i];
    b_prev_[i] = b_[i];
    const PidGains& Ka = p_.amplitude_gains[i];
    const PidGains& Kb = p_.bias_gains[i];
    a_[i] = p_.amplitude + Ka.P.dot(e) + Ka.I.dot(integral_) + Ka.D.dot(qd_b);  // (3.45)
    b_[i] = p_.bias + Kb.P.dot(e) + Kb.I.dot(integral_) + Kb.D.dot(qd_b);
  }
  if (!started_) a_prev_ = a_, b_prev_ = b_;
  started_ = true;
  last_update_ = t;
  next_update_ = t + p_.sampling_period;
  return true;
}

AngleSample FlapController::command(int i, double t) const {
  // Quintic transition S(τ) = 10τ³ - 15τ⁴ + 6τ⁵ from the previous to the latest update.
  const double T = p_.sampling_period;
  const double tau = std::clamp((t - last_update_) / T, 0.0, 1.0);
  const double S = tau * tau * tau * (10 - 15 * tau + 6 * tau * tau);
  const double dS = 30 * tau * tau * (1 - tau) * (1 - tau) / T;
  const double ddS = 60 * tau * (1 - tau) * (1 - 2 * tau) / (T * T);
  const double da = a_[i] - a_prev_[i], db = b_[i] - b_prev_[i];
  const double a = a_prev_[i] + da * S, ad = da * dS, add = da * ddS;
  const double b = b_prev_[i] + db * S, bd = db * dS, bdd = db * ddS;
  const double w = 2 * constants::pi * p_.frequency;
  const double s = std::sin(w * t), c = std::cos(w * t);
  // Eq. (3.44) and its derivatives (3.46).
  return {a * s + b, ad * s + w * a * c + bd, add * s + 2 * w * ad * c - w * w * a * s + bdd};
}

}  // namespace flapsim::control
