#include "flapsim/config/wing_case.hpp"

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
const Dimension kLength{"m"}, kAngle{"rad"}, kRate{"rad/s"}, kTime{"s"}, kFreq{"1/s"},
    kInertia{"kg*m^2"}, kMass{"kg"}, kStiffness{"N*m/rad"}, kDamping{"N*m*s/rad"},
    kDensity{"kg/m^3"}, kOne{"1"};

std::string resolve_path(const std::string& base_dir, const std::string& f) {
  const fs::path p(f);
  return p.is_absolute() ? f : (fs::path(base_dir) / p).lexically_normal().string();
}

}  // namespace

aero::Planform parse_planform(const Node& n, const std::string& base_dir,
                              std::optional<double> preset_le_offset) {
  const std::string shape =
      n.choice_or("shape", {"rectangle", "semi-ellipse", "ellipse", "bio", "table"}, "");
  if (shape == "table") {
    const std::string file = resolve_path(base_dir, n.string("file"));
    n.finish();
    try {
      return aero::Planform::read_csv(file);
    } catch (const ConfigError& e) {
      n.fail("file", e.what());
    }
  }
  using S = aero::Planform::Shape;
  const S s = shape == "rectangle"      ? S::kRectangle
              : shape == "semi-ellipse" ? S::kSemiEllipse
              : shape == "ellipse"      ? S::kEllipse
                                        : S::kBio;
  const double span = n.quantity("span", kLength, Bounds::positive());
  const double chord = n.quantity("max_chord", kLength, Bounds::positive());
  double le = 0;
  if (n.has("le_offset") || !preset_le_offset) {
    le = n.quantity("le_offset", kLength, Bounds::any());
  } else {
    le = n.quantity_or("le_offset", kLength, *preset_le_offset, Bounds::any());
  }
  double exponent = 0.6;
  if (s == S::kBio) exponent = n.quantity_or("exponent", kOne, 0.6, Bounds::positive());
  n.finish();
  return aero::Planform::analytic(s, span, chord, le, exponent);
}

namespace {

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
      h.limit.kind = K::kStiffness;
      h.limit.theta_limit = lim->quantity("theta_limit", kAngle, Bounds::positive());
      h.limit.k_c = lim->quantity("k_c", kStiffness, Bounds::any());
      h.limit.c_c = lim->quantity_or("c_c", kDamping, 0.0, Bounds::non_negative());
    }
    lim->finish();
  }
  n->finish();
  return h;
}

}  // namespace

void parse_coefficients(const Node& n, aero::QsCoefficients& c) {
  const auto coef = [&](const char* key, double& v) {
    v = n.quantity_or(key, kOne, v, Bounds::any());
  };
  coef("CL1", c.CL1);
  coef("CL2", c.CL2);
  coef("CL3", c.CL3);
  coef("CD_max", c.CD_max);
  coef("CD0", c.CD0);
  coef("C_rot", c.C_rot);
  coef("C_rd", c.C_rd);
  coef("C_add", c.C_add);
  coef("C_nc", c.C_nc);
  coef("x_rot", c.x_rot);
  if (c.CD_max < 0 || c.CD0 < 0) n.fail("CD_max", "drag coefficients must be non-negative");
  if (c.C_add < 0) n.fail("C_add", "the added-mass coefficient must be non-negative");
  if (c.C_rd < 0) n.fail("C_rd", "the rotational-damping coefficient must be non-negative");
  const std::string cop = n.choice_or("centre_of_pressure", {"revised", "classic", "quarter-chord"},
                                      aero::to_string(c.cop));
  c.cop = cop == "revised"   ? aero::CopModel::kRevised
          : cop == "classic" ? aero::CopModel::kClassic
                             : aero::CopModel::kQuarterChord;
  const std::string rot = n.choice_or("rotational_force", {"standard", "sin2alpha"},
                                      aero::to_string(c.rotational));
  c.rotational = rot == "standard" ? aero::RotationalForm::kStandard : aero::RotationalForm::kSin2Alpha;
}

