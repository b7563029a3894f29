#include "flapsim/config/wing_case.hpp"

#include "flapsim/config/qs_preset_file.hpp"
#include "flapsim/config/sections.hpp"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>

#include "flapsim/aero/qs_coefficients.hpp"
#include "flapsim/core/constants.hpp"
#include "flapsim/core/error.hpp"

namespace flapsim::config {
namespace {

namespace fs = std::filesystem;
using units::Dimension;
const Dimension kLength{"m"}, kAngle{"rad"}, kRate{"rad/s"}, kInertia{"kg*m^2"}, kMass{"kg"},
    kStiffness{"N*m/rad"}, kOne{"1"};

wing::WingInertia parse_inertia(const Node& n, const aero::Planform& planform,
                                std::vector<std::string>& warnings, Resolved& resolved) {
  wing::WingInertia J;
  if (n.has("thin_plate_mass")) {
    const double m = n.quantity("thin_plate_mass", kMass, Bounds::positive());
    for (const char* k : {"Jx", "Jy", "Jz", "Jxy", "mass", "com"})
      if (n.has(k)) n.fail(k, "give either thin_plate_mass or the inertia, not both");
    n.finish();
    const aero::PlateInertia p = aero::thin_plate_inertia(planform, m);
    J = {p.Jx, p.Jy, p.Jz, p.Jxy, p.mass, p.x_c, p.y_c};
    resolved.values["wing"]["inertia"]["computed"] = {{"Jx", p.Jx}, {"Jy", p.Jy}, {"Jz", p.Jz},
                                               {"Jxy", p.Jxy}, {"mass", p.mass},
                                               {"com", {p.x_c, p.y_c}}};
    return J;
  }
  J.Jx = n.quantity("Jx", kInertia, Bounds::non_negative());
  J.Jy = n.quantity("Jy", kInertia, Bounds::positive());
  J.Jz = n.quantity("Jz", kInertia, Bounds::non_negative());
  J.Jxy = n.quantity("Jxy", kInertia, Bounds::any());
  if (n.has("mass")) {
    J.mass = n.quantity("mass", kMass, Bounds::positive());
    const auto com = n.quantity_list("com", kLength);
    if (com.size() != 2) n.fail("com", "with mass, give the CoM as [x_c, y_c] in wing axes");
    J.x_c = com[0];
    J.y_c = com[1];
  } else if (n.has("com")) {
    n.fail("com", "a CoM without wing mass has no use; give mass too");
  }
  n.finish();
  // Physical realisability: principal moments obey the triangle inequality; a thin plate about
  // the root has J_z = J_x + J_y (the form Eqs. 2.5–2.8 are printed in).
  if (J.Jx + J.Jy < J.Jz * (1 - 0.01) || J.Jy + J.Jz < J.Jx * (1 - 0.01))
    n.fail("Jz", fmt::format("non-physical inertia: Jx={:g}, Jy={:g}, Jz={:g} kg*m^2 violate the "
                             "triangle inequality (a thin plate has Jz = Jx + Jy)",
                             J.Jx, J.Jy, J.Jz));
  if (std::abs(J.Jz - J.Jx - J.Jy) > 0.05 * J.Jy)
    warnings.push_back(fmt::format("{}: Jz - Jx - Jy = {:g} kg*m^2: not a thin plate; the pitch "
                                   "equation uses Jz - Jx in place of Jy",
                                   n.where("Jz"), J.Jz - J.Jx - J.Jy));
  return J;
}

wing::Hinge parse_hinge(const Node& root, std::optional<double> preset_k, bool active) {
  wing::Hinge h;
  const auto n = root.optional_child("hinge");
  if (!n) {
    if (!preset_k && !active)
      root.fail("hinge", "section 'hinge' (with stiffness) is required for a passive wing "
                         "without a QS preset that gives one");
    h.stiffness = preset_k.value_or(0.0);
    return h;
  }
  if (n->has("stiffness") || (!preset_k && !active))
    h.stiffness = n->quantity("stiffness", kStiffness, Bounds::positive());
  else
    h.stiffness = n->quantity_or("stiffness", kStiffness, preset_k.value_or(0.0), Bounds::non_negative());
  if (auto lim = n->optional_child("limit")) {
    const std::string model = lim->choice_or("model", {"none", "geometric", "stiffness"}, "none");
    using K = wing::HingeLimit::Kind;
    if (model == "geometric") {
      h.limit.kind = K::kGeometric;
      h.limit.theta_limit = lim->quantity("theta_limit", kAngle, Bounds::positive());
      h.limit.band = lim->quantity_or("band", kAngle, 0.01, Bounds::positive());
    } else if (model == "stiffness") {
      h.limit = parse_stiffness_limit(*lim);
    }
    lim->finish();
  }
  n->finish();
  return h;
}

}  // namespace

WingCase load_wing_case(const std::string& file,
                        const std::map<std::string, std::string>& overrides) {
  auto source = std::make_shared<Source>(Source{file, overrides});
  WingCase wc;
  wc.file = file;
  wc.overrides = overrides;
  const YAML::Node yaml = load_yaml(file, overrides);
  const Node root(yaml, source, "", &wc.resolved);
  const std::string base_dir = fs::path(file).parent_path().string();
  wc.name = root.string_or("name", fs::path(file).stem().string());
  root.string_or("description", "");
  root.choice_or("kind", {"wing"}, "wing");
  wing::WingModel& m = wc.model;

  m.qs.density = parse_fluid_density(root, source, &wc.resolved);

  // Aerodynamics: preset first, then coefficient overrides.
  const auto aero_node = root.optional_child("aero");
  std::optional<aero::QsPreset> preset;
  if (aero_node) {
    const std::string model = aero_node->choice_or("model", {"qs", "none"}, "qs");
    m.aero = model == "qs" ? wing::AeroModel::kQs : wing::AeroModel::kNone;
    if (aero_node->has("preset")) {
      preset = parse_qs_preset(*aero_node, "preset", base_dir);
      m.qs.coefficients = preset->coefficients;
    }
    parse_coefficients(*aero_node, m.qs.coefficients);
    const std::string added =
        aero_node->choice_or("added_inertia", {"implicit", "lagged"}, "implicit");
    m.added_inertia = added == "implicit" ? wing::AddedInertia::kImplicit : wing::AddedInertia::kLagged;
    aero_node->finish();
  } else {
    m.aero = wing::AeroModel::kQs;
    wc.resolved.values["aero"] = {{"model", "qs"}, {"note", "default coefficients (P1 values)"}};
  }

  const Node wing_node = root.child("wing");
  m.planform = parse_planform(wing_node.child("planform"), base_dir,
                              preset ? preset->le_offset : std::nullopt);
  const int n_el = wing_node.integer_or("elements", aero::kDefaultBladeElements, 1, 100000);
  m.elements = aero::make_blade_elements(m.planform, n_el);
  m.inertia = parse_inertia(wing_node.child("inertia"), m.planform, wc.warnings, wc.resolved);
  wing_node.finish();

  const Node kin = root.child("kinematics");
  m.flap = parse_profile(kin.child("flap"), base_dir);
  if (kin.has("pitch")) m.pitch = parse_profile(kin.child("pitch"), base_dir);
  kin.finish();
  const bool active = m.pitch.has_value();
  m.hinge = parse_hinge(root, preset ? preset->hinge_stiffness : std::nullopt, active);

  wing::RunSettings& run = wc.run;
  if (auto init = root.optional_child("initial")) {
    if (active) init->fail("", "an active case prescribes the pitch; remove 'initial'");
    run.theta0 = init->quantity_or("theta", kAngle, 0.0, Bounds::any());
    run.theta_dot0 = init->quantity_or("theta_dot", kRate, 0.0, Bounds::any());
    init->finish();
  }

  const Node time = root.child("time");
  // ~200 samples per cycle by default: smooth plots, converged cycle averages.
  const TimeSpec ts = parse_time(time, m.flap.frequency(), 200.0);
  run.t_end = ts.t_end;
  run.steps = ts.steps;
  using integrate::Scheme;
  if (run.steps.scheme == Scheme::kDormandPrince) {
    if (m.hinge.limit.kind == wing::HingeLimit::Kind::kGeometric)
      time.fail("integrator", "the geometric limiter (2.22) changes the state after each step; "
                              "use rk4 or modified-euler");
    if (m.added_inertia == wing::AddedInertia::kLagged)
      time.fail("integrator", "aero.added_inertia: lagged needs a fixed-step integrator");
  }
  time.finish();

  const auto avg = root.optional_child("averaging");
  if (avg) {
    run.skip_cycles = avg->quantity_or("skip_cycles", kOne, wing::kDefaultSkipCycles,
                                       Bounds::non_negative());
    avg->finish();
  } else {
    wc.resolved.values["averaging"]["skip_cycles"] = run.skip_cycles;
  }
  root.finish();
  wc.resolved.values["derived"] = {{"added_pitch_inertia[kg*m^2]", m.added_inertia_value()},
                            {"blade_elements", m.elements.size()},
                            {"t_end[s]", run.t_end}};
  return wc;
}

}  // namespace flapsim::config
