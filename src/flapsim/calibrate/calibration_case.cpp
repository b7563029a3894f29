#include "flapsim/calibrate/calibration_case.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "flapsim/config/qs_preset_file.hpp"
#include "flapsim/config/sections.hpp"
#include "flapsim/config/wing_case.hpp"
#include "flapsim/core/error.hpp"
#include "flapsim/fsi/fsi_case.hpp"
#include "flapsim/io/csv_table.hpp"

namespace flapsim::calibrate {

namespace fs = std::filesystem;
using config::Bounds;
using config::Node;

namespace {

const units::Dimension kTime{"s"};
constexpr std::size_t kMinSamples = 10;

HistorySource parse_source(const Node& n, const std::string& name, const std::string& base_dir) {
  HistorySource s;
  s.name = name;
  s.where = n.where();
  if (n.has("run") == (n.has("data"))) n.fail("", "give either 'run' (a run directory) or 'data' (a CSV file)");
  if (n.has("run")) s.run = config::resolve_path(base_dir, n.string("run"));
  if (n.has("data")) {
    s.data = config::resolve_path(base_dir, n.string("data"));
    s.wing_case = config::resolve_path(base_dir, n.string("wing"));
  }
  if (n.has("channels")) {
    s.channels = n.strings("channels");
    const auto& known = wing_channel_names();
    for (const auto& c : s.channels)
      if (std::find(known.begin(), known.end(), c) == known.end())
        n.fail("channels", fmt::format("unknown channel '{}' (known: {})", c, fmt::join(known, ", ")));
  }
  if (n.has("from")) s.from = n.quantity("from", kTime, Bounds::any());
  if (n.has("to")) s.to = n.quantity("to", kTime, Bounds::any());
  if (s.from && s.to && !(*s.to > *s.from)) n.fail("to", "the window must end after it starts");
  n.finish();
  return s;
}

// Second-order finite-difference derivative on a non-uniform grid (one-sided at the ends).
std::vector<double> derivative(const std::vector<double>& t, const std::vector<double>& y) {
  const std::size_t n = t.size();
  std::vector<double> d(n, 0.0);
  if (n < 3) return d;
  const auto three = [&](std::size_t a, std::size_t b, std::size_t c, std::size_t at) {
    // Derivative at t[at] of the parabola through (a, b, c).
    const double ta = t[a], tb = t[b], tc = t[c], x = t[at];
    return y[a] * ((x - tb) + (x - tc)) / ((ta - tb) * (ta - tc)) +
           y[b] * ((x - ta) + (x - tc)) / ((tb - ta) * (tb - tc)) +
           y[c] * ((x - ta) + (x - tb)) / ((tc - ta) * (tc - tb));
  };
  d[0] = three(0, 1, 2, 0);
  for (std::size_t i = 1; i + 1 < n; ++i) d[i] = three(i - 1, i, i + 1, i);
  d[n - 1] = three(n - 3, n - 2, n - 1, n - 1);
  return d;
}

// An angle and its rates from `table`: the rate columns when present, else finite differences.
std::vector<control::AngleSample> angle_samples(const io::CsvTable& table, const std::string& name,
                                                const std::vector<double>& t) {
  const std::vector<double> v = table.column(name, "rad");
  const std::vector<double> r =
      table.find(name + "_dot") ? table.column(name + "_dot", "rad/s") : derivative(t, v);
  const std::vector<double> a =
      table.find(name + "_ddot") ? table.column(name + "_ddot", "rad/s^2") : derivative(t, r);
  std::vector<control::AngleSample> out(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) out[i] = {v[i], r[i], a[i]};
  return out;
}

// Column names of a channel in the wing tier's files (the first) and accepted aliases.
std::vector<std::string> column_names(const std::string& channel, bool section) {
  if (channel == "hinge_moment") return section ? std::vector<std::string>{"tau_hinge"}
                                                : std::vector<std::string>{"tau_aero_pitch", "hinge_moment"};
  if (channel == "normal_force") return {"force_normal", "normal_force"};
  if (channel == "flap_moment") return {"tau_aero_normal", "flap_moment"};
  return {channel};
}

std::string channel_unit(const std::string& channel, bool section) {
  const bool moment = channel == "hinge_moment" || channel == "flap_moment";
  return moment ? (section ? "N*m/m" : "N*m") : (section ? "N/m" : "N");
}

// Measured channels over all rows: the requested ones (all must be present), or the defaults that are.
std::map<std::string, std::vector<double>> measured_channels(const HistorySource& s, const io::CsvTable& table,
                                                             bool section) {
  const std::vector<std::string> defaults = {"lift", "drag", "hinge_moment"};
  std::map<std::string, std::vector<double>> out;
  for (const auto& ch : s.channels.empty() ? defaults : s.channels) {
    if (section && ch != "lift" && ch != "drag" && ch != "hinge_moment")
      throw ConfigError(fmt::format("{}: channel '{}': a section run has lift, drag and hinge_moment", s.where, ch));
    std::optional<std::string> column;
    for (const auto& c : column_names(ch, section))
      if (!column && table.find(c)) column = c;
    if (!column) {
      if (s.channels.empty()) continue;
      throw ConfigError(fmt::format("{}: no column for channel '{}' (expected '{}[{}]'; columns: {})", table.file(), ch,
                                    column_names(ch, section).front(), channel_unit(ch, section),
                                    fmt::join(table.headers(), ", ")));
    }
    out[ch] = table.column(*column, channel_unit(ch, section));
  }
  if (out.empty())
    throw ConfigError(fmt::format("{}: no load column (lift, drag, hinge moment) in {}", s.where, table.file()));
  return out;
}

std::vector<std::size_t> window(const HistorySource& s, const std::vector<double>& t, std::optional<double> from,
                                std::optional<double> to, const std::string& file) {
  std::vector<std::size_t> keep;
  for (std::size_t i = 0; i < t.size(); ++i)
    if ((!from || t[i] >= *from - 1e-12) && (!to || t[i] <= *to + 1e-12)) keep.push_back(i);
  if (keep.size() < kMinSamples)
    throw ConfigError(fmt::format("{}: {}: {} samples in the window{}: need at least {}", s.where, file, keep.size(),
                                  from || to ? fmt::format(" [{:.6g}, {:.6g}] s", from.value_or(t.front()),
                                                           to.value_or(t.back()))
                                             : "",
                                  kMinSamples));
  for (std::size_t k = 1; k < keep.size(); ++k)
    if (!(t[keep[k]] > t[keep[k - 1]]))
      throw ConfigError(fmt::format("{}: column 't' does not increase at row {}", file, keep[k] + 1));
  return keep;
}

template <class T>
std::vector<T> pick(const std::vector<T>& v, const std::vector<std::size_t>& keep) {
  std::vector<T> out;
  for (std::size_t i : keep) out.push_back(v[i]);
  return out;
}

std::map<std::string, std::vector<double>> pick(const std::map<std::string, std::vector<double>>& m,
                                                const std::vector<std::size_t>& keep) {
  std::map<std::string, std::vector<double>> out;
  for (const auto& [k, v] : m) out[k] = pick(v, keep);
  return out;
}

nlohmann::json read_summary(const fs::path& dir) {
  const fs::path p = dir / "summary.json";
  std::ifstream in(p);
  if (!in) throw IoError(fmt::format("{}: cannot open: not a flapsim run directory", p.string()));
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw ConfigError(fmt::format("{}: not valid JSON: {}", p.string(), e.what()));
  }
}

QsHistory read_run(const HistorySource& s) {
  const fs::path dir(s.run);
  const nlohmann::json summary = read_summary(dir);
  const std::string kind = summary.value("kind", "");
  const std::string status = summary.value("status", "");
  if (status != "ok")
    throw ConfigError(fmt::format("{}: {}: the run's status is '{}': calibrate on finished runs", s.where, s.run, status));
  // The case as the run read it: its own file if still there (relative paths in it resolve from
  // there), else the copy in the run directory, with the same --set overrides.
  std::string case_file = summary.value("case_file", "");
  if (case_file.empty() || !fs::exists(case_file)) case_file = (dir / "case.yaml").string();
  const auto overrides = summary.value("overrides", std::map<std::string, std::string>{});
  std::optional<double> from = s.from, to = s.to;
  if (summary.contains("results") && summary["results"].contains("averaging_window[s]")) {
    const auto& w = summary["results"]["averaging_window[s]"];
    if (!from) from = w.at(0).get<double>();
    if (!to) to = w.at(1).get<double>();
  }
  const io::CsvTable table = io::CsvTable::read((dir / "timeseries.csv").string());
  const std::vector<double> t_all = table.column("t", "s");
  const auto keep = window(s, t_all, from, to, table.file());
  const std::vector<double> t = pick(t_all, keep);
  const std::string label = fmt::format("{} ({})", s.name, s.run);
  if (kind == "wing") {
    const config::WingCase wc = config::load_wing_case(case_file, overrides);
    return wing_history(label, wc.model, t, pick(angle_samples(table, "phi", t_all), keep),
                        pick(angle_samples(table, "theta", t_all), keep), pick(measured_channels(s, table, false), keep));
  }
  if (kind == "fsi") {
    const fsi::FsiCase fc = fsi::load_fsi_case(case_file, overrides);
    if (!fc.qs)
      throw ConfigError(fmt::format("{}: {}: the run's case has no 'qs:' section, which gives the section's chord "
                                    "and pitch axis", s.where, case_file));
    return section_history(label, *fc.qs, fc.section, t, pick(angle_samples(table, "theta", t_all), keep),
                           pick(measured_channels(s, table, true), keep));
  }
  throw ConfigError(fmt::format("{}: {}: a '{}' run: calibration reads flapsim wing and flapsim fsi runs", s.where,
                                s.run, kind));
}

QsHistory read_data(const HistorySource& s) {
  const config::WingCase wc = config::load_wing_case(s.wing_case);
  const io::CsvTable table = io::CsvTable::read(s.data);
  const std::vector<double> t_all = table.column("t", "s");
  // Columns first, so that a missing one is named even in a file too short to fit.
  const auto phi = angle_samples(table, "phi", t_all), theta = angle_samples(table, "theta", t_all);
  const auto measured = measured_channels(s, table, false);
  const auto keep = window(s, t_all, s.from, s.to, s.data);
  return wing_history(fmt::format("{} ({})", s.name, s.data), wc.model, pick(t_all, keep), pick(phi, keep),
                      pick(theta, keep), pick(measured, keep));
}

}  // namespace

