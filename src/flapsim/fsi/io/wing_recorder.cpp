// The recorder of a 3D wing coupled to the flow: the wing tier's timeseries columns with the
// aerodynamic ones from the flow (the QS component split has no CFD counterpart and is left
// out), the fluid's force and moment in F0, and the wing tier's QS loads along the run's own
// motion beside them (Figs. 2.9-2.10).
#include <cmath>

#include <fmt/format.h>

#include "flapsim/core/constants.hpp"
#include "flapsim/fsi/io/fsi_recorder.hpp"
#include "flapsim/wing/pitch_dynamics.hpp"
#include "flapsim/wing/wing_sample.hpp"

namespace flapsim::fsi::io {

namespace {

std::vector<std::string> wing_columns(const FsiCase& c) {
  const wing::WingModel& m = c.wing->model;
  std::vector<std::string> cols = {"t[s]", "phi[rad]", "theta[rad]", "phi_dot[rad/s]", "theta_dot[rad/s]",
                                   "phi_ddot[rad/s^2]", "theta_ddot[rad/s^2]", "lift[N]", "drag[N]",
                                   "force_normal[N]", "tau_aero_pitch[N*m]", "tau_aero_normal[N*m]",
                                   "tau_hinge[N*m]", "tau_drive[N*m]"};
  if (m.pitch) cols.push_back("tau_pitch_drive[N*m]");
  for (const char* n : {"power[W]", "energy[J]", "work_drive[J]"}) cols.push_back(n);
  if (m.inertia.mass)
    for (const char* n : {"lift_inertial[N]", "drag_inertial[N]", "lift_total[N]"}) cols.push_back(n);
  for (const char* n : {"force_x[N]", "force_y[N]", "force_z[N]", "moment_x[N*m]", "moment_y[N*m]", "moment_z[N*m]",
                        "subiterations[1]", "coupling_residual[rad]"})
    cols.push_back(n);
  if (m.aero == wing::AeroModel::kQs)
    for (const char* n : {"qs_lift[N]", "qs_drag[N]", "qs_tau_aero_pitch[N*m]", "qs_alpha[rad]"}) cols.push_back(n);
  return cols;
}

std::vector<std::string> wing_force_columns(const FsiCase& c) {
  std::vector<std::string> cols = {"t[s]"};
  for (const auto& p : c.wing_parts)
    for (const char* q : {"pressure_fx[N]", "pressure_fy[N]", "pressure_fz[N]", "viscous_fx[N]", "viscous_fy[N]",
                          "viscous_fz[N]", "m_pitch[N*m]"})
      cols.push_back(fmt::format("{}_{}", p, q));
  return cols;
}

class WingRecorder final : public FsiRecorder {
 public:
  WingRecorder(const std::string& dir, const FsiCase& c, const WingBody& body,
               const cfd::io::CheckpointReader* resume)
      : FsiRecorder(dir, 3, wing_columns(c), wing_force_columns(c), resume), c_(c), body_(body) {}

