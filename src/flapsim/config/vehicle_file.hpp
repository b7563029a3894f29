#pragma once
/// @file
/// A vehicle defined from its parts (issue 13, docs/user-guide.md "Vehicle definitions"): the
/// body (mass, inertia about the CoM, the cylinder that stands for it, leg tips), each wing
/// (planform, mass, CoM, inertia about the CoM or the root or of a thin plate, root position,
/// hinge stiffness) and an optional hinge limit (3.59). The same YAML is a file of its own
/// (`kind: vehicle`), the `vehicle:` section of a vehicle case written inline, or a preset:
/// the files under cases/vehicles/ (Appendix B), compiled into the library so that
/// `preset: MAV_I` works from any folder.
///
/// Wings are written as the wing tier writes a wing (wing axes: x toward the leading edge, y
/// outboard along the hinge, z = x × y), whichever side they are on: `wing:` defines the right
/// wing (wing 2, root at y_b > 0) and its mirror image as the left one; `wings: {left, right}`
/// defines both, each with its own root in F_b.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "flapsim/config/node.hpp"
#include "flapsim/mav/mav_model.hpp"
#include "flapsim/wing/wing_model.hpp"

namespace flapsim::config {

/// A parsed, checked vehicle.
struct VehicleDefinition {
  mav::MavModel model;                        ///< gravity left at its default: the case sets it
  std::optional<wing::HingeLimit> hinge_limit;  ///< (3.59), stiffness form, if defined
  std::string source;                         ///< the file (or preset) it came from
};

/// Parses the definition in `n` (body, wing or wings, hinge_limit, name, source) and checks it
/// (mav::validate); errors name the file, line and key of the part at fault. Calls n.finish().
VehicleDefinition parse_vehicle(const Node& n, const std::string& base_dir);

/// Reads a vehicle file (`kind: vehicle`). `overrides` are `--set` keys relative to the file
/// (e.g. "wing.hinge_stiffness"); values are recorded into `resolved` under `path` if given.
VehicleDefinition read_vehicle_file(const std::string& file,
                                    const std::map<std::string, std::string>& overrides = {},
                                    Resolved* resolved = nullptr, const std::string& path = "");

/// A shipped vehicle by its name (MAV_I, MAV_II), from the compiled-in copy of its file.
VehicleDefinition vehicle_preset(const std::string& name,
                                 const std::map<std::string, std::string>& overrides = {},
                                 Resolved* resolved = nullptr, const std::string& path = "");

/// Names of the shipped vehicles, in file order.
std::vector<std::string> vehicle_preset_names();

}  // namespace flapsim::config
