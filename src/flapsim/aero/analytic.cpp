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
  const LiftDrag ld = lift_drag_coefficients(k, ca, sa);
  const double CN = ld.CL * ca + ld.CD * sa;
  const double xcp = centre_of_pressure(k, alpha);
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
