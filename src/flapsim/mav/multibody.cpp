#include "flapsim/mav/multibody.hpp"

#include <cmath>

#include "flapsim/core/constants.hpp"

namespace flapsim::mav {

Mat3 body_rate_map(double ph, double th) {
  const double cp = std::cos(ph), sp = std::sin(ph), ct = std::cos(th), st = std::sin(th);
  Mat3 T;
  T << 1, 0, -st, 0, cp, ct * sp, 0, -sp, ct * cp;  // Eq. (3.11)
  return T;
}

BodyChart euler_chart(const Vec3& Th, const Vec3& Thd) {
  const double ph = Th[0], th = Th[1], ps = Th[2];
  BodyChart c;
  c.R_b = rot_x(ph) * rot_y(th) * rot_z(ps);  // Eq. (A.1a)
  c.G = body_rate_map(ph, th);
  const double cp = std::cos(ph), sp = std::sin(ph), ct = std::cos(th), st = std::sin(th);
  Mat3 dT_dph, dT_dth;  // §2.3
  dT_dph << 0, 0, 0, 0, -sp, ct * cp, 0, -cp, -ct * sp;
  dT_dth << 0, 0, -ct, 0, 0, -st * sp, 0, 0, -st * cp;
  c.G_dot_rate = (dT_dph * Thd[0] + dT_dth * Thd[1]) * Thd;
  return c;
}

BodyChart dual_euler_chart(const Vec3& Thp, const Vec3& Thpd) {
  BodyChart c = euler_chart(Thp, Thpd);  // T_b keeps its form in the primed set (spec §2.8)
  c.R_b = c.R_b * rot_y(constants::pi / 2);  // R_b = R(Θ') R_0'0, R_0'0 = R_y(π/2)
  return c;
}

BodyChart body_rate_chart(const Mat3& R_b) {
  BodyChart c;
  c.R_b = R_b;
  return c;  // G = I, Ġ = 0
}

Mat3 wing_attitude(const WingParams& w, double phi, double theta) {
  // The stroke and pitch rates stay those of (3.15): R_rb is constant, so Ṙ_i = -ω̃_rel R_i.
  return rot_y(theta) * rot_x(phi) * w.R_rb;  // Eq. (A.1b), zero deviation
}

Kinematics kinematics(const MavModel& m, const Vec10& q, const Vec10& qd) {
  return kinematics(m, q, qd, euler_chart(q.segment<3>(kPhiB), qd.segment<3>(kPhiB)));
}

Kinematics kinematics(const MavModel& m, const Vec10& q, const Vec10& qd, const BodyChart& chart) {
  Kinematics k;
  const Vec3 Theta_b_dot = qd.segment<3>(kPhiB);
  k.R_b = chart.R_b;
  k.T_b = chart.G;
  k.omega_b = k.T_b * Theta_b_dot;
  k.alpha0_b = chart.G_dot_rate;
  const Mat3 Rb_T = k.R_b.transpose();
  k.Jv_b.setZero();
  k.Jv_b.block<3, 3>(0, kXb) = Mat3::Identity();
  k.Jw_b.setZero();
  k.Jw_b.block<3, 3>(0, kPhiB) = k.T_b;
  const Vec3 r_b = q.segment<3>(kXb);
  for (int i = 0; i < 2; ++i) {
    const WingParams& w = m.wings[i];
    const int jf = flap_index(i), jp = pitch_index(i);
    const double phi = q[jf], tht = q[jp];
    const double ct = std::cos(tht), st = std::sin(tht);
    k.R_w[i] = wing_attitude(w, phi, tht);
    k.T_w[i] << ct, 0, 0, 1, st, 0;      // Eq. (3.15)
    k.T_w_dot[i] << -st * qd[jp], 0, 0, 0, ct * qd[jp], 0;
    const Eigen::Vector2d Theta_i_dot(qd[jf], qd[jp]);
    const Vec3 omega_rel = k.T_w[i] * Theta_i_dot;  // F_i relative to F_b, in F_i
    const Mat3& Ri = k.R_w[i];
    k.omega_w[i] = Ri * k.omega_b + omega_rel;  // Eq. (3.14)
    const Mat3 W_T = Rb_T * Ri.transpose();     // F_i -> F0
    k.r_com_w[i] = r_b + Rb_T * w.root_b + W_T * w.com_i;  // Eq. (3.16)
    // Jacobians (A.3).
    Jac& Jw = k.Jw_w[i];
    Jw.setZero();
    Jw.block<3, 3>(0, kPhiB) = Ri * k.T_b;
    Jw.block<3, 2>(0, jf) = k.T_w[i];
    Jac& Jr = k.Jv_root[i];
    Jr.setZero();
    Jr.block<3, 3>(0, kXb) = Mat3::Identity();
    Jr.block<3, 3>(0, kPhiB) = -Rb_T * skew(w.root_b) * k.T_b;
    Jac& Jv = k.Jv_w[i];
    Jv = Jr;  // v_i = v_root + (R_i R_b)ᵀ (ω_i × r_c); J_ω is zero outside ρ_b and wing i's two
    const Mat3 WS = W_T * skew(w.com_i);
    Jv.block<3, 3>(0, kPhiB).noalias() -= WS * Jw.block<3, 3>(0, kPhiB);
    Jv.block<3, 2>(0, jf).noalias() -= WS * Jw.block<3, 2>(0, jf);
    // Accelerations at q̈ = 0 (A.8): Ṙ_i = -ω̃_rel R_i, so Ṙ_i T_b Θ̇_b = -ω_rel × (R_i ω_b).
    k.alpha0_w[i] = -omega_rel.cross(Ri * k.omega_b) + Ri * k.alpha0_b + k.T_w_dot[i] * Theta_i_dot;
    const Vec3& wb = k.omega_b;
    const Vec3& wi = k.omega_w[i];
    k.a0_w[i] = Rb_T * (k.alpha0_b.cross(w.root_b) + wb.cross(wb.cross(w.root_b))) +
                W_T * (k.alpha0_w[i].cross(w.com_i) + wi.cross(wi.cross(w.com_i)));
  }
  return k;
}

Eigen::Matrix<double, 3, 8> wing_columns(const Jac& J, int i) {
  Eigen::Matrix<double, 3, 8> out;
  out.leftCols<6>() = J.leftCols<6>();
  out.rightCols<2>() = J.middleCols<2>(flap_index(i));
  return out;
}

void add_wing_block(Mat10& M, const Eigen::Matrix<double, 8, 8>& B, int i) {
  const int j = flap_index(i);
  M.topLeftCorner<6, 6>() += B.topLeftCorner<6, 6>();
  M.block<6, 2>(0, j) += B.topRightCorner<6, 2>();
  M.block<2, 6>(j, 0) += B.bottomLeftCorner<2, 6>();
  M.block<2, 2>(j, j) += B.bottomRightCorner<2, 2>();
}

Mat10 mass_matrix(const MavModel& m, const Kinematics& k) {
  // Each wing adds J_vᵀ m J_v + J_ωᵀ J J_ω on its 8 coordinates only (the other wing's columns
  // of its Jacobians are zero); lazyProduct: coefficient-wise products beat Eigen's GEMM path at
  // these tiny fixed sizes.
  Mat10 M = Mat10::Zero();
  M.block<3, 3>(kXb, kXb) = m.body.mass * Mat3::Identity();
  M.block<3, 3>(kPhiB, kPhiB) = k.T_b.transpose() * m.body.inertia * k.T_b;
  for (int i = 0; i < 2; ++i) {
    // Mi = Gᵀ D G with G = [J_v; J_ω] and D = diag(m I, J): symmetric, so one triangle.
    Eigen::Matrix<double, 6, 8> G, DG;
    G.topRows<3>() = wing_columns(k.Jv_w[i], i);
    G.bottomRows<3>() = wing_columns(k.Jw_w[i], i);
    DG.topRows<3>() = m.wings[i].mass * G.topRows<3>();
    DG.bottomRows<3>() = m.wings[i].inertia * G.bottomRows<3>();
    Eigen::Matrix<double, 8, 8> Mi;
    for (int a = 0; a < 8; ++a)
      for (int b = a; b < 8; ++b) Mi(a, b) = Mi(b, a) = G.col(a).dot(DG.col(b));
    add_wing_block(M, Mi, i);
  }
  return M;
}

Vec10 velocity_forces(const MavModel& m, const Kinematics& k) {
  const Mat3& Jb = m.body.inertia;
  Vec10 h = k.Jw_b.transpose() * (Jb * k.alpha0_b + k.omega_b.cross(Jb * k.omega_b));
  for (int i = 0; i < 2; ++i) {
    const Mat3& J = m.wings[i].inertia;
    const Vec3& w = k.omega_w[i];
    h += k.Jv_w[i].transpose() * (m.wings[i].mass * k.a0_w[i]) +
         k.Jw_w[i].transpose() * (J * k.alpha0_w[i] + w.cross(J * w));
  }
  return h;
}

Vec10 potential_forces(const MavModel& m, const Kinematics& k, const Vec10& q) {
  const Vec3 up(1, 0, 0);  // u of Eq. (3.18): x0 up
  // ∂r_k/∂q = J_v,k for holonomic coordinates, so (∂V/∂q)ᵀ = Σ m_k g J_v,kᵀ u (A.11).
  Vec10 g = m.gravity * (m.body.mass * k.Jv_b.transpose() * up);
  for (int i = 0; i < 2; ++i) {
    g += m.gravity * m.wings[i].mass * k.Jv_w[i].transpose() * up;
    g[pitch_index(i)] += m.wings[i].hinge_stiffness * q[pitch_index(i)];  // Eq. (3.19)
  }
  return g;
}

double kinetic_energy(const MavModel& m, const Kinematics& k, const Vec10& qd) {
  const Vec3 vb = qd.segment<3>(kXb);
  double T = 0.5 * m.body.mass * vb.squaredNorm() + 0.5 * k.omega_b.dot(m.body.inertia * k.omega_b);
  for (int i = 0; i < 2; ++i) {
    const Vec3 v = k.Jv_w[i] * qd;
    T += 0.5 * m.wings[i].mass * v.squaredNorm() +
         0.5 * k.omega_w[i].dot(m.wings[i].inertia * k.omega_w[i]);
  }
  return T;  // Eq. (3.1)
}

double potential_energy(const MavModel& m, const Kinematics& k, const Vec10& q) {
  double V = m.body.mass * m.gravity * q[kXb];  // Eq. (3.18), u = x0
  for (int i = 0; i < 2; ++i) {
    V += m.wings[i].mass * m.gravity * k.r_com_w[i].x();
    V += 0.5 * m.wings[i].hinge_stiffness * q[pitch_index(i)] * q[pitch_index(i)];
  }
  return V;
}

Momenta momenta(const MavModel& m, const Kinematics& k, const Vec10& q, const Vec10& qd) {
  Momenta out;
  out.linear = m.body.mass * qd.head<3>();
  out.angular = q.head<3>().cross(out.linear) + k.R_b.transpose() * (m.body.inertia * k.omega_b);
  for (int i = 0; i < 2; ++i) {
    const Vec3 p = m.wings[i].mass * (k.Jv_w[i] * qd);
    out.linear += p;
    out.angular += k.r_com_w[i].cross(p) +
                   (k.R_w[i] * k.R_b).transpose() * (m.wings[i].inertia * k.omega_w[i]);
  }
  return out;
}

Vec10 generalized_forces(const Kinematics& k, const ExternalLoads& L) {
  // Eq. (3.20) without the constraint torques (those are the drive torques of (3.26)).
  Vec10 p = k.Jv_b.transpose() * L.f_body_0 + k.Jw_b.transpose() * L.tau_body_b;
  for (int i = 0; i < 2; ++i)
    p += k.Jv_root[i].transpose() * L.f_wing_0[i] + k.Jw_w[i].transpose() * L.tau_wing_i[i];
  return p;
}

namespace {

// Eq. (3.26): with q̈ known, the flap rows give the drive torques.
void set_drive_torques(const Mat10& M, const Vec10& h, PrescribedFlapAccel& out) {
  for (int i = 0; i < 2; ++i) {
    const int j = flap_index(i);
    out.drive_torque[static_cast<std::size_t>(i)] = M.row(j).dot(out.qdd) + h[j];
  }
}

}  // namespace

PrescribedFlapAccel solve_prescribed_flaps(const Mat10& M, const Vec10& h,
                                           const std::array<double, 2>& phi_ddot) {
  // Eq. (3.27): keep K = {1..6, 8, 10} (1-based), move the prescribed flap terms to the right.
  constexpr std::array<int, 8> K = {0, 1, 2, 3, 4, 5, kTheta1, kTheta2};
  Eigen::Matrix<double, 8, 8> Mr;
  Eigen::Matrix<double, 8, 1> rhs;
  for (int a = 0; a < 8; ++a) {
    rhs[a] = -h[K[a]] - M(K[a], kPhi1) * phi_ddot[0] - M(K[a], kPhi2) * phi_ddot[1];
    for (int b = 0; b < 6; ++b) Mr(a, b) = M(K[a], b);
    Mr(a, 6) = M(K[a], kTheta1);
    Mr(a, 7) = M(K[a], kTheta2);
  }
  const Eigen::Matrix<double, 8, 1> x = Mr.partialPivLu().solve(rhs);
  PrescribedFlapAccel out;
  for (int a = 0; a < 8; ++a) out.qdd[K[a]] = x[a];
  out.qdd[kPhi1] = phi_ddot[0];
  out.qdd[kPhi2] = phi_ddot[1];
  set_drive_torques(M, h, out);
  return out;
}

PrescribedFlapAccel solve_clamped_body(const Mat10& M, const Vec10& h,
                                       const std::array<double, 2>& phi_ddot) {
  PrescribedFlapAccel out;
  out.qdd.setZero();
  for (int i = 0; i < 2; ++i) out.qdd[flap_index(i)] = phi_ddot[static_cast<std::size_t>(i)];
  // Rows θ_1, θ_2 with q̈_b = 0: M_θθ θ̈ = -(h_θ + M_θφ φ̈). M_θ1θ2 = 0 for the rigid-body M; the
  // added mass can couple them, so the 2×2 block is solved whole.
  Eigen::Matrix2d A;
  Eigen::Vector2d b;
  for (int r = 0; r < 2; ++r) {
    const int i = pitch_index(r);
    for (int c = 0; c < 2; ++c) A(r, c) = M(i, pitch_index(c));
    b[r] = -(h[i] + M(i, kPhi1) * phi_ddot[0] + M(i, kPhi2) * phi_ddot[1]);
  }
  const Eigen::Vector2d thdd = A.partialPivLu().solve(b);
  out.qdd[kTheta1] = thdd[0];
  out.qdd[kTheta2] = thdd[1];
  set_drive_torques(M, h, out);
  out.body_reaction = M.topRows<6>() * out.qdd + h.head<6>();
  return out;
}

PrescribedFlapAccel prescribed_flap_dynamics(const MavModel& m, const Kinematics& k,
                                             const Vec10& q, const std::array<double, 2>& phi_ddot,
                                             const ExternalLoads& loads) {
  const Vec10 h = velocity_forces(m, k) + potential_forces(m, k, q) - generalized_forces(k, loads);
  return solve_prescribed_flaps(mass_matrix(m, k), h, phi_ddot);
}

Vec10 free_dynamics(const MavModel& m, const Kinematics& k, const Vec10& q,
                    const ExternalLoads& loads, const std::array<double, 2>& flap_torque) {
  Vec10 rhs = -(velocity_forces(m, k) + potential_forces(m, k, q) - generalized_forces(k, loads));
  rhs[kPhi1] += flap_torque[0];
  rhs[kPhi2] += flap_torque[1];
  return mass_matrix(m, k).llt().solve(rhs);
}

}  // namespace flapsim::mav
