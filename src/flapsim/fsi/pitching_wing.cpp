#include "flapsim/fsi/pitching_wing.hpp"

#include <cmath>

#include <fmt/format.h>

#include "flapsim/core/error.hpp"

namespace flapsim::fsi {

namespace {

// The model without aerodynamics: the flow's moment is the whole fluid load (QS loads and the
// QS added inertia J_add of Eq. 2.25 would count the fluid twice).
wing::WingModel without_aero(wing::WingModel m) {
  m.aero = wing::AeroModel::kNone;
  return m;
}

cfd::FlappingMotion flapping_of(const wing::WingModel& m, const WingPlacement& p) {
  cfd::FlappingMotion f;
  f.root = p.root;
  f.stroke_axis = p.stroke_axis;
  f.hinge_axis = p.hinge_axis;
  f.flap = m.flap;
  return f;
}

}  // namespace

WingBody::WingBody(const wing::WingModel& model, const WingPlacement& placement)
    : model_(without_aero(model)), placement_(placement), motion_(flapping_of(model_, placement)), dynamics_(model_) {
  const Vec3& s = placement.stroke_axis;
  const Vec3& h = placement.hinge_axis;
  if (std::abs(s.norm() - 1.0) > 1e-9 || std::abs(h.norm() - 1.0) > 1e-9 || std::abs(s.dot(h)) > 1e-9)
    throw ConfigError(fmt::format("wing placement: the stroke axis [{}, {}, {}] and the hinge axis [{}, {}, {}] must "
                                  "be unit vectors normal to each other",
                                  s.x(), s.y(), s.z(), h.x(), h.y(), h.z()));
  axes_0_.col(0) = s;
  axes_0_.col(1) = h;
  axes_0_.col(2) = s.cross(h);
}

cfd::mesh::RigidPose WingBody::pose(double t, double theta) const {
  return cfd::flapping_pose(motion_, model_.flap.evaluate(t).value, 0.0, theta);
}

Mat3 WingBody::wing_axes(double t, double theta) const { return pose(t, theta).rotation * axes_0_; }

double WingBody::hinge_moment(double t, double theta, const Vec3& moment_0) const {
  return moment_0.dot(wing_axes(t, theta).col(1));
}

double WingBody::pitch_acceleration(double t, const PitchState& y, double hinge_moment) const {
  aero::QsLoads load;
  load.moment_w[0] = Vec3(0.0, hinge_moment, 0.0);  // Eq. (2.7) reads τ_ae,y only
  return dynamics_.theta_ddot(t, {y.theta, y.theta_dot, 0.0}, load);
}

std::optional<control::AngleSample> WingBody::prescribed_pitch(double t) const {
  if (!model_.pitch) return std::nullopt;
  return model_.pitch->evaluate(t);
}

void WingBody::project(PitchState& y) const {
  const wing::HingeLimit& lim = model_.hinge.limit;
  // Eq. (2.22), as PitchDynamics::after_step: only a rate that drives θ further out is scaled.
  if (lim.kind == wing::HingeLimit::Kind::kGeometric && y.theta * y.theta_dot > 0)
    y.theta_dot *= wing::limiter_scale(lim, y.theta);
}

WingFluidLoads wing_fluid_loads(const WingBody& body, double t, double theta, const Vec3& force_0,
                                const Vec3& moment_0) {
  const Mat3 R_0w = body.wing_axes(t, theta);
  const Mat3 R_0s = body.wing_axes(t, 0.0);  // the stroke frame: the wing axes without pitch
  WingFluidLoads l;
  l.lift = force_0.dot(body.placement().stroke_axis);  // e_x0 (spec §1.7)
  l.drag = force_0.dot(R_0s.col(2));                     // e_zs
  l.normal = force_0.dot(R_0w.col(2));
  l.moment_w = R_0w.transpose() * moment_0;
  return l;
}

}  // namespace flapsim::fsi
