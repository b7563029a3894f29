#include "flapsim/aero/qs_wing.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "flapsim/core/constants.hpp"

// glibc's libmvec has vector atan2 (SSE2, AVX, AVX2, AVX-512 variants, max error 4 ulp), but
// math.h declares them only under -ffast-math; this declaration lets the `omp simd` loop below
// use them without it. atan2 per strip was a quarter of a free-flight RHS (docs/performance.md).
extern "C" double atan2(double, double) noexcept __attribute__((__simd__("notinbranch")));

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
    case CopModel::kLinear: break;  // needs its constants: the overload below
  }
  throw std::logic_error("centre_of_pressure: the linear law needs its coefficients");
}

double centre_of_pressure(const QsCoefficients& c, double alpha) {
  if (c.cop == CopModel::kLinear) return c.cop_offset + c.cop_slope / pi * std::abs(alpha);
  return centre_of_pressure(c.cop, alpha);
}

namespace {

// Everything that depends on the angle of attack only (shared by both evaluation forms).
struct Incidence {
  double cos_a = 0, sin_a = 0, alpha = 0.5 * pi;
  double CN = 0;       // normal-force coefficient C_L cos α + C_D sin α
  double x_cp = 0;     // CoP from the LE over chord
  double rot_factor = 1;  // 1 or sin 2α (corrected rotational form)
};

// From the cosine, sine and angle of attack α ∈ [0, π] (Eq. 2.15).
Incidence incidence(const QsCoefficients& c, double cos_a, double sin_a, double alpha) {
  Incidence in;
  in.cos_a = cos_a;
  in.sin_a = sin_a;
  in.alpha = alpha;
  const LiftDrag ld = lift_drag_coefficients(c, in.cos_a, in.sin_a);
  in.CN = ld.CL * in.cos_a + ld.CD * in.sin_a;
  in.x_cp = centre_of_pressure(c, in.alpha);
  in.rot_factor = c.rotational == RotationalForm::kSin2Alpha ? 2 * in.sin_a * in.cos_a : 1.0;
  return in;
}

// From the normal-plane velocity (vx, vz) and its magnitude; at rest α = π/2.
Incidence incidence_of_velocity(const QsCoefficients& c, double vx, double vz, double speed) {
  if (!(speed > 0)) return incidence(c, 0.0, 1.0, 0.5 * pi);
  const double ca = std::clamp(vx / speed, -1.0, 1.0), sa = std::abs(vz) / speed;
  return incidence(c, ca, sa, std::atan2(sa, ca));
}

double sgn(double x) { return (x > 0) - (x < 0); }

}  // namespace


namespace {

// Per-wing constants of the strip loop.
struct StripConstants {
  double vx0, vz0, wz, wx, wy;  // normal-plane root velocity, angular velocity (Eq. 2.14)
  double acc0, acc_r, acc_xd;   // added-mass acceleration terms (Eq. 2.18)
  double rot2;                  // (2.13c) factor
  double rho;
  double cd_mean, cd_amp, cl1, cl2, cl3;  // (2.16b), (2.17)
  double cop0, cop1;            // x_cp = cop0 + cop1 α (Eqs. 2.20, 2.21, or 1/4)
  double sin2_rot;              // 1: rotational force × sin 2α (corrected form), 0: standard
  double C_rot;
};

// The α-dependent part of the strips [0, m): translational and rotational-circulation forces
// (2.13a,b) and the translational force's arm about the pitch axis (x_cp c - d_h, Eq. 2.19b).
// One `omp simd` loop cloned for AVX2: the angle of attack needs atan2 per strip, which glibc's
// libmvec gives 4-wide there (the baseline clone's 2-wide variant loops over the scalar one).
__attribute__((target_clones("avx2,fma", "default")))
void strip_forces(const StripConstants& k, int m, const double* __restrict r,
                  const double* __restrict dr, const double* __restrict chord,
                  const double* __restrict d_h, double* __restrict f_tr, double* __restrict f_r1,
                  double* __restrict arm_tr, double* __restrict alpha_out) {
#pragma omp simd
  for (int i = 0; i < m; ++i) {
    const double vx = k.vx0 - r[i] * k.wz, vz = k.vz0 + r[i] * k.wx;
    const double speed = std::sqrt(vx * vx + vz * vz);  // no overflow risk: |v| << 1e150
    const double inv = 1.0 / (speed + 1e-300);          // = 1/speed to the last bit unless ~0
    // Eq. (2.15): α ∈ [0, π] between v_n and e_x; at rest (v = 0, so ca = 0) sa = 1 and α = π/2.
    // Written without branches, which would stop the vectorisation.
    const double ca = vx * inv, sa = std::abs(vz) * inv + static_cast<double>(speed == 0);
    const double alpha = atan2(sa, ca);
    const double sin2a = 2 * sa * ca, cos2a = ca * ca - sa * sa;
    const double CD = k.cd_mean - k.cd_amp * cos2a;               // (2.16b)
    const double CL = sin2a * (k.cl1 + k.cl2 * ca + k.cl3 * sa);  // (2.17)
    const double CN = CL * ca + CD * sa;
    const double rot_factor = 1 + k.sin2_rot * (sin2a - 1);
    const double ch = chord[i];
    // sgn(v_z); at v_z = 0 the normal coefficient is 0 (sin α = 0), so the sign of ±1 is moot.
    const double sgn_vz = std::copysign(1.0, vz);
    f_tr[i] = -sgn_vz * CN * 0.5 * k.rho * speed * speed * ch * dr[i];          // (2.13a)
    f_r1[i] = -k.C_rot * k.rho * speed * k.wy * ch * ch * rot_factor * dr[i];   // (2.13b)
    arm_tr[i] = (k.cop0 + k.cop1 * alpha) * ch - d_h[i];
    alpha_out[i] = alpha;
  }
}

}  // namespace

