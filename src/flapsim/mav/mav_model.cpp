#include "flapsim/mav/mav_model.hpp"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

#include "flapsim/core/constants.hpp"
#include "flapsim/core/error.hpp"

namespace flapsim::mav {
namespace {

void check_inertia(const Mat3& J, const std::string& what) {
  if (!J.isApprox(J.transpose(), 1e-12))
    throw ConfigError(fmt::format("{}: inertia matrix is not symmetric", what));
  const Eigen::SelfAdjointEigenSolver<Mat3> es(J);
  const Vec3 p = es.eigenvalues();
  if (p.minCoeff() <= 0)
    throw ConfigError(fmt::format("{}: inertia matrix is not positive definite (principal "
                                  "moments {:g}, {:g}, {:g} kg*m^2)",
                                  what, p(0), p(1), p(2)));
  // Principal moments of a rigid body obey the triangle inequality.
  if (p(0) + p(1) < p(2) * (1 - 1e-9))
    throw ConfigError(fmt::format("{}: principal moments {:g}, {:g}, {:g} kg*m^2 violate the "
                                  "triangle inequality",
                                  what, p(0), p(1), p(2)));
}

const char* wing_part(int i) { return i == 0 ? "wings.left" : "wings.right"; }

// The CoM of a wing lies over its planform: at a span station of the wing and between that
// station's leading and trailing edges (F_i: x toward the LE, y along the hinge, the left wing
// spanning y < 0).
void check_com_over_planform(const WingParams& w, int i) {
  const aero::Planform& p = w.planform;
  if (!(p.span() > 0)) return;
  const double r = i == 0 ? -w.com_i.y() : w.com_i.y();  // outboard span coordinate
  const double xi = -w.com_i.x();                         // toward the TE from the hinge
  constexpr double tol = 1e-9;                            // [m]
  if (r < p.root_station() - tol || r > p.span() + tol)
    throw ConfigError(fmt::format("{}: the CoM is {:.4g} mm outboard of the root, outside the "
                                  "planform's span ({:.4g}..{:.4g} mm)",
                                  wing_part(i), r * 1e3, p.root_station() * 1e3, p.span() * 1e3));
  const aero::Section s = p.section(r);
  if (xi < s.xi_le - tol || xi > s.xi_te + tol)
    throw ConfigError(fmt::format("{}: the CoM is {:.4g} mm behind the hinge at {:.4g} mm span, "
                                  "off the planform's chord there ({:.4g}..{:.4g} mm)",
                                  wing_part(i), xi * 1e3, r * 1e3, s.xi_le * 1e3, s.xi_te * 1e3));
}

// The wing roots sit on the body's surface or outside it, wing 1 on the left (spec §0.3).
void check_root(const BodyParams& b, const WingParams& w, int i) {
  const Vec3& r = w.root_b;
  if ((i == 0 && r.y() > 0) || (i == 1 && r.y() < 0))
    throw ConfigError(fmt::format("{}: root at y_b = {:.4g} mm is on the {} side (wing 1 is the "
                                  "left wing, y_b < 0)",
                                  wing_part(i), r.y() * 1e3, r.y() > 0 ? "right" : "left"));
  if (!(b.diameter > 0) || !(b.length > 0)) return;
  const double radial = std::hypot(r.y(), r.z());
  const bool along = r.x() > -(b.length - b.head_to_com) && r.x() < b.head_to_com;
  if (along && radial < 0.5 * b.diameter * (1 - 1e-9))
    throw ConfigError(fmt::format("{}: root at [{:.4g}, {:.4g}, {:.4g}] mm lies inside the body "
                                  "(a cylinder of diameter {:.4g} mm, {:.4g} mm from the axis)",
                                  wing_part(i), r.x() * 1e3, r.y() * 1e3, r.z() * 1e3,
                                  b.diameter * 1e3, radial * 1e3));
}

}  // namespace

WingParams mirrored(const WingParams& w) {
  const Mat3 M = Vec3(1, -1, 1).asDiagonal();
  WingParams o = w;
  o.inertia = M * w.inertia * M;
  o.root_b = M * w.root_b;
  o.com_i = M * w.com_i;
  o.R_rb = M * w.R_rb * M;
  return o;
}

Mat3 root_frame(const Vec3& stroke_axis_b, const Vec3& hinge_axis_b, bool left) {
  const double ns = stroke_axis_b.norm(), nh = hinge_axis_b.norm();
  if (!(ns > 0)) throw ConfigError("the stroke axis is zero");
  if (!(nh > 0)) throw ConfigError("the hinge axis is zero");
  const Vec3 x = stroke_axis_b / ns;
  Vec3 y = hinge_axis_b / nh;
  const double off = std::abs(std::asin(std::clamp(x.dot(y), -1.0, 1.0)));
  if (off > 1e-3)
    throw ConfigError(fmt::format("the stroke and hinge axes must be perpendicular (they are "
                                  "{:.4g} deg apart)", 90 - off * 180 / constants::pi));
  y = (y - x.dot(y) * x).normalized();
  if (left) y = -y;  // y_r points right on both sides (spec §0.3)
  Mat3 R;
  R.row(0) = x.transpose();
  R.row(1) = y.transpose();
  R.row(2) = x.cross(y).transpose();
  return R;
}

Mat3 inertia_about_com(const Mat3& J_about_point, double mass, const Vec3& c) {
  return J_about_point - mass * (c.squaredNorm() * Mat3::Identity() - c * c.transpose());
}

void validate(const MavModel& m) {
  if (!(m.body.mass > 0)) throw ConfigError("body: mass must be positive");
  check_inertia(m.body.inertia, "body");
  for (int i = 0; i < 2; ++i) {
    const auto& w = m.wings[i];
    const std::string name = wing_part(i);
    if (!(w.mass > 0)) throw ConfigError(name + ": mass must be positive");
    check_inertia(w.inertia, name);
    if (w.hinge_stiffness < 0) throw ConfigError(name + ": hinge stiffness must be >= 0");
    if (!(w.R_rb * w.R_rb.transpose()).isApprox(Mat3::Identity(), 1e-9) || w.R_rb.determinant() < 0)
      throw ConfigError(name + ": the root frame is not a rotation");
    check_com_over_planform(w, i);
    check_root(m.body, w, i);
  }
  if (!(m.gravity >= 0)) throw ConfigError("gravity must be >= 0");
}

}  // namespace flapsim::mav
