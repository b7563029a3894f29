#pragma once
/// @file
/// Blade-element discretisation of a planform: N span strips of equal width, each evaluated at its
/// mid-span station (midpoint rule), with the chordwise integrals of the QS terms in closed form.

#include <vector>

#include "flapsim/aero/planform.hpp"

namespace flapsim::aero {

/// Default number of blade elements: the QS mean lift changes by < 0.1 % from 50 to 400
/// elements for the shipped planforms (docs/theory/wing.md).
inline constexpr int kDefaultBladeElements = 50;

/// Per-element geometry [m] and, precomputed, the span sums that the QS loads reduce to when the
/// incident-velocity direction is the same on every strip (root at rest; Eq. (2.14) in hover).
struct BladeElements {
  std::vector<double> r;      ///< mid-span station
  std::vector<double> dr;     ///< strip width
  std::vector<double> chord;  ///< c(r)
  std::vector<double> d_h;    ///< LE-to-pitch-axis distance, -xi_le
  std::vector<double> x_d;    ///< section midpoint behind the axis, c/2 - d_h
  std::vector<double> i1;     ///< ∫ xi |xi| dxi over the chord (rotational damping force)
  std::vector<double> i2;     ///< ∫ xi^2 |xi| dxi over the chord (rotational damping moment)

  /// Span sums Σ(...)dr used by the uniform-incidence evaluation (names spell the integrand).
  struct Sums {
    double c_r2 = 0, c_r3 = 0, c2_r2 = 0, dh_c_r2 = 0;            // translational
    double r_c2 = 0, r2_c2 = 0, r_c3 = 0, dh_r_c2 = 0;            // rotational circulation
    double i1 = 0, r_i1 = 0, i2 = 0;                              // rotational damping
    double c2 = 0, xd_c2 = 0, r_xd_c2 = 0, xd2_c2 = 0;            // added mass
  } sums;

  int size() const { return static_cast<int>(r.size()); }
};

/// Discretises `planform` into `n` equal-width strips between its root station and its span.
BladeElements make_blade_elements(const Planform& planform, int n);

}  // namespace flapsim::aero
