#include "flapsim/io/mav_run.hpp"

#include <chrono>
#include <cmath>

#include "flapsim/core/constants.hpp"
#include "flapsim/core/error.hpp"
#include "flapsim/io/csv_recorder.hpp"
#include "flapsim/io/run_directory.hpp"

namespace flapsim::io {

using namespace mav;

std::vector<std::string> flight_columns(bool controlled, bool clamped) {
  std::vector<std::string> c = {"t[s]", "x_b[m]", "y_b[m]", "z_b[m]",
                                // spec §2.1: roll ψ_b about z0', pitch θ_b, yaw φ_b about x_b
                                "roll_b[rad]", "pitch_b[rad]", "yaw_b[rad]",
                                "phi_1[rad]", "theta_1[rad]", "phi_2[rad]", "theta_2[rad]",
                                "x_b_dot[m/s]", "y_b_dot[m/s]", "z_b_dot[m/s]",
                                "roll_b_dot[rad/s]", "pitch_b_dot[rad/s]", "yaw_b_dot[rad/s]",
                                "phi_1_dot[rad/s]", "theta_1_dot[rad/s]", "phi_2_dot[rad/s]",
                                "theta_2_dot[rad/s]", "tau_drive_1[N*m]", "tau_drive_2[N*m]",
                                "energy[J]", "kinetic_energy[J]", "power_drive[W]"};
  for (const char* who : {"wing_1", "wing_2", "body"})
    for (const char* ax : {"x", "y", "z"}) c.push_back(std::string("force_") + who + "_" + ax + "[N]");
  for (const char* who : {"wing_1", "wing_2", "body"})
    for (const char* ax : {"x", "y", "z"}) c.push_back(std::string("moment_") + who + "_" + ax + "[N*m]");
  for (const char* ax : {"x", "y", "z"}) c.push_back(std::string("omega_b_") + ax + "[rad/s]");
  for (const char* ax : {"x", "y", "z"}) c.push_back(std::string("momentum_") + ax + "[kg*m/s]");
  for (const char* ax : {"x", "y", "z"})
    c.push_back(std::string("angular_momentum_") + ax + "[kg*m^2/s]");
  if (controlled)
    for (const char* n : {"flap_amplitude_1[rad]", "flap_bias_1[rad]", "flap_amplitude_2[rad]",
                          "flap_bias_2[rad]"})
      c.push_back(n);
  if (clamped) {
    for (const char* ax : {"x0", "y0", "z0"}) c.push_back(std::string("clamp_force_") + ax + "[N]");
    for (const char* ax : {"x_b", "y_b", "z_b"}) c.push_back(std::string("clamp_moment_") + ax + "[N*m]");
  }
  return c;
}

void flight_values(const FlightSample& s, bool controlled, bool clamped, std::vector<double>& v) {
  v.clear();
  v.push_back(s.t);
  // q order is [x, y, z, φ_b, θ_b, ψ_b, ...]; columns list roll (ψ_b), pitch, yaw (φ_b).
  const auto angles = [&](const Vec10& x) {
    for (int a = 0; a < 3; ++a) v.push_back(x[a]);
    v.push_back(x[kPsiB]);
    v.push_back(x[kThetaB]);
    v.push_back(x[kPhiB]);
    for (int a = kPhi1; a <= kTheta2; ++a) v.push_back(x[a]);
  };
  angles(s.q);
  angles(s.qd);
  v.push_back(s.drive_torque[0]);
  v.push_back(s.drive_torque[1]);
  v.push_back(s.kinetic + s.potential);
  v.push_back(s.kinetic);
  v.push_back(s.drive_torque[0] * s.qd[kPhi1] + s.drive_torque[1] * s.qd[kPhi2]);
  const ExternalLoads& L = s.total;
  for (const Vec3* f : {&L.f_wing_0[0], &L.f_wing_0[1], &L.f_body_0})
    for (int a = 0; a < 3; ++a) v.push_back((*f)[a]);
  for (const Vec3* f : {&L.tau_wing_i[0], &L.tau_wing_i[1], &L.tau_body_b})
    for (int a = 0; a < 3; ++a) v.push_back((*f)[a]);
  for (int a = 0; a < 3; ++a) v.push_back(s.omega_b[a]);
  for (int a = 0; a < 3; ++a) v.push_back(s.momenta.linear[a]);
  for (int a = 0; a < 3; ++a) v.push_back(s.momenta.angular[a]);
  if (controlled)
    for (int i = 0; i < 2; ++i) {
      v.push_back(s.amplitude[i]);
      v.push_back(s.bias[i]);
    }
  if (clamped) {
    for (int a = 0; a < 3; ++a) v.push_back(s.clamp_force_0[a]);
    for (int a = 0; a < 3; ++a) v.push_back(s.clamp_moment_b[a]);
  }
}

void FlightStatistics::add(const FlightSample& s) {
  max_pitch_ = std::max(max_pitch_, std::abs(s.q[kThetaB]));
  const double power = s.drive_torque[0] * s.qd[kPhi1] + s.drive_torque[1] * s.qd[kPhi2];
  const double fx = s.total.f_wing_0[0].x() + s.total.f_wing_0[1].x();
  if (first_) t0_ = s.t;
  else {
    // The time-averaged model's samples carry the mean power over the step they start; the
    // others are instantaneous (trapezoidal rule).
    work_ += last_.mean_drive_power ? (s.t - last_.t) * *last_.mean_drive_power
                                    : 0.5 * (s.t - last_.t) * (power + prev_power_);
    impulse_ += 0.5 * (s.t - last_.t) * (fx + prev_fx_);
    Eigen::Matrix<double, 6, 1> c, c_prev;
    c << s.clamp_force_0, s.clamp_moment_b;
    c_prev << last_.clamp_force_0, last_.clamp_moment_b;
    clamp_impulse_ += 0.5 * (s.t - last_.t) * (c + c_prev);
  }
  first_ = false;
  prev_power_ = power;
  prev_fx_ = fx;
  last_ = s;
}

std::map<std::string, double> FlightStatistics::finish() const {
  std::map<std::string, double> r;
  const double span = last_.t - t0_;
  r["final_x_b[m]"] = last_.q[kXb];
  r["final_y_b[m]"] = last_.q[kYb];
  r["final_z_b[m]"] = last_.q[kZb];
  r["final_pitch_b[rad]"] = last_.q[kThetaB];
  r["max_abs_pitch_b[rad]"] = max_pitch_;
  if (span > 0) {
    r["mean_drive_power[W]"] = work_ / span;
    r["mean_wing_vertical_force[N]"] = impulse_ / span;
    const double weight =
        (vehicle_.body.mass + vehicle_.wings[0].mass + vehicle_.wings[1].mass) * vehicle_.gravity;
    if (weight > 0) r["mean_wing_vertical_force_over_weight"] = impulse_ / span / weight;
    if (clamp_impulse_.norm() > 0) {
      const char* names[] = {"mean_clamp_force_x0[N]", "mean_clamp_force_y0[N]", "mean_clamp_force_z0[N]",
                             "mean_clamp_moment_x_b[N*m]", "mean_clamp_moment_y_b[N*m]",
                             "mean_clamp_moment_z_b[N*m]"};
      for (int a = 0; a < 6; ++a) r[names[a]] = clamp_impulse_[a] / span;
    }
  }
  return r;
}

std::map<std::string, double> run_mav_case(const config::MavCase& mc, const std::string& dir,
                                           const integrate::ProgressFn& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  const auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  const auto summary = [&](const std::string& status, const std::string& msg,
                           const std::map<std::string, double>* results) {
    nlohmann::json s = summary_head("mav", status, msg, mc.file, mc.overrides, mc.resolved.values,
                                    mc.name, mc.resolved.units, elapsed());
    if (!mc.warnings.empty()) s["warnings"] = mc.warnings;
    if (results != nullptr) s["results"] = *results;
    write_summary(dir, s);
  };
  prepare_run_directory(dir, mc.file);
  summary("running", "", nullptr);
  FlightStatistics stats(mc.model.vehicle);
  {
    const bool controlled = mc.model.controller.has_value(), clamped = mc.model.clamped;
    CsvRecorder csv(dir + "/timeseries.csv", flight_columns(controlled, clamped));
    std::vector<double> row;
    try {
      simulate_flight(
          mc.model, mc.q0, mc.qd0, mc.t_end, mc.steps,
          [&](const FlightSample& s) {
            flight_values(s, controlled, clamped, row);
            csv.write(row);
            stats.add(s);
          },
          progress);
    } catch (const Error& e) {
      csv.flush();
      summary("failed", e.what(), nullptr);
      throw;
    }
  }
  const std::map<std::string, double> r = stats.finish();
  summary("ok", "", &r);
  return r;
}

}  // namespace flapsim::io
