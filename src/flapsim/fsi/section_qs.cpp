#include "flapsim/fsi/section_qs.hpp"

#include "flapsim/core/error.hpp"

namespace flapsim::fsi {

SectionQs make_section_qs(const aero::QsModel& model, double chord, double hinge_from_le, const Vec3& le_0) {
  if (!(chord > 0.0)) throw ConfigError("section QS: the chord must be positive");
  if (!(le_0.norm() > 0.0) || std::abs(le_0.z()) > 1e-12 * le_0.norm())
    throw ConfigError("section QS: the leading-edge direction must be a non-zero vector in the x-y plane");
  SectionQs q;
  q.model = model;
  q.leading_edge_0 = le_0.normalized();
  // A rectangle of unit span with the pitch axis at the root end: one strip at r = 0.5 m, but the
  // strip's velocity is the hinge's (no flap rotation), so its station does not enter.
  const aero::Planform rect = aero::Planform::analytic(aero::Planform::Shape::kRectangle, 1.0, chord, hinge_from_le);
  q.strip = aero::make_blade_elements(rect, 1);
  return q;
}

SectionQsLoads section_qs_loads(const SectionQs& q, const SectionModel& m, double t, const SectionState& y,
                                double theta_ddot) {
  const Eigen::Matrix3d R = Eigen::AngleAxisd(y.theta, Vec3::UnitZ()).toRotationMatrix();
  const Vec3 x_w = R * q.leading_edge_0, y_w = Vec3::UnitZ(), z_w = x_w.cross(y_w);
  Eigen::Matrix3d R_w0;  // F0 -> F_w
  R_w0.row(0) = x_w.transpose();
  R_w0.row(1) = y_w.transpose();
  R_w0.row(2) = z_w.transpose();
  const HingeMotion h = hinge_motion(m, t);
  aero::WingMotion w;
  w.omega_w = Vec3(0.0, y.theta_dot, 0.0);
  w.omega_dot_w = Vec3(0.0, theta_ddot, 0.0);
  w.v_root_w = R_w0 * h.velocity;
  w.a_root_w = R_w0 * h.acceleration;
  const aero::QsLoads l = aero::qs_loads_elementwise(q.strip, q.model, w);
  SectionQsLoads out;
  out.normal_force = l.force;
  out.force_0 = l.force_total() * z_w;
  out.moment_hinge = l.moment_total().y();  // about y_w = +z_0
  out.alpha = l.alpha;
  return out;
}

}  // namespace flapsim::fsi
