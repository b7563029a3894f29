#include "flapsim/wing/simulate.hpp"

#include <fmt/format.h>

#include <cmath>

#include "flapsim/core/constants.hpp"
#include "flapsim/wing/pitch_dynamics.hpp"

namespace flapsim::wing {

using constants::pi;

std::pair<double, double> averaging_window(double frequency, double t_end, double skip_cycles) {
  if (frequency <= 0) return {0.0, t_end};
  const double period = 1.0 / frequency;
  const double start = skip_cycles * period;
  const double cycles = std::floor((t_end - start) / period + 1e-9);
  if (cycles < 1) return {start, start};
  return {start, start + cycles * period};
}

CycleStatistics::CycleStatistics(double window_start, double window_end, double frequency)
    : t0_(window_start), t1_(window_end), freq_(frequency) {}

std::array<double, CycleStatistics::kCount> CycleStatistics::integrands(const WingSample& s) {
  std::array<double, kCount> f{s.lift, s.drag, std::abs(s.drag), s.theta.value,
                               s.loads.force_total()};
  for (int k = 0; k < aero::kComponents; ++k) f[kLiftComp0 + k] = s.lift_component[k];
  f[kInertial] = s.lift_inertial.value_or(0.0);
  return f;
}

void CycleStatistics::add(const WingSample& s) {
  const double eps = 1e-9 * std::max(1e-3, t1_);
  if (s.t < t0_ - eps || s.t > t1_ + eps) return;
  theta_min_ = std::min(theta_min_, s.theta.value);
  theta_max_ = std::max(theta_max_, s.theta.value);
  has_inertial_ = s.lift_inertial.has_value();
  if (!started_) {
    started_ = true;
    first_t_ = s.t;
    work_start_ = s.work_drive;
  } else {
    const double h = s.t - prev_.t;
    const auto fa = integrands(prev_), fb = integrands(s);
    for (int k = 0; k < kCount; ++k) integrals_[k] += 0.5 * h * (fa[k] + fb[k]);
    const double w = 2 * pi * freq_;
    const auto harm = [&](double& c, double& sn, double a, double b) {
      c += 0.5 * h * (a * std::cos(w * prev_.t) + b * std::cos(w * s.t));
      sn += 0.5 * h * (a * std::sin(w * prev_.t) + b * std::sin(w * s.t));
    };
    harm(theta_c_, theta_s_, prev_.theta.value, s.theta.value);
    harm(phi_c_, phi_s_, prev_.phi.value, s.phi.value);
    duration_ += h;
  }
  work_end_ = s.work_drive;
  prev_ = s;
}

WingResults CycleStatistics::finish() const {
  WingResults r;
  r.window_start = t0_;
  r.window_end = t1_;
  if (duration_ <= 0) {
    r.notes.push_back("no averages: the run is shorter than the start-up cycles plus one cycle");
    return r;
  }
  // The samples span [first sample >= t0, last sample <= t1]: whole cycles only when the period
  // is a multiple of the output spacing.
  r.window_start = first_t_;
  r.window_end = prev_.t;
  r.cycles = freq_ > 0 ? duration_ * freq_ : 0;
  if (freq_ > 0 && std::abs(r.cycles - std::round(r.cycles)) > 1e-6)
    r.notes.push_back(fmt::format(
        "the averaging window holds {:.6g} cycles, not a whole number: the flapping period is "
        "not a multiple of time.output_dt",
        r.cycles));
  const auto mean = [&](int k) { return integrals_[k] / duration_; };
  auto& v = r.values;
  const double to_mg = constants::mg_per_kg / constants::g;
  v["mean_lift[N]"] = mean(kLift);
  v["mean_lift[mg]"] = mean(kLift) * to_mg;
  v["mean_drag[N]"] = mean(kDrag);
  v["mean_abs_drag[N]"] = mean(kAbsDrag);
  v["mean_force_normal[N]"] = mean(kNormal);
  for (int k = 0; k < aero::kComponents; ++k)
    v[std::string("mean_lift_") + aero::kComponentNames[k] + "[N]"] = mean(kLiftComp0 + k);
  v["mean_power[W]"] = (work_end_ - work_start_) / duration_;
  v["mean_theta[rad]"] = mean(kTheta);
  v["pitch_amplitude[rad]"] = 0.5 * (theta_max_ - theta_min_);
  if (has_inertial_) {
    v["mean_lift_inertial[N]"] = mean(kInertial);
    v["mean_lift_total[N]"] = mean(kLift) + mean(kInertial);
    v["mean_lift_total[mg]"] = v["mean_lift_total[N]"] * to_mg;
  } else {
    r.notes.push_back("no inertial force: wing.inertia.mass (and CoM) not given");
  }
  if (freq_ > 0) {
    // Phase of the first harmonics, sin-referenced: x ≈ A sin(ωt + ψ) => ψ = atan2(C, S).
    const double psi_theta = std::atan2(theta_c_, theta_s_);
    const double psi_phi = std::atan2(phi_c_, phi_s_);
    v["pitch_phase_lead[rad]"] = std::remainder(psi_theta - psi_phi, 2 * pi);
    v["pitch_first_harmonic[rad]"] = 2 * std::hypot(theta_c_, theta_s_) / duration_;
  }
  return r;
}

namespace {

WingSample make_sample(const PitchDynamics& dyn, double t, const PitchDynamics::State& y) {
  const WingModel& m = dyn.model();
  WingSample s;
  s.t = t;
  s.phi = m.flap.evaluate(t);
  double th_dd = 0;
  if (m.pitch) {
    s.theta = m.pitch->evaluate(t);
    th_dd = s.theta.accel;
    s.loads = m.aero == AeroModel::kQs
                  ? aero::qs_loads(m.elements, m.qs,
                                   wing_motion(s.phi, s.theta.value, s.theta.rate, th_dd))
                  : aero::QsLoads{};
  } else {
    const PitchDynamics::Load load = dyn.load(t, y);
    th_dd = dyn.theta_ddot(t, y, load);
    s.theta = {y[0], y[1], th_dd};
    s.loads = dyn.full_load(load, th_dd);
  }
  const PitchDynamics::State yy{s.theta.value, s.theta.rate, y[2]};
  const double sn = std::sin(s.theta.value), cs = std::cos(s.theta.value);
  const double F = s.loads.force_total();
  s.lift = F * sn;  // f·e_x0 (spec §1.7)
  s.drag = F * cs;  // f·e_zs
  for (int k = 0; k < aero::kComponents; ++k) s.lift_component[k] = s.loads.force[k] * sn;
  const HingeLimit& lim = m.hinge.limit;
  s.tau_hinge = -m.hinge.stiffness * s.theta.value - limit_torque(lim, s.theta.value, s.theta.rate);
  s.tau_drive = dyn.drive_torque(s.phi, yy, th_dd, s.loads);
  if (m.pitch) {
    const WingInertia& J = m.inertia;
    // Torque that enforces the prescribed pitch: the residual of Eq. (2.7).
    s.tau_pitch_drive = J.Jy * th_dd + J.Jxy * cs * s.phi.accel -
                        0.5 * (J.Jz - J.Jx) * s.phi.rate * s.phi.rate * std::sin(2 * s.theta.value) -
                        s.loads.moment_total().y() - s.tau_hinge;
  }
  s.power = s.tau_drive * s.phi.rate + s.tau_pitch_drive * s.theta.rate;
  s.energy = kinetic_energy(m.inertia, s.phi.rate, s.theta.value, s.theta.rate) + strain_energy(m.hinge, s.theta.value);
  s.work_drive = y[2];
  if (m.inertia.mass) {
    const auto f = inertial_force(m.inertia, s.phi, s.theta);
    s.lift_inertial = f[0];
    s.drag_inertial = f[1];
  }
  return s;
}

}  // namespace

WingResults simulate(const WingModel& model, const RunSettings& settings, const SampleSink& sink,
                     const integrate::ProgressFn& progress) {
  const double freq = model.flap.frequency();
  const auto [w0, w1] = averaging_window(freq, settings.t_end, settings.skip_cycles);
  CycleStatistics stats(w0, w1, freq);
  PitchDynamics dyn(model);
  const auto emit = [&](const WingSample& s) {
    stats.add(s);
    if (sink) sink(s);
  };
  if (model.pitch) {
    // Active mode (Sec. 2.3.3): nothing to integrate; the actuator work is accumulated by the
    // trapezoidal rule over the samples.
    const double h = settings.steps.output_dt > 0 ? settings.steps.output_dt : settings.steps.dt;
    const long n_full = static_cast<long>(std::floor(settings.t_end / h * (1 + 1e-12) + 1e-9));
    const bool tail = settings.t_end - static_cast<double>(n_full) * h > 1e-9 * h;
    double work = 0, prev_power = 0, prev_t = 0;
    for (long k = 0; k <= n_full + (tail ? 1 : 0); ++k) {
      const double t = k > n_full ? settings.t_end : static_cast<double>(k) * h;
      WingSample s = make_sample(dyn, t, {0, 0, work});
      if (k > 0) {
        work += 0.5 * (t - prev_t) * (prev_power + s.power);
        s.work_drive = work;
      }
      prev_power = s.power;
      prev_t = t;
      emit(s);
      if (progress && (k & 1023) == 1023) progress(t);
    }
  } else {
    const PitchDynamics::State y0{settings.theta0, settings.theta_dot0, 0.0};
    integrate::run(
        dyn, y0, 0.0, settings.t_end, settings.steps,
        [&](double t, const PitchDynamics::State& y) { emit(make_sample(dyn, t, y)); }, progress);
  }
  return stats.finish();
}

}  // namespace flapsim::wing
