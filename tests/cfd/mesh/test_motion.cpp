// Block motion and the geometric conservation law: swept volumes sum to the change of every
// cell's volume, for rigid motion and for deformation, in 2D and 3D.
#include <gtest/gtest.h>

#include <cmath>

#include "flapsim/cfd/mesh/motion.hpp"
#include "flapsim/cfd/mesh/structured.hpp"
#include "flapsim/core/error.hpp"

using namespace flapsim::cfd::mesh;

namespace {

// Largest |sum_f sign * swept_f - (V_new - V_old)| over cells, relative to the cell volume.
double gcl_error(Mesh& mesh, const std::vector<Vec3>& new_points) {
  const std::vector<Vec3> old_points = mesh.points();
  const std::vector<double> old_volumes = mesh.cell_volumes();
  const auto swept = face_swept_volumes(mesh, old_points, new_points);
  mesh.move_points(new_points);
  double worst = 0.0;
  for (Index c = 0; c < mesh.n_cells(); ++c) {
    double sum = 0.0;
    for (Index f : mesh.cell_faces(c))
      sum += (mesh.face_owner(f) == c ? 1.0 : -1.0) * swept[static_cast<std::size_t>(f)];
    const double change = mesh.cell_volume(c) - old_volumes[static_cast<std::size_t>(c)];
    worst = std::max(worst, std::abs(sum - change) / old_volumes[static_cast<std::size_t>(c)]);
  }
  return worst;
}

Mesh wavy_box_3d() {
  return Mesh::from_elements(structured_block("b", 6, 5, 4, [](int i, int j, int k) {
    return Vec3(0.2 * i + 0.02 * std::sin(j + k), 0.25 * j + 0.03 * std::cos(1.7 * i),
                0.3 * k + 0.01 * i * j);
  }));
}

}  // namespace

TEST(Motion, DeformationSatisfiesTheDiscreteGclToRoundOff) {
  Mesh m = wavy_box_3d();  // warped (non-planar) faces
  const std::vector<Vec3> ref = m.points();
  const Deformation bend = [](const Vec3& x, double t) {
    return Vec3(0.05 * std::sin(3 * x.y() + t), 0.04 * x.x() * x.z() * t, 0.03 * std::cos(2 * x.x()) * t);
  };
  for (double t : {0.5, 1.0, 1.7}) {
    const auto next = moved_points(ref, RigidPose{}, bend, t);
    EXPECT_LT(gcl_error(m, next), 1e-12) << "t = " << t;
  }
}

TEST(Motion, RigidRotationSweepsNoNetVolumeAndKeepsEveryCellVolume) {
  Mesh m = wavy_box_3d();
  const std::vector<Vec3> ref = m.points();
  const std::vector<double> v0 = m.cell_volumes();
  PrescribedRigidMotion motion;
  motion.translation[0] = {0.0, 0.1, 2.0, 0.0, 0.3};
  motion.angle = {0.0, 0.6, 1.0, 0.2, 0.0};
  motion.axis = Vec3(1, 2, 3).normalized();
  motion.pivot = Vec3(0.5, 0.5, 0.5);
  for (double t : {0.1, 0.2, 0.35}) {
    const auto next = moved_points(ref, motion.pose(t));
    EXPECT_LT(gcl_error(m, next), 1e-12);
    for (Index c = 0; c < m.n_cells(); ++c)
      EXPECT_NEAR(m.cell_volume(c), v0[static_cast<std::size_t>(c)], 1e-14);
  }
}

TEST(Motion, TranslatedFaceSweepsAreaTimesNormalDistance) {
  Mesh m = Mesh::from_elements(structured_block("c", 2, 2, 2, [](int i, int j, int k) {
    return Vec3(2.0 * i, 3.0 * j, 1.0 * k);
  }));
  const Vec3 shift(0.1, -0.2, 0.7);
  std::vector<Vec3> next = m.points();
  for (auto& x : next) x += shift;
  const auto swept = face_swept_volumes(m, m.points(), next);
  for (Index f = 0; f < m.n_faces(); ++f)
    EXPECT_NEAR(swept[static_cast<std::size_t>(f)], m.face_area_vector(f).dot(shift), 1e-14);
}

