#include "flapsim/fsi/io/fsi_recorder.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "flapsim/cfd/fvm/forces.hpp"
#include "flapsim/core/error.hpp"

namespace flapsim::fsi::io {

namespace {

std::vector<std::string> residual_columns(int dimension) {
  std::vector<std::string> c = {"step[1]", "time[s]", "subiterations[1]", "outer_iterations[1]", "momentum_x[1]",
                                "momentum_y[1]"};
  if (dimension == 3) c.push_back("momentum_z[1]");
  for (const char* n : {"continuity[1]", "divergence_rms[1/s]", "pressure_linear_iterations[1]", "flow_time[s]",
                        "coupling_time[s]"})
    c.push_back(n);
  return c;
}

// A CSV file of the run: new, or continued from where a restart file says it stood.
flapsim::io::CsvRecorder open_csv(const std::string& path, const std::vector<std::string>& columns,
                                  const cfd::io::CheckpointReader* resume, const std::string& key) {
  if (resume == nullptr) return {path, columns};
  const auto at = resume->integers("recorder/" + key);
  if (at.size() != 2) throw IoError(fmt::format("{}: 'recorder/{}' is malformed", resume->path().string(), key));
  return {path, columns, flapsim::io::CsvRecorder::Resume{at[0], at[1]}};
}

constexpr const char* kHistory[] = {"t", "lift", "drag", "power", "theta", "moment", "qs_lift", "qs_drag", "qs_moment"};

std::vector<double>* history_column(CycleHistory& h, int k) {
  std::vector<double>* all[] = {&h.t, &h.lift, &h.drag, &h.power, &h.theta, &h.moment, &h.qs_lift, &h.qs_drag,
                                &h.qs_moment};
  return all[k];
}

}  // namespace

FsiRecorder::FsiRecorder(const std::string& dir, int dimension, const std::vector<std::string>& series_columns,
                         const std::vector<std::string>& force_columns, const cfd::io::CheckpointReader* resume)
    : series_(open_csv(dir + "/timeseries.csv", series_columns, resume, "timeseries")),
      forces_(open_csv(dir + "/forces.csv", force_columns, resume, "forces")),
      dimension_(dimension),
      residuals_(open_csv(dir + "/residuals.csv", residual_columns(dimension), resume, "residuals")) {
  if (resume == nullptr) return;
  for (int k = 0; k < 9; ++k) *history_column(history_, k) = resume->doubles(std::string("recorder/history/") + kHistory[k]);
  work_ = resume->number("recorder/work");
}

void FsiRecorder::save(cfd::io::CheckpointWriter& out) {
  flush();
  const auto put = [&](const char* key, const flapsim::io::CsvRecorder& r) {
    const std::int64_t at[2] = {r.position().bytes, r.position().rows};
    out.put(std::string("recorder/") + key, std::span<const std::int64_t>(at, 2));
  };
  put("timeseries", series_);
  put("forces", forces_);
  put("residuals", residuals_);
  for (int k = 0; k < 9; ++k) out.put(std::string("recorder/history/") + kHistory[k], *history_column(history_, k));
  out.put("recorder/work", work_);
}

void FsiRecorder::residual(long step, const CoupledStep& s) {
  const auto& r = s.flow.flow;
  std::vector<double> row = {static_cast<double>(step), s.time, static_cast<double>(s.subiterations),
                             static_cast<double>(r.outer_iterations)};
  for (int d = 0; d < dimension_; ++d) row.push_back(r.momentum_residual[d]);
  row.insert(row.end(), {r.continuity_residual, r.divergence_rms, static_cast<double>(r.pressure_iterations),
                         s.flow.flow_seconds, s.coupling_seconds});
  residuals_.write(row);
}

void FsiRecorder::flush() {
  series_.flush();
  forces_.flush();
  residuals_.flush();
}

double window_mean(const std::vector<double>& t, const std::vector<double>& y, double t0) {
  double area = 0.0, span = 0.0;
  for (std::size_t i = 1; i < t.size(); ++i) {
    if (t[i - 1] < t0 - 1e-12 * std::abs(t0)) continue;
    const double h = t[i] - t[i - 1];
    area += 0.5 * h * (y[i] + y[i - 1]);
    span += h;
  }
  return span > 0.0 ? area / span : NAN;
}

// Cycle averages over the whole cycles after skip_cycles, QS against CFD, and the pitch's own
// oscillation frequency (free decay: from its zero crossings about the rest angle).
nlohmann::json cycle_results(const CycleHistory& h, const FsiCase& c, double rest_angle, bool qs, const CycleUnits& u) {
  nlohmann::json j = nlohmann::json::object();
  if (h.t.empty()) return j;
  const double t0 = c.flow.start_time, t_end = h.t.back();
  const auto key = [](const char* name, const std::string& unit) { return fmt::format("{}[{}]", name, unit); };
  const double period = c.frequency > 0.0 ? 1.0 / c.frequency : 0.0;
  if (period > 0.0) {
    const double cycles = std::floor((t_end - t0) / period + 1e-9) - c.skip_cycles;
    if (cycles >= 1.0) {
      const double w0 = t_end - cycles * period;
      const auto in_window = [&](std::size_t i) { return h.t[i] >= w0 - 1e-12; };
      j["averaging_window[s]"] = {w0, t_end};
      j["averaged_cycles"] = cycles;
      const double lift = window_mean(h.t, h.lift, w0), drag = window_mean(h.t, h.drag, w0);
      j[key("mean_lift", u.force)] = lift;
      j[key("mean_drag", u.force)] = drag;
      j[key("mean_power", u.power)] = window_mean(h.t, h.power, w0);
      double lo = INFINITY, hi = -INFINITY;
      for (std::size_t i = 0; i < h.t.size(); ++i)
        if (in_window(i)) lo = std::min(lo, h.theta[i]), hi = std::max(hi, h.theta[i]);
      j["pitch_amplitude[rad]"] = 0.5 * (hi - lo);
      j["pitch_mean[rad]"] = 0.5 * (hi + lo);
      if (qs) {
        const double ql = window_mean(h.t, h.qs_lift, w0), qd = window_mean(h.t, h.qs_drag, w0);
        j[key("qs_mean_lift", u.force)] = ql;
        j[key("qs_mean_drag", u.force)] = qd;
        j["qs_minus_cfd_mean_lift[%]"] = 100.0 * (ql / lift - 1.0);
        j["qs_minus_cfd_mean_drag[%]"] = 100.0 * (qd / drag - 1.0);
        double m2 = 0.0, d2 = 0.0;
        for (std::size_t i = 0; i < h.t.size(); ++i)
          if (in_window(i)) {
            m2 += h.moment[i] * h.moment[i];
            d2 += (h.qs_moment[i] - h.moment[i]) * (h.qs_moment[i] - h.moment[i]);
          }
        if (m2 > 0.0) j["qs_hinge_moment_rms_difference[%]"] = 100.0 * std::sqrt(d2 / m2);
      }
    }
  }
  std::vector<double> theta_rel(h.theta.size());
  for (std::size_t i = 0; i < h.theta.size(); ++i) theta_rel[i] = h.theta[i] - rest_angle;
  const double f = cfd::fvm::dominant_frequency(h.t, theta_rel);
  if (f > 0.0) j["pitch_frequency[Hz]"] = f;
  return j;
}


}  // namespace flapsim::fsi::io
