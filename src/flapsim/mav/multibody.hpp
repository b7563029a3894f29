#pragma once
/// @file
/// Equations of motion of the 10-coordinate vehicle, M(q) q̈ + C(q, q̇) q̇ + D(q, q̇) = 0 (Eq. 3.21),
/// in the Jacobian form of the alternative Lagrange equations (3.7): for each body k (body, wing 1,
/// wing 2) with CoM velocity Jacobian J_v,k (F0) and angular-velocity Jacobian J_ω,k (own frame),
///   M     = Σ J_v,kᵀ m_k J_v,k + J_ω,kᵀ J_k J_ω,k                       (Appendix A, M_1..M_4)
///   C q̇   = Σ J_v,kᵀ m_k a⁰_k + J_ω,kᵀ (J_k α⁰_k + ω_k × J_k ω_k)       (Appendix A, C_1..C_4)
/// where a⁰, α⁰ are the accelerations at q̈ = 0; the gyroscopic term is the spec's shortcut
/// (d/dt ∂ω/∂q̇ − ∂ω/∂q)ᵀ J ω = (∂ω/∂q̇)ᵀ (ω × J ω) (§2.2).
///
/// Coordinates (spec §2.1): q = [x_b, y_b, z_b, φ_b, θ_b, ψ_b, φ_1, θ_1, φ_2, θ_2], body attitude
/// R_b = R_x(φ_b) R_y(θ_b) R_z(ψ_b) (yaw about x_b, pitch, roll about z0'), wing attitude
/// R_i = R_y(θ_i) R_x(φ_i) relative to the body.

#include <array>

#include "flapsim/mav/mav_model.hpp"

