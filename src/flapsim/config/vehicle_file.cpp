#include "flapsim/config/vehicle_file.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "flapsim/aero/planform.hpp"
#include "flapsim/config/sections.hpp"
#include "flapsim/core/error.hpp"

namespace flapsim::config {

namespace detail {
// cases/vehicles/*.yaml as compiled in by src/flapsim/CMakeLists.txt.
struct EmbeddedFile {
  const char* path;
  const char* text;
};
extern const EmbeddedFile kVehiclePresets[];
extern const std::size_t kVehiclePresetCount;
}  // namespace detail

namespace {

namespace fs = std::filesystem;
using units::Dimension;
using flapsim::Mat3;
using flapsim::Vec3;
const Dimension kLength{"m"}, kMass{"kg"}, kInertia{"kg*m^2"}, kStiffness{"N*m/rad"}, kOne{"1"};

// A point given as [x, y, z] (or [x, y] where z = 0 is the natural default: a wing's CoM).
Vec3 point(const Node& n, const std::string& key, bool z_optional) {
  const auto v = n.quantity_list(key, kLength);
  if (v.size() == 3) return {v[0], v[1], v[2]};
  if (z_optional && v.size() == 2) return {v[0], v[1], 0.0};
  n.fail(key, z_optional ? "expected [x, y] or [x, y, z]" : "expected [x, y, z]");
}

// Tensor entries (J_xy = -∫ x y dm), the convention of Tables A.2 and A.4.
Mat3 inertia_tensor(const Node& n) {
  const double Jx = n.quantity("Jx", kInertia, Bounds::positive());
  const double Jy = n.quantity("Jy", kInertia, Bounds::positive());
  const double Jz = n.quantity("Jz", kInertia, Bounds::positive());
  const double Jxy = n.quantity_or("Jxy", kInertia, 0.0, Bounds::any());
  const double Jxz = n.quantity_or("Jxz", kInertia, 0.0, Bounds::any());
  const double Jyz = n.quantity_or("Jyz", kInertia, 0.0, Bounds::any());
  Mat3 J;
  J << Jx, Jxy, Jxz, Jxy, Jy, Jyz, Jxz, Jyz, Jz;
  return J;
}

mav::BodyParams parse_body(const Node& n) {
  mav::BodyParams b;
  b.mass = n.quantity("mass", kMass, Bounds::positive());
  const Node J = n.child("inertia");  // about the CoM, in F_b
  b.inertia = inertia_tensor(J);
  J.finish();
  b.length = n.quantity("length", kLength, Bounds::positive());
  b.head_to_com = n.quantity("head_to_com", kLength, Bounds::non_negative());
  if (b.head_to_com > b.length) n.fail("head_to_com", "longer than the body");
  b.diameter = n.quantity("diameter", kLength, Bounds::positive());
  for (const auto& p : n.triple_list("legs", kLength)) b.legs_b.emplace_back(p[0], p[1], p[2]);
  n.finish();
  return b;
}

// The wing's root frame from `root_axes: {stroke: [..], hinge: [..]}` in F_b (directions, the
// hinge pointing outboard); absent, the dissertation's root frame parallel to F_b.
Mat3 parse_root_axes(const Node& n, bool left) {
  const auto ra = n.optional_child("root_axes");
  if (!ra) return Mat3::Identity();
  const auto axis = [&](const char* key, const Vec3& fallback) {
    const auto v = ra->vector_or(key, kOne, 3, {fallback[0], fallback[1], fallback[2]});
    return Vec3(v[0], v[1], v[2]);
  };
  const Vec3 stroke = axis("stroke", Vec3::UnitX());
  const Vec3 hinge = axis("hinge", left ? Vec3(-Vec3::UnitY()) : Vec3(Vec3::UnitY()));
  ra->finish();
  try {
    return mav::root_frame(stroke, hinge, left);
  } catch (const ConfigError& e) {
    ra->fail("", e.what());
  }
}

// One wing in the wing tier's axes (x toward the LE, y outboard, z = x × y), root and root axes
// in F_b.
mav::WingParams parse_wing(const Node& n, const std::string& base_dir, bool left) {
  mav::WingParams w;
  w.planform = parse_planform(n.child("planform"), base_dir, std::nullopt);
  w.mass = n.quantity("mass", kMass, Bounds::positive());
  w.root_b = point(n, "root", false);
  w.R_rb = parse_root_axes(n, left);
  w.hinge_stiffness = n.quantity("hinge_stiffness", kStiffness, Bounds::non_negative());
  const Node in = n.child("inertia");
  if (in.boolean_or("thin_plate", false)) {
    // A uniform plate of the wing's planform and mass (aero::thin_plate_inertia, about the root).
    for (const char* k : {"Jx", "Jy", "Jz", "Jxy", "Jxz", "Jyz", "about"})
      if (in.has(k)) in.fail(k, "a thin plate's inertia follows from its planform and mass");
    if (n.has("com")) n.fail("com", "a thin plate's CoM follows from its planform");
    in.finish();
    const aero::PlateInertia p = aero::thin_plate_inertia(w.planform, w.mass);
    w.com_i = Vec3(p.x_c, p.y_c, 0.0);
    Mat3 J_root;
    J_root << p.Jx, p.Jxy, 0, p.Jxy, p.Jy, 0, 0, 0, p.Jz;
    w.inertia = mav::inertia_about_com(J_root, w.mass, w.com_i);
  } else {
    w.com_i = point(n, "com", true);
    const std::string about = in.choice_or("about", {"com", "root"}, "com");
    const Mat3 J = inertia_tensor(in);
    in.finish();
    w.inertia = about == "com" ? J : mav::inertia_about_com(J, w.mass, w.com_i);
  }
  n.finish();
  return w;
}

VehicleDefinition read_text(const std::string& text, const std::string& label,
                            const std::string& base_dir,
                            const std::map<std::string, std::string>& overrides,
                            Resolved* resolved, const std::string& path) {
  // --set keys are relative to the file; the Source keeps them with the node's path so that
  // messages name them as the user wrote them.
  std::map<std::string, std::string> named;
  for (const auto& [k, v] : overrides) named[path.empty() ? k : path + "." + k] = v;
  auto source = std::make_shared<Source>(Source{label, named});
  Resolved local;
  const Node root(load_yaml_text(text, label, overrides), source, path,
                  resolved != nullptr ? resolved : &local);
  root.choice_or("kind", {"vehicle"}, "vehicle");
  root.string_or("description", "");
  VehicleDefinition v = parse_vehicle(root, base_dir);
  v.source = label;
  return v;
}

}  // namespace

VehicleDefinition parse_vehicle(const Node& n, const std::string& base_dir) {
  VehicleDefinition v;
  mav::MavModel& m = v.model;
  m.name = n.string_or("name", "vehicle");
  n.string_or("source", "");
  const Node body = n.child("body");
  m.body = parse_body(body);
  std::optional<Node> left, right;
  if (n.has("wing")) {
    if (n.has("wings")) n.fail("wings", "give either 'wing' (mirrored) or 'wings' (left, right)");
    right = n.child("wing");
    left = right;
    m.wings[1] = parse_wing(*right, base_dir, false);
    m.wings[0] = mav::mirrored(m.wings[1]);
  } else {
    const Node ws = n.child("wings");
    left = ws.child("left");
    right = ws.child("right");
    // Both in wing axes; the left one's CoM and inertia go to F_1 (y_1 points inboard there),
    // its root and root axes are in F_b as written.
    const mav::WingParams l = parse_wing(*left, base_dir, true);
    m.wings[0] = mav::mirrored(l);
    m.wings[0].root_b = l.root_b;
    m.wings[0].R_rb = l.R_rb;
    m.wings[1] = parse_wing(*right, base_dir, false);
    ws.finish();
  }
  if (auto lim = n.optional_child("hinge_limit")) {  // (3.59) with the form of (2.23)
    v.hinge_limit = parse_stiffness_limit(*lim);
    lim->finish();
  }
  n.finish();
  try {
    mav::validate(m);
  } catch (const ConfigError& e) {
    // The message starts with the part at fault: point at its line.
    const std::string msg = e.what();
    const auto at = [&](const Node& part, const char* prefix) {
      const std::string p = std::string(prefix) + ": ";
      if (msg.rfind(p, 0) == 0) part.fail("", msg.substr(p.size()));
    };
    at(body, "body");
    at(*left, "wings.left");
    at(*right, "wings.right");
    n.fail("", msg);
  }
  return v;
}

VehicleDefinition read_vehicle_file(const std::string& file,
                                    const std::map<std::string, std::string>& overrides,
                                    Resolved* resolved, const std::string& path) {
  std::ifstream in(file);
  if (!in) throw ConfigError(fmt::format("{}: cannot open vehicle file", file));
  std::stringstream text;
  text << in.rdbuf();
  return read_text(text.str(), file, fs::path(file).parent_path().string(), overrides, resolved,
                   path);
}

namespace {

std::string preset_name(const detail::EmbeddedFile& f) {
  const YAML::Node y = load_yaml_text(f.text, f.path, {});
  return y["name"] ? y["name"].as<std::string>() : fs::path(f.path).stem().string();
}

}  // namespace

VehicleDefinition vehicle_preset(const std::string& name,
                                 const std::map<std::string, std::string>& overrides,
                                 Resolved* resolved, const std::string& path) {
  for (std::size_t i = 0; i < detail::kVehiclePresetCount; ++i) {
    const detail::EmbeddedFile& f = detail::kVehiclePresets[i];
    // A preset is self-contained (no planform table files): it is read from memory.
    if (preset_name(f) == name) return read_text(f.text, f.path, "", overrides, resolved, path);
  }
  throw ConfigError(fmt::format("unknown vehicle preset '{}' (known: {})", name,
                                fmt::join(vehicle_preset_names(), ", ")));
}

std::vector<std::string> vehicle_preset_names() {
  std::vector<std::string> names;
  for (std::size_t i = 0; i < detail::kVehiclePresetCount; ++i)
    names.push_back(preset_name(detail::kVehiclePresets[i]));
  return names;
}

}  // namespace flapsim::config
