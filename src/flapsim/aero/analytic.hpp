#pragma once
/// @file
/// Closed-form QS loads of a rectangular wing with its root at rest: the span integrals of
/// Eqs. (2.13), (2.19) done by hand (∫r² dr = R³/3, ...), for checking the blade-element sums.
/// The coefficient laws (2.16), (2.17), (2.20), (2.21) are evaluated here independently of the
/// library's, in other algebraic forms, so that the check covers them too.

#include "flapsim/aero/qs_wing.hpp"

namespace flapsim::aero {

/// Exact QS loads of a rectangle of span R and chord c whose pitch axis lies d_h behind the LE,
/// for a motion with v_root_w = 0 (the incident direction is then common to all strips).
QsLoads rectangular_wing_loads(double span, double chord, double le_offset, const QsModel& m,
                               const WingMotion& w);

}  // namespace flapsim::aero
