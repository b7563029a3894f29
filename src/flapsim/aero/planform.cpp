#include "flapsim/aero/planform.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "flapsim/core/constants.hpp"
#include "flapsim/core/error.hpp"
#include "flapsim/core/units.hpp"

namespace flapsim::aero {

Planform Planform::analytic(Shape shape, double span, double max_chord, double le_offset,
                            double exponent) {
  if (shape == Shape::kTable) throw ConfigError("Planform::analytic: use Planform::table");
  Planform p;
  p.shape_ = shape;
  p.span_ = span;
  p.max_chord_ = max_chord;
  p.le_offset_ = le_offset;
  p.exponent_ = exponent;
  return p;
}

Planform Planform::table(std::vector<double> r, std::vector<double> chord,
                         std::vector<double> le_offset) {
  if (r.size() < 2 || r.size() != chord.size() || r.size() != le_offset.size())
    throw ConfigError("planform table: needs at least 2 rows of (r, chord, le_offset)");
  for (std::size_t i = 0; i < r.size(); ++i) {
    if (i > 0 && !(r[i] > r[i - 1]))
      throw ConfigError(fmt::format("planform table: r must increase (row {})", i + 1));
    if (chord[i] < 0) throw ConfigError(fmt::format("planform table: negative chord (row {})", i + 1));
  }
  if (r.front() < 0) throw ConfigError("planform table: r must be >= 0");
  Planform p;
  p.shape_ = Shape::kTable;
  p.span_ = r.back();
  p.max_chord_ = *std::max_element(chord.begin(), chord.end());
  p.r_ = std::move(r);
  p.chord_ = std::move(chord);
  p.le_ = std::move(le_offset);
  return p;
}

Planform Planform::read_csv(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw ConfigError(fmt::format("{}: cannot open planform table", file));
  std::string line;
  if (!std::getline(in, line)) throw ConfigError(fmt::format("{}: empty planform table", file));
  std::vector<double> scale;
  {
    std::stringstream hs(line);
    std::string h;
    while (std::getline(hs, h, ',')) {
      const auto a = h.find('['), b = h.rfind(']');
      double s = 1;
      if (a != std::string::npos && b != std::string::npos && b > a) {
        try {
          s = units::to_si("1 " + h.substr(a + 1, b - a - 1), {"m"});
        } catch (const std::invalid_argument& e) {
          throw ConfigError(fmt::format("{}:1: column '{}': {}", file, h, e.what()));
        }
      }
      scale.push_back(s);
    }
  }
  if (scale.size() != 3)
    throw ConfigError(fmt::format(
        "{}:1: expected the header r[mm],chord[mm],le_offset[mm] (3 columns), got {}", file,
        scale.size()));
  std::vector<double> cols[3];
  int row = 1;
  while (std::getline(in, line)) {
    ++row;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::stringstream ls(line);
    std::string cell;
    int k = 0;
    try {
      while (std::getline(ls, cell, ',')) {
        if (k >= 3) throw std::invalid_argument("too many columns");
        const auto v = units::parse_number(cell);
        if (!v || !std::isfinite(*v)) throw std::invalid_argument("not a number");
        cols[k].push_back(*v * scale[k]);
        ++k;
      }
      if (k != 3) throw std::invalid_argument("too few columns");
    } catch (const std::exception&) {
      throw ConfigError(fmt::format("{}:{}: expected three numbers, got '{}'", file, row, line));
    }
  }
  try {
    return table(cols[0], cols[1], cols[2]);
  } catch (const ConfigError& e) {
    throw ConfigError(fmt::format("{}: {}", file, e.what()));
  }
}

Section Planform::section(double r) const {
  const double R = span_;
  const double x = std::clamp(r / R, 0.0, 1.0);
  double c = 0, d = le_offset_;
  switch (shape_) {
    case Shape::kRectangle: c = max_chord_; break;
    case Shape::kSemiEllipse: c = max_chord_ * std::sqrt(std::max(0.0, 1 - x * x)); break;
    case Shape::kEllipse: {
      const double u = 2 * x - 1;
      c = max_chord_ * std::sqrt(std::max(0.0, 1 - u * u));
      break;
    }
    case Shape::kBio: c = max_chord_ * std::pow(std::sin(constants::pi * x), exponent_); break;
    case Shape::kTable: {
      if (r <= r_.front() || r >= r_.back()) {
        if (r < r_.front() || r > r_.back()) return {0, 0};
        const std::size_t i = r <= r_.front() ? 0 : r_.size() - 1;
        return {-le_[i], chord_[i] - le_[i]};
      }
      const auto it = std::upper_bound(r_.begin(), r_.end(), r);
      const std::size_t i = static_cast<std::size_t>(it - r_.begin()) - 1;
      const double w = (r - r_[i]) / (r_[i + 1] - r_[i]);
      c = (1 - w) * chord_[i] + w * chord_[i + 1];
      d = (1 - w) * le_[i] + w * le_[i + 1];
      break;
    }
  }
  return {-d, c - d};
}

std::string Planform::shape_name() const {
  switch (shape_) {
    case Shape::kRectangle: return "rectangle";
    case Shape::kSemiEllipse: return "semi-ellipse";
    case Shape::kEllipse: return "ellipse";
    case Shape::kBio: return "bio";
    case Shape::kTable: return "table";
  }
  return "?";
}

namespace {

template <class F>
double gauss_legendre(F&& f, double a, double b, int panels) {
  static constexpr double xg[4] = {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563,
                                   0.8611363115940526};
  static constexpr double wg[4] = {0.3478548451374538, 0.6521451548625461, 0.6521451548625461,
                                   0.3478548451374538};
  const double h = (b - a) / panels;
  double sum = 0;
  for (int i = 0; i < panels; ++i) {
    const double m = a + (i + 0.5) * h;
    for (int k = 0; k < 4; ++k) sum += wg[k] * f(m + 0.5 * h * xg[k]);
  }
  return 0.5 * h * sum;
}


// Composite Gauss–Legendre (4 points on each of n panels) of f(r) over [a, b] after the change of
// variable r = a + (b - a)(1 - cos πu)/2, which clusters points at both ends and makes the
// square-root end behaviour of elliptic chord laws smooth in u.
template <class F>
double integrate_span(F&& f, double a, double b, int panels = 400) {
  const auto g = [&](double u) {
    return f(a + (b - a) * 0.5 * (1 - std::cos(constants::pi * u))) * (b - a) * 0.5 *
           constants::pi * std::sin(constants::pi * u);
  };
  return gauss_legendre(g, 0.0, 1.0, panels);
}

}  // namespace

PlanformMoments planform_moments(const Planform& p) {
  const double a = p.root_station(), b = p.span();
  PlanformMoments m;
  m.area = integrate_span([&](double r) { return p.section(r).chord(); }, a, b);
  const double s2 = integrate_span([&](double r) { return r * r * p.section(r).chord(); }, a, b);
  m.mean_chord = m.area / (b - a);
  m.r2_hat = std::sqrt(s2 / m.area) / b;
  return m;
}

PlateInertia thin_plate_inertia(const Planform& p, double mass) {
  const double a = p.root_station(), b = p.span();
  const double area = planform_moments(p).area;
  const double sigma = mass / area;  // areal density
  PlateInertia J;
  J.mass = mass;
  // Section integrals in wing axes, x = -xi: ∫x^2 dξ = (ξte³-ξle³)/3, ∫x dξ = -(ξte²-ξle²)/2.
  J.Jx = sigma * integrate_span([&](double r) { return r * r * p.section(r).chord(); }, a, b);
  J.Jy = sigma * integrate_span(
                     [&](double r) {
                       const Section s = p.section(r);
                       return (std::pow(s.xi_te, 3) - std::pow(s.xi_le, 3)) / 3.0;
                     },
                     a, b);
  J.Jz = J.Jx + J.Jy;  // thin plate: perpendicular-axis theorem
  const double first_x = integrate_span(
      [&](double r) {
        const Section s = p.section(r);
        return -(s.xi_te * s.xi_te - s.xi_le * s.xi_le) / 2.0;
      },
      a, b);
  const double first_xy = integrate_span(
      [&](double r) {
        const Section s = p.section(r);
        return -r * (s.xi_te * s.xi_te - s.xi_le * s.xi_le) / 2.0;
      },
      a, b);
  J.Jxy = -sigma * first_xy;  // tensor entry -∫xy dm
  J.x_c = first_x / area;
  J.y_c = integrate_span([&](double r) { return r * p.section(r).chord(); }, a, b) / area;
  return J;
}

}  // namespace flapsim::aero
