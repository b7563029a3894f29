#include "flapsim/config/mav_case.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <variant>

#include "flapsim/aero/qs_coefficients.hpp"
#include "flapsim/config/qs_preset_file.hpp"
#include "flapsim/config/sections.hpp"
#include "flapsim/config/vehicle_file.hpp"
#include "flapsim/core/constants.hpp"
#include "flapsim/core/error.hpp"
#include "flapsim/mav/body_presets.hpp"

namespace flapsim::config {
namespace {

namespace fs = std::filesystem;
using units::Dimension;
const Dimension kLength{"m"}, kAngle{"rad"}, kRate{"rad/s"}, kTime{"s"}, kDensity{"kg/m^3"},
    kAccel{"m/s^2"}, kVolume{"m^3"}, kSpeed{"m/s"},
    kOne{"1"};

Vec3 vec3(const Node& n, const std::string& key, const Dimension& d) {
  const auto v = n.quantity_list(key, d);
  if (v.empty()) return Vec3::Zero();
  if (v.size() != 3) n.fail(key, "expected a list of three values");
  return Vec3(v[0], v[1], v[2]);
}

// The QS set of the wings; their shape is the vehicle's (one planform for inertia and loads).
void parse_wing_aero(const Node& n, const std::string& base_dir, const mav::MavModel& v,
                     mav::FlightAero& a, std::vector<std::string>& warnings) {
  // a.alpha_v, a.alpha_a hold the defaults (1, or a correction set's) on entry.
  if (n.has("planform"))
    n.fail("planform", "the planform belongs to the vehicle (vehicle.wing.planform, or the "
                       "vehicle file's), so that the wing's inertia and its QS loads use one shape");
  std::optional<aero::QsPreset> preset;
  if (n.has("preset")) {
    preset = parse_qs_preset(n, "preset", base_dir);
    a.wing_qs.coefficients = preset->coefficients;
  }
  parse_coefficients(n, a.wing_qs.coefficients);
  const int n_el = n.integer_or("elements", aero::kDefaultBladeElements, 1, 100000);
  for (std::size_t i = 0; i < 2; ++i)
    a.wing_elements[i] = aero::make_blade_elements(v.wings[i].planform, n_el);
  // A QS set calibrated with another LE-to-hinge distance (Table 2.4 lists d_h with P4, P5).
  const aero::Planform& p = v.wings[1].planform;
  const double d_h = -p.section(0.5 * p.span()).xi_le;
  if (preset && preset->le_offset && std::abs(*preset->le_offset - d_h) > 1e-6)
    warnings.push_back(fmt::format("{}: QS set {} was calibrated with d_h = {:g} mm; the "
                                   "vehicle's wing has {:g} mm at mid-span",
                                   n.where("preset"), preset->name, *preset->le_offset * 1e3,
                                   d_h * 1e3));
  a.alpha_v = n.quantity_or("alpha_v", kOne, a.alpha_v, Bounds::non_negative());  // (3.49)
  a.alpha_a = n.quantity_or("alpha_a", kOne, a.alpha_a, Bounds::non_negative());
  n.finish();
}

void parse_body_aero(const Node& n, const mav::MavModel& v, mav::BodyAero& b) {
  const std::string model = n.choice_or("model", {"morison", "none"}, "morison");
  b.enabled = model == "morison";
  if (!b.enabled) return;  // model: none switches the body loads off; its other keys stay unread
  // A named set (P6-P10 of Table 3.1, P12 of Table 3.3) first, then the keys given here.
  // d_e: the set's, else the vehicle's cylinder.
  b.diameter = v.body.diameter;
  if (n.has("preset")) {
    const mav::BodyQsPreset& p = mav::body_qs_preset(n.choice_or("preset", mav::body_qs_preset_names(), ""));
    b.diameter = p.diameter;
    b.C_d = p.C_d;
    b.C_a = p.C_a;
    b.induced = p.induced;
  }
  b.diameter = n.quantity_or("diameter", kLength, b.diameter, Bounds::positive());
  b.length = v.body.length;
  b.head_to_com = v.body.head_to_com;
  b.C_d = n.quantity_or("C_d", kOne, b.C_d, Bounds::non_negative());
  b.C_a = n.quantity_or("C_a", kOne, b.C_a, Bounds::non_negative());
  b.elements = n.integer_or("elements", 20, 1, 10000);
  if (n.has("induced_flow") && !n.is_section("induced_flow")) {
    n.choice_or("induced_flow", {"none"}, "none");
    b.induced.reset();  // `induced_flow: none` switches a set's induced flow off
  } else if (auto ind = n.optional_child("induced_flow")) {  // (3.51), Table 3.1
    const mav::BodyAero::InducedFlow d = b.induced.value_or(mav::BodyAero::InducedFlow{});
    const bool from_set = b.induced.has_value();
    mav::BodyAero::InducedFlow f;
    const auto req = [&](const char* key, const units::Dimension& dim, double fallback, Bounds bd) {
      return from_set ? ind->quantity_or(key, dim, fallback, bd) : ind->quantity(key, dim, bd);
    };
    f.r_c = req("r_c", kLength, d.r_c, Bounds::positive());
    f.c_loc = req("c_loc", kOne, d.c_loc, Bounds::any());
    f.theta_c = req("theta_c", kAngle, d.theta_c, Bounds::any());
    f.phase_lag = ind->quantity_or("phase_lag", kAngle, d.phase_lag, Bounds::any());
    ind->finish();
    b.induced = f;
  }
  n.finish();
}

// Which equations move the vehicle (spec §2.9): full, massless-wing or time-averaged. Every key
// is read whatever the model (so that --set dynamics.model=... switches a case); each applies
// only to the models its comment names.
void parse_dynamics(const Node& d, mav::FlightModel& fm) {
  using mav::Reduction;
  const std::string model = d.choice_or("model", {"full", "massless-wing", "time-averaged"}, "full");
  fm.reduction = model == "full"            ? Reduction::kFull
                 : model == "massless-wing" ? Reduction::kMasslessWing
                                            : Reduction::kTimeAveraged;
  const bool averaged = fm.reduction == Reduction::kTimeAveraged;
  const int update = d.integer_or("wing_update", 2, 1, 3);  // massless-wing, time-averaged
  if (averaged && update == 1)
    d.fail("wing_update", "the time-averaged inner loop freezes the body: use Model 2 or 3");
  fm.wing_update = static_cast<mav::WingUpdate>(update);
  fm.averaging.wing_update = fm.wing_update;  // time-averaged only, below
  fm.averaging.outer_periods = d.integer_or("outer_periods", 1, 1, 1000000);
  fm.averaging.inner_steps = d.integer_or("inner_steps", 100, 1, 100000000);
  const std::string sch = d.choice_or("inner_integrator", {"rk4", "modified-euler"}, "rk4");
  fm.averaging.inner_scheme =
      sch == "rk4" ? integrate::Scheme::kRk4 : integrate::Scheme::kModifiedEuler;
  d.finish();
  if (fm.reduction == Reduction::kFull) return;
  if (fm.attitude == mav::Attitude::kQuaternion)
    d.fail("model", "the massless-wing and time-averaged models use Euler or dual Euler angles "
                    "(attitude: dual-euler)");
  if (fm.coupling == mav::AddedMassCoupling::kLagged)
    d.fail("model", "the massless-wing and time-averaged models need aero.added_mass: strong");
}

// The vehicle: by preset or file (their keys changed by --set vehicle.KEY), or inline.
VehicleDefinition parse_vehicle_section(const Node& veh, bool by_reference,
                                        const std::map<std::string, std::string>& vehicle_overrides,
                                        const std::string& base_dir, Resolved* resolved) {
  if (!by_reference) return parse_vehicle(veh, base_dir);
  for (const auto& k : veh.keys())
    if (k != "preset" && k != "file")
      veh.fail(k, "a vehicle given by preset or file is changed with --set vehicle.KEY=VALUE; "
                  "or write its whole definition here");
  if (veh.has("preset") && veh.has("file")) veh.fail("file", "give either preset or file");
  VehicleDefinition def =
      veh.has("preset")
          ? vehicle_preset(veh.choice_or("preset", vehicle_preset_names(), ""), vehicle_overrides,
                           resolved, "vehicle")
          : read_vehicle_file(resolve_path(base_dir, veh.string("file")), vehicle_overrides,
                              resolved, "vehicle");
  veh.finish();
  return def;
}

// `aero:` with QS wings: the wings' QS set, the Morison body, the added-mass coupling and
// buoyancy (density, incoming flow and corrections already in fm.aero). With model: none the
// other keys are left unread on purpose (so that --set aero.model=none works on any case).
void parse_aero(const Node& an, const std::string& base_dir, mav::FlightModel& fm,
                std::vector<std::string>& warnings) {
  mav::FlightAero& a = fm.aero;
  const std::string model = an.choice_or("model", {"qs", "none"}, "qs");
  a.wings_enabled = model == "qs";
  if (!a.wings_enabled) return;
  parse_wing_aero(an.child("wing"), base_dir, fm.vehicle, a, warnings);
  if (auto b = an.optional_child("body")) parse_body_aero(*b, fm.vehicle, a.body);
  const std::string coupling = an.choice_or("added_mass", {"strong", "lagged"}, "strong");
  fm.coupling = coupling == "strong" ? mav::AddedMassCoupling::kStrong : mav::AddedMassCoupling::kLagged;
  if (auto bu = an.optional_child("buoyancy")) {  // (3.53)
    a.buoyancy = true;
    const double d = fm.vehicle.body.diameter;
    const double fallback = constants::pi / 4 * d * d * fm.vehicle.body.length;
    a.displaced_volume = bu->quantity_or("volume", kVolume, fallback, Bounds::positive());
    bu->finish();
  }
  an.finish();
}

// Both wings alike (flap), or each its own (left.flap, right.flap; Sec. 3.8.2's 100/50 Hz).
// Returns true for the per-wing form.
bool parse_kinematics(const Node& kin, const std::string& base_dir, mav::FlightModel& fm) {
  const bool per_wing = kin.has("left") || kin.has("right");
  if (per_wing) {
    if (kin.has("flap")) kin.fail("flap", "give either flap (both wings) or left.flap and right.flap");
    for (std::size_t i = 0; i < 2; ++i) {
      const Node side = kin.child(i == 0 ? "left" : "right");
      fm.flap[i] = parse_profile(side.child("flap"), base_dir);
      side.finish();
    }
  } else {
    fm.flap[0] = fm.flap[1] = parse_profile(kin.child("flap"), base_dir);
  }
  kin.finish();
  return per_wing;
}

// The PID of (3.44)-(3.46) on a sinusoidal flap shared by both wings.
control::FlapControllerParams parse_control(const Node& c, const mav::FlightModel& fm, bool per_wing) {
  const auto* sin = std::get_if<control::Sinusoid>(&fm.flap[0].kind());
  if (per_wing || sin == nullptr || sin->drift_rate != 0 || sin->phase != 0)
    c.fail("", "control needs one kinematics.flap for both wings, of type sinusoid (amplitude, "
               "frequency, bias; no phase or drift): the controller modulates its amplitude and bias");
  control::FlapControllerParams p;
  p.amplitude = sin->amplitude;
  p.bias = sin->bias;
  p.frequency = sin->frequency;
  p.sampling_period = c.quantity("sampling_period", kTime, Bounds::positive());
  const auto ref = c.quantity_list("reference", kOne);
  if (!ref.empty() && ref.size() != 6)
    c.fail("reference", "give the six body coordinates [x_b, y_b, z_b, yaw, pitch, roll] (SI)");
  for (std::size_t a = 0; a < ref.size(); ++a) p.reference[static_cast<int>(a)] = ref[a];
  const auto gains = [&](const std::string& key, std::array<control::PidGains, 2>& out) {
    const auto g = c.optional_child(key);
    if (!g) return;
    for (int i = 0; i < 2; ++i) {
      const auto w = g->optional_child(i == 0 ? "wing1" : "wing2");
      if (!w) continue;
      for (const char* term : {"P", "I", "D"}) {
        const auto v = w->quantity_list(term, kOne);
        if (v.empty()) continue;
        if (v.size() != 6) w->fail(term, "a gain row has six entries (one per body coordinate)");
        control::Row6& row = term[0] == 'P' ? out[i].P : term[0] == 'I' ? out[i].I : out[i].D;
        for (int a = 0; a < 6; ++a) row[a] = v[static_cast<std::size_t>(a)];
      }
      w->finish();
    }
    g->finish();
  };
  gains("amplitude_gains", p.amplitude_gains);
  gains("bias_gains", p.bias_gains);
  c.finish();
  return p;
}

// `initial:` body position, attitude (as a vector or by the output columns' names) and rates,
// wing pitch.
void parse_initial(const Node& init, mav::Vec10& q0, mav::Vec10& qd0) {
  using namespace mav;
  q0.segment<3>(kXb) = vec3(init, "position", kLength);
  q0.segment<3>(kPhiB) = vec3(init, "attitude", kAngle);  // [yaw φ_b, pitch θ_b, roll ψ_b]
  qd0.segment<3>(kXb) = vec3(init, "velocity", kSpeed);
  qd0.segment<3>(kPhiB) = vec3(init, "attitude_rate", kRate);
  // The same angles by the names of the output columns (roll_b, pitch_b, yaw_b), which list
  // them in the other order than the attitude vector (issue 13).
  const std::array<std::pair<const char*, int>, 3> named = {{{"roll", kPsiB}, {"pitch", kThetaB}, {"yaw", kPhiB}}};
  for (const auto& [name, index] : named) {
    const std::string rate = std::string(name) + "_rate";
    if (init.has(name)) {
      if (init.has("attitude")) init.fail(name, "give the attitude either as 'attitude' or as roll, pitch, yaw");
      q0[index] = init.quantity(name, kAngle, Bounds::any());
    }
    if (init.has(rate)) {
      if (init.has("attitude_rate"))
        init.fail(rate, "give the attitude rate either as 'attitude_rate' or as roll_rate, pitch_rate, yaw_rate");
      qd0[index] = init.quantity(rate, kRate, Bounds::any());
    }
  }
  q0[kTheta1] = q0[kTheta2] = init.quantity_or("theta", kAngle, 0.0, Bounds::any());
  qd0[kTheta1] = qd0[kTheta2] = init.quantity_or("theta_dot", kRate, 0.0, Bounds::any());
  init.finish();
}

// Leg-ground bounce (3.60): the legs here or the vehicle's, the ground under each at t = 0.
mav::GroundContact parse_ground(const Node& g, const mav::MavModel& v,
                                const std::optional<mav::CorrectionPreset>& corr, const mav::Vec10& q0) {
  mav::GroundContact gc;
  const units::Dimension kSpring{"N/m"};
  gc.stiffness = corr ? g.quantity_or("leg_stiffness", kSpring, corr->leg_stiffness, Bounds::positive())
                      : g.quantity("leg_stiffness", kSpring, Bounds::positive());
  for (const auto& p : g.triple_list("legs", kLength)) gc.legs_b.emplace_back(p[0], p[1], p[2]);
  if (gc.legs_b.empty()) gc.legs_b = v.body.legs_b;
  if (gc.legs_b.empty())
    g.fail("legs", "give the leg-tip positions in F_b as a list of [x, y, z], here or as the "
                   "vehicle's body.legs (the leg-tip geometry is not reported in the dissertation)");
  const Mat3 R0 = mav::euler_chart(q0.segment<3>(mav::kPhiB), Vec3::Zero()).R_b;
  for (const Vec3& p : gc.legs_b) gc.ground.push_back(q0.x() + (R0.transpose() * p).x());
  g.finish();
  return gc;
}

// A load balance: the body held where `initial` puts it (Sec. 3.8.2's body-fixed runs).
void check_clamped(const Node& root, const MavCase& mc) {
  const mav::FlightModel& fm = mc.model;
  if (fm.reduction != mav::Reduction::kFull)
    root.fail("clamped", "a clamped vehicle uses the full model's wing rows (dynamics.model: full)");
  if (fm.attitude == mav::Attitude::kQuaternion)
    root.fail("clamped", "a clamped vehicle uses Euler or dual Euler angles (attitude)");
  if (fm.ground) root.fail("clamped", "a clamped vehicle does not touch the ground: remove 'ground'");
  if (mc.qd0.head<6>().norm() > 0)
    root.fail("clamped", "a clamped body is at rest: remove initial.velocity and the attitude rates");
}

// `time:` and what the integrator choice rules out for this model.
void parse_flight_time(const Node& root, MavCase& mc) {
  const mav::FlightModel& fm = mc.model;
  const Node time = root.child("time");
  const TimeSpec ts = parse_time(time, mav::flap_frequency(fm), 100.0);  // ~100 samples a cycle
  mc.t_end = ts.t_end;
  mc.steps = ts.steps;
  using integrate::Scheme;
  if (fm.controller && fm.controller->sampling_period < mc.steps.dt)
    time.fail("dt", "the controller's sampling period is shorter than the time step");
  if (mc.steps.scheme == Scheme::kDormandPrince &&
      (fm.coupling == mav::AddedMassCoupling::kLagged || fm.attitude == mav::Attitude::kQuaternion ||
       fm.controller)) {
    time.fail("integrator", "the adaptive scheme cannot renormalise the quaternion, lag the added "
                            "mass or sample a controller; use rk4");
  }
  if (fm.reduction == mav::Reduction::kTimeAveraged) {
    if (!(mav::flap_frequency(fm) > 0))
      root.fail("dynamics", "the time-averaged model needs a periodic flapping profile");
    const double dt_out = fm.averaging.outer_periods / mav::flap_frequency(fm);
    const double n = mc.t_end / dt_out;
    if (n < 1 - 1e-9) time.fail("end", fmt::format("shorter than one outer step of the time-averaged "
                                                   "model ({:g} s)", dt_out));
    if (std::abs(n - std::round(n)) > 1e-6)
      mc.warnings.push_back(fmt::format("{}: time.end = {:g} s is not a whole number of outer steps "
                                        "({:g} s); the run ends at {:g} s", mc.file, mc.t_end, dt_out,
                                        std::floor(n + 1e-9) * dt_out));
  }
  time.finish();
}

}  // namespace

MavCase load_mav_case(const std::string& file,
                      const std::map<std::string, std::string>& overrides) {
  // --set vehicle.KEY reaches a vehicle given by preset or file (as --set wing.KEY reaches the
  // wing case of a coupled case); an inline vehicle takes them as any other key.
  std::map<std::string, std::string> case_overrides, vehicle_overrides;
  for (const auto& [k, v] : overrides) {
    if (k.rfind("vehicle.", 0) == 0 && k != "vehicle.preset" && k != "vehicle.file")
      vehicle_overrides[k.substr(8)] = v;
    else
      case_overrides[k] = v;
  }
  YAML::Node yaml = load_yaml(file, case_overrides);
  const YAML::Node v = yaml["vehicle"];
  const bool by_reference = v.IsMap() && (v["preset"].IsDefined() || v["file"].IsDefined());
  if (!by_reference) yaml = load_yaml(file, overrides);
  auto source = std::make_shared<Source>(Source{file, by_reference ? case_overrides : overrides});
  MavCase mc;
  mc.file = file;
  mc.overrides = overrides;
  const Node root(yaml, source, "", &mc.resolved);
  const std::string base_dir = fs::path(file).parent_path().string();
  mc.name = root.string_or("name", fs::path(file).stem().string());
  root.string_or("description", "");
  root.choice_or("kind", {"mav"}, "mav");
  mav::FlightModel& fm = mc.model;

  const VehicleDefinition def = parse_vehicle_section(root.child("vehicle"), by_reference,
                                                      vehicle_overrides, base_dir, &mc.resolved);
  fm.vehicle = def.model;
  fm.vehicle.gravity = root.quantity_or("gravity", kAccel, constants::g, Bounds::non_negative());
  const std::string att = root.choice_or("attitude", {"dual-euler", "euler", "quaternion"}, "dual-euler");
  fm.attitude = att == "euler"        ? mav::Attitude::kEuler
                : att == "dual-euler" ? mav::Attitude::kDualEuler
                                      : mav::Attitude::kQuaternion;

  std::array<double, 3> u_inf{};
  const double rho = parse_fluid_density(root, source, &mc.resolved, &u_inf);
  // Table 3.4's corrections by name: defaults for alpha_v, alpha_a, hinge_limit and the leg
  // stiffness, each overridden where the case gives it.
  std::optional<mav::CorrectionPreset> corr;
  if (root.has("corrections"))
    corr = mav::correction_preset(root.choice_or("corrections", mav::correction_preset_names(), ""));
  mav::FlightAero& a = fm.aero;
  if (corr) {
    a.alpha_v = corr->alpha_v;
    a.alpha_a = corr->alpha_a;
  }
  a.density = rho;
  a.freestream_0 = Vec3(u_inf[0], u_inf[1], u_inf[2]);
  a.wing_qs.density = rho;
  parse_aero(root.child("aero"), base_dir, fm, mc.warnings);

  if (def.hinge_limit) fm.bending = *def.hinge_limit;
  if (corr) fm.bending = corr->hinge_limit;
  if (auto lim = root.optional_child("hinge_limit")) {  // (3.59) with the form of (2.23), the case's
    fm.bending = parse_stiffness_limit(*lim);
    lim->finish();
  }

  const bool per_wing = parse_kinematics(root.child("kinematics"), base_dir, fm);
  if (auto c = root.optional_child("control")) fm.controller = parse_control(*c, fm, per_wing);
  if (auto init = root.optional_child("initial")) parse_initial(*init, mc.q0, mc.qd0);
  if (auto g = root.optional_child("ground")) fm.ground = parse_ground(*g, fm.vehicle, corr, mc.q0);
  if (auto d = root.optional_child("dynamics")) parse_dynamics(*d, fm);
  fm.clamped = root.boolean_or("clamped", false);
  if (fm.clamped) check_clamped(root, mc);
  parse_flight_time(root, mc);
  root.finish();
  mc.resolved.values["derived"] = {
      {"body_length[m]", fm.vehicle.body.length},
      {"head_to_com[m]", fm.vehicle.body.head_to_com},
      {"total_mass[kg]", fm.vehicle.body.mass + fm.vehicle.wings[0].mass + fm.vehicle.wings[1].mass},
      {"t_end[s]", mc.t_end}};
  return mc;
}

}  // namespace flapsim::config
