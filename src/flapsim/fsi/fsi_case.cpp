#include "flapsim/fsi/fsi_case.hpp"

#include <cmath>
#include <filesystem>

#include <fmt/format.h>

#include "flapsim/aero/qs_coefficients.hpp"
#include "flapsim/config/qs_preset_file.hpp"
#include "flapsim/config/sections.hpp"
#include "flapsim/core/error.hpp"

namespace flapsim::fsi {

namespace fs = std::filesystem;
using config::Bounds;
using config::Node;
using units::Dimension;

namespace {

const Dimension kLength{"m"}, kAngle{"rad"}, kRate{"rad/s"}, kTime{"s"}, kOne{"1"};
// Per unit span of the 2D section.
const Dimension kMassPerSpan{"kg/m"}, kInertiaPerSpan{"kg*m"}, kStiffnessPerSpan{"N/rad"}, kDampingPerSpan{"N*s/rad"};

Vec3 vec2(const std::vector<double>& v) { return Vec3(v[0], v[1], 0.0); }

void parse_section(const Node& n, SectionModel& s) {
  s.mass = n.quantity_or("mass", kMassPerSpan, 0.0, Bounds::non_negative());
  s.inertia = n.quantity("inertia", kInertiaPerSpan, Bounds::positive());
  s.com_offset_0 = vec2(n.vector_or("com", kLength, 2, {0.0, 0.0}));
  if (s.mass == 0.0 && s.com_offset_0.norm() > 0.0) n.fail("com", "a centre of mass offset needs the mass");
  if (s.inertia < s.mass * s.com_offset_0.squaredNorm() * (1.0 - 1e-12))
    n.fail("inertia", fmt::format("{:g} kg*m is below m |com|^2 = {:g} kg*m: not a physical inertia about the hinge",
                                  s.inertia, s.mass * s.com_offset_0.squaredNorm()));
  s.hinge_0 = vec2(n.vector_or("hinge", kLength, 2, {0.0, 0.0}));
  s.stiffness = n.quantity("stiffness", kStiffnessPerSpan, Bounds::non_negative());
  s.damping = n.quantity_or("damping", kDampingPerSpan, 0.0, Bounds::non_negative());
  s.rest_angle = n.quantity_or("rest_angle", kAngle, 0.0, Bounds::any());
  n.finish();
}

void parse_kinematics(const Node& n, const std::string& base, SectionModel& s, PitchState& init) {
  if (auto st = n.optional_child("stroke")) {
    s.stroke_radius = st->quantity("radius", kLength, Bounds::positive());
    Vec3 d = vec2(st->vector_or("direction", kOne, 2, {1.0, 0.0}));
    if (!(d.norm() > 0.0)) st->fail("direction", "must not be zero");
    s.stroke_direction = d.normalized();
    st->finish();
    s.flap = config::parse_profile(n.child("flap"), base);
  } else if (n.has("flap")) {
    n.fail("flap", "a flapping profile needs 'stroke' (radius: the span station the section stands for)");
  }
  if (n.has("pitch")) s.pitch = config::parse_profile(n.child("pitch"), base);
  if (auto i = n.optional_child("initial")) {
    if (s.pitch) i->fail("", "the pitch is prescribed (kinematics.pitch); remove 'initial'");
    init.theta = i->quantity_or("theta", kAngle, 0.0, Bounds::any());
    init.theta_dot = i->quantity_or("theta_dot", kRate, 0.0, Bounds::any());
    i->finish();
  }
  n.finish();
}

// The 3D wing: the wing tier's case file and its placement in the flow case.
void parse_wing(const Node& n, const std::string& base, const std::map<std::string, std::string>& overrides,
                FsiCase& fc) {
  const std::string file = config::resolve_path(base, n.string("case"));
  const auto vec3 = [&](const char* key, const std::vector<double>& dflt) {
    const std::vector<double> v = n.vector_or(key, kLength, 3, dflt);
    return Vec3(v[0], v[1], v[2]);
  };
  fc.placement.root = vec3("root", {0.0, 0.0, 0.0});
  const auto axis = [&](const char* key, const std::vector<double>& dflt) {
    const std::vector<double> v = n.vector_or(key, kOne, 3, dflt);
    const Vec3 a(v[0], v[1], v[2]);
    if (!(a.norm() > 0.0)) n.fail(key, "must not be zero");
    return Vec3(a.normalized());
  };
  fc.placement.stroke_axis = axis("stroke_axis", {1.0, 0.0, 0.0});
  fc.placement.hinge_axis = axis("hinge_axis", {0.0, 1.0, 0.0});
  if (std::abs(fc.placement.stroke_axis.dot(fc.placement.hinge_axis)) > 1e-6)
    n.fail("hinge_axis", "must be normal to stroke_axis (the pitch axis lies in the stroke plane)");
  n.finish();
  try {
    fc.wing = config::load_wing_case(file, overrides);
  } catch (const Error& e) {
    throw ConfigError(fmt::format("{}: {}", n.where("case"), e.what()));
  }
  const wing::WingModel& m = fc.wing->model;
  fc.initial = {fc.wing->run.theta0, fc.wing->run.theta_dot0};
  fc.frequency = m.flap.frequency();
  if (m.pitch && fc.frequency == 0.0) fc.frequency = m.pitch->frequency();
  fc.skip_cycles = fc.wing->run.skip_cycles;
  fc.resolved.values["wing"]["resolved"] = fc.wing->resolved.values;
}

CouplingSettings parse_coupling(const Node& n) {
  CouplingSettings c;
  const std::string scheme = n.choice_or("scheme", {"staggered", "strong"}, "staggered");
  c.scheme = scheme == "strong" ? CouplingScheme::strong : CouplingScheme::staggered;
  c.extrapolation_order = n.integer_or("extrapolation_order", c.extrapolation_order, 0, 6);
  c.extrapolation_samples = n.integer_or("extrapolation_samples", c.extrapolation_samples, c.extrapolation_order + 1, 50);
  c.tolerance = n.quantity_or("tolerance", kAngle, c.tolerance, Bounds::positive());
  c.max_subiterations = n.integer_or("max_subiterations", c.max_subiterations, 1, 1000);
  c.initial_relaxation = n.quantity_or("relaxation", kOne, c.initial_relaxation, Bounds{0.0, 1.0, true});
  c.divergence_angle = n.quantity_or("divergence_angle", kAngle, c.divergence_angle, Bounds::positive());
  n.finish();
  return c;
}

// The time span and step (`time:`); returns the start time.
double parse_time(const Node& time, FsiCase& fc) {
  if (time.has("end") == time.has("cycles")) time.fail("end", "give exactly one of 'end' (a time) and 'cycles'");
  // A start at a stroke reversal (φ̇ = 0) spares the flow the impulsive start at full stroke
  // speed that φ = A sin ωt from t = 0 would be.
  const double start = time.quantity_or("start", kTime, 0.0, Bounds::non_negative());
  if (time.has("cycles")) {
    if (!(fc.frequency > 0.0)) time.fail("cycles", "the case has no periodic flapping or pitch profile; give 'end'");
    fc.end_time = start + time.quantity("cycles", kOne, Bounds::positive()) / fc.frequency;
  } else {
    fc.end_time = time.quantity("end", kTime, Bounds::positive());
    if (!(fc.end_time > start)) time.fail("end", "must be after 'start'");
  }
  if (time.has("steps_per_cycle")) {
    if (!(fc.frequency > 0.0)) time.fail("steps_per_cycle", "the case has no periodic profile; give 'step'");
    if (time.has("step")) time.fail("step", "give either 'step' or 'steps_per_cycle'");
    fc.time_step = 1.0 / (fc.frequency * time.integer_or("steps_per_cycle", 200, 4, 1000000));
  } else {
    fc.time_step = time.quantity("step", kTime, Bounds::positive());
  }
  if (fc.time_step > fc.end_time - start) time.fail("step", "the time step is longer than the run");
  time.finish();
  return start;
}

// Loads the flow case on this case's clock and checks the body's block and patches in it.
void attach_flow(const Node& flow, const std::string& flow_file, const std::vector<std::string>& patches,
                 std::map<std::string, std::string> flow_overrides, double start, FsiCase& fc) {
  // A steady flow case has no clock to run on (refused before its time keys are set).
  {
    const YAML::Node peek = config::load_yaml(flow_file, flow_overrides);
    if (peek["time"] && peek["time"]["scheme"] && peek["time"]["scheme"].as<std::string>() == "steady")
      throw ConfigError(fmt::format("{}: {} is a steady flow case; a coupled run needs time.scheme euler or bdf2",
                                    flow.where("case"), flow_file));
  }
  // The flow case runs on this case's clock.
  flow_overrides["time.step"] = fmt::format("{:.17g} s", fc.time_step);
  flow_overrides["time.end"] = fmt::format("{:.17g} s", fc.end_time);
  flow_overrides["time.start"] = fmt::format("{:.17g} s", start);
  try {
    fc.flow = cfd::load_flow_case(flow_file, flow_overrides);
  } catch (const Error& e) {
    throw ConfigError(fmt::format("{}: {}", flow.where("case"), e.what()));
  }
  const cfd::OversetBlockInput* wing = nullptr;
  for (std::size_t b = 0; b < fc.flow.blocks.size(); ++b)
    if (fc.flow.blocks[b].name == fc.wing_block) {
      wing = &fc.flow.blocks[b];
      fc.wing_block_index = static_cast<int>(b);
    }
  if (!wing) throw ConfigError(fmt::format("{}: the flow case has no block '{}'", flow.where("block"), fc.wing_block));
  if (!wing->motion.is_static() || wing->deformation)
    throw ConfigError(fmt::format("{}: block '{}' has a motion of its own in {}; the coupling moves it (remove "
                                  "its 'motion')", flow.where("block"), fc.wing_block, flow_file));
  if (wing->mesh.dimension() != (fc.wing ? 3 : 2))
    throw ConfigError(fmt::format("{}: block '{}' is {}D; {}", flow.where("block"), fc.wing_block,
                                  wing->mesh.dimension(),
                                  fc.wing ? "a 3D wing ('wing:') needs a 3D flow" : "a pitching section needs a 2D flow "
                                                                                     "(3D wings: 'wing:')"));
  for (const auto& p : patches) {
    bool found = false;
    for (const auto& mp : wing->mesh.patches()) found = found || mp.name == p;
    if (!found) throw ConfigError(fmt::format("{}: block '{}' has no patch '{}'", flow.where("patches"), fc.wing_block, p));
    fc.wing_parts.push_back(cfd::mesh::union_patch_name(fc.wing_block, p));
  }
}

// `qs:` of a section case: the wing tier's QS model on the section.
SectionQs parse_section_qs(const Node& n, const std::string& base, double density) {
  // The wing tier's QS model on the section: a preset and coefficient overrides as in wing
  // cases, the section's chord and pitch-axis position, the fluid of the flow case.
  aero::QsModel model;
  model.density = density;
  if (n.has("preset")) model.coefficients = config::parse_qs_preset(n, "preset", base).coefficients;
  config::parse_coefficients(n, model.coefficients);
  const double chord = n.quantity("chord", kLength, Bounds::positive());
  const double hinge_from_le = n.quantity_or("hinge_from_le", kLength, 0.0, Bounds::closed(0.0, chord));
  const Vec3 le = vec2(n.vector_or("leading_edge", kOne, 2, {0.0, 1.0}));
  if (!(le.norm() > 0.0)) n.fail("leading_edge", "must not be zero");
  n.finish();
  return make_section_qs(model, chord, hinge_from_le, le);
}

}  // namespace

FsiCase load_fsi_case(const std::string& file, const std::map<std::string, std::string>& overrides) {
  FsiCase fc;
  fc.file = file;
  fc.overrides = overrides;
  // Overrides of the flow case travel under flow.<its key>, those of the wing case under
  // wing.<its key>.
  std::map<std::string, std::string> own, flow_overrides, wing_overrides;
  for (const auto& [k, v] : overrides) {
    const bool own_flow_key = k == "flow.case" || k == "flow.block" || k.rfind("flow.patches", 0) == 0;
    const bool own_wing_key = k == "wing.case" || k.rfind("wing.root", 0) == 0 ||
                              k.rfind("wing.stroke_axis", 0) == 0 || k.rfind("wing.hinge_axis", 0) == 0;
    if (k.rfind("flow.", 0) == 0 && !own_flow_key) flow_overrides[k.substr(5)] = v;
    else if (k.rfind("wing.", 0) == 0 && !own_wing_key) wing_overrides[k.substr(5)] = v;
    else own[k] = v;
  }
  auto source = std::make_shared<config::Source>(config::Source{file, own});
  const YAML::Node yaml = config::load_yaml(file, own);
  const Node root(yaml, source, "", &fc.resolved);
  const std::string base = fs::path(file).parent_path().string();
  fc.name = root.string_or("name", fs::path(file).stem().string());
  root.string_or("description", "");
  root.choice_or("kind", {"fsi"}, "fsi");

  if (auto w = root.optional_child("wing")) {
    for (const char* k : {"section", "kinematics", "qs"})
      if (root.has(k)) root.fail(k, "a 3D wing case ('wing:') takes its structure, kinematics and QS set from the "
                                    "wing case; remove this section");
    parse_wing(*w, base, wing_overrides, fc);
  } else {
    if (!wing_overrides.empty())
      throw ConfigError(fmt::format("--set {}: the case has no 'wing' section", "wing." + wing_overrides.begin()->first));
    parse_section(root.child("section"), fc.section);
    parse_kinematics(root.child("kinematics"), base, fc.section, fc.initial);
    fc.frequency = fc.section.stroke_radius > 0.0 ? fc.section.flap.frequency() : 0.0;
    if (fc.section.pitch && fc.frequency == 0.0) fc.frequency = fc.section.pitch->frequency();
  }
  if (auto c = root.optional_child("coupling")) fc.coupling = parse_coupling(*c);
  else fc.resolved.values["coupling"] = {{"scheme", "staggered"}};

  const double start = parse_time(root.child("time"), fc);
  if (auto av = root.optional_child("averaging")) {
    fc.skip_cycles = av->quantity_or("skip_cycles", kOne, fc.skip_cycles, Bounds::non_negative());
    av->finish();
  }
  if (auto out = root.optional_child("output")) {
    fc.output_every = out->integer_or("every", 0, 0, 1 << 30);
    out->finish();
  }
  if (auto k = root.optional_child("checkpoint")) {
    fc.checkpoint_every = k->integer_or("every", 0, 0, 1 << 30);
    k->finish();
  }

  std::optional<Node> qs_node = fc.wing ? std::nullopt : root.optional_child("qs");
  const Node flow = root.child("flow");
  const std::string flow_file = config::resolve_path(base, flow.string("case"));
  fc.wing_block = flow.string("block");
  std::vector<std::string> patches = flow.has("patches") ? flow.strings("patches") : std::vector<std::string>{"wall"};
  flow.finish();
  root.finish();

  attach_flow(flow, flow_file, patches, flow_overrides, start, fc);
  if (qs_node) fc.qs = parse_section_qs(*qs_node, base, fc.flow.model.fluid.density);
  fc.resolved.values["flow"]["resolved"] = fc.flow.resolved.values;
  fc.resolved.values["derived"] = {{"time_step[s]", fc.time_step}, {"end_time[s]", fc.end_time},
                                   {"frequency[Hz]", fc.frequency}};
  return fc;
}

}  // namespace flapsim::fsi
