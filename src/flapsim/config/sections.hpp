#pragma once
/// @file
/// Case-file sections shared by the single-wing and the vehicle cases.

#include <array>
#include <memory>
#include <optional>
#include <string>

#include "flapsim/aero/planform.hpp"
#include "flapsim/aero/qs_coefficients.hpp"
#include "flapsim/config/node.hpp"
#include "flapsim/control/profile.hpp"
#include "flapsim/integrate/driver.hpp"
#include "flapsim/wing/wing_model.hpp"

namespace flapsim::config {

/// A path relative to the case file's folder.
std::string resolve_path(const std::string& base_dir, const std::string& file);

/// `fluid:` (medium air | water, density) -> density [kg/m^3]; the section is optional.
/// With `velocity` non-null the section may also give the uniform incoming flow
/// `velocity: [U_x, U_y, U_z]` (F0, default at rest); elsewhere that key is an error.
double parse_fluid_density(const Node& root, const std::shared_ptr<const Source>& source,
                           Resolved* resolved, std::array<double, 3>* velocity = nullptr);

/// Profile (type: sinusoid | fourier | table).
control::Profile parse_profile(const Node& node, const std::string& base_dir);
/// Planform (shape: rectangle | semi-ellipse | ellipse | bio | table).
aero::Planform parse_planform(const Node& node, const std::string& base_dir,
                              std::optional<double> preset_le_offset);
/// The stiffness form of a hinge limit, Eq. (2.23) / (3.59): theta_limit, k_c, c_c (optional).
/// Does not call finish().
wing::HingeLimit parse_stiffness_limit(const Node& node);
/// QS coefficient overrides, CoP law and rotational form, applied on top of `c`.
void parse_coefficients(const Node& node, aero::QsCoefficients& c);

/// `time:` section: run length (end or cycles of a profile of frequency `freq`), integrator, step
/// (default 1000 per cycle) and output spacing (default about `samples_per_cycle`). Does not call
/// finish(): callers add their own restrictions first.
struct TimeSpec {
  double t_end = 0;
  integrate::StepSettings steps;
  std::string scheme_name;
};
TimeSpec parse_time(const Node& time, double freq, double samples_per_cycle);

}  // namespace flapsim::config
