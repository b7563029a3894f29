#include "flapsim/control/profile.hpp"

#include <fmt/format.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_spline.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "flapsim/core/constants.hpp"
#include "flapsim/core/error.hpp"
#include "flapsim/core/units.hpp"

namespace flapsim::control {

using constants::pi;

struct TabulatedProfile::Spline {
  gsl_spline* s = nullptr;
  ~Spline() { gsl_spline_free(s); }
};

TabulatedProfile::TabulatedProfile(std::vector<double> t, std::vector<double> angle,
                                   bool periodic)
    : t_(std::move(t)), angle_(std::move(angle)), periodic_(periodic) {
  if (t_.size() != angle_.size()) throw ConfigError("profile table: columns differ in length");
  const std::size_t min_points = periodic_ ? 5 : 3;
  if (t_.size() < min_points)
    throw ConfigError(fmt::format("profile table: needs at least {} samples, has {}", min_points,
                                  t_.size()));
  for (std::size_t i = 1; i < t_.size(); ++i)
    if (!(t_[i] > t_[i - 1]))
      throw ConfigError(fmt::format("profile table: time must increase (row {})", i + 1));
  if (periodic_ && std::abs(angle_.front() - angle_.back()) > 1e-9 * (1 + std::abs(angle_[0])))
    throw ConfigError("profile table: periodic table must end at its first angle");
  if (periodic_) angle_.back() = angle_.front();
  gsl_set_error_handler_off();
  auto sp = std::make_shared<Spline>();
  sp->s = gsl_spline_alloc(periodic_ ? gsl_interp_cspline_periodic : gsl_interp_cspline,
                           t_.size());
  if (sp->s == nullptr || gsl_spline_init(sp->s, t_.data(), angle_.data(), t_.size()) != 0)
    throw ConfigError("profile table: spline construction failed");
  spline_ = sp;
}

AngleSample TabulatedProfile::evaluate(double t) const {
  double tt = t;
  if (periodic_) {
    const double T = period();
    tt = t_.front() + std::fmod(t - t_.front(), T);
    if (tt < t_.front()) tt += T;
  } else if (const double tol = 1e-9 * (t_.back() - t_.front());
             t < t_.front() - tol || t > t_.back() + tol) {
    throw SimulationError(fmt::format(
        "tabulated profile evaluated at t = {:g} s, outside its table [{:g}, {:g}] s", t,
        t_.front(), t_.back()));
  }
  if (!periodic_) tt = std::clamp(tt, t_.front(), t_.back());  // round-off at the table ends
  // A null accelerator keeps evaluation free of shared mutable state (safe across threads).
  return {gsl_spline_eval(spline_->s, tt, nullptr), gsl_spline_eval_deriv(spline_->s, tt, nullptr),
          gsl_spline_eval_deriv2(spline_->s, tt, nullptr)};
}

namespace {

AngleSample eval(const Sinusoid& s, double t) {
  const double w = 2 * pi * s.frequency;
  const double a = w * t + s.phase;
  const double sn = std::sin(a), cs = std::cos(a);
  const bool drifting = t < s.drift_end;  // Eq. (3.58): constant bias after t_c
  const double bias = s.bias + s.drift_rate * (drifting ? t : s.drift_end);
  return {bias + s.amplitude * sn, s.amplitude * w * cs + (drifting ? s.drift_rate : 0.0),
          -s.amplitude * w * w * sn};
}

AngleSample eval(const FourierSeries& f, double t) {
  AngleSample out{f.a0, 0, 0};
  const double w = 2 * pi * f.frequency;
  const std::size_t n = std::max(f.cos_coeffs.size(), f.sin_coeffs.size());
  for (std::size_t k = 1; k <= n; ++k) {
    const double a = k <= f.cos_coeffs.size() ? f.cos_coeffs[k - 1] : 0.0;
    const double b = k <= f.sin_coeffs.size() ? f.sin_coeffs[k - 1] : 0.0;
    const double wk = w * static_cast<double>(k);
    const double c = std::cos(wk * t), s = std::sin(wk * t);
    out.value += a * c + b * s;
    out.rate += wk * (-a * s + b * c);
    out.accel += -wk * wk * (a * c + b * s);
  }
  return out;
}

AngleSample eval(const TabulatedProfile& p, double t) { return p.evaluate(t); }

}  // namespace

AngleSample Profile::evaluate(double t) const {
  return std::visit([t](const auto& k) { return eval(k, t); }, kind_);
}

bool identical(const Profile& a, const Profile& b) {
  if (const auto* s = std::get_if<Sinusoid>(&a.kind())) {
    const auto* t = std::get_if<Sinusoid>(&b.kind());
    return t != nullptr && *s == *t;
  }
  if (const auto* s = std::get_if<FourierSeries>(&a.kind())) {
    const auto* t = std::get_if<FourierSeries>(&b.kind());
    return t != nullptr && *s == *t;
  }
  return false;
}

double Profile::frequency() const {
  struct {
    double operator()(const Sinusoid& s) const { return s.frequency; }
    double operator()(const FourierSeries& f) const { return f.frequency; }
    double operator()(const TabulatedProfile& p) const {
      return p.periodic() ? p.cycles() / p.period() : 0.0;
    }
  } visitor;
  return std::visit(visitor, kind_);
}

namespace {

// "name[unit]" -> unit ("1" when absent, i.e. SI).
std::string unit_of(const std::string& header) {
  const auto a = header.find('['), b = header.rfind(']');
  if (a == std::string::npos || b == std::string::npos || b < a) return "";
  return header.substr(a + 1, b - a - 1);
}

}  // namespace

TabulatedProfile read_profile_csv(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw ConfigError(fmt::format("{}: cannot open profile table", file));
  std::string line;
  if (!std::getline(in, line)) throw ConfigError(fmt::format("{}: empty profile table", file));
  std::stringstream hs(line);
  std::string h_t, h_a, extra;
  std::getline(hs, h_t, ',');
  std::getline(hs, h_a, ',');
  if (h_a.empty() || std::getline(hs, extra, ','))
    throw ConfigError(fmt::format("{}:1: expected a header of two columns, e.g. t[s],phi[rad]",
                                  file));
  double t_scale = 1, a_scale = 1;
  try {
    const std::string ut = unit_of(h_t), ua = unit_of(h_a);
    if (!ut.empty()) t_scale = units::to_si("1 " + ut, {"s"});
    if (!ua.empty()) a_scale = units::to_si("1 " + ua, {"rad"});
  } catch (const std::invalid_argument& e) {
    throw ConfigError(fmt::format("{}:1: header units: {}", file, e.what()));
  }
  std::vector<double> t, a;
  int row = 1;
  while (std::getline(in, line)) {
    ++row;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::stringstream ls(line);
    std::string c1, c2;
    std::getline(ls, c1, ',');
    std::getline(ls, c2, ',');
    std::string extra_cell;
    const auto v1 = units::parse_number(c1), v2 = units::parse_number(c2);
    if (!v1 || !v2 || !std::isfinite(*v1) || !std::isfinite(*v2) || std::getline(ls, extra_cell, ','))
      throw ConfigError(fmt::format("{}:{}: expected two numbers, got '{}'", file, row, line));
    t.push_back(*v1 * t_scale);
    a.push_back(*v2 * a_scale);
  }
  const bool periodic = t.size() >= 2 && std::abs(a.front() - a.back()) <= 1e-9 * (1 + std::abs(a[0]));
  try {
    return TabulatedProfile(std::move(t), std::move(a), periodic);
  } catch (const ConfigError& e) {
    throw ConfigError(fmt::format("{}: {}", file, e.what()));
  }
}

}  // namespace flapsim::control