TEST(Motion, TwoDimensionalDeformationSatisfiesTheGcl) {
  Mesh m = Mesh::from_elements(structured_block("o", 17, 5, 1, [](int i, int j, int) {
    const double a = 0.3 * i, r = 1.0 + 0.25 * j;
    return Vec3(r * std::cos(a), r * std::sin(a), 0.0);
  }));
  const std::vector<Vec3> ref = m.points();
  const Deformation pulse = [](const Vec3& x, double t) {
    return Vec3(0.1 * x.x() * t, -0.05 * x.y() * x.x() * t, 0.0);
  };
  EXPECT_LT(gcl_error(m, moved_points(ref, RigidPose{}, pulse, 1.0)), 1e-12);
}

TEST(Motion, PoseInverseRecoversTheReferencePoint) {
  PrescribedRigidMotion motion;
  motion.translation[1] = {0.2, 0.5, 1.0, 0.0, 0.0};
  motion.angle = {0.1, 0.4, 0.5, 0.0, 0.0};
  motion.pivot = Vec3(1, 0, 0);
  const RigidPose p = motion.pose(0.3);
  const Vec3 x(0.3, -0.7, 0.2);
  EXPECT_LT((p.inverse(p.apply(x)) - x).norm(), 1e-15);
  EXPECT_TRUE(PrescribedRigidMotion{}.is_static());
  EXPECT_FALSE(motion.is_static());
}

TEST(Motion, RigidGeometryMapEqualsRecomputedGeometry) {
  Mesh m = wavy_box_3d();
  const std::vector<Vec3> ref = m.points();
  PrescribedRigidMotion motion;
  motion.translation[2] = {0.1, 0.2, 1.0, 0.0, 0.0};
  motion.angle = {0.2, 0.5, 1.0, 0.0, 0.0};
  motion.axis = Vec3(1, -1, 2).normalized();
  const RigidPose pose = motion.pose(0.3);
  Mesh mapped = m, recomputed = m;
  mapped.move_points_rigidly(moved_points(ref, pose), pose.rotation, pose.pivot + pose.translation - pose.rotation * pose.pivot);
  recomputed.move_points(moved_points(ref, pose));
  for (Index c = 0; c < m.n_cells(); ++c) {
    EXPECT_LT((mapped.cell_centroid(c) - recomputed.cell_centroid(c)).norm(), 1e-13);
    EXPECT_NEAR(mapped.cell_volume(c), recomputed.cell_volume(c), 1e-14);
  }
  for (Index f = 0; f < m.n_faces(); ++f) {
    EXPECT_LT((mapped.face_centroid(f) - recomputed.face_centroid(f)).norm(), 1e-13);
    EXPECT_LT((mapped.face_area_vector(f) - recomputed.face_area_vector(f)).norm(), 1e-13);
  }
}

TEST(Motion, InvertingMotionIsRefusedAndTheMeshIsUnchanged) {
  Mesh m = wavy_box_3d();
  const std::vector<Vec3> before = m.points();
  const std::vector<double> volumes = m.cell_volumes();
  std::vector<Vec3> folded = before;
  for (auto& x : folded) x.x() = -x.x() * x.x();  // folds the cells with x < 0.5 over
  try {
    m.move_points(folded);
    FAIL() << "expected MeshError";
  } catch (const flapsim::MeshError& e) {
    EXPECT_NE(std::string(e.what()).find("inverted"), std::string::npos) << e.what();
  }
  EXPECT_EQ(m.points(), before);
  for (Index c = 0; c < m.n_cells(); ++c) EXPECT_EQ(m.cell_volume(c), volumes[static_cast<std::size_t>(c)]);
}
