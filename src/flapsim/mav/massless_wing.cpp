#include "flapsim/mav/massless_wing.hpp"

#include <Eigen/LU>
#include <optional>

#include "flapsim/wing/pitch_dynamics.hpp"

namespace flapsim::mav {

MavModel without_wing_inertia(const MavModel& m) {
  MavModel out = m;
  for (WingParams& w : out.wings) {
    w.mass = 0;
    w.inertia.setZero();
  }
  return out;
}

Vec10 single_wing_correction(const MavModel& m, const FullState& s, const Kinematics& k) {
  Vec10 qd = s.qd;
  qd.head<6>().setZero();
  BodyChart chart = s.chart;
  chart.G_dot_rate.setZero();  // Ġ ρ̇ = 0 at ρ̇ = 0
  const Vec10 c_rest = velocity_forces(m, kinematics(m, s.q, qd, chart));
  const Vec10 c = velocity_forces(m, k);
  Vec10 out = Vec10::Zero();
  for (int i = 0; i < 2; ++i) out[pitch_index(i)] = c_rest[pitch_index(i)] - c[pitch_index(i)];
  return out;
}

WingRow wing_equation_row(const FlightModel& fm, const FullState& s, const Kinematics& k,
                          const FlightLoads& L, int i, WingCoordinate c) {
  const WingParams& w = fm.vehicle.wings[i];
  const bool pitch = c == WingCoordinate::pitch;
  const int r = pitch ? pitch_index(i) : flap_index(i);
  const Vec3 jv = k.Jv_w[i].col(r), jw = k.Jw_w[i].col(r);
  const Vec3& om = k.omega_w[i];
  WingRow row;
  // Appendix A: M = Σ J_vᵀ m J_v + J_ωᵀ J J_ω and C q̇ = Σ J_vᵀ m a⁰ + J_ωᵀ (J α⁰ + ω × J ω).
  row.M = w.mass * jv.transpose() * k.Jv_w[i] + (w.inertia * jw).transpose() * k.Jw_w[i];
  if (fm.coupling == AddedMassCoupling::kStrong) row.M += L.added_mass.row(r);  // (3.54)
  row.h = jv.dot(w.mass * k.a0_w[i]) + jw.dot(w.inertia * k.alpha0_w[i] + om.cross(w.inertia * om)) +
          fm.vehicle.gravity * w.mass * jv.x() -  // (3.19), u = x0
          jw.dot(L.loads.tau_wing_i[i]);  // p of (3.20): the root force does no work on θ_i or φ_i
  if (pitch)
    row.h += w.hinge_stiffness * s.q[r] + wing::limit_torque(fm.bending, s.q[r], s.qd[r]);  // (3.19), (3.59)
  return row;
}

PrescribedFlapAccel massless_wing_accelerations(const FlightModel& fm, const MavModel& massless,
                                                const FullState& s, const Kinematics& k,
                                                const FlightLoads& L) {
  // Full equations (wing rows, drive torques) and the body rows of (3.38).
  Mat10 M;
  Vec10 h;
  total_equations(fm, s, k, L, Vec10::Zero(), M, h);
  Mat10 Mb = mass_matrix(massless, k);
  if (fm.coupling == AddedMassCoupling::kStrong) Mb += L.added_mass;  // (3.54) on the body rows
  const Vec10 hb = velocity_forces(massless, k) + potential_forces(massless, k, s.q) -
                   generalized_forces(k, L.loads);  // (3.38c): −m_b g u + Σ f, moments, signs as h

  constexpr std::array<int, 8> K = {kXb, kYb, kZb, kPhiB, kThetaB, kPsiB, kTheta1, kTheta2};
  const auto flap_terms = [&](const Mat10& A, int row) {
    return A(row, kPhi1) * s.phi_ddot[0] + A(row, kPhi2) * s.phi_ddot[1];
  };
  Eigen::Matrix<double, 8, 8> A = Eigen::Matrix<double, 8, 8>::Zero();
  Eigen::Matrix<double, 8, 1> rhs;
  for (int a = 0; a < 6; ++a) {
    for (int b = 0; b < 8; ++b) A(a, b) = Mb(K[a], K[b]);
    rhs[a] = -hb[K[a]] - flap_terms(Mb, K[a]);
  }
  std::optional<PrescribedFlapAccel> full;
  if (fm.wing_update == WingUpdate::kModel1) full = solve_prescribed_flaps(M, h, s.phi_ddot);
  const Vec10 h3 = fm.wing_update == WingUpdate::kModel3 ? Vec10(h + single_wing_correction(fm.vehicle, s, k)) : h;
  for (int i = 0; i < 2; ++i) {
    const int a = 6 + i, r = pitch_index(i);
    switch (fm.wing_update) {
      case WingUpdate::kModel1:  // θ̈_i of (3.27)
        A(a, a) = 1;
        rhs[a] = full->qdd[r];
        break;
      case WingUpdate::kModel2:  // (3.39): the whole row, solved with the body rows
        for (int b = 0; b < 8; ++b) A(a, b) = M(r, K[b]);
        rhs[a] = -h[r] - flap_terms(M, r);
        break;
      case WingUpdate::kModel3:  // (3.40): own pitch and flap only, body at rest
        A(a, a) = M(r, r);
        rhs[a] = -h3[r] - M(r, flap_index(i)) * s.phi_ddot[i];
        break;
    }
  }
  const Eigen::Matrix<double, 8, 1> x = A.partialPivLu().solve(rhs);
  PrescribedFlapAccel out;
  for (int a = 0; a < 8; ++a) out.qdd[K[a]] = x[a];
  out.qdd[kPhi1] = s.phi_ddot[0];
  out.qdd[kPhi2] = s.phi_ddot[1];
  for (int i = 0; i < 2; ++i) {
    const int j = flap_index(i);
    out.drive_torque[i] = M.row(j).dot(out.qdd) + h[j];  // (3.26) for this motion
  }
  return out;
}

}  // namespace flapsim::mav
