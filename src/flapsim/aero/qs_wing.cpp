#include "flapsim/aero/qs_wing.hpp"

#include <algorithm>
#include <array>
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

// From the cosine, sine and angle of attack α ∈ [0, π] (Eq. 2.15).
Incidence incidence(const QsCoefficients& c, double cos_a, double sin_a, double alpha) {
  Incidence in;
  in.cos_a = cos_a;
  in.sin_a = sin_a;
  in.alpha = alpha;
  const LiftDrag ld = lift_drag_coefficients(c, in.cos_a, in.sin_a);
  in.CN = ld.CL * in.cos_a + ld.CD * in.sin_a;
  in.x_cp = centre_of_pressure(c.cop, in.alpha);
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

// glibc's libmvec has vector atan2 (SSE2, AVX, AVX2, AVX-512 variants, max error 4 ulp), but
// math.h declares them only under -ffast-math; this declaration lets the `omp simd` loop below
// use them without it. atan2 per strip was a quarter of a free-flight RHS (docs/performance.md).
extern "C" double atan2(double, double) noexcept __attribute__((__simd__("notinbranch")));

namespace {

// Speeds |v_n| and the cosine, sine and angle of attack (Eq. 2.15) of strips [i0, i0 + m) for
// the normal-plane velocity v(r) = (vx0 - r ωz, vz0 + r ωx). Cloned for AVX2, where libmvec's
// atan2 is 4-wide (the baseline clone's 2-wide one loops over the scalar function). At rest the
// division is by 1e-300 (v = 0 exactly, so the cosine and sine come out 0; the caller fixes α).
__attribute__((target_clones("avx2,fma", "default")))
void strip_incidence(const double* __restrict r, int m, double vx0, double vz0, double wz, double wx,
                     double* __restrict speed, double* __restrict cos_a, double* __restrict sin_a,
                     double* __restrict alpha) {
#pragma omp simd
  for (int j = 0; j < m; ++j) {
    const double vx = vx0 - r[j] * wz, vz = vz0 + r[j] * wx;
    const double s = std::sqrt(vx * vx + vz * vz);  // no overflow risk: |v| << 1e150
    const double inv = 1.0 / (s + 1e-300);          // = 1/s to the last bit for s > 1e-284
    speed[j] = s;
    cos_a[j] = vx * inv;
    sin_a[j] = std::abs(vz) * inv;
    alpha[j] = atan2(sin_a[j], cos_a[j]);
  }
}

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
  const int n = e.size();
  const int ref = std::min(n - 1, static_cast<int>(0.7 * n));
  // Eq. (2.14): velocity of the pitch-axis point ω×[0,r,0] + v_root, spanwise part dropped; the
  // incidence of a chunk of strips first (vectorised), then their loads.
  constexpr int kChunk = 64;
  std::array<double, kChunk> sp, ca, sa, al;
  for (int i0 = 0; i0 < n; i0 += kChunk) {
    const int m = std::min(kChunk, n - i0);
    strip_incidence(e.r.data() + i0, m, w.v_root_w.x(), w.v_root_w.z(), om.z(), om.x(), sp.data(),
                    ca.data(), sa.data(), al.data());
    for (int j = 0; j < m; ++j) {
      const int i = i0 + j;
      const double r = e.r[i], dr = e.dr[i], ch = e.chord[i], dh = e.d_h[i], xd = e.x_d[i];
      const double vz = w.v_root_w.z() + r * om.x();
      const double speed = sp[j];
      const Incidence in = speed > 0 ? incidence(c, std::clamp(ca[j], -1.0, 1.0), sa[j], al[j])
                                     : incidence(c, 0.0, 1.0, 0.5 * pi);  // at rest: α = π/2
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
