#pragma once
/// @file
/// Prescribed angle histories (flapping, and pitching in active mode): sinusoid with bias,
/// Fourier series, and tabulated samples with smooth (cubic-spline) derivatives.

#include <limits>
#include <memory>
#include <string>
#include <variant>
#include <vector>

namespace flapsim::control {

/// An angle and its first two time derivatives at one instant [rad, rad/s, rad/s^2].
struct AngleSample {
  double value = 0;
  double rate = 0;
  double accel = 0;
};

/// angle(t) = β(t) + amplitude * sin(2 pi f t + phase), with the drifting bias of Eqs. (3.57),
/// (3.58): β(t) = bias + drift_rate * min(t, drift_end).
struct Sinusoid {
  double amplitude = 0;
  double frequency = 0;
  double phase = 0;
  double bias = 0;
  double drift_rate = 0;                                   ///< a_0 [rad/s]
  double drift_end = std::numeric_limits<double>::infinity();  ///< t_c [s]
  bool operator==(const Sinusoid&) const = default;
};

/// angle(t) = a0 + sum_k [a_k cos(2 pi k f t) + b_k sin(2 pi k f t)], k = 1..n.
struct FourierSeries {
  double frequency = 0;
  double a0 = 0;
  std::vector<double> cos_coeffs;  ///< a_1..a_n
  std::vector<double> sin_coeffs;  ///< b_1..b_n
  bool operator==(const FourierSeries&) const = default;
};

/// Samples (t_i, angle_i) interpolated by a cubic spline (GSL): periodic when the table is one
/// period (first and last angle equal, repeated with that period), natural otherwise.
class TabulatedProfile {
 public:
  TabulatedProfile(std::vector<double> t, std::vector<double> angle, bool periodic);
  AngleSample evaluate(double t) const;
  bool periodic() const { return periodic_; }
  /// Time span of the table (its repetition period when periodic).
  double period() const { return t_.back() - t_.front(); }
  /// Flapping cycles the table holds (a measured record of several strokes); frequency() is
  /// cycles() / period().
  double cycles() const { return cycles_; }
  void set_cycles(double n) { cycles_ = n; }
  const std::vector<double>& times() const { return t_; }

 private:
  struct Spline;
  std::vector<double> t_, angle_;
  bool periodic_;
  double cycles_ = 1;
  std::shared_ptr<const Spline> spline_;
};

/// Any prescribed angle history.
class Profile {
 public:
  using Kind = std::variant<Sinusoid, FourierSeries, TabulatedProfile>;
  explicit Profile(Kind kind) : kind_(std::move(kind)) {}
  AngleSample evaluate(double t) const;
  /// Fundamental frequency [Hz]: given for sinusoid/Fourier, cycles/period for a periodic table,
  /// 0 for a non-periodic table (no cycles).
  double frequency() const;
  const Kind& kind() const { return kind_; }

 private:
  Kind kind_;
};

/// True when both are the same sinusoid or the same Fourier series (tables are not compared and
/// count as different): one evaluation then serves both.
bool identical(const Profile& a, const Profile& b);

/// Reads a two-column CSV ("t[unit],angle[unit]" header, units converted to SI) for a table.
TabulatedProfile read_profile_csv(const std::string& file);

}  // namespace flapsim::control
