#include "flapsim/cfd/block_motion.hpp"

#include <cmath>

namespace flapsim::cfd {

namespace {

Mat3 rotation(const Vec3& axis, double angle) { return Eigen::AngleAxisd(angle, axis).toRotationMatrix(); }

control::AngleSample sample(const std::optional<control::Profile>& p, double t) {
  return p ? p->evaluate(t) : control::AngleSample{};
}

// Derivatives of a harmonic offset + a sin(2 pi f t + phase) + rate t.
double harmonic_rate(const mesh::Harmonic& h, double t) {
  const double w = 2.0 * M_PI * h.frequency;
  return h.amplitude * w * std::cos(w * t + h.phase) + h.rate;
}
double harmonic_accel(const mesh::Harmonic& h, double t) {
  const double w = 2.0 * M_PI * h.frequency;
  return -h.amplitude * w * w * std::sin(w * t + h.phase);
}

bool profile_static(const control::Profile& p) {
  if (const auto* s = std::get_if<control::Sinusoid>(&p.kind()))
    return s->amplitude == 0.0 && s->drift_rate == 0.0;
  return false;
}

// ω and ω̇ of R = R_s(φ) R_d(ψ) R_h(θ): ω = φ̇ e_s + ψ̇ R_s e_d + θ̇ R_s R_d e_h.
void flapping_rates(const FlappingMotion& m, double t, Vec3& omega, Vec3& omega_dot) {
  const auto phi = m.flap.evaluate(t), psi = sample(m.deviation, t), th = sample(m.pitch, t);
  const Vec3 e_s = m.stroke_axis, e_d = m.stroke_axis.cross(m.hinge_axis).normalized();
  const Mat3 R_s = rotation(e_s, phi.value), R_sd = R_s * rotation(e_d, psi.value);
  const Vec3 d = R_s * e_d, h = R_sd * m.hinge_axis;
  const Vec3 w_s = phi.rate * e_s, w_sd = w_s + psi.rate * d;
  omega = w_sd + th.rate * h;
  omega_dot = phi.accel * e_s + psi.accel * d + psi.rate * w_s.cross(d) + th.accel * h + th.rate * w_sd.cross(h);
}

}  // namespace

mesh::RigidPose flapping_pose(const FlappingMotion& m, double phi, double psi, double theta) {
  const Vec3 e_d = m.stroke_axis.cross(m.hinge_axis).normalized();
  mesh::RigidPose p;
  p.pivot = m.root;
  p.rotation = rotation(m.stroke_axis, phi) * rotation(e_d, psi) * rotation(m.hinge_axis, theta);
  return p;
}

mesh::RigidPose plunge_pitch_pose(const Vec3& pivot, const Vec3& translation, double theta) {
  mesh::RigidPose p;
  p.pivot = pivot;
  p.translation = translation;
  p.rotation = rotation(Vec3::UnitZ(), theta);
  return p;
}

mesh::RigidPose BlockMotion::pose(double t) const {
  if (const auto* h = harmonic()) return h->pose(t);
  if (const auto* f = std::get_if<FlappingMotion>(&kind_))
    return flapping_pose(*f, f->flap.evaluate(t).value, sample(f->deviation, t).value, sample(f->pitch, t).value);
  const auto& s = std::get<PlungePitchMotion>(kind_);
  return plunge_pitch_pose(s.pivot, s.stroke_radius * s.flap.evaluate(t).value * s.stroke_direction,
                           sample(s.pitch, t).value);
}

bool BlockMotion::is_static() const {
  if (const auto* h = harmonic()) return h->is_static();
  if (const auto* f = std::get_if<FlappingMotion>(&kind_))
    return profile_static(f->flap) && (!f->pitch || profile_static(*f->pitch)) &&
           (!f->deviation || profile_static(*f->deviation));
  const auto& s = std::get<PlungePitchMotion>(kind_);
  return (s.stroke_radius == 0.0 || profile_static(s.flap)) && (!s.pitch || profile_static(*s.pitch));
}

// ω and ω̇ of any kind of motion.
std::pair<Vec3, Vec3> BlockMotion::rates(double t) const {
  if (const auto* h = harmonic()) return {harmonic_rate(h->angle, t) * h->axis, harmonic_accel(h->angle, t) * h->axis};
  if (const auto* f = std::get_if<FlappingMotion>(&kind_)) {
    Vec3 w, wd;
    flapping_rates(*f, t, w, wd);
    return {w, wd};
  }
  const auto th = sample(std::get<PlungePitchMotion>(kind_).pitch, t);
  return {th.rate * Vec3::UnitZ(), th.accel * Vec3::UnitZ()};
}

Vec3 BlockMotion::angular_velocity(double t) const { return rates(t).first; }
Vec3 BlockMotion::angular_acceleration(double t) const { return rates(t).second; }

}  // namespace flapsim::cfd
