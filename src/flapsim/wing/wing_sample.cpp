#include "flapsim/wing/wing_sample.hpp"

#include <cmath>

#include "flapsim/wing/pitch_dynamics.hpp"

namespace flapsim::wing {

std::vector<std::string> sample_columns(const WingModel& model) {
  std::vector<std::string> c = {"t[s]",          "phi[rad]",          "theta[rad]",
                                "phi_dot[rad/s]", "theta_dot[rad/s]", "phi_ddot[rad/s^2]",
                                "theta_ddot[rad/s^2]", "alpha[rad]", "lift[N]", "drag[N]"};
  for (const char* n : aero::kComponentNames) c.push_back(std::string("lift_") + n + "[N]");
  c.push_back("force_normal[N]");
  for (const char* n : aero::kComponentNames) c.push_back(std::string("force_normal_") + n + "[N]");
  c.push_back("tau_aero_pitch[N*m]");
  for (const char* n : aero::kComponentNames) c.push_back(std::string("tau_aero_pitch_") + n + "[N*m]");
  c.push_back("tau_aero_normal[N*m]");
  for (const char* n : {"tau_hinge[N*m]", "tau_drive[N*m]"}) c.push_back(n);
  if (model.pitch) c.push_back("tau_pitch_drive[N*m]");
  for (const char* n : {"power[W]", "energy[J]", "work_drive[J]"}) c.push_back(n);
  if (model.inertia.mass)
    for (const char* n : {"lift_inertial[N]", "drag_inertial[N]", "lift_total[N]"}) c.push_back(n);
  return c;
}

void sample_values(const WingModel& model, const WingSample& s, std::vector<double>& v) {
  v.clear();
  const aero::QsLoads& L = s.loads;
  for (double x : {s.t, s.phi.value, s.theta.value, s.phi.rate, s.theta.rate, s.phi.accel,
                   s.theta.accel, L.alpha, s.lift, s.drag})
    v.push_back(x);
  for (double x : s.lift_component) v.push_back(x);
  v.push_back(L.force_total());
  for (double x : L.force) v.push_back(x);
  v.push_back(L.moment_total().y());
  for (const auto& m : L.moment_w) v.push_back(m.y());
  v.push_back(L.moment_total().x());
  v.push_back(s.tau_hinge);
  v.push_back(s.tau_drive);
  if (model.pitch) v.push_back(s.tau_pitch_drive);
  for (double x : {s.power, s.energy, s.work_drive}) v.push_back(x);
  if (model.inertia.mass) {
    v.push_back(*s.lift_inertial);
    v.push_back(*s.drag_inertial);
    v.push_back(s.lift + *s.lift_inertial);
  }
}

std::array<double, 2> inertial_force(const WingInertia& J, const control::AngleSample& phi,
                                     const control::AngleSample& theta) {
  const aero::WingMotion w = wing_motion(phi, theta.value, theta.rate, theta.accel);
  const aero::Vec3 p(J.x_c, J.y_c, 0);
  const aero::Vec3 a_w = w.omega_dot_w.cross(p) + w.omega_w.cross(w.omega_w.cross(p));
  const double c = std::cos(theta.value), s = std::sin(theta.value);
  // e_x0 = [cos θ, 0, sin θ] and e_zs = [-sin θ, 0, cos θ] in wing axes.
  const double m = *J.mass;
  return {-m * (a_w.x() * c + a_w.z() * s), -m * (-a_w.x() * s + a_w.z() * c)};
}

}  // namespace flapsim::wing
