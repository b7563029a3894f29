#include "flapsim/io/sweep.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "flapsim/config/mav_case.hpp"
#include "flapsim/config/wing_case.hpp"
#include "flapsim/core/constants.hpp"
#include "flapsim/core/error.hpp"
#include "flapsim/io/mav_run.hpp"
#include "flapsim/io/wing_run.hpp"
#include "flapsim/wing/simulate.hpp"

namespace flapsim::io {

SweepAxis parse_sweep_axis(const std::string& spec) {
  const auto eq = spec.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == spec.size())
    throw ConfigError(fmt::format("--vary {}: expected key=v1,v2,...", spec));
  SweepAxis a;
  a.key = spec.substr(0, eq);
  std::stringstream ss(spec.substr(eq + 1));
  std::string v;
  while (std::getline(ss, v, ',')) {
    const auto b = v.find_first_not_of(' '), e = v.find_last_not_of(' ');
    if (b == std::string::npos) throw ConfigError(fmt::format("--vary {}: empty value", spec));
    a.values.push_back(v.substr(b, e - b + 1));
  }
  return a;
}

SweepKind sweep_kind(const std::string& case_file) {
  const YAML::Node root = config::load_yaml(case_file, {});
  if (root["kind"] && root["kind"].IsScalar()) {
    const std::string k = root["kind"].as<std::string>();
    if (k == "mav") return SweepKind::kMav;
    if (k == "wing") return SweepKind::kWing;
    throw ConfigError(fmt::format("{}: kind '{}' cannot be swept (wing or mav)", case_file, k));
  }
  return root["vehicle"] ? SweepKind::kMav : SweepKind::kWing;
}

namespace {

// A table column of sweep.md: a result key, its header and the factor to the header's unit.
struct Column {
  const char* key;
  const char* header;
  double scale;
};

// The results each kind reports (sweep.csv) and shows (sweep.md).
struct KindTables {
  std::vector<std::string> csv;
  std::vector<Column> md;
  Column headline;  // the two-axis table
  std::string intro;
};

KindTables tables_of(SweepKind kind) {
  if (kind == SweepKind::kWing)
    return {{"mean_lift[N]", "mean_lift[mg]", "mean_power[W]", "pitch_amplitude[rad]",
             "pitch_phase_lead[rad]", "mean_lift_total[mg]"},
            {{"mean_lift[N]", "mean lift [mN]", 1e3},
             {"mean_lift[mg]", "mean lift [mg]", 1},
             {"mean_power[W]", "mean power [mW]", 1e3},
             {"pitch_amplitude[rad]", "pitch amplitude [deg]", 180 / constants::pi}},
            {"mean_lift[mg]", "Mean lift [mg]", 1},
            fmt::format("Mean values over the averaging window of each run (lift in mg = force / g, "
                        "g = {} m/s^2).", constants::g)};
  return {{"final_x_b[m]", "final_y_b[m]", "final_z_b[m]", "final_pitch_b[rad]",
           "max_abs_pitch_b[rad]", "mean_drive_power[W]", "mean_wing_vertical_force[N]",
           "mean_wing_vertical_force_over_weight"},
          {{"final_x_b[m]", "final x_b [mm]", 1e3},
           {"final_z_b[m]", "final z_b [mm]", 1e3},
           {"final_pitch_b[rad]", "final pitch [deg]", 180 / constants::pi},
           {"max_abs_pitch_b[rad]", "max abs pitch [deg]", 180 / constants::pi},
           {"mean_drive_power[W]", "mean drive power [mW]", 1e3},
           {"mean_wing_vertical_force_over_weight", "wing vertical force / weight", 1}},
          {"final_pitch_b[rad]", "Final body pitch [deg]", 180 / constants::pi},
          "State at the end of each flight and means over the whole run (x_b is up)."};
}

const nlohmann::json* find_path(const nlohmann::json& j, const std::string& dotted) {
  const nlohmann::json* cur = &j;
  std::stringstream ss(dotted);
  std::string part;
  while (std::getline(ss, part, '.')) {
    if (!cur->is_object() || !cur->contains(part)) return nullptr;
    cur = &(*cur)[part];
  }
  return cur;
}

}  // namespace

std::string sweep_unit(const std::string& case_file, const SweepAxis& axis,
                       const std::map<std::string, std::string>& overrides) {
  std::map<std::string, std::string> o = overrides;
  if (!axis.values.empty()) o[axis.key] = axis.values.front();
  const config::Resolved r = sweep_kind(case_file) == SweepKind::kWing
                                 ? config::load_wing_case(case_file, o).resolved
                                 : config::load_mav_case(case_file, o).resolved;
  const auto it = r.units.find(axis.key);
  return it == r.units.end() ? "" : it->second;
}

