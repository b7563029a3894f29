#pragma once
/// @file
/// The wing tier's quasi-steady blade-element loads (Eqs. 2.12-2.21) on a 2D section, per unit
/// span: one strip of unit width at the pitch axis, moving with the section's hinge and pitching
/// with it. Evaluated along a coupled run's own motion, it puts QS and CFD side by side for the
/// same kinematics (Figs. 2.9-2.10).
///
/// Frames: the QS wing frame F_w of aero/qs_wing.hpp (x_w toward the leading edge, y_w the pitch
/// axis, z_w = x_w × y_w the wing normal) is the section's: y_w = +z_0, x_w = R(θ) e_le.
#include <array>

#include "flapsim/aero/qs_wing.hpp"
#include "flapsim/fsi/pitching_section.hpp"

namespace flapsim::fsi {

/// QS model of a section: coefficients, fluid and the strip's geometry.
struct SectionQs {
  aero::QsModel model;
  aero::BladeElements strip;  ///< one strip of unit width
  Vec3 leading_edge_0 = Vec3::UnitY();  ///< unit, hinge toward the leading edge, as meshed (θ = 0)
};

/// A section of chord `chord` whose pitch axis lies `hinge_from_le` behind its leading edge.
SectionQs make_section_qs(const aero::QsModel& model, double chord, double hinge_from_le, const Vec3& leading_edge_0);

/// Directions in F0 of a section's lift (normal to the stroke: the stroke direction turned +90°)
/// and drag (against the stroke velocity; zero at rest), in which both flow and QS loads are reported.
struct LiftDragAxes {
  Vec3 lift = Vec3::Zero(), drag = Vec3::Zero();
};
LiftDragAxes lift_drag_axes(const Vec3& e_stroke, double phi_rate);

/// The section's motion as the QS wing frame sees it: the strip's rigid motion in F_w and the
/// wing normal z_w in F0 (the direction of the QS normal force).
struct SectionStripMotion {
  aero::WingMotion motion;
  Vec3 normal_0 = Vec3::Zero();
};
SectionStripMotion section_strip_motion(const SectionQs& qs, const SectionModel& model, double t, double theta,
                                        double theta_dot, double theta_ddot);

/// QS loads on the section: the force in F0 [N/m] (the QS normal force, along z_w), its moment
/// about the hinge (z_0) [N*m/m], and the four components of the normal force.
struct SectionQsLoads {
  Vec3 force_0 = Vec3::Zero();
  double moment_hinge = 0.0;
  std::array<double, aero::kComponents> normal_force{};
  double alpha = 0.0;  ///< angle of attack [rad]
};
SectionQsLoads section_qs_loads(const SectionQs& qs, const SectionModel& model, double t, const PitchState& y,
                                double theta_ddot);

}  // namespace flapsim::fsi