  void record(const CoupledStep& s, const cfd::FlowSimulation& sim) override {
    const wing::WingModel& m = body_.model();  // no aerodynamics: the flow's loads are the fluid's
    const wing::WingInertia& J = m.inertia;
    const double t = s.time, th = s.state.theta, thd = s.state.theta_dot, thdd = s.theta_ddot;
    const control::AngleSample phi = m.flap.evaluate(t);
    const WingFluidLoads f = wing_fluid_loads(body_, t, th, s.force_fluid, s.moment_0);
    aero::QsLoads fluid;  // the flow's moment in the slot the wing tier's drive torque reads
    fluid.moment_w[0] = f.moment_w;
    const wing::HingeLimit& lim = m.hinge.limit;
    const double tau_hinge = -m.hinge.stiffness * th - wing::limit_torque(lim, th, thd);
    const double tau_drive = body_.dynamics().drive_torque(phi, {th, thd, 0.0}, thdd, fluid);  // Eq. (2.8)
    // Active mode: the torque that holds the prescribed pitch, the residual of Eq. (2.7).
    const double tau_pitch = m.pitch ? J.Jy * (thdd - body_.pitch_acceleration(t, s.state, f.moment_w.y())) : 0.0;
    const double power = tau_drive * phi.rate + tau_pitch * thd;
    if (!history_.t.empty()) work_ += 0.5 * (t - history_.t.back()) * (power + history_.power.back());
    const double energy = wing::kinetic_energy(J, phi.rate, th, thd) + wing::strain_energy(m.hinge, th);
    row_ = {t, phi.value, th, phi.rate, thd, phi.accel, thdd, f.lift, f.drag, f.normal, f.moment_w.y(),
            f.moment_w.x(), tau_hinge, tau_drive};
    if (m.pitch) row_.push_back(tau_pitch);
    row_.insert(row_.end(), {power, energy, work_});
    if (J.mass) {
      const auto inertial = wing::inertial_force(J, phi, {th, thd, thdd});
      row_.insert(row_.end(), {inertial[0], inertial[1], f.lift + inertial[0]});
    }
    row_.insert(row_.end(), {s.force_fluid.x(), s.force_fluid.y(), s.force_fluid.z(), s.moment_0.x(), s.moment_0.y(),
                             s.moment_0.z(), static_cast<double>(s.subiterations), s.residual});
    const wing::WingModel& full = c_.wing->model;
    if (full.aero == wing::AeroModel::kQs) {
      // The QS loads of the wing tier along this run's own θ, θ̇, θ̈ (Eqs. 2.12-2.21).
      const aero::QsLoads q = aero::qs_loads(full.elements, full.qs, wing::wing_motion(phi, th, thd, thdd));
      const double fn = q.force_total();
      const double q_lift = fn * std::sin(th), q_drag = fn * std::cos(th);  // f·e_x0, f·e_zs (spec §1.7)
      row_.insert(row_.end(), {q_lift, q_drag, q.moment_total().y(), q.alpha});
      history_.qs_lift.push_back(q_lift);
      history_.qs_drag.push_back(q_drag);
      history_.qs_moment.push_back(q.moment_total().y());
    }
    series_.write(row_);
    row_ = {t};
    const Vec3 e_h = body_.wing_axes(t, th).col(1);
    for (const auto& p : c_.wing_parts) {
      const cfd::Loads l = sim.loads(p, body_.placement().root);
      row_.insert(row_.end(), {l.pressure.x(), l.pressure.y(), l.pressure.z(), l.viscous.x(), l.viscous.y(),
                               l.viscous.z(), l.moment.dot(e_h)});
    }
    forces_.write(row_);
    history_.t.push_back(t);
    history_.lift.push_back(f.lift);
    history_.drag.push_back(f.drag);
    history_.power.push_back(power);
    history_.theta.push_back(th);
    history_.moment.push_back(s.moment_fluid);
  }

  nlohmann::json results() const override {
    nlohmann::json j = cycle_results(history_, c_, 0.0, c_.wing->model.aero == wing::AeroModel::kQs, {"N", "W", "N*m"});
    // In the wing tier's units too (the dissertation reports lift in mg).
    const double to_mg = constants::mg_per_kg / constants::g;
    for (const char* k : {"mean_lift", "qs_mean_lift"})
      if (j.contains(fmt::format("{}[N]", k))) j[fmt::format("{}[mg]", k)] = j[fmt::format("{}[N]", k)].get<double>() * to_mg;
    return j;
  }

 private:
  const FsiCase& c_;
  const WingBody& body_;
  std::vector<double> row_;
};

}  // namespace

std::unique_ptr<FsiRecorder> make_wing_recorder(const std::string& dir, const FsiCase& c, const WingBody& body,
                                                const cfd::io::CheckpointReader* resume) {
  return std::make_unique<WingRecorder>(dir, c, body, resume);
}

}  // namespace flapsim::fsi::io
