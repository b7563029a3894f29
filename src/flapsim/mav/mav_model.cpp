#include "flapsim/mav/mav_model.hpp"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>

#include "flapsim/core/error.hpp"

namespace flapsim::mav {
namespace {

void check_inertia(const Mat3& J, const std::string& what) {
  if (!J.isApprox(J.transpose(), 1e-12))
    throw ConfigError(fmt::format("{}: inertia matrix is not symmetric", what));
  const Eigen::SelfAdjointEigenSolver<Mat3> es(J);
  const Vec3 p = es.eigenvalues();
  if (p.minCoeff() <= 0)
    throw ConfigError(fmt::format("{}: inertia matrix is not positive definite (principal "
                                  "moments {:g}, {:g}, {:g} kg*m^2)",
                                  what, p(0), p(1), p(2)));
  // Principal moments of a rigid body obey the triangle inequality.
  if (p(0) + p(1) < p(2) * (1 - 1e-9))
    throw ConfigError(fmt::format("{}: principal moments {:g}, {:g}, {:g} kg*m^2 violate the "
                                  "triangle inequality",
                                  what, p(0), p(1), p(2)));
}

// Appendix B values are in mg, mm: convert.
constexpr double mg = 1e-6, mm = 1e-3, mgmm2 = 1e-12, uNm = 1e-6;

Mat3 sym(double j11, double j12, double j13, double j22, double j23, double j33) {
  Mat3 J;
  J << j11, j12, j13, j12, j22, j23, j13, j23, j33;
  return J * mgmm2;
}

// Wing 1 (left) from Table A.2; the right wing is its mirror image M J M, M = diag(1, -1, 1).
std::array<WingParams, 2> mirrored_wings(double m, const Mat3& J1, const Vec3& root1,
                                         const Vec3& com1, double k) {
  const Mat3 M = Vec3(1, -1, 1).asDiagonal();
  WingParams w1{m, J1, root1, com1, k};
  WingParams w2{m, M * J1 * M, M * root1, M * com1, k};
  return {w1, w2};
}

}  // namespace

void validate(const MavModel& m) {
  if (!(m.body.mass > 0)) throw ConfigError("mav: body mass must be positive");
  check_inertia(m.body.inertia, "mav.body");
  for (int i = 0; i < 2; ++i) {
    const auto& w = m.wings[i];
    const std::string name = fmt::format("mav.wing{}", i + 1);
    if (!(w.mass > 0)) throw ConfigError(name + ": mass must be positive");
    check_inertia(w.inertia, name);
    if (w.hinge_stiffness < 0) throw ConfigError(name + ": hinge stiffness must be >= 0");
  }
  if (!(m.gravity >= 0)) throw ConfigError("mav: gravity must be >= 0");
}

MavModel mav_preset(const std::string& name) {
  MavModel m;
  m.name = name;
  if (name == "MAV_I") {
    m.body = {60.0 * mg, sym(215.553, 0, 0, 4443.85, 0, 4443.85), 27.3 * mm, 14.5 * mm};  // A.4, A.3
    m.wings = mirrored_wings(1.192 * mg, sym(16.989, -0.261, 0, 1.268, 0, 18.254),  // Table A.2
                             Vec3(6.554, -2.5, 0.0) * mm,                         // Table A.3
                             Vec3(-0.2841, -6.902, 0) * mm,                       // Table A.1
                             1.5 * uNm);                                          // Table 2.4
  } else if (name == "MAV_II") {
    m.body = {69.0 * mg, sym(67.0, 0, 21.3, 1272.3, 0, 1286.3), 14.0 * mm, 9.0 * mm};
    m.wings = mirrored_wings(1.09 * mg, sym(17.02, -0.31, 0, 2.16, 0, 19.13),
                             Vec3(8.15, -1.235, -0.1) * mm, Vec3(-0.837, -6.041, 0) * mm,
                             2.44 * uNm);  // Table 3.2
  } else {
    throw ConfigError(fmt::format("unknown MAV preset '{}' (known: MAV_I, MAV_II)", name));
  }
  validate(m);
  return m;
}

}  // namespace flapsim::mav
