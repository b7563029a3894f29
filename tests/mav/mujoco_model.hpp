#pragma once
// The flapsim vehicle built in MuJoCo (the independent engine of issue 3): free joint at the body
// CoM and, per wing, a flap hinge about x then a pitch hinge about the carried y at the root.
// Written in mm, mg, s: MuJoCo's inertia handling loses accuracy with SI wing inertias ~1e-12
// (spec/dynamics.md §4). Used by the tests and the benchmark.

#include <mujoco/mujoco.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <memory>
#include <stdexcept>
#include <string>

#include "flapsim/mav/multibody.hpp"

namespace flapsim::mav::testing {

inline std::string fmt_number(double v) {
  char b[64];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

inline std::string fmt3(const Vec3& v, double s) {
  char b[128];
  std::snprintf(b, sizeof b, "%.17g %.17g %.17g", v.x() * s, v.y() * s, v.z() * s);
  return b;
}

// The inertia in its principal axes, as `quat='w x y z' diaginertia='A B C'` (mg*mm^2).
// Diagonalised here with Eigen (to round-off) rather than by MuJoCo from `fullinertia`: MuJoCo's
// own decomposition loses ~1e-9 of the matrix for products of inertia of 1e-3 of the moments,
// ~1e-7 for 1e-1 (measured on tests/data/vehicles/asymmetric.yaml). A thin plate has
// C = A + B exactly, which rounding can push past MuJoCo's strict triangle check (flapsim's
// own, mav::validate, allows 1e-9): 1e-14 of the trace is added to each moment.
inline std::string principal_inertia(const Mat3& J) {
  const Eigen::SelfAdjointEigenSolver<Mat3> es(J);
  Mat3 V = es.eigenvectors();
  if (V.determinant() < 0) V.col(2) = -V.col(2);  // a rotation
  const Vec3 d = es.eigenvalues() + Vec3::Constant(1e-14 * J.trace());
  const Eigen::Quaterniond q(V);
  char b[384];
  std::snprintf(b, sizeof b, "quat='%.17g %.17g %.17g %.17g' diaginertia='%.17g %.17g %.17g'",
                q.w(), q.x(), q.y(), q.z(), d.x() * 1e12, d.y() * 1e12, d.z() * 1e12);
  return b;
}

inline std::string mjcf(const MavModel& m) {
  std::string x = "<mujoco model='mav'><compiler angle='radian' inertiafromgeom='false'/>";
  x += "<option gravity='" + fmt3(Vec3(-m.gravity, 0, 0), 1e3) + "'/><worldbody>";
  x += "<body name='body' pos='0 0 0'><freejoint name='root'/>";
  x += "<inertial pos='0 0 0' mass='" + fmt_number(m.body.mass * 1e6) + "' " +
       principal_inertia(m.body.inertia) + "/>";
  for (int i = 0; i < 2; ++i) {
    const WingParams& w = m.wings[i];
    const std::string n = std::to_string(i + 1);
    // The root frame F_r (a tilted stroke plane or hinge): MuJoCo's body quat maps the child's
    // coordinates to the parent's, v_b = R_rbᵀ v_r; the joints then act about F_r's x and y.
    const Eigen::Quaterniond q_br(Mat3(w.R_rb.transpose()));
    char quat[160];
    std::snprintf(quat, sizeof quat, "%.17g %.17g %.17g %.17g", q_br.w(), q_br.x(), q_br.y(), q_br.z());
    x += "<body name='wing" + n + "' pos='" + fmt3(w.root_b, 1e3) + "' quat='" + quat + "'>";
    x += "<joint name='phi" + n + "' type='hinge' axis='1 0 0'/>";
    x += "<joint name='theta" + n + "' type='hinge' axis='0 1 0' stiffness='" +
         fmt_number(w.hinge_stiffness * 1e12) + "'/>";  // N*m/rad -> mg*mm^2/s^2/rad
    x += "<inertial pos='" + fmt3(w.com_i, 1e3) + "' mass='" + fmt_number(w.mass * 1e6) + "' " +
         principal_inertia(w.inertia) + "/></body>";
  }
  return x + "</body></worldbody></mujoco>";
}

struct MjModelFree {
  void operator()(mjModel* p) const { mj_deleteModel(p); }
};
struct MjDataFree {
  void operator()(mjData* p) const { mj_deleteData(p); }
};

/// A MuJoCo model and data for a flapsim vehicle, with the coordinate maps between the two.
class MujocoMav {
 public:
  explicit MujocoMav(const MavModel& m) {
    const std::string xml = mjcf(m);
    mjVFS vfs;
    mj_defaultVFS(&vfs);
    if (mj_makeEmptyFileVFS(&vfs, "mav.xml", static_cast<int>(xml.size())) != 0)
      throw std::runtime_error("MuJoCo VFS");
    std::memcpy(vfs.filedata[vfs.nfile - 1], xml.data(), xml.size());
    char err[1000] = "";
    model_.reset(mj_loadXML("mav.xml", &vfs, err, sizeof err));
    mj_deleteVFS(&vfs);
    if (!model_) throw std::runtime_error(std::string("MuJoCo: ") + err);
    data_.reset(mj_makeData(model_.get()));
  }

  /// Sets MuJoCo's state from flapsim's (q, q̇) and runs mj_forward.
  void set_state(const Vec10& q, const Vec10& qd) {
    mjData* d = data_.get();
    const Mat3 Rb = rot_x(q[kPhiB]) * rot_y(q[kThetaB]) * rot_z(q[kPsiB]);
    const Eigen::Quaterniond u(Rb.transpose());  // body -> world, active
    for (int a = 0; a < 3; ++a) d->qpos[a] = q[a] * 1e3;
    d->qpos[3] = u.w();
    d->qpos[4] = u.x();
    d->qpos[5] = u.y();
    d->qpos[6] = u.z();
    for (int a = 0; a < 4; ++a) d->qpos[7 + a] = q[kPhi1 + a];
    const Vec3 wb = body_rate_map(q[kPhiB], q[kThetaB]) * qd.segment<3>(kPhiB);
    for (int a = 0; a < 3; ++a) d->qvel[a] = qd[a] * 1e3;  // world-frame velocity
    for (int a = 0; a < 3; ++a) d->qvel[3 + a] = wb[a];   // body-frame angular velocity
    for (int a = 0; a < 4; ++a) d->qvel[6 + a] = qd[kPhi1 + a];
    mj_forward(model_.get(), d);
  }

  /// MuJoCo's mass matrix in its own velocity coordinates, converted to SI.
  Mat10 mass_matrix_native() const {
    Mat10 M;
    mj_fullM(model_.get(), M.data(), data_->qM);  // symmetric: row/column order does not matter
    return scale() * M * scale() * 1e-12;
  }
  /// qfrc_bias - qfrc_passive (Coriolis, centrifugal, gravity, springs), SI, native coordinates.
  Vec10 bias_native() const {
    Vec10 b;
    for (int a = 0; a < 10; ++a) b[a] = data_->qfrc_bias[a] - data_->qfrc_passive[a];
    return scale() * b * 1e-12;
  }
  mjModel* model() { return model_.get(); }
  mjData* data() { return data_.get(); }

  /// q̇_native = G q̇ (G = diag(I, T_b, I)) and Ġ q̇.
  static Mat10 velocity_map(const Vec10& q) {
    Mat10 G = Mat10::Identity();
    G.block<3, 3>(kPhiB, kPhiB) = body_rate_map(q[kPhiB], q[kThetaB]);
    return G;
  }

 private:
  static Eigen::DiagonalMatrix<double, 10> scale() {  // mm-based translational rows -> m
    Vec10 s = Vec10::Ones();
    s.head<3>().setConstant(1e3);
    return s.asDiagonal();
  }
  std::unique_ptr<mjModel, MjModelFree> model_;
  std::unique_ptr<mjData, MjDataFree> data_;
};

}  // namespace flapsim::mav::testing