namespace flapsim::mav {

using Vec10 = Eigen::Matrix<double, 10, 1>;
using Mat10 = Eigen::Matrix<double, 10, 10>;
using Jac = Eigen::Matrix<double, 3, 10>;

/// Indices into q.
enum Coordinate { kXb = 0, kYb, kZb, kPhiB, kThetaB, kPsiB, kPhi1, kTheta1, kPhi2, kTheta2 };
/// Index of φ_i and θ_i for wing i = 0, 1 (spec: rows 7 + 2(i-1) and 8 + 2(i-1), 1-based).
constexpr int flap_index(int i) { return kPhi1 + 2 * i; }
constexpr int pitch_index(int i) { return kTheta1 + 2 * i; }

/// How the body attitude is parametrised: its rotation R_b (F0 -> F_b) and the map G from the
/// attitude rates ρ̇ (the entries 4-6 of q̇) to the body angular velocity, ω_b = G ρ̇ (F_b), with
/// Ġ ρ̇ (the angular acceleration at ρ̈ = 0).
struct BodyChart {
  Mat3 R_b = Mat3::Identity();
  Mat3 G = Mat3::Identity();
  Vec3 G_dot_rate = Vec3::Zero();
};

/// z-y-x Euler angles Θ_b = [φ_b, θ_b, ψ_b]: R_b = R_x R_y R_z (A.1a), G = T_b (3.11).
BodyChart euler_chart(const Vec3& Theta, const Vec3& Theta_dot);
/// The second Euler set of Eqs. (3.28)-(3.34), measured from F0' = F0 turned by +π/2 about y0:
/// R_b = R_x(φ') R_y(θ') R_z(ψ') R_y(π/2), G = T_b(Θ'); regular where the first set is singular.
BodyChart dual_euler_chart(const Vec3& Theta_p, const Vec3& Theta_p_dot);
/// Body angular velocity itself as the attitude rates (G = I): the quasi-velocity form used by
/// the quaternion formulation (3.36), with R_b from the quaternion.
BodyChart body_rate_chart(const Mat3& R_b);

/// Everything the equations need that follows from (q, q̇), computed once per evaluation.
struct Kinematics {
  Mat3 R_b, T_b;                        ///< body attitude and its rate map G (T_b for Euler angles)
  std::array<Mat3, 2> R_w;              ///< wing attitude relative to the body (A.1b)
  std::array<Eigen::Matrix<double, 3, 2>, 2> T_w, T_w_dot;  ///< (3.15) and its rate
  Vec3 omega_b;                         ///< body angular velocity, F_b
  std::array<Vec3, 2> omega_w;          ///< wing angular velocity, F_i (3.14)
  std::array<Vec3, 2> r_com_w;          ///< wing CoM position, F0 (3.16)
  Jac Jv_b, Jw_b;                       ///< body Jacobians (A.3)
  std::array<Jac, 2> Jv_w, Jw_w, Jv_root;  ///< wing CoM, wing angular, wing-root Jacobians (A.3)
  Vec3 alpha0_b;                        ///< body angular acceleration at q̈ = 0, F_b
  std::array<Vec3, 2> alpha0_w, a0_w;   ///< wing angular (F_i) and CoM (F0) accelerations at q̈ = 0
};

/// Kinematics with z-y-x Euler angles in q[3..5].
Kinematics kinematics(const MavModel& m, const Vec10& q, const Vec10& qd);
/// Kinematics for any body chart (q[3..5] and q̇[3..5] then hold that chart's parameters and
/// rates; only the chart reads them).
Kinematics kinematics(const MavModel& m, const Vec10& q, const Vec10& qd, const BodyChart& chart);

/// Wing attitude relative to the body, F_b -> F_i: R_i = R_y(θ) R_x(φ) R_rb (A.1b with zero
/// deviation, after the constant root frame of a tilted stroke plane or hinge).
Mat3 wing_attitude(const WingParams& w, double phi, double theta);

/// Rate map T_b of Eq. (3.11): ω_b (F_b) = T_b [φ̇_b, θ̇_b, ψ̇_b]; singular at θ_b = ±π/2.
Mat3 body_rate_map(double phi_b, double theta_b);

/// Wing i's Jacobians depend on 8 coordinates only: the body's six and its own φ_i, θ_i. These
/// gather a Jacobian's columns for them and add an 8×8 block over them into a 10×10 matrix.
Eigen::Matrix<double, 3, 8> wing_columns(const Jac& J, int i);
void add_wing_block(Mat10& M, const Eigen::Matrix<double, 8, 8>& B, int i);

/// Mass matrix M(q) (symmetric positive definite away from θ_b = ±π/2).
Mat10 mass_matrix(const MavModel& m, const Kinematics& k);
/// Coriolis and centrifugal forces C(q, q̇) q̇.
Vec10 velocity_forces(const MavModel& m, const Kinematics& k);
/// Gravity and hinge-spring forces (∂V/∂q)ᵀ, Eqs. (3.19), (A.11): Σ m_k g J_v,kᵀ u + k_h θ_i.
Vec10 potential_forces(const MavModel& m, const Kinematics& k, const Vec10& q);

/// Kinetic energy (3.1) and potential energy (3.18).
double kinetic_energy(const MavModel& m, const Kinematics& k, const Vec10& qd);
double potential_energy(const MavModel& m, const Kinematics& k, const Vec10& q);

/// Linear momentum of the vehicle and its angular momentum about the F0 origin, both in F0.
struct Momenta {
  Vec3 linear = Vec3::Zero();   ///< [kg*m/s]
  Vec3 angular = Vec3::Zero();  ///< [kg*m^2/s]
};
Momenta momenta(const MavModel& m, const Kinematics& k, const Vec10& q, const Vec10& qd);

/// External loads: body force (F0) and moment about the body CoM (F_b); wing force (F0) and
/// moment about the wing root (F_i), as in Eq. (3.20).
struct ExternalLoads {
  Vec3 f_body_0 = Vec3::Zero();
  Vec3 tau_body_b = Vec3::Zero();
  std::array<Vec3, 2> f_wing_0{Vec3::Zero(), Vec3::Zero()};
  std::array<Vec3, 2> tau_wing_i{Vec3::Zero(), Vec3::Zero()};
};

/// Generalized forces of the loads, p_f + p_τ,1 of Eq. (3.23).
Vec10 generalized_forces(const Kinematics& k, const ExternalLoads& loads);

/// Accelerations of the reduced model (3.27): φ_i(t) prescribed (φ, φ̇ already in q, q̇), the 8
/// other coordinates free. Returns the full q̈ (with the prescribed φ̈) and the flapping drive
/// torques of Eq. (3.26).
struct PrescribedFlapAccel {
  Vec10 qdd;
  std::array<double, 2> drive_torque{};
  /// Generalized force a clamp applies on the body rows (zero in free flight): [force in F0;
  /// the attitude rows' share, Gᵀ τ_b].
  Eigen::Matrix<double, 6, 1> body_reaction = Eigen::Matrix<double, 6, 1>::Zero();
};
PrescribedFlapAccel prescribed_flap_dynamics(const MavModel& m, const Kinematics& k,
                                             const Vec10& q, const std::array<double, 2>& phi_ddot,
                                             const ExternalLoads& loads);

/// The elimination of (3.27) for a given total mass matrix (M, or M + M_a, which need not be
/// symmetric) and total force h = C q̇ + ∂V/∂q − p: solves the 8 free rows, then the drive
/// torques (3.26) from the flap rows.
PrescribedFlapAccel solve_prescribed_flaps(const Mat10& M, const Vec10& h,
                                           const std::array<double, 2>& phi_ddot);

/// The same with the body clamped (its six coordinates at rest, q̈_b = 0): the two pitch rows
/// give θ̈_i, the flap rows the drive torques, the body rows the clamp's reaction.
PrescribedFlapAccel solve_clamped_body(const Mat10& M, const Vec10& h,
                                       const std::array<double, 2>& phi_ddot);

/// Accelerations with all 10 coordinates free and given flap torques (τ_φ,i on rows φ_i).
Vec10 free_dynamics(const MavModel& m, const Kinematics& k, const Vec10& q,
                    const ExternalLoads& loads, const std::array<double, 2>& flap_torque);

}  // namespace flapsim::mav
