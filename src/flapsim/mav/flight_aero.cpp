#include "flapsim/mav/flight_aero.hpp"

#include <cassert>
#include <cmath>

#include "flapsim/core/constants.hpp"

namespace flapsim::mav {

using constants::pi;

namespace {

// Wing i: QS loads from the vehicle motion, and its added-mass matrix.
void wing_loads(const MavModel& m, const FlightAero& a, const Kinematics& k, const Vec10& qd,
                int i, bool report_rows, FlightLoads& out) {
  const WingParams& w = m.wings[i];
  const double sigma = i == 0 ? -1.0 : 1.0;  // wing 1 is the left wing (spec §0.3)
  const Mat3 W = k.R_w[i] * k.R_b;           // F0 -> F_i
  // Root velocity and its q̈ = 0 acceleration (3.47c), (3.48), in F_i, with the corrections (3.49).
  const Vec3 v_root_0 = k.Jv_root[i] * qd - a.freestream_0;  // relative to the incoming flow
  const Vec3& wb = k.omega_b;
  const Vec3 a0_root_0 =
      k.R_b.transpose() * (k.alpha0_b.cross(w.root_b) + wb.cross(wb.cross(w.root_b)));
  aero::WingMotion mo;
  mo.omega_w = k.omega_w[i];
  mo.omega_dot_w = k.alpha0_w[i];
  mo.v_root_w = a.alpha_v * (W * v_root_0);
  mo.a_root_w = a.alpha_a * (W * a0_root_0);
  mo.damping_rate = qd[pitch_index(i)];  // (2.13c) keeps the relative pitch rate (§2.11)
  aero::QsLoads L = sigma > 0 ? aero::qs_loads_elementwise(a.wing_elements[i], a.wing_qs, mo)
                              : aero::mirrored(aero::qs_loads_elementwise(
                                    a.wing_elements[i], a.wing_qs, aero::mirrored(mo)));
  out.wing_qs[i] = L;
  out.loads.f_wing_0[i] = W.transpose() * Vec3(0, 0, L.force_total());
  out.loads.tau_wing_i[i] = L.moment_total();

  // Added mass (3.54): a strip's normal velocity is (A + σ r B + x_d C) q̇ with A the root part,
  // B = row x and C = row y of J_ω (the q̈ part of (2.18) generalised); its force acts with the
  // QS moment arms (C_nc σ r, x_d), so M_a = k Σ c² dr (A + C_nc σ r B + x_d C)ᵀ(α_a A + σ r B + x_d C).
  using Row = Eigen::Matrix<double, 1, 10>;
  const Row A = W.row(2) * k.Jv_root[i];
  const Row B = sigma * k.Jw_w[i].row(0);
  const Row C = k.Jw_w[i].row(1);
  const auto& s = a.wing_elements[i].sums;
  const double kk = a.wing_qs.coefficients.C_add * 0.25 * pi * a.wing_qs.density;
  const double cn = a.wing_qs.coefficients.C_nc;
  const Row Aa = a.alpha_a * A;
  // The same q̈ part as loads: normal force -k Σ c² dr (α_a A + σ r B + x_d C) q̈ and its moments.
  if (report_rows) {
    const Row f_row = -kk * (s.c2 * Aa + s.r_c2 * B + s.xd_c2 * C);
    out.wing_force_qdd[i] = W.transpose().col(2) * f_row;
    out.wing_moment_qdd[i].row(0) = -kk * cn * sigma * (s.r_c2 * Aa + s.r2_c2 * B + s.r_xd_c2 * C);
    out.wing_moment_qdd[i].row(1) = -kk * (s.xd_c2 * Aa + s.r_xd_c2 * B + s.xd2_c2 * C);
  }
  // M_a = k Lᵀ S R with L = [A; C_nc B; C], R = [α_a A; B; C] and S the span sums, on the 8
  // coordinates wing i's Jacobians depend on (the body's and its own flap and pitch).
  Eigen::Matrix<double, 3, 10> L10, R10;
  L10 << A, cn * B, C;
  R10 << Aa, B, C;
  const Eigen::Matrix<double, 3, 8> Lm = wing_columns(L10, i), Rm = wing_columns(R10, i);
  Mat3 S;
  S << s.c2, s.r_c2, s.xd_c2, s.r_c2, s.r2_c2, s.r_xd_c2, s.xd_c2, s.r_xd_c2, s.xd2_c2;
  const Eigen::Matrix<double, 3, 8> SR = kk * S * Rm;
  const Eigen::Matrix<double, 8, 8> Ma = Lm.transpose().lazyProduct(SR);
  add_wing_block(out.added_mass, Ma, i);
}

void body_loads(const MavModel& m, const FlightAero& a, const Kinematics& k, const Vec10& qd,
                const FlapCommand& flap, double t, bool report_rows, FlightLoads& out) {
  const BodyAero& b = a.body;
  const double rho = a.density;
  const Vec3 v_b = k.R_b * (qd.segment<3>(kXb) - a.freestream_0);  // relative to U∞, in F_b
  const Vec3& w = k.omega_b;
  const double dl = b.length / b.elements;
  using Row = Eigen::Matrix<double, 1, 10>;
  const Row vrow = (k.R_b * k.Jv_b).row(2);  // z_b velocity of the CoM per q̇
  const Row wrow = k.Jw_b.row(1);            // ω_y per q̇
  // Induced flow (3.51): the critical-point velocity once, its decay per element (3.51b).
  // Each wing's own flapping drives its share (the same for symmetric flapping).
  std::array<double, 2> vc{}, vc_dot{};
  if (b.induced && flap.profiles != nullptr) {
    const auto& ind = *b.induced;
    const double ct = std::cos(ind.theta_c);
    for (std::size_t i = 0; i < 2; ++i) {
      const control::Profile& prof = (*flap.profiles)[i];
      const double f = flap.frequency.value_or(prof.frequency());
      const double dt_phi = f > 0 ? ind.phase_lag / (2 * pi * f) : 0.0;
      const control::AngleSample ph = prof.evaluate(t - dt_phi);
      const double c = std::cos(ph.value), s = std::sin(ph.value);
      vc[i] = ph.rate * ind.r_c * ct * c;
      vc_dot[i] = (ph.accel * c - ph.rate * ph.rate * s) * ind.r_c * ct;
    }
  }
  double F = 0, tau_y = 0, s0 = 0, s1 = 0, s2 = 0;
  for (int e = 0; e < b.elements; ++e) {
    const double l = -(b.length - b.head_to_com) + (e + 0.5) * dl;
    double v_ind = 0, a_ind = 0;
    if (b.induced)
      for (std::size_t i = 0; i < 2; ++i) {  // not clipped when negative (spec: ambiguous)
        const double decay = 1 - b.induced->c_loc * std::abs(l - m.wings[i].root_b.x()) / b.length;
        v_ind += vc[i] * decay;
        a_ind += vc_dot[i] * decay;
      }
    // (3.50b,c): normal velocity relative to the air (3.52); acceleration at q̈ = 0.
    const double v_n = v_b.z() - w.y() * l - v_ind;
    const double a0_n = w.z() * w.x() * l - k.alpha0_b.y() * l - a_ind;
    const double dF = -(0.5 * rho * b.C_d * std::abs(v_n) * v_n * b.diameter +
                        0.25 * pi * rho * b.C_a * a0_n * b.diameter * b.diameter) * dl;  // (3.50a)
    F += dF;
    tau_y += -l * dF;  // l_e × [0, 0, dF]
    s0 += dl;
    s1 += l * dl;
    s2 += l * l * dl;
  }
  out.body_normal_force = F;
  out.loads.f_body_0 += k.R_b.transpose() * Vec3(0, 0, F);
  out.loads.tau_body_b += Vec3(0, tau_y, 0);
  // Added mass of the elements, Σ k_b J_eᵀ J_e with J_e = vrow - l wrow (3.54), by the sums of l;
  // the body Jacobians touch the body coordinates only (vrow columns 1-3, wrow 4-6).
  const double ka = 0.25 * pi * rho * b.C_a * b.diameter * b.diameter;
  const Row J0 = ka * (s0 * vrow - s1 * wrow), J1 = ka * (s1 * vrow - s2 * wrow);
  out.added_mass.topLeftCorner<6, 6>().noalias() +=
      vrow.head<6>().transpose().lazyProduct(J0.head<6>()) -
      wrow.head<6>().transpose().lazyProduct(J1.head<6>());
  if (report_rows) {
    out.body_force_qdd -= k.R_b.transpose().col(2) * J0;
    out.body_moment_qdd.row(1) += J1;  // Σ l ka J_e
  }
}

}  // namespace

ExternalLoads operator+(ExternalLoads a, const ExternalLoads& b) {
  a.f_body_0 += b.f_body_0;
  a.tau_body_b += b.tau_body_b;
  for (int i = 0; i < 2; ++i) {
    a.f_wing_0[i] += b.f_wing_0[i];
    a.tau_wing_i[i] += b.tau_wing_i[i];
  }
  return a;
}

ExternalLoads operator*(double s, ExternalLoads a) {
  a.f_body_0 *= s;
  a.tau_body_b *= s;
  for (int i = 0; i < 2; ++i) {
    a.f_wing_0[i] *= s;
    a.tau_wing_i[i] *= s;
  }
  return a;
}

FlightLoads operator+(FlightLoads a, const FlightLoads& b) {
  a.has_report_rows = a.has_report_rows && b.has_report_rows;
  a.loads = a.loads + b.loads;
  a.added_mass += b.added_mass;
  a.body_normal_force += b.body_normal_force;
  a.body_force_qdd += b.body_force_qdd;
  a.body_moment_qdd += b.body_moment_qdd;
  for (int i = 0; i < 2; ++i) {
    a.wing_qs[i] = a.wing_qs[i] + b.wing_qs[i];
    a.wing_force_qdd[i] += b.wing_force_qdd[i];
    a.wing_moment_qdd[i] += b.wing_moment_qdd[i];
  }
  return a;
}

FlightLoads operator*(double s, FlightLoads a) {
  a.loads = s * a.loads;
  a.added_mass *= s;
  a.body_normal_force *= s;
  a.body_force_qdd *= s;
  a.body_moment_qdd *= s;
  for (int i = 0; i < 2; ++i) {
    a.wing_qs[i] = s * a.wing_qs[i];
    a.wing_force_qdd[i] *= s;
    a.wing_moment_qdd[i] *= s;
  }
  return a;
}

ExternalLoads FlightLoads::total(const Vec10& qdd) const {
  assert(has_report_rows && "loads evaluated without their q̈ rows");
  ExternalLoads L = loads;
  for (int i = 0; i < 2; ++i) {
    L.f_wing_0[i] += wing_force_qdd[i] * qdd;
    L.tau_wing_i[i] += wing_moment_qdd[i] * qdd;
  }
  L.f_body_0 += body_force_qdd * qdd;
  L.tau_body_b += body_moment_qdd * qdd;
  return L;
}

FlightLoads flight_loads(const MavModel& m, const FlightAero& a, const Kinematics& k,
                         const Vec10& qd, const FlapCommand& flap, double t, bool report_rows) {
  FlightLoads out;
  out.has_report_rows = report_rows;
  if (a.wings_enabled)
    for (int i = 0; i < 2; ++i) wing_loads(m, a, k, qd, i, report_rows, out);
  if (a.body.enabled) body_loads(m, a, k, qd, flap, t, report_rows, out);
  if (a.buoyancy) out.loads.f_body_0 += Vec3(a.density * a.displaced_volume * m.gravity, 0, 0);  // (3.53)
  return out;
}

}  // namespace flapsim::mav
