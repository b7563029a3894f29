#pragma once
/// @file
/// Wing planform: the chordwise extent of each span station relative to the pitch (hinge) axis.
///
/// Convention (spec/dynamics.md §0.4): span coordinate r >= 0 outboard from the root along the
/// pitch axis; chordwise coordinate xi measured from the pitch axis toward the trailing edge, so
/// the leading edge is at xi_le = -d_h(r) and the trailing edge at xi_te = c(r) - d_h(r).

#include <string>
#include <vector>

namespace flapsim::aero {

/// Chordwise extent of one span station [m].
struct Section {
  double xi_le = 0;  ///< leading edge (negative when the LE is ahead of the axis)
  double xi_te = 0;  ///< trailing edge
  double chord() const { return xi_te - xi_le; }
};

/// A planform defined by an analytic chord law with a straight leading edge, or by a table.
class Planform {
 public:
  enum class Shape {
    kRectangle,    ///< c(r) = c_max
    kSemiEllipse,  ///< c(r) = c_max sqrt(1 - (r/R)^2): largest chord at the root, zero at the tip
    kEllipse,      ///< c(r) = c_max sqrt(1 - (2r/R - 1)^2): zero at root and tip
    kBio,          ///< c(r) = c_max sin^p(pi r / R), insect-like; p = 0.6 fits MAV I (spec §1.7)
    kTable,        ///< linear interpolation of (r, c, LE offset) rows
  };

  /// Analytic shape; `le_offset` = d_h, the distance from the LE back to the pitch axis.
  static Planform analytic(Shape shape, double span, double max_chord, double le_offset,
                           double exponent = 0.6);
  /// Tabulated stations r_i (increasing, from 0 or more to the span), chords and LE offsets d_h.
  static Planform table(std::vector<double> r, std::vector<double> chord,
                        std::vector<double> le_offset);
  /// Reads "r[unit],chord[unit],le_offset[unit]" CSV rows (units in the header, SI if none).
  static Planform read_csv(const std::string& file);

  Section section(double r) const;
  double span() const { return span_; }
  /// Innermost station with aerodynamic surface (0 for analytic shapes).
  double root_station() const { return r_.empty() ? 0.0 : r_.front(); }
  Shape shape() const { return shape_; }
  std::string shape_name() const;

 private:
  Shape shape_ = Shape::kRectangle;
  double span_ = 0, max_chord_ = 0, le_offset_ = 0, exponent_ = 0.6;
  std::vector<double> r_, chord_, le_;  // table only
};

/// Wing area [m^2] and area moments by Gauss–Legendre quadrature of the planform (independent
/// of the blade-element discretisation).
struct PlanformMoments {
  double area = 0;
  double mean_chord = 0;
  double r2_hat = 0;  ///< non-dimensional radius of the second moment of area, sqrt(S2/S)/R
};
PlanformMoments planform_moments(const Planform& p);

/// Mass properties of a thin uniform plate with this planform [kg, kg m^2], about the root point
/// in wing axes (x toward the LE, y along the pitch axis, z normal), products as tensor entries.
struct PlateInertia {
  double mass = 0;
  double Jx = 0, Jy = 0, Jz = 0, Jxy = 0;
  double x_c = 0, y_c = 0;  ///< CoM in wing axes (x_c < 0: behind the pitch axis)
};
PlateInertia thin_plate_inertia(const Planform& p, double mass);

}  // namespace flapsim::aero
