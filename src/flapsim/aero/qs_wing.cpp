#include "flapsim/aero/qs_wing.hpp"

#include <algorithm>
#include <cmath>

#include "flapsim/core/constants.hpp"

namespace flapsim::aero {

using constants::pi;

LiftDrag lift_drag_coefficients(const QsCoefficients& c, double cos_a, double sin_a) {
  const double sin2a = 2 * sin_a * cos_a;
  const double cos2a = cos_a * cos_a - sin_a * sin_a;
  LiftDrag ld;
  // Eq. (2.16b) Dickinson's sinusoidal drag; Eq. (2.17) revised lift (CL2 = CL3 = 0: Eq. 2.16a).
  ld.CD = 0.5 * (c.CD_max + c.CD0) - 0.5 * (c.CD_max - c.CD0) * cos2a;
  ld.CL = sin2a * (c.CL1 + c.CL2 * cos_a + c.CL3 * sin_a);
  return ld;
}

double centre_of_pressure(CopModel model, double alpha) {
  switch (model) {
    case CopModel::kQuarterChord: return 0.25;
    case CopModel::kClassic: return 0.82 / pi * std::abs(alpha) + 0.05;  // Eq. (2.20)
    case CopModel::kRevised: return 0.4 / pi * std::abs(alpha) + 0.25;   // Eq. (2.21)
  }
  return 0.25;
}

namespace {

// Everything that depends on the angle of attack only (shared by both evaluation forms).
struct Incidence {
  double cos_a = 0, sin_a = 0, alpha = 0.5 * pi;
  double CN = 0;       // normal-force coefficient C_L cos α + C_D sin α
  double x_cp = 0;     // CoP from the LE over chord
  double rot_factor = 1;  // 1 or sin 2α (corrected rotational form)
};

Incidence incidence(const QsCoefficients& c, double vx, double vz, double speed) {
  Incidence in;
  if (speed > 0) {
    // Eq. (2.15): α = angle between v_n and e_x, in [0, π].
    in.cos_a = std::clamp(vx / speed, -1.0, 1.0);
    in.sin_a = std::abs(vz) / speed;
    in.alpha = std::atan2(in.sin_a, in.cos_a);
  } else {
    in.cos_a = 0;
    in.sin_a = 1;
  }
  const LiftDrag ld = lift_drag_coefficients(c, in.cos_a, in.sin_a);
  in.CN = ld.CL * in.cos_a + ld.CD * in.sin_a;
  in.x_cp = centre_of_pressure(c.cop, in.alpha);
  in.rot_factor = c.rotational == RotationalForm::kSin2Alpha ? 2 * in.sin_a * in.cos_a : 1.0;
  return in;
}

double sgn(double x) { return (x > 0) - (x < 0); }

}  // namespace

QsLoads qs_loads_elementwise(const BladeElements& e, const QsModel& m, const WingMotion& w) {
  const QsCoefficients& c = m.coefficients;
  const double rho = m.density;
  const Vec3& om = w.omega_w;
  const Vec3& omd = w.omega_dot_w;
  const double wy = om.y();  // pitch rate about the span axis
  // Added-mass acceleration of a section point p = [-x_d, r, 0]: a_root + ω̇×p + ω×(ω×p), z part
  // (Eq. 2.18 generalised): a_z = a0_z + r (ω̇x + ωz ωy) + x_d (ω̇y - ωz ωx).
  const double acc_r = omd.x() + om.z() * om.y();
  const double acc_xd = omd.y() - om.z() * om.x();
  const double wd = std::isnan(w.damping_rate) ? wy : w.damping_rate;
  const double rot2 = -0.5 * rho * c.C_rd * wd * std::abs(wd);
  QsLoads L;
  const int ref = std::min(e.size() - 1, static_cast<int>(0.7 * e.size()));
  for (int i = 0; i < e.size(); ++i) {
    const double r = e.r[i], dr = e.dr[i], ch = e.chord[i], dh = e.d_h[i], xd = e.x_d[i];
    // Eq. (2.14): velocity of the pitch-axis point ω×[0,r,0] + v_root, spanwise part dropped.
    const double vx = w.v_root_w.x() - r * om.z();
    const double vz = w.v_root_w.z() + r * om.x();
    const double speed = std::sqrt(vx * vx + vz * vz);  // no overflow risk: |v| << 1e150
    const Incidence in = incidence(c, vx, vz, speed);
    if (i == ref) L.alpha = in.alpha;
    const double f_tr = -sgn(vz) * in.CN * 0.5 * rho * speed * speed * ch * dr;     // (2.13a)
    const double f_r1 = -c.C_rot * rho * speed * wy * ch * ch * in.rot_factor * dr;  // (2.13b)
    const double f_r2 = rot2 * e.i1[i] * dr;                                          // (2.13c)
    const double a_n = w.a_root_w.z() + r * acc_r + xd * acc_xd;                      // (2.18)
    const double f_ad = -c.C_add * 0.25 * pi * rho * ch * ch * dr * a_n;              // (2.13d)
    const double f[4] = {f_tr, f_r1, f_r2, f_ad};
    // Eq. (2.19b): arms of each component about the pitch axis.
    const double arm_py[4] = {in.x_cp * ch - dh, c.x_rot * ch - dh, 0.0, xd};
    for (int k = 0; k < kComponents; ++k) {
      L.force[k] += f[k];
      L.moment_w[k].x() += c.C_nc * r * f[k];  // Eq. (2.19a), right wing (σ = +1, Chapter 2)
      L.moment_w[k].y() += arm_py[k] * f[k];
    }
    L.moment_w[kRot2].y() += rot2 * e.i2[i] * dr;
  }
  return L;
}

QsLoads qs_loads_uniform(const BladeElements& e, const QsModel& m, const WingMotion& w) {
  const QsCoefficients& c = m.coefficients;
  const double rho = m.density;
  const auto& s = e.sums;
  const Vec3& om = w.omega_w;
  const Vec3& omd = w.omega_dot_w;
  const double wy = om.y();
  // v_n(r) = r [-ωz, ωx]: one direction for all strips, magnitude r Ω.
  const double ux = -om.z(), uz = om.x();
  const double Omega = std::sqrt(ux * ux + uz * uz);
  const Incidence in = incidence(c, ux, uz, Omega);
  QsLoads L;
  L.alpha = in.alpha;

  const double k_tr = -sgn(uz) * in.CN * 0.5 * rho * Omega * Omega;  // (2.13a) over Σ c r² dr
  L.force[kTrans] = k_tr * s.c_r2;
  L.moment_w[kTrans] = Vec3(c.C_nc * k_tr * s.c_r3, k_tr * (in.x_cp * s.c2_r2 - s.dh_c_r2), 0);

  const double k_r1 = -c.C_rot * rho * Omega * wy * in.rot_factor;  // (2.13b) over Σ r c² dr
  L.force[kRot1] = k_r1 * s.r_c2;
  L.moment_w[kRot1] = Vec3(c.C_nc * k_r1 * s.r2_c2, k_r1 * (c.x_rot * s.r_c3 - s.dh_r_c2), 0);

  const double wd = std::isnan(w.damping_rate) ? wy : w.damping_rate;
  const double k_r2 = -0.5 * rho * c.C_rd * wd * std::abs(wd);  // (2.13c)
  L.force[kRot2] = k_r2 * s.i1;
  L.moment_w[kRot2] = Vec3(c.C_nc * k_r2 * s.r_i1, k_r2 * s.i2, 0);

  const double k_ad = -c.C_add * 0.25 * pi * rho;  // (2.13d) with a_n of (2.18)
  const double a0 = w.a_root_w.z();
  const double acc_r = omd.x() + om.z() * om.y();
  const double acc_xd = omd.y() - om.z() * om.x();
  L.force[kAdd] = k_ad * (a0 * s.c2 + acc_r * s.r_c2 + acc_xd * s.xd_c2);
  L.moment_w[kAdd] = Vec3(c.C_nc * k_ad * (a0 * s.r_c2 + acc_r * s.r2_c2 + acc_xd * s.r_xd_c2),
                          k_ad * (a0 * s.xd_c2 + acc_r * s.r_xd_c2 + acc_xd * s.xd2_c2), 0);
  return L;
}

QsLoads qs_loads(const BladeElements& e, const QsModel& m, const WingMotion& w) {
  return w.v_root_w.isZero(0.0) ? qs_loads_uniform(e, m, w) : qs_loads_elementwise(e, m, w);
}

WingMotion mirrored(const WingMotion& w) {
  const Vec3 M(1, -1, 1);
  WingMotion m = w;
  m.omega_w = -M.cwiseProduct(w.omega_w);
  m.omega_dot_w = -M.cwiseProduct(w.omega_dot_w);
  m.v_root_w = M.cwiseProduct(w.v_root_w);
  m.a_root_w = M.cwiseProduct(w.a_root_w);
  // damping_rate is a rate about y, and the y component of -M ω is ω_y itself: unchanged.
  return m;
}

QsLoads mirrored(const QsLoads& L) {
  const Vec3 M(1, -1, 1);
  QsLoads out = L;  // normal forces along z are unchanged by the mirror
  for (auto& tau : out.moment_w) tau = -M.cwiseProduct(tau);
  return out;
}

double added_pitch_inertia(const BladeElements& e, const QsModel& m) {
  return m.coefficients.C_add * 0.25 * pi * m.density * e.sums.xd2_c2;
}

}  // namespace flapsim::aero

namespace flapsim::aero {

QsLoads qs_added_mass_increment(const BladeElements& e, const QsModel& m, const Vec3& d_omega_dot_w,
                                const Vec3& d_a_root_w) {
  const auto& s = e.sums;
  const double k_ad = -m.coefficients.C_add * 0.25 * pi * m.density;
  const double a0 = d_a_root_w.z(), acc_r = d_omega_dot_w.x(), acc_xd = d_omega_dot_w.y();
  QsLoads L;
  L.force[kAdd] = k_ad * (a0 * s.c2 + acc_r * s.r_c2 + acc_xd * s.xd_c2);
  L.moment_w[kAdd] = Vec3(
      m.coefficients.C_nc * k_ad * (a0 * s.r_c2 + acc_r * s.r2_c2 + acc_xd * s.r_xd_c2),
      k_ad * (a0 * s.xd_c2 + acc_r * s.r_xd_c2 + acc_xd * s.xd2_c2), 0);
  return L;
}

}  // namespace flapsim::aero
