#include "flapsim/config/sections.hpp"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>

#include "flapsim/core/constants.hpp"
#include "flapsim/core/error.hpp"

namespace flapsim::config {
namespace {

namespace fs = std::filesystem;
using units::Dimension;
const Dimension kLength{"m"}, kAngle{"rad"}, kRate{"rad/s"}, kTime{"s"}, kFreq{"1/s"},
    kStiffness{"N*m/rad"}, kDamping{"N*m*s/rad"},
    kDensity{"kg/m^3"}, kOne{"1"};

}  // namespace

std::string resolve_path(const std::string& base_dir, const std::string& f) {
  const fs::path p(f);
  return p.is_absolute() ? f : (fs::path(base_dir) / p).lexically_normal().string();
}

double parse_fluid_density(const Node& root, const std::shared_ptr<const Source>& source,
                           Resolved* resolved, std::array<double, 3>* velocity) {
  // Air or water defaults (spec §0.1), density overridable.
  const Node fluid = root.has("fluid") ? root.child("fluid")
                                       : Node(YAML::Node(YAML::NodeType::Map), source, "fluid", resolved);
  const std::string medium = fluid.choice_or("medium", {"air", "water"}, "air");
  const double rho = fluid.quantity_or(
      "density", kDensity, medium == "air" ? constants::rho_air : constants::rho_water,
      Bounds::positive());
  if (fluid.has("velocity") && velocity == nullptr)
    fluid.fail("velocity", "a uniform incoming flow is a vehicle-case (flapsim mav) setting");
  if (velocity != nullptr) {
    const auto v = fluid.vector_or("velocity", Dimension{"m/s"}, 3, {0.0, 0.0, 0.0});
    *velocity = {v[0], v[1], v[2]};
  }
  fluid.finish();
  return rho;
}

TimeSpec parse_time(const Node& time, double freq, double samples_per_cycle) {
  TimeSpec ts;
  if (time.has("end") == time.has("cycles"))
    time.fail("end", "give exactly one of 'end' (a time) and 'cycles'");
  if (time.has("cycles")) {
    if (freq <= 0) time.fail("cycles", "the flapping profile is not periodic; give 'end'");
    ts.t_end = time.quantity("cycles", kOne, Bounds::positive()) / freq;
  } else {
    ts.t_end = time.quantity("end", kTime, Bounds::positive());
  }
  ts.scheme_name =
      time.choice_or("integrator", {"rk4", "modified-euler", "dopri5", "extrapolated-rk4"}, "rk4");
  using integrate::Scheme;
  auto& st = ts.steps;
  st.scheme = ts.scheme_name == "rk4"              ? Scheme::kRk4
              : ts.scheme_name == "modified-euler" ? Scheme::kModifiedEuler
              : ts.scheme_name == "dopri5"         ? Scheme::kDormandPrince
                                                   : Scheme::kExtrapolatedRk4;
  if (st.scheme == Scheme::kExtrapolatedRk4) {  // Eq. (3.43)
    st.extrapolation_order = time.integer_or("extrapolation_order", 2, 0, 6);
    st.extrapolation_samples = time.integer_or("extrapolation_samples", 5, st.extrapolation_order + 1, 50);
  }
  // Default: 1000 steps per flapping cycle (the dissertation's 0.1 ms at 100 Hz is 100).
  const double dt_default = freq > 0 ? 1.0 / (1000.0 * freq) : ts.t_end / 1e5;
  st.dt = time.quantity_or("dt", kTime, dt_default, Bounds::positive());
  if (st.dt > ts.t_end) time.fail("dt", "time step is longer than the run");
  // Default output: every step, or `samples_per_cycle` when steps are finer (a multiple of dt).
  const double out_default =
      freq > 0 ? st.dt * std::max(1.0, std::round(1.0 / (samples_per_cycle * freq) / st.dt)) : st.dt;
  st.output_dt = time.quantity_or("output_dt", kTime, out_default, Bounds::positive());
  st.rtol = time.quantity_or("rtol", kOne, 1e-8, Bounds::positive());
  st.atol = time.quantity_or("atol", kOne, 1e-10, Bounds::positive());
  if (st.scheme != Scheme::kDormandPrince) {
    const double ratio = st.output_dt / st.dt;
    if (std::abs(ratio - std::round(ratio)) > 1e-6 * ratio || ratio < 1 - 1e-9)
      time.fail("output_dt", fmt::format("must be a whole multiple of dt ({:g} s) for {}", st.dt,
                                         ts.scheme_name));
  }
  return ts;
}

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

wing::HingeLimit parse_stiffness_limit(const Node& n) {
  wing::HingeLimit h;
  h.kind = wing::HingeLimit::Kind::kStiffness;
  h.theta_limit = n.quantity("theta_limit", kAngle, Bounds::positive());
  h.k_c = n.quantity("k_c", kStiffness, Bounds::any());  // may be negative (2.23)
  h.c_c = n.quantity_or("c_c", kDamping, 0.0, Bounds::non_negative());
  return h;
}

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
  const std::string cop = n.choice_or("centre_of_pressure", {"revised", "classic", "quarter-chord", "linear"},
                                      aero::to_string(c.cop));
  c.cop = cop == "revised"   ? aero::CopModel::kRevised
          : cop == "classic" ? aero::CopModel::kClassic
          : cop == "linear"  ? aero::CopModel::kLinear
                             : aero::CopModel::kQuarterChord;
  if (c.cop == aero::CopModel::kLinear) {
    // x_cp/c = cop_offset + cop_slope |alpha|/pi: the form of Eqs. (2.20)/(2.21), fitted constants.
    c.cop_offset = n.quantity_or("cop_offset", kOne, c.cop_offset, Bounds::any());
    c.cop_slope = n.quantity_or("cop_slope", kOne, c.cop_slope, Bounds::any());
  } else {
    for (const char* key : {"cop_offset", "cop_slope"})
      if (n.has(key)) n.fail(key, "applies to 'centre_of_pressure: linear' only");
  }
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

}  // namespace flapsim::config
