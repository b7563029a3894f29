#pragma once
/// @file
/// Massless-wing models (spec §2.9, Eqs. 3.38-3.40): the body moves as a 6-DOF rigid body under
/// the wing loads (wing inertia removed from its rows, A_i = B_i = 0), while the wing pitch still
/// follows a dynamic equation (Model 1, 2 or 3), because R_i and the loads need it.
///
/// The dissertation integrates these in a staggered way (Fig. 3.3b: wings first with the body of
/// the previous step, then the body). Here the same equations are solved together at every stage
/// of the integrator, which removes the one-step lag and keeps the scheme's order; the models
/// differ only in which rows move the wings:
///   Model 1: θ̈_i from the full coupled reduced model (3.27);
///   Model 2: the full wing row (3.39) with the body accelerations of the massless body;
///   Model 3: the wing row (3.40) on a body at rest (body velocities and accelerations dropped
///            from the wing's inertial terms; the aerodynamic loads still see the real motion).

#include "flapsim/mav/flight.hpp"

namespace flapsim::mav {

/// The vehicle with its wings' mass and inertia set to zero (hinge, root and CoM offset kept):
/// the body rows of its M, C q̇ and ∂V/∂q are M_b, C_b q̇_b and m_b g u of (3.38).
MavModel without_wing_inertia(const MavModel& m);

/// What (3.40) changes in h for the wing rows: the velocity forces C q̇ with the body at rest
/// (q̇_b = 0, Ġ ρ̇ = 0), C_(8,7) φ̇_1 + C_(8,8) θ̇_1, minus those of the real motion; zero on the
/// other rows. Add it to h of the total equations.
Vec10 single_wing_correction(const MavModel& m, const FullState& s, const Kinematics& k);

/// Row θ_i (or φ_i) of the total equations M_tot q̈ + h = 0 (total_equations), assembled from
/// wing i's Jacobians alone (no other body has a θ_i or φ_i column): the cheap form for the wing
/// updates, and for the drive torque τ_i = M q̈ + h of the flap row (3.26).
struct WingRow {
  Eigen::Matrix<double, 1, 10> M;
  double h = 0;
};
enum class WingCoordinate { pitch, flap };
WingRow wing_equation_row(const FlightModel& fm, const FullState& s, const Kinematics& k,
                          const FlightLoads& L, int i, WingCoordinate c = WingCoordinate::pitch);

/// Accelerations of the massless-wing model (3.38) with the wing update of `fm.wing_update`;
/// `massless` is without_wing_inertia(fm.vehicle). Drive torques are those of the full flap rows
/// (3.26) for the motion found.
PrescribedFlapAccel massless_wing_accelerations(const FlightModel& fm, const MavModel& massless,
                                                const FullState& s, const Kinematics& k,
                                                const FlightLoads& L);

}  // namespace flapsim::mav
