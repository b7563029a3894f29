#include "flapsim/io/optimize_study.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <memory>

#include "flapsim/config/mav_case.hpp"
#include "flapsim/config/sections.hpp"
#include "flapsim/config/wing_case.hpp"
#include "flapsim/core/error.hpp"
#include "flapsim/core/units.hpp"
#include "flapsim/io/sweep.hpp"

namespace flapsim::io {
namespace {

namespace fs = std::filesystem;

// `set:` as dotted keys, whether written flat (time.cycles: 4) or nested (time: {cycles: 4}).
void flatten(const YAML::Node& n, const std::string& prefix, std::map<std::string, std::string>& out) {
  if (n.IsMap()) {
    for (const auto& kv : n) {
      const std::string k = kv.first.as<std::string>();
      flatten(kv.second, prefix.empty() ? k : prefix + "." + k, out);
    }
  } else if (n.IsScalar()) {
    out[prefix] = n.as<std::string>();
  } else {
    YAML::Emitter e;
    e << YAML::Flow << n;
    out[prefix] = e.c_str();
  }
}

// The SI unit a summary value's name carries: "mean_power[W]" -> W, "ratio" -> 1.
units::Dimension unit_of_value(const std::string& name) {
  const auto open = name.rfind('['), close = name.rfind(']');
  if (open == std::string::npos || close != name.size() - 1 || close <= open + 1)
    return units::Dimension{"1"};
  return units::Dimension{name.substr(open + 1, close - open - 1)};
}

// A bound of a summary value, converted to the value's own unit (40 mg on mean_lift[mg]: 40).
double bound_in_unit_of(const config::Node& n, const std::string& key, const std::string& value) {
  const units::Dimension d = unit_of_value(value);
  const std::string text = n.string(key);
  try {
    return units::to_si(text, d) / units::to_si("1 " + d.si, d);
  } catch (const std::exception& e) {
    n.fail(key, e.what());
  }
}

}  // namespace

OptimizeStudy load_optimize_study(const std::string& file,
                                  const std::map<std::string, std::string>& overrides) {
  // --set case.KEY=VALUE goes to the case (as the study's `set:` does); the rest to the study.
  std::map<std::string, std::string> own, to_case;
  for (const auto& [k, v] : overrides) {
    if (k.rfind("case.", 0) == 0) to_case[k.substr(5)] = v;
    else own[k] = v;
  }
  auto source = std::make_shared<config::Source>(config::Source{file, own});
  OptimizeStudy st;
  st.file = file;
  const YAML::Node yaml = config::load_yaml(file, own);
  const config::Node root(yaml, source, "", &st.resolved);
  const std::string base_dir = fs::path(file).parent_path().string();
  st.name = root.string_or("name", fs::path(file).stem().string());
  root.string_or("description", "");
  root.choice_or("kind", {"optimize"}, "optimize");
  st.case_file = config::resolve_path(base_dir, root.string("case"));
  if (!fs::exists(st.case_file)) root.fail("case", fmt::format("{}: no such case file", st.case_file));
  if (root.has("set")) {
    if (!root.is_section("set")) root.fail("set", "expected a section of case keys and values");
    root.child("set");  // read here as dotted keys (the case checks them)
    flatten(yaml["set"], "", st.fixed);
  }
  for (const auto& [k, v] : to_case) st.fixed[k] = v;

  // Variables: the unit of each key from the case loaded with its start value as written.
  const config::Node vars = root.child("variables");
  if (vars.keys().empty()) vars.fail("", "give at least one case key to vary");
  for (const auto& key : vars.keys()) {
    if (st.fixed.count(key)) vars.fail(key, "also fixed by `set:`; vary it or fix it");
    const config::Node v = vars.child(key);
    OptimizeVariable var;
    var.key = key;
    SweepAxis axis{key, {v.string("start")}};
    try {
      var.unit = sweep_unit(st.case_file, axis, st.fixed);
    } catch (const ConfigError& e) {
      v.fail("start", fmt::format("the case at the start point: {}", e.what()));
    }
    const units::Dimension d{var.unit.empty() ? "1" : var.unit};
    var.min = v.quantity("min", d, config::Bounds::any());
    var.max = v.quantity("max", d, config::Bounds::any());
    var.start = v.quantity("start", d, config::Bounds::closed(var.min, var.max));
    if (!(var.max > var.min)) v.fail("max", "must be above min");
    v.finish();
    st.variables.push_back(var);
  }
  vars.finish();

  const config::Node obj = root.child("objective");
  if (obj.has("maximize") == obj.has("minimize"))
    obj.fail("", "give either maximize or minimize (a summary value, e.g. mean_lift[N])");
  st.maximize = obj.has("maximize");
  st.objective = obj.string(st.maximize ? "maximize" : "minimize");
  st.per = obj.string_or("per", "");
  obj.finish();

  if (auto cons = root.optional_child("constraints")) {
    for (const auto& value : cons->keys()) {
      const config::Node c = cons->child(value);
      OptimizeConstraint oc;
      oc.value = value;
      if (c.has("min")) oc.min = bound_in_unit_of(c, "min", value);
      if (c.has("max")) oc.max = bound_in_unit_of(c, "max", value);
      if (!oc.min && !oc.max) c.fail("", "give min, max or both");
      if (oc.min && oc.max && !(*oc.max > *oc.min)) c.fail("max", "must be above min");
      c.finish();
      st.constraints.push_back(oc);
    }
    cons->finish();
  }

  st.algorithm_name = root.choice_or("algorithm", {"cobyla", "nelder-mead", "bobyqa"}, "cobyla");
  st.algorithm = st.algorithm_name == "cobyla"        ? OptimizeAlgorithm::kCobyla
                 : st.algorithm_name == "nelder-mead" ? OptimizeAlgorithm::kNelderMead
                                                      : OptimizeAlgorithm::kBobyqa;
  if (!st.constraints.empty() && st.algorithm != OptimizeAlgorithm::kCobyla)
    root.fail("algorithm", fmt::format("{} takes bounds only; constraints need cobyla",
                                       st.algorithm_name));
  if (st.algorithm == OptimizeAlgorithm::kBobyqa && st.variables.size() < 2)
    root.fail("algorithm", "bobyqa needs two or more variables (use nelder-mead or cobyla)");
  st.max_evaluations = root.integer_or("max_evaluations", 50, 1, 100000);
  st.x_tolerance = root.quantity_or("x_tolerance", units::Dimension{"1"}, 1e-4, config::Bounds::positive());
  st.constraint_tolerance = root.quantity_or("constraint_tolerance", units::Dimension{"1"}, 1e-3,
                                             config::Bounds::non_negative());
  st.f_tolerance = root.quantity_or("f_tolerance", units::Dimension{"1"}, 1e-6, config::Bounds::non_negative());
  st.initial_step = root.quantity_or("initial_step", units::Dimension{"1"}, 0.1,
                                     config::Bounds{0.0, 1.0, true});
  root.finish();
  return st;
}

}  // namespace flapsim::io
