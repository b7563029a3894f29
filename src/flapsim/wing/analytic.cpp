#include "flapsim/wing/analytic.hpp"

#include <cmath>

namespace flapsim::wing {

FreeOscillation free_pitch_oscillation(double Jy, double kh, double theta0, double theta_dot0,
                                       double t) {
  const double w = std::sqrt(kh / Jy);
  const double c = std::cos(w * t), s = std::sin(w * t);
  return {theta0 * c + theta_dot0 / w * s, -theta0 * w * s + theta_dot0 * c};
}

}  // namespace flapsim::wing
