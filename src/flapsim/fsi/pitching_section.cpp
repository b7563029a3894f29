#include "flapsim/fsi/pitching_section.hpp"

#include "flapsim/cfd/block_motion.hpp"

#include <cmath>
#include <numbers>

namespace flapsim::fsi {

namespace {

cfd::mesh::Mat3 rotation_z(double theta) {
  return Eigen::AngleAxisd(theta, Vec3::UnitZ()).toRotationMatrix();
}

// ẑ × v for an in-plane vector.
Vec3 perp(const Vec3& v) { return Vec3(-v.y(), v.x(), 0.0); }

}  // namespace

HingeMotion hinge_motion(const SectionModel& m, double t) {
  HingeMotion h;
  h.position = m.hinge_0;
  if (m.stroke_radius == 0.0) return h;
  const control::AngleSample phi = m.flap.evaluate(t);
  h.position += m.stroke_radius * phi.value * m.stroke_direction;
  h.velocity = m.stroke_radius * phi.rate * m.stroke_direction;
  h.acceleration = m.stroke_radius * phi.accel * m.stroke_direction;
  return h;
}

cfd::mesh::RigidPose section_pose(const SectionModel& m, double t, double theta) {
  return cfd::plunge_pitch_pose(m.hinge_0, hinge_motion(m, t).position - m.hinge_0, theta);
}

// Lagrange's equation of the section (pitching_section.hpp; the 2D counterpart of Eq. 2.7):
// I_h θ̈ = M_fluid - m r̈ · (ẑ × R s) - c θ̇ - k (θ - θ_rest).
double pitch_acceleration(const SectionModel& m, double t, const PitchState& y, double moment_fluid) {
  const Vec3 a = hinge_motion(m, t).acceleration;
  const Vec3 s = rotation_z(y.theta) * m.com_offset_0;
  const double inertial = m.mass * a.dot(perp(s));
  return (moment_fluid - inertial - m.damping * y.theta_dot - m.stiffness * (y.theta - m.rest_angle)) / m.inertia;
}

// Newton for the centre of mass p = r + R s: p̈ = r̈ + θ̈ ẑ × R s - θ̇² R s (the section's Eq. 2.8).
Vec3 hinge_force(const SectionModel& m, double t, const PitchState& y, double theta_ddot, const Vec3& force_fluid) {
  const Vec3 a = hinge_motion(m, t).acceleration;
  const Vec3 s = rotation_z(y.theta) * m.com_offset_0;
  const Vec3 a_com = a + theta_ddot * perp(s) - y.theta_dot * y.theta_dot * s;
  return m.mass * a_com - force_fluid;
}

double pitch_actuator_moment(const SectionModel& m, double t, const PitchState& y, double theta_ddot,
                             double moment_fluid) {
  if (!m.pitch) return 0.0;
  return m.inertia * (theta_ddot - pitch_acceleration(m, t, y, moment_fluid));
}

// Lamb (1932) §72: pi rho (a^2 - b^2)^2 / 8 about the centre, plus the normal added mass pi rho a^2
// carried to the hinge.
double ellipse_added_inertia(double rho, double a, double b, double offset) {
  const double d2 = a * a - b * b;
  return std::numbers::pi * rho * (d2 * d2 / 8.0 + a * a * offset * offset);
}

}  // namespace flapsim::fsi
