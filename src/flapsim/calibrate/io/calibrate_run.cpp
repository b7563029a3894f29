#include "flapsim/calibrate/io/calibrate_run.hpp"

#include <fmt/format.h>

#include <cctype>
#include <chrono>
#include <filesystem>

#include "flapsim/config/qs_preset_file.hpp"
#include "flapsim/core/error.hpp"
#include "flapsim/core/stopwatch.hpp"
#include "flapsim/io/csv_recorder.hpp"
#include "flapsim/io/run_directory.hpp"

namespace flapsim::calibrate::io {

namespace fs = std::filesystem;

namespace {

// A history's name as a file name: letters, digits, '-' and '_' kept, the rest '_'.
std::string file_stem(const std::string& name) {
  std::string s;
  for (char ch : name) s += (std::isalnum(static_cast<unsigned char>(ch)) || ch == '-' || ch == '_') ? ch : '_';
  return s.empty() ? "history" : s;
}

void write_fit_csv(const std::string& path, const QsHistory& h, const aero::QsCoefficients& start,
                   const aero::QsCoefficients& fitted) {
  std::vector<std::string> cols = {"t[s]"};
  for (const auto& ch : h.channels)
    for (const char* what : {"data", "start", "fit"}) cols.push_back(fmt::format("{}_{}[{}]", ch.name, what, ch.unit));
  flapsim::io::CsvRecorder out(path, cols);
  const auto p0 = predict(h, start), p1 = predict(h, fitted);
  std::vector<double> row;
  for (std::size_t i = 0; i < h.size(); ++i) {
    row = {h.t[i]};
    for (std::size_t k = 0; k < h.channels.size(); ++k) row.insert(row.end(), {h.channels[k].measured[i], p0[k][i], p1[k][i]});
    out.write(row);
  }
}

nlohmann::json results(const CalibrationCase& c, const std::vector<QsHistory>& histories, const FitResult& f) {
  nlohmann::json r;
  nlohmann::json params = nlohmann::json::object();
  for (std::size_t j = 0; j < f.free.size(); ++j) {
    const auto i = static_cast<Eigen::Index>(j);
    params[f.free[j]] = {{"start", f.start_values[i]}, {"value", f.values[i]}, {"std_error", f.std_errors[i]}};
  }
  r["parameters"] = params;
  r["correlation"] = {{"names", f.free}, {"matrix", nlohmann::json::array()}};
  for (Eigen::Index i = 0; i < f.correlation.rows(); ++i) {
    std::vector<double> row(f.correlation.cols());
    for (Eigen::Index j = 0; j < f.correlation.cols(); ++j) row[static_cast<std::size_t>(j)] = f.correlation(i, j);
    r["correlation"]["matrix"].push_back(row);
  }
  r["objective_start"] = f.objective_start;
  r["objective"] = f.objective;
  r["iterations"] = f.iterations;
  r["evaluations"] = f.evaluations;
  r["stop_reason"] = f.stop_reason;
  r["samples"] = f.samples;
  r["at_bound"] = f.at_bound;
  nlohmann::json chans = nlohmann::json::array();
  for (const ChannelFit& ch : f.channels) {
    chans.push_back({{"history", c.sources[ch.history].name},
                     {"channel", ch.channel},
                     {"unit", ch.unit},
                     {"rms_data", ch.rms_data},
                     {"rms_error_start", ch.rms_error_start},
                     {"rms_error", ch.rms_error},
                     {"relative_rms_error_start[%]", 100.0 * ch.rms_error_start / ch.rms_data},
                     {"relative_rms_error[%]", 100.0 * ch.rms_error / ch.rms_data},
                     {"mean_data", ch.mean_data},
                     {"mean_start", ch.mean_start},
                     {"mean_fit", ch.mean_fit}});
  }
  r["channels"] = chans;
  nlohmann::json hs = nlohmann::json::array();
  for (std::size_t i = 0; i < histories.size(); ++i)
    hs.push_back({{"name", c.sources[i].name},
                  {"label", histories[i].label},
                  {"samples", histories[i].size()},
                  {"window[s]", {histories[i].t.front(), histories[i].t.back()}},
                  {"file", "fit_" + file_stem(c.sources[i].name) + ".csv"}});
  r["histories"] = hs;
  r["preset_file"] = "preset.yaml";
  return r;
}

}  // namespace

nlohmann::json run_calibration(const CalibrationCase& c, const std::string& dir) {
  const auto t0 = std::chrono::steady_clock::now();
  flapsim::io::prepare_run_directory(dir, c.file);
  const auto summary = [&](const std::string& status, const std::string& message) {
    return flapsim::io::summary_head("calibration", status, message, c.file, c.overrides, c.resolved.values, c.name,
                                     c.resolved.units, seconds_since(t0));
  };
  try {
    std::vector<QsHistory> histories;
    for (const HistorySource& s : c.sources) histories.push_back(read_history(s));
    const FitResult f = fit_qs(histories, c.start.coefficients, c.settings);
    for (std::size_t i = 0; i < histories.size(); ++i)
      write_fit_csv((fs::path(dir) / ("fit_" + file_stem(c.sources[i].name) + ".csv")).string(), histories[i],
                    f.start, f.coefficients);
    aero::QsPreset p = c.start;
    p.name = c.preset_name;
    p.coefficients = f.coefficients;
    std::string names;
    for (const auto& s : c.sources) names += (names.empty() ? "" : ", ") + s.name;
    p.source = fmt::format("flapsim calibrate {}: {} fitted to {} ({} samples), start {}", c.file,
                           fmt::join(f.free, " "), names, f.samples, c.start.name);
    config::write_qs_preset_file(
        (fs::path(dir) / "preset.yaml").string(), p,
        fmt::format("QS preset '{}' written by flapsim {} calibrate.\nName this file as a preset in a wing, vehicle "
                    "or coupled case:  aero: {{preset: path/to/preset.yaml}}.\nFit objective (sum over channels of "
                    "(rms error / rms data)^2): {:.6g} at the start, {:.6g} fitted.",
                    p.name, flapsim::io::version(), f.objective_start, f.objective));
    nlohmann::json s = summary("ok", "");
    s["results"] = results(c, histories, f);
    flapsim::io::write_summary(dir, s);
    return s;
  } catch (const Error& e) {
    flapsim::io::write_summary(dir, summary("failed", e.what()));
    throw;
  }
}

}  // namespace flapsim::calibrate::io
