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

LiftDragAxes lift_drag_axes(const Vec3& e_stroke, double phi_rate) {
  LiftDragAxes a;
  a.lift = Vec3(-e_stroke.y(), e_stroke.x(), 0.0);
  if (phi_rate != 0.0) a.drag = -e_stroke * (phi_rate > 0.0 ? 1.0 : -1.0);
  return a;
}

SectionStripMotion section_strip_motion(const SectionQs& q, const SectionModel& m, double t, double theta,
                                        double theta_dot, double theta_ddot) {
  const Eigen::Matrix3d R = Eigen::AngleAxisd(theta, Vec3::UnitZ()).toRotationMatrix();
  const Vec3 x_w = R * q.leading_edge_0, y_w = Vec3::UnitZ(), z_w = x_w.cross(y_w);
  Eigen::Matrix3d R_w0;  // F0 -> F_w
  R_w0.row(0) = x_w.transpose();
  R_w0.row(1) = y_w.transpose();
  R_w0.row(2) = z_w.transpose();
  const HingeMotion h = hinge_motion(m, t);
  SectionStripMotion s;
  s.motion.omega_w = Vec3(0.0, theta_dot, 0.0);
  s.motion.omega_dot_w = Vec3(0.0, theta_ddot, 0.0);
  s.motion.v_root_w = R_w0 * h.velocity;
  s.motion.a_root_w = R_w0 * h.acceleration;
  s.normal_0 = z_w;
  return s;
}

SectionQsLoads section_qs_loads(const SectionQs& q, const SectionModel& m, double t, const PitchState& y,
                                double theta_ddot) {
  const SectionStripMotion s = section_strip_motion(q, m, t, y.theta, y.theta_dot, theta_ddot);
  const aero::QsLoads l = aero::qs_loads_elementwise(q.strip, q.model, s.motion);
  SectionQsLoads out;
  out.normal_force = l.force;
  out.force_0 = l.force_total() * s.normal_0;
  out.moment_hinge = l.moment_total().y();  // about y_w = +z_0
  out.alpha = l.alpha;
  return out;
}

}  // namespace flapsim::fsi
