#include "flapsim/aero/analytic.hpp"

#include <cassert>
#include <cmath>

#include "flapsim/core/constants.hpp"

namespace flapsim::aero {

QsLoads rectangular_wing_loads(double R, double c, double dh, const QsModel& m,
                               const WingMotion& w) {
  assert(w.v_root_w.isZero(0.0));
  const QsCoefficients& k = m.coefficients;
  const double rho = m.density, pi = constants::pi;
  const Vec3& om = w.omega_w;
  const double wy = om.y();
  const double ux = -om.z(), uz = om.x(), U = std::hypot(ux, uz);  // |v_n| = r U
  const double ca = ux / U, sa = std::abs(uz) / U, alpha = std::atan2(sa, ca);
  // The coefficient laws written again from the spec in another form, not the library's
  // lift_drag_coefficients / centre_of_pressure: Eq. (2.16b) as C_D0 + (C_Dmax - C_D0) sin²α,
  // Eq. (2.17) with sin 2α from α itself, and the CoP laws (2.20), (2.21) per model.
  const double CL = std::sin(2 * alpha) * (k.CL1 + k.CL2 * std::cos(alpha) + k.CL3 * std::sin(alpha));
  const double CD = k.CD0 + (k.CD_max - k.CD0) * std::pow(std::sin(alpha), 2);
  const double CN = CL * std::cos(alpha) + CD * std::sin(alpha);
  const double a_over_pi = std::abs(alpha) / pi;
  const double xcp = k.cop == CopModel::kQuarterChord ? 0.25
                     : k.cop == CopModel::kClassic    ? 0.05 + 0.82 * a_over_pi
                     : k.cop == CopModel::kRevised    ? 0.25 + 0.4 * a_over_pi
                                                      : k.cop_offset + k.cop_slope * a_over_pi;
  const double rot = k.rotational == RotationalForm::kSin2Alpha ? 2 * sa * ca : 1.0;
  const double xle = -dh, xte = c - dh, xd = c / 2 - dh;
  const auto abs_mom = [&](int p) {  // ∫ ξ^p |ξ| dξ over the chord
    const auto F = [p](double x) { return std::pow(x, p + 1) * std::abs(x) / (p + 2); };
    return F(xte) - F(xle);
  };
  const double R2 = R * R / 2, R3 = R * R * R / 3, R4 = R * R * R * R / 4;
  QsLoads L;
  L.alpha = alpha;
  const double q = -(uz > 0 ? 1 : -1) * CN * 0.5 * rho * U * U;  // per c r² dr
  L.force[kTrans] = q * c * R3;
  L.moment_w[kTrans] = Vec3(k.C_nc * q * c * R4, q * (xcp * c - dh) * c * R3, 0);
  const double g = -k.C_rot * rho * U * wy * rot;  // per r c² dr
  L.force[kRot1] = g * c * c * R2;
  L.moment_w[kRot1] = Vec3(k.C_nc * g * c * c * R3, g * (k.x_rot * c - dh) * c * c * R2, 0);
  const double d = -0.5 * rho * k.C_rd * wy * std::abs(wy);
  L.force[kRot2] = d * abs_mom(1) * R;
  L.moment_w[kRot2] = Vec3(k.C_nc * d * abs_mom(1) * R2, d * abs_mom(2) * R, 0);
  const double a = -k.C_add * 0.25 * pi * rho * c * c;  // per dr, times a_n(r)
  const double a0 = w.a_root_w.z(), ar = w.omega_dot_w.x() + om.z() * om.y(),
               ax = w.omega_dot_w.y() - om.z() * om.x();
  // ∫ a_n dr, ∫ r a_n dr with a_n = a0 + r ar + x_d ax.
  const double int_a = a0 * R + ar * R2 + xd * ax * R;
  const double int_ra = a0 * R2 + ar * R3 + xd * ax * R2;
  L.force[kAdd] = a * int_a;
  L.moment_w[kAdd] = Vec3(k.C_nc * a * int_ra, a * xd * int_a, 0);
  return L;
}

}  // namespace flapsim::aero