QsHistory read_history(const HistorySource& source) {
  return source.run.empty() ? read_data(source) : read_run(source);
}

CalibrationCase load_calibration_case(const std::string& file, const std::map<std::string, std::string>& overrides,
                                      const std::vector<std::string>& extra_runs) {
  auto source = std::make_shared<config::Source>(config::Source{file, overrides});
  CalibrationCase c;
  c.file = file;
  c.overrides = overrides;
  const YAML::Node yaml = config::load_yaml(file, overrides);
  const Node root(yaml, source, "", &c.resolved);
  const std::string base_dir = fs::path(file).parent_path().string();
  c.name = root.string_or("name", fs::path(file).stem().string());
  root.string_or("description", "");
  root.choice_or("kind", {"calibration"}, "calibration");

  const Node start = root.child("start");
  if (start.has("preset")) c.start = config::parse_qs_preset(start, "preset", base_dir);
  else c.start = {"start", aero::QsCoefficients{}, {}, {}, "default coefficients"};
  config::parse_coefficients(start, c.start.coefficients);
  start.finish();

  c.settings.free = root.strings("fit");
  for (const auto& p : c.settings.free) {
    const auto& known = qs_parameter_names();
    if (std::find(known.begin(), known.end(), p) == known.end())
      root.fail("fit", fmt::format("unknown coefficient '{}' (known: {})", p, fmt::join(known, ", ")));
  }
  if (c.settings.free.empty()) root.fail("fit", "name at least one coefficient to fit");
  if (auto solver = root.optional_child("solver")) {
    c.settings.tolerance = solver->quantity_or("tolerance", units::Dimension{"1"}, c.settings.tolerance,
                                               Bounds::closed(1e-16, 1e-2));
    c.settings.max_evaluations = solver->integer_or("max_evaluations", c.settings.max_evaluations, 10, 10000000);
    solver->finish();
  }
  if (auto hist = root.optional_child("histories"))
    for (const auto& key : hist->keys()) c.sources.push_back(parse_source(hist->child(key), key, base_dir));
  for (const auto& run : extra_runs) {
    HistorySource s;
    s.name = fs::path(run).filename().string();
    if (s.name.empty()) s.name = fs::path(run).parent_path().filename().string();
    s.where = "command line: " + run;
    s.run = run;
    c.sources.push_back(s);
  }
  if (c.sources.empty())
    root.fail("histories", "no history to fit: list some under 'histories' or give run directories on the command line");
  c.preset_name = c.name;
  if (auto out = root.optional_child("output")) {
    c.preset_name = out->string_or("preset", c.name);
    out->finish();
  }
  root.finish();
  return c;
}

}  // namespace flapsim::calibrate
