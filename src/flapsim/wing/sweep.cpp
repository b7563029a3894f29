#include "flapsim/wing/sweep.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "flapsim/core/constants.hpp"
#include "flapsim/core/error.hpp"
#include "flapsim/io/wing_run.hpp"

namespace flapsim::wing {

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

namespace {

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

std::string sweep_unit(const std::string& case_file, const std::string& key,
                       const std::map<std::string, std::string>& overrides) {
  const config::WingCase wc = config::load_wing_case(case_file, overrides);
  const auto it = wc.resolved.units.find(key);
  return it == wc.resolved.units.end() ? "" : it->second;
}

std::vector<SweepCell> run_sweep(const std::string& case_file,
                                 const std::map<std::string, std::string>& base_overrides,
                                 const std::vector<SweepAxis>& axes, int jobs,
                                 const std::string& run_dir_root) {
  std::size_t n = 1;
  for (const auto& a : axes) n *= a.values.size();
  std::vector<SweepCell> cells(n);
  std::vector<config::WingCase> cases;
  cases.reserve(n);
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
    cases.push_back(config::load_wing_case(case_file, c.overrides));
    for (const auto& a : axes) {
      const nlohmann::json* v = find_path(cases.back().resolved.values, a.key);
      if (v == nullptr)
        throw ConfigError(fmt::format("--vary {}: this case does not use the key", a.key));
      c.si.push_back(v->is_number() ? v->get<double>() : std::nan(""));
    }
  }
  std::atomic<std::size_t> next{0};
  const auto worker = [&] {
    for (std::size_t i; (i = next++) < n;) {
      try {
        cells[i].results =
            run_dir_root.empty()
                ? simulate(cases[i].model, cases[i].run, nullptr)
                : io::run_wing_case(cases[i], fmt::format("{}/cell-{:04d}", run_dir_root, i));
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
  const std::vector<std::string> result_keys = {"mean_lift[N]", "mean_lift[mg]", "mean_power[W]",
                                                "pitch_amplitude[rad]", "pitch_phase_lead[rad]",
                                                "mean_lift_total[mg]"};
  std::ofstream csv(dir + "/sweep.csv");
  if (!csv) throw IoError(fmt::format("{}/sweep.csv: cannot write", dir));
  for (std::size_t k = 0; k < axes.size(); ++k)
    csv << axes[k].key << "[" << (units[k].empty() ? "1" : units[k]) << "],";
  for (const auto& r : result_keys) csv << r << ",";
  csv << "status\n";
  for (const auto& c : cells) {
    for (double v : c.si) csv << fmt::format("{:.17g},", v);
    for (const auto& r : result_keys) {
      const auto it = c.results.values.find(r);
      csv << (it != c.results.values.end() ? fmt::format("{:.17g}", it->second) : "") << ",";
    }
    csv << c.status << "\n";
  }

  std::ofstream md(dir + "/sweep.md");
  if (!md) throw IoError(fmt::format("{}/sweep.md: cannot write", dir));
  md << "# Sweep of " << case_file << "\n\n";
  md << "Mean values over the averaging window of each run (lift in mg = force / g, g = "
     << constants::g << " m/s^2).\n\n|";
  for (const auto& a : axes) md << " " << a.key << " |";
  md << " mean lift [mN] | mean lift [mg] | mean power [mW] | pitch amplitude [deg] | status |\n|";
  for (std::size_t k = 0; k < axes.size() + 5; ++k) md << "---|";
  md << "\n";
  const auto get = [](const SweepCell& c, const char* key, double scale) {
    const auto it = c.results.values.find(key);
    return it == c.results.values.end() ? std::string("—") : fmt::format("{:.4g}", it->second * scale);
  };
  for (const auto& c : cells) {
    md << "|";
    for (const auto& g : c.given) md << " " << g << " |";
    md << " " << get(c, "mean_lift[N]", 1e3) << " | " << get(c, "mean_lift[mg]", 1) << " | "
       << get(c, "mean_power[W]", 1e3) << " | "
       << get(c, "pitch_amplitude[rad]", 180 / constants::pi) << " | " << c.status << " |\n";
  }
  if (axes.size() == 2) {
    // The layout of the dissertation's Table 2.2: first key down, second key across.
    md << "\n## Mean lift [mg]: " << axes[0].key << " (rows) x " << axes[1].key << " (columns)\n\n|";
    md << " " << axes[0].key << " |";
    for (const auto& v : axes[1].values) md << " " << v << " |";
    md << "\n|";
    for (std::size_t k = 0; k <= axes[1].values.size(); ++k) md << "---|";
    md << "\n";
    for (std::size_t i = 0; i < axes[0].values.size(); ++i) {
      md << "| " << axes[0].values[i] << " |";
      for (std::size_t j = 0; j < axes[1].values.size(); ++j)
        md << " " << get(cells[i * axes[1].values.size() + j], "mean_lift[mg]", 1) << " |";
      md << "\n";
    }
  }
  for (const auto& c : cells)
    if (c.status != "ok") md << "\nFailed cell (" << fmt::format("{}", fmt::join(c.given, ", ")) << "): " << c.message << "\n";
}

}  // namespace flapsim::wing
