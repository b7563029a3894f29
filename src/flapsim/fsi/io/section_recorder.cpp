#include "flapsim/fsi/io/fsi_recorder.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "flapsim/cfd/fvm/forces.hpp"
#include "flapsim/fsi/section_qs.hpp"

namespace flapsim::fsi::io {

namespace {

const std::vector<std::string> kColumns = {
    "t[s]", "phi[rad]", "phi_dot[rad/s]", "x_hinge[m]", "y_hinge[m]", "theta[rad]", "theta_dot[rad/s]",
    "theta_ddot[rad/s^2]", "lift[N/m]", "drag[N/m]", "force_x[N/m]", "force_y[N/m]", "tau_hinge[N*m/m]",
    "tau_actuator[N*m/m]", "hinge_force_x[N/m]", "hinge_force_y[N/m]", "drive_force[N/m]", "power[W/m]",
    "subiterations[1]", "coupling_residual[rad]"};
const std::vector<std::string> kQsColumns = {"qs_lift[N/m]", "qs_drag[N/m]", "qs_tau_hinge[N*m/m]", "qs_alpha[rad]"};

std::pair<double, double> lift_drag(const Vec3& force, const Vec3& e_stroke, double phi_rate) {
  const LiftDragAxes a = lift_drag_axes(e_stroke, phi_rate);
  return {force.dot(a.lift), force.dot(a.drag)};
}

// The CSV files of a coupled run and the history of what they hold.
class SectionRecorder final : public FsiRecorder {
 public:
  SectionRecorder(const std::string& dir, const FsiCase& c, const cfd::io::CheckpointReader* resume)
      : FsiRecorder(dir, 2, columns(c), force_columns(c), resume), c_(c) {}

  void record(const CoupledStep& s, const cfd::FlowSimulation& sim) override {
    const SectionModel& m = c_.section;
    const HingeMotion h = hinge_motion(m, s.time);
    const control::AngleSample phi = m.stroke_radius > 0.0 ? m.flap.evaluate(s.time) : control::AngleSample{};
    const auto [lift, drag] = lift_drag(s.force_fluid, m.stroke_direction, phi.rate);
    const Vec3 fh = hinge_force(m, s.time, s.state, s.theta_ddot, s.force_fluid);
    const double power = fh.dot(h.velocity);
    const double actuator = pitch_actuator_moment(m, s.time, s.state, s.theta_ddot, s.moment_fluid);
    row_ = {s.time, phi.value, phi.rate, h.position.x(), h.position.y(), s.state.theta, s.state.theta_dot,
            s.theta_ddot, lift, drag, s.force_fluid.x(), s.force_fluid.y(), s.moment_fluid, actuator, fh.x(), fh.y(),
            fh.dot(m.stroke_direction), power, static_cast<double>(s.subiterations), s.residual};
    if (c_.qs) {
      // The QS loads along this run's own motion (its θ, θ̇ and θ̈), side by side.
      const SectionQsLoads q = section_qs_loads(*c_.qs, m, s.time, s.state, s.theta_ddot);
      const auto [q_lift, q_drag] = lift_drag(q.force_0, m.stroke_direction, phi.rate);
      row_.insert(row_.end(), {q_lift, q_drag, q.moment_hinge, q.alpha});
      history_.qs_lift.push_back(q_lift);
      history_.qs_drag.push_back(q_drag);
      history_.qs_moment.push_back(q.moment_hinge);
    }
    series_.write(row_);
    row_ = {s.time};
    for (const auto& p : c_.wing_parts) {
      const cfd::Loads l = sim.loads(p, h.position);
      row_.insert(row_.end(), {l.pressure.x(), l.pressure.y(), l.viscous.x(), l.viscous.y(), l.moment.z()});
    }
    forces_.write(row_);
    history_.t.push_back(s.time);
    history_.lift.push_back(lift);
    history_.drag.push_back(drag);
    history_.power.push_back(power);
    history_.theta.push_back(s.state.theta);
    history_.moment.push_back(s.moment_fluid);
  }

  nlohmann::json results() const override {
    return cycle_results(history_, c_, c_.section.rest_angle, c_.qs.has_value(), {"N/m", "W/m", "N*m/m"});
  }

 private:
  static std::vector<std::string> columns(const FsiCase& c) {
    std::vector<std::string> cols = kColumns;
    if (c.qs) cols.insert(cols.end(), kQsColumns.begin(), kQsColumns.end());
    return cols;
  }
  static std::vector<std::string> force_columns(const FsiCase& c) {
    std::vector<std::string> cols = {"t[s]"};
    for (const auto& p : c.wing_parts)
      for (const char* q : {"pressure_fx[N/m]", "pressure_fy[N/m]", "viscous_fx[N/m]", "viscous_fy[N/m]", "mz_hinge[N*m/m]"})
        cols.push_back(fmt::format("{}_{}", p, q));
    return cols;
  }

  const FsiCase& c_;
  std::vector<double> row_;
};

}  // namespace

std::unique_ptr<FsiRecorder> make_section_recorder(const std::string& dir, const FsiCase& c,
                                                   const cfd::io::CheckpointReader* resume) {
  return std::make_unique<SectionRecorder>(dir, c, resume);
}

}  // namespace flapsim::fsi::io