control::Profile parse_profile(const Node& n, const std::string& base_dir) {
  const std::string type = n.choice_or("type", {"sinusoid", "fourier", "table"}, "");
  if (type == "sinusoid") {
    control::Sinusoid s;
    s.amplitude = n.quantity("amplitude", kAngle, Bounds::any());
    s.frequency = n.quantity("frequency", kFreq, Bounds::positive());
    s.phase = n.quantity_or("phase", kAngle, 0.0, Bounds::any());
    s.bias = n.quantity_or("bias", kAngle, 0.0, Bounds::any());
    if (n.has("drift_rate")) {  // Eqs. (3.57), (3.58)
      s.drift_rate = n.quantity("drift_rate", kRate, Bounds::any());
      s.drift_end = n.quantity_or("drift_end", kTime, s.drift_end, Bounds::non_negative());
    } else if (n.has("drift_end")) {
      n.fail("drift_end", "drift_end without drift_rate has no effect");
    }
    n.finish();
    return control::Profile(s);
  }
  if (type == "fourier") {
    control::FourierSeries f;
    f.frequency = n.quantity("frequency", kFreq, Bounds::positive());
    f.a0 = n.quantity_or("a0", kAngle, 0.0, Bounds::any());
    f.cos_coeffs = n.quantity_list("cos", kAngle);
    f.sin_coeffs = n.quantity_list("sin", kAngle);
    if (f.cos_coeffs.empty() && f.sin_coeffs.empty())
      n.fail("cos", "a Fourier profile needs at least one of the lists 'cos' and 'sin'");
    n.finish();
    return control::Profile(f);
  }
  const std::string file = resolve_path(base_dir, n.string("file"));
  // A measured record may hold several strokes; the flapping frequency is cycles / table span.
  const double cycles = n.quantity_or("cycles_in_table", kOne, 1.0, Bounds::positive());
  n.finish();
  try {
    control::TabulatedProfile table = control::read_profile_csv(file);
    if (!table.periodic() && n.has("cycles_in_table"))
      n.fail("cycles_in_table", "the table is not periodic (its last angle differs from its first)");
    table.set_cycles(cycles);
    return control::Profile(std::move(table));
  } catch (const ConfigError& e) {
    n.fail("file", e.what());
  }
}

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

  // Fluid: air or water defaults (spec §0.1), density overridable.
  const Node fluid = root.has("fluid") ? root.child("fluid") : Node(YAML::Node(YAML::NodeType::Map), source, "fluid", &wc.resolved);
  const std::string medium = fluid.choice_or("medium", {"air", "water"}, "air");
  m.qs.density = fluid.quantity_or("density", kDensity,
                                   medium == "air" ? constants::rho_air : constants::rho_water,
                                   Bounds::positive());
  fluid.finish();

  // Aerodynamics: preset first, then coefficient overrides.
  const auto aero_node = root.optional_child("aero");
  std::optional<aero::QsPreset> preset;
  if (aero_node) {
    const std::string model = aero_node->choice_or("model", {"qs", "none"}, "qs");
    m.aero = model == "qs" ? wing::AeroModel::kQs : wing::AeroModel::kNone;
    if (aero_node->has("preset")) {
      try {
        preset = aero::qs_preset(aero_node->string("preset"));
      } catch (const ConfigError& e) {
        aero_node->fail("preset", e.what());
      }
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
  const double freq = m.flap.frequency();
  if (time.has("end") == time.has("cycles"))
    time.fail("end", "give exactly one of 'end' (a time) and 'cycles'");
  if (time.has("cycles")) {
    if (freq <= 0) time.fail("cycles", "the flapping profile is not periodic; give 'end'");
    run.t_end = time.quantity("cycles", kOne, Bounds::positive()) / freq;
  } else {
    run.t_end = time.quantity("end", kTime, Bounds::positive());
  }
  const std::string scheme =
      time.choice_or("integrator", {"rk4", "modified-euler", "dopri5", "extrapolated-rk4"}, "rk4");
  using integrate::Scheme;
  run.steps.scheme = scheme == "rk4"              ? Scheme::kRk4
                     : scheme == "modified-euler" ? Scheme::kModifiedEuler
                     : scheme == "dopri5"         ? Scheme::kDormandPrince
                                                  : Scheme::kExtrapolatedRk4;
  if (run.steps.scheme == Scheme::kExtrapolatedRk4) {  // Eq. (3.43)
    run.steps.extrapolation_order = time.integer_or("extrapolation_order", 2, 0, 6);
    run.steps.extrapolation_samples =
        time.integer_or("extrapolation_samples", 5, run.steps.extrapolation_order + 1, 50);
  }
  // Default: 1000 steps per flapping cycle (the dissertation's 0.1 ms at 100 Hz is 100).
  const double dt_default = freq > 0 ? 1.0 / (1000.0 * freq) : run.t_end / 1e5;
  run.steps.dt = time.quantity_or("dt", kTime, dt_default, Bounds::positive());
  if (run.steps.dt > run.t_end) time.fail("dt", "time step is longer than the run");
  // Default output: every step, or about 200 samples per cycle when steps are finer than that
  // (smooth plots, cycle averages converged; a whole multiple of dt).
  const double out_default =
      freq > 0 ? run.steps.dt * std::max(1.0, std::round(1.0 / (200.0 * freq) / run.steps.dt))
               : run.steps.dt;
  run.steps.output_dt = time.quantity_or("output_dt", kTime, out_default, Bounds::positive());
  run.steps.rtol = time.quantity_or("rtol", kOne, 1e-8, Bounds::positive());
  run.steps.atol = time.quantity_or("atol", kOne, 1e-10, Bounds::positive());
  if (run.steps.scheme != Scheme::kDormandPrince) {
    const double ratio = run.steps.output_dt / run.steps.dt;
    if (std::abs(ratio - std::round(ratio)) > 1e-6 * ratio || ratio < 1 - 1e-9)
      time.fail("output_dt", fmt::format("must be a whole multiple of dt ({:g} s) for {}",
                                         run.steps.dt, scheme));
  } else {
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
