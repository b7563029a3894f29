#include "flapsim/io/wing_run.hpp"

#include <chrono>

#include "flapsim/core/error.hpp"
#include "flapsim/io/csv_recorder.hpp"
#include "flapsim/io/run_directory.hpp"

namespace flapsim::io {

nlohmann::json results_json(const wing::WingResults& r) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [k, v] : r.values) j[k] = v;
  j["averaging_window[s]"] = {r.window_start, r.window_end};
  j["averaged_cycles"] = r.cycles;
  if (!r.notes.empty()) j["notes"] = r.notes;
  return j;
}

nlohmann::json wing_summary(const config::WingCase& wc, const wing::WingResults* results,
                            const std::string& status, const std::string& message,
                            double wall_seconds) {
  nlohmann::json s = summary_head("wing", status, message, wc.file, wc.overrides,
                                  wc.resolved.values, wc.name, wc.resolved.units, wall_seconds);
  if (!wc.warnings.empty()) s["warnings"] = wc.warnings;
  if (results != nullptr) s["results"] = results_json(*results);
  return s;
}

wing::WingResults run_wing_case(const config::WingCase& wc, const std::string& dir,
                                const integrate::ProgressFn& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  const auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  prepare_run_directory(dir, wc.file);
  write_summary(dir, wing_summary(wc, nullptr, "running", "", 0.0));
  wing::WingResults results;
  {
    CsvRecorder csv(dir + "/timeseries.csv", wing::sample_columns(wc.model));
    std::vector<double> row;
    try {
      results = wing::simulate(
          wc.model, wc.run,
          [&](const wing::WingSample& s) {
            wing::sample_values(wc.model, s, row);
            csv.write(row);
          },
          progress);
    } catch (const Error& e) {
      csv.flush();
      write_summary(dir, wing_summary(wc, nullptr, "failed", e.what(), elapsed()));
      throw;
    }
  }
  write_summary(dir, wing_summary(wc, &results, "ok", "", elapsed()));
  return results;
}

}  // namespace flapsim::io