std::vector<SweepCell> run_sweep(const std::string& case_file,
                                 const std::map<std::string, std::string>& base_overrides,
                                 const std::vector<SweepAxis>& axes, int jobs,
                                 const std::string& run_dir_root) {
  std::size_t n = 1;
  for (const auto& a : axes) n *= a.values.size();
  std::vector<SweepCell> cells(n);
  const SweepKind kind = sweep_kind(case_file);
  std::vector<config::WingCase> wings;
  std::vector<config::MavCase> mavs;
  if (kind == SweepKind::kWing) wings.reserve(n);
  else mavs.reserve(n);  // no reallocation: the cells' cases stay where the runs read them
  for (std::size_t i = 0; i < n; ++i) {
    SweepCell& c = cells[i];
    c.overrides = base_overrides;
    std::size_t rest = i;
    std::vector<std::size_t> idx(axes.size());
    for (std::size_t k = axes.size(); k-- > 0;) {
      idx[k] = rest % axes[k].values.size();
      rest /= axes[k].values.size();
    }
    for (std::size_t k = 0; k < axes.size(); ++k) {
      c.overrides[axes[k].key] = axes[k].values[idx[k]];
      c.given.push_back(axes[k].values[idx[k]]);
    }
    const config::Resolved* resolved = nullptr;
    if (kind == SweepKind::kWing) {
      wings.push_back(config::load_wing_case(case_file, c.overrides));
      resolved = &wings.back().resolved;
    } else {
      mavs.push_back(config::load_mav_case(case_file, c.overrides));
      resolved = &mavs.back().resolved;
    }
    for (const auto& a : axes) {
      const nlohmann::json* v = find_path(resolved->values, a.key);
      if (v == nullptr)
        throw ConfigError(fmt::format("--vary {}: this case does not use the key", a.key));
      c.si.push_back(v->is_number() ? v->get<double>() : std::nan(""));
    }
  }
  const auto run_cell = [&](std::size_t i) -> std::map<std::string, double> {
    const std::string dir = run_dir_root.empty() ? "" : fmt::format("{}/cell-{:04d}", run_dir_root, i);
    if (kind == SweepKind::kWing) {
      const config::WingCase& wc = wings[i];
      return (dir.empty() ? wing::simulate(wc.model, wc.run, nullptr) : run_wing_case(wc, dir)).values;
    }
    const config::MavCase& mc = mavs[i];
    if (!dir.empty()) return run_mav_case(mc, dir);
    FlightStatistics stats(mc.model.vehicle);
    mav::simulate_flight(mc.model, mc.q0, mc.qd0, mc.t_end, mc.steps,
                         [&](const mav::FlightSample& s) { stats.add(s); });
    return stats.finish();
  };
  std::atomic<std::size_t> next{0};
  const auto worker = [&] {
    for (std::size_t i; (i = next++) < n;) {
      try {
        cells[i].results = run_cell(i);
      } catch (const std::exception& e) {  // anything, so that one cell cannot end the sweep
        cells[i].status = "failed";
        cells[i].message = e.what();
      }
    }
  };
  const int threads = std::max(1, std::min<int>(jobs, static_cast<int>(n)));
  {
    std::vector<std::jthread> pool;  // joined at the end of this block, before `cells` is returned
    for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
    worker();
  }
  return cells;
}

void write_sweep_tables(const std::string& dir, const std::string& case_file,
                        const std::vector<SweepAxis>& axes, const std::vector<SweepCell>& cells,
                        const std::vector<std::string>& units) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw IoError(fmt::format("{}: cannot create: {}", dir, ec.message()));
  const KindTables tab = tables_of(sweep_kind(case_file));
  std::ofstream csv(dir + "/sweep.csv");
  if (!csv) throw IoError(fmt::format("{}/sweep.csv: cannot write", dir));
  for (std::size_t k = 0; k < axes.size(); ++k)
    csv << axes[k].key << "[" << (units[k].empty() ? "1" : units[k]) << "],";
  for (const auto& r : tab.csv) csv << r << ",";
  csv << "status\n";
  for (const auto& c : cells) {
    for (double v : c.si) csv << fmt::format("{:.17g},", v);
    for (const auto& r : tab.csv) {
      const auto it = c.results.find(r);
      csv << (it != c.results.end() ? fmt::format("{:.17g}", it->second) : "") << ",";
    }
    csv << c.status << "\n";
  }

  std::ofstream md(dir + "/sweep.md");
  if (!md) throw IoError(fmt::format("{}/sweep.md: cannot write", dir));
  md << "# Sweep of " << case_file << "\n\n" << tab.intro << "\n\n|";
  for (const auto& a : axes) md << " " << a.key << " |";
  for (const auto& col : tab.md) md << " " << col.header << " |";
  md << " status |\n|";
  for (std::size_t k = 0; k < axes.size() + tab.md.size() + 1; ++k) md << "---|";
  md << "\n";
  const auto get = [](const SweepCell& c, const Column& col) {
    const auto it = c.results.find(col.key);
    return it == c.results.end() ? std::string("—") : fmt::format("{:.4g}", it->second * col.scale);
  };
  for (const auto& c : cells) {
    md << "|";
    for (const auto& g : c.given) md << " " << g << " |";
    for (const auto& col : tab.md) md << " " << get(c, col) << " |";
    md << " " << c.status << " |\n";
  }
  if (axes.size() == 2) {
    // The layout of the dissertation's Table 2.2: first key down, second key across.
    md << "\n## " << tab.headline.header << ": " << axes[0].key << " (rows) x " << axes[1].key
       << " (columns)\n\n|";
    md << " " << axes[0].key << " |";
    for (const auto& v : axes[1].values) md << " " << v << " |";
    md << "\n|";
    for (std::size_t k = 0; k <= axes[1].values.size(); ++k) md << "---|";
    md << "\n";
    for (std::size_t i = 0; i < axes[0].values.size(); ++i) {
      md << "| " << axes[0].values[i] << " |";
      for (std::size_t j = 0; j < axes[1].values.size(); ++j)
        md << " " << get(cells[i * axes[1].values.size() + j], tab.headline) << " |";
      md << "\n";
    }
  }
  for (const auto& c : cells)
    if (c.status != "ok") md << "\nFailed cell (" << fmt::format("{}", fmt::join(c.given, ", ")) << "): " << c.message << "\n";
}

}  // namespace flapsim::io