QsLoads qs_loads_elementwise(const BladeElements& e, const QsModel& m, const WingMotion& w) {
  const QsCoefficients& c = m.coefficients;
  const Vec3& om = w.omega_w;
  const Vec3& omd = w.omega_dot_w;
  const double wy = om.y();  // pitch rate about the span axis
  const double wd = std::isnan(w.damping_rate) ? wy : w.damping_rate;
  StripConstants k{};
  // Eq. (2.14): velocity of the pitch-axis point ω×[0,r,0] + v_root, spanwise part dropped.
  k.vx0 = w.v_root_w.x();
  k.vz0 = w.v_root_w.z();
  k.wz = om.z();
  k.wx = om.x();
  k.wy = wy;
  // Added-mass acceleration of a section point p = [-x_d, r, 0]: a_root + ω̇×p + ω×(ω×p), z part
  // (Eq. 2.18 generalised): a_z = a0_z + r (ω̇x + ωz ωy) + x_d (ω̇y - ωz ωx).
  k.acc0 = w.a_root_w.z();
  k.acc_r = omd.x() + om.z() * om.y();
  k.acc_xd = omd.y() - om.z() * om.x();
  k.rho = m.density;
  k.rot2 = -0.5 * m.density * c.C_rd * wd * std::abs(wd);
  k.cd_mean = 0.5 * (c.CD_max + c.CD0);
  k.cd_amp = 0.5 * (c.CD_max - c.CD0);
  k.cl1 = c.CL1;
  k.cl2 = c.CL2;
  k.cl3 = c.CL3;
  // x_cp linear in α: the centre_of_pressure() laws.
  k.cop0 = centre_of_pressure(c, 0.0);
  k.cop1 = centre_of_pressure(c, 1.0) - k.cop0;
  k.sin2_rot = c.rotational == RotationalForm::kSin2Alpha ? 1.0 : 0.0;
  k.C_rot = c.C_rot;
  QsLoads L;
  constexpr int kChunk = 64;
  std::array<double, kChunk> f_tr, f_r1, arm_tr, alpha;
  // The reported angle of attack: that of the strip at 70 % of the strips.
  const int ref = std::min(e.size() - 1, static_cast<int>(0.7 * e.size()));
  for (int i0 = 0; i0 < e.size(); i0 += kChunk) {
    const int m = std::min(kChunk, e.size() - i0);
    strip_forces(k, m, e.r.data() + i0, e.dr.data() + i0, e.chord.data() + i0, e.d_h.data() + i0,
                 f_tr.data(), f_r1.data(), arm_tr.data(), alpha.data());
    if (ref >= i0 && ref < i0 + m) L.alpha = alpha[ref - i0];
    for (int j = 0; j < m; ++j) {
      const int i = i0 + j;
      const double ch = e.chord[i], w = e.dr[i];
      const double f_r2 = k.rot2 * e.i1[i] * w;                                     // (2.13c)
      const double a_n = k.acc0 + e.r[i] * k.acc_r + e.x_d[i] * k.acc_xd;          // (2.18)
      const double f_ad = -c.C_add * 0.25 * pi * k.rho * ch * ch * w * a_n;        // (2.13d)
      const double f[4] = {f_tr[j], f_r1[j], f_r2, f_ad};
      // Eq. (2.19b): arms of each component about the pitch axis.
      const double arm_py[4] = {arm_tr[j], c.x_rot * ch - e.d_h[i], 0.0, e.x_d[i]};
      for (int q = 0; q < kComponents; ++q) {
        L.force[q] += f[q];
        L.moment_w[q].x() += c.C_nc * e.r[i] * f[q];  // Eq. (2.19a), right wing (σ = +1, Ch. 2)
        L.moment_w[q].y() += arm_py[q] * f[q];
      }
      L.moment_w[kRot2].y() += k.rot2 * e.i2[i] * w;
    }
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
  const Incidence in = incidence_of_velocity(c, ux, uz, Omega);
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
