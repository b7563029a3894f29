#include "flapsim/config/qs_preset_file.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "flapsim/config/sections.hpp"
#include "flapsim/core/error.hpp"

namespace flapsim::config {

namespace fs = std::filesystem;

namespace {

const units::Dimension kStiffness{"N*m/rad"}, kLength{"m"};

bool is_file_name(const std::string& s) {
  const std::string ext = fs::path(s).extension().string();
  return ext == ".yaml" || ext == ".yml";
}

}  // namespace

aero::QsPreset parse_qs_preset(const Node& n, const std::string& key, const std::string& base_dir) {
  const std::string value = n.string(key);
  if (is_file_name(value)) {
    try {
      return read_qs_preset_file(resolve_path(base_dir, value));
    } catch (const Error& e) {
      n.fail(key, e.what());
    }
  }
  try {
    return aero::qs_preset(value);
  } catch (const ConfigError& e) {
    n.fail(key, std::string(e.what()) + ", or a preset file (.yaml) written by flapsim calibrate");
  }
}

aero::QsPreset read_qs_preset_file(const std::string& file) {
  auto source = std::make_shared<Source>(Source{file, {}});
  Resolved resolved;
  const YAML::Node yaml = load_yaml(file, {});
  const Node root(yaml, source, "", &resolved);
  root.choice_or("kind", {"qs-preset"}, "");
  aero::QsPreset p;
  p.name = root.string("name");
  p.source = root.string_or("source", file);
  const Node coef = root.child("coefficients");
  parse_coefficients(coef, p.coefficients);
  coef.finish();
  if (root.has("hinge_stiffness"))
    p.hinge_stiffness = root.quantity("hinge_stiffness", kStiffness, Bounds::non_negative());
  if (root.has("le_offset")) p.le_offset = root.quantity("le_offset", kLength, Bounds::any());
  root.finish();
  return p;
}

void write_qs_preset_file(const std::string& file, const aero::QsPreset& p, const std::string& header) {
  const aero::QsCoefficients& c = p.coefficients;
  std::ostringstream out;
  std::istringstream lines(header);
  for (std::string line; std::getline(lines, line);) out << "# " << line << "\n";
  // {} of a double is the shortest decimal that reads back to the same value.
  out << "kind: qs-preset\n" << fmt::format("name: \"{}\"\nsource: \"{}\"\n", p.name, p.source);
  out << "coefficients:\n";
  const std::pair<const char*, double> values[] = {
      {"CL1", c.CL1},     {"CL2", c.CL2},     {"CL3", c.CL3},     {"CD_max", c.CD_max},
      {"CD0", c.CD0},     {"C_rot", c.C_rot}, {"C_rd", c.C_rd},   {"C_add", c.C_add},
      {"C_nc", c.C_nc},   {"x_rot", c.x_rot}};
  for (const auto& [k, v] : values) out << fmt::format("  {}: {}\n", k, v);
  out << fmt::format("  centre_of_pressure: {}\n", aero::to_string(c.cop));
  if (c.cop == aero::CopModel::kLinear)
    out << fmt::format("  cop_offset: {}\n  cop_slope: {}\n", c.cop_offset, c.cop_slope);
  out << fmt::format("  rotational_force: {}\n", aero::to_string(c.rotational));
  if (p.hinge_stiffness) out << fmt::format("hinge_stiffness: {}   # [N*m/rad]\n", *p.hinge_stiffness);
  if (p.le_offset) out << fmt::format("le_offset: {}   # [m]\n", *p.le_offset);
  const fs::path tmp = file + ".tmp";
  {
    std::ofstream f(tmp);
    if (!f) throw IoError(fmt::format("{}: cannot write", tmp.string()));
    f << out.str();
    if (!f) throw IoError(fmt::format("{}: write failed", tmp.string()));
  }
  std::error_code ec;
  fs::rename(tmp, file, ec);
  if (ec) throw IoError(fmt::format("{}: cannot write: {}", file, ec.message()));
}

}  // namespace flapsim::config
