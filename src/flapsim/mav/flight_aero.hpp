#pragma once
/// @file
/// Quasi-steady loads on the vehicle in free flight (spec/dynamics.md §2.11, §2.12): the blade-
/// element wing model of Chapter 2 driven by the full rigid-body motion (3.47), (3.48) with the
/// lumped corrections α_v, α_a (3.49); the cylindrical body by the Morison equation (3.50) with the
/// wing-induced flow (3.51), (3.52); buoyancy (3.53).
///
/// Added mass is strongly coupled (3.54), (3.55): the loads returned here hold only the part at
/// q̈ = 0, and the q̈-proportional part is the added-mass matrix M_a (from the same span sums), which
/// the equations of motion move to the left-hand side. In air that changes nothing but stability.

#include <array>
#include <optional>

#include "flapsim/aero/blade_elements.hpp"
#include "flapsim/aero/qs_wing.hpp"
#include "flapsim/control/profile.hpp"
#include "flapsim/mav/multibody.hpp"

namespace flapsim::mav {

/// Cylindrical-body Morison model (3.50) and its wing-induced flow (3.51).
struct BodyAero {
  bool enabled = false;
  double diameter = 0;         ///< d_e [m]
  double length = 0;           ///< l_b [m]
  double head_to_com = 0;      ///< l_c [m]: the body spans x_b in [-(l_b - l_c), l_c]
  double C_d = 1.0, C_a = 1.0; ///< C_b,d, C_b,a
  int elements = 20;
  struct InducedFlow {
    double r_c = 0;            ///< critical-point radius [m]
    double c_loc = 0;          ///< decay slope along the body
    double theta_c = 0;        ///< pitch at maximum flapping speed [rad]
    double phase_lag = 0;      ///< 2π f Δt_φ [rad]
  };
  std::optional<InducedFlow> induced;  ///< none: no induced flow (e.g. under water)
};

/// Everything aerodynamic about the vehicle; immutable.
struct FlightAero {
  bool wings_enabled = true;
  std::array<aero::BladeElements, 2> wing_elements;  ///< both describe a right wing (mirror trick)
  aero::QsModel wing_qs;
  double alpha_v = 1.0, alpha_a = 1.0;  ///< lumped corrections (3.49)
  BodyAero body;
  bool buoyancy = false;
  double displaced_volume = 0;          ///< [m^3], for buoyancy (3.53)
  double density = 1.2;                 ///< fluid density [kg/m^3]
  /// Uniform incoming flow U∞ in F0 [m/s] (Fig. 3.10): the loads see the vehicle's velocity
  /// relative to it (steady, so the added mass is unchanged).
  Vec3 freestream_0 = Vec3::Zero();
};

/// Commanded flap angles φ̂_i of both wings ([0] = wing 1, §0.3): needed by the induced flow.
struct FlapCommand {
  const std::array<control::Profile, 2>* profiles = nullptr;
  /// The frequency that turns the phase lag 2π f Δt_φ into Δt_φ; default each profile's own.
  std::optional<double> frequency;
};

/// Loads at q̈ = 0 (for the generalized forces) and the added-mass matrix.
struct FlightLoads {
  ExternalLoads loads;                   ///< wing and body loads without their q̈ part, buoyancy
  Mat10 added_mass = Mat10::Zero();      ///< M_a: generalized added-mass force = -M_a q̈
  std::array<aero::QsLoads, 2> wing_qs;  ///< per-wing QS components (wing axes; q̈ = 0 part)
  double body_normal_force = 0;          ///< Σ dF_b along z_b (drag and q̈ = 0 added mass)
  /// The q̈ part of each load for reporting: wing force (F0), wing moment (F_i) and body force
  /// (F0) and moment (F_b) are these rows times q̈ (they are already inside added_mass).
  using Rows = Eigen::Matrix<double, 3, 10>;
  std::array<Rows, 2> wing_force_qdd{Rows::Zero(), Rows::Zero()};
  std::array<Rows, 2> wing_moment_qdd{Rows::Zero(), Rows::Zero()};
  Rows body_force_qdd = Rows::Zero(), body_moment_qdd = Rows::Zero();
  bool has_report_rows = true;  ///< false: the rows above were not computed (see flight_loads)
  /// Loads with the q̈ part included, for output.
  ExternalLoads total(const Vec10& qdd) const;
};

/// Linear combinations (load extrapolation, Eq. 3.43).
ExternalLoads operator+(ExternalLoads a, const ExternalLoads& b);
ExternalLoads operator*(double s, ExternalLoads a);
FlightLoads operator+(FlightLoads a, const FlightLoads& b);
FlightLoads operator*(double s, FlightLoads a);

/// The loads at a state. `report_rows` = false skips the q̈ rows kept for output (the *_qdd
/// members stay zero and total() must not be called): the integrators' hot path needs only the
/// loads and M_a.
FlightLoads flight_loads(const MavModel& m, const FlightAero& a, const Kinematics& k,
                         const Vec10& qd, const FlapCommand& flap, double t, bool report_rows = true);

}  // namespace flapsim::mav
