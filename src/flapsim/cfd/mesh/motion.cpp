#include "flapsim/cfd/mesh/motion.hpp"

#include <cmath>

#include <Eigen/Geometry>
#include <fmt/format.h>

#include "flapsim/core/constants.hpp"
#include "flapsim/core/error.hpp"

namespace flapsim::cfd::mesh {

double Harmonic::value(double t) const {
  return offset + amplitude * std::sin(2.0 * constants::pi * frequency * t + phase) + rate * t;
}

RigidPose PrescribedRigidMotion::pose(double t) const {
  RigidPose p;
  p.pivot = pivot;
  for (int i = 0; i < 3; ++i) p.translation[i] = translation[i].value(t);
  p.rotation = Eigen::AngleAxisd(angle.value(t), axis.normalized()).toRotationMatrix();
  return p;
}

bool PrescribedRigidMotion::is_static() const {
  auto still = [](const Harmonic& h) { return h.amplitude == 0.0 && h.rate == 0.0; };
  return still(translation[0]) && still(translation[1]) && still(translation[2]) && still(angle);
}

std::vector<Vec3> moved_points(std::span<const Vec3> reference, const RigidPose& pose,
                               const Deformation& deformation, double t) {
  std::vector<Vec3> x(reference.size());
  for (std::size_t i = 0; i < reference.size(); ++i)
    x[i] = pose.apply(deformation ? Vec3(reference[i] + deformation(reference[i], t)) : reference[i]);
  return x;
}

std::vector<double> face_swept_volumes(const Mesh& mesh, std::span<const Vec3> old_points,
                                       std::span<const Vec3> new_points) {
  if (old_points.size() != static_cast<std::size_t>(mesh.n_points()) ||
      new_points.size() != old_points.size())
    throw MeshError(fmt::format("mesh '{}': swept volumes need {} old and new points",
                                mesh.name(), mesh.n_points()));
  std::vector<double> swept(static_cast<std::size_t>(mesh.n_faces()));
  // A triangle whose vertices move linearly has an area vector quadratic in time and a linear
  // velocity field, so its swept volume  int_0^1 w_mean . A(t) dt  is Simpson's rule exactly.
  auto triangle = [](const Vec3& a0, const Vec3& b0, const Vec3& c0, const Vec3& a1,
                     const Vec3& b1, const Vec3& c1) {
    auto area = [](const Vec3& a, const Vec3& b, const Vec3& c) {
      return Vec3(0.5 * (b - a).cross(c - a));
    };
    const Vec3 w = ((a1 - a0) + (b1 - b0) + (c1 - c0)) / 3.0;
    const Vec3 mid = (area(a0, b0, c0) + 4.0 * area(0.5 * (a0 + a1), 0.5 * (b0 + b1), 0.5 * (c0 + c1)) +
                      area(a1, b1, c1)) / 6.0;
    return w.dot(mid);
  };
  for (Index f = 0; f < mesh.n_faces(); ++f) {
    const auto nodes = mesh.face_nodes(f);
    double v = 0.0;
    if (mesh.dimension() == 2) {
      // An edge's normal (dy, -dx) is linear in time: the midpoint rule is exact.
      const Vec3 a = 0.5 * (old_points[nodes[0]] + new_points[nodes[0]]);
      const Vec3 b = 0.5 * (old_points[nodes[1]] + new_points[nodes[1]]);
      const Vec3 w = 0.5 * ((new_points[nodes[0]] - old_points[nodes[0]]) +
                            (new_points[nodes[1]] - old_points[nodes[1]]));
      v = w.dot(Vec3(b.y() - a.y(), a.x() - b.x(), 0.0));
    } else if (nodes.size() == 3) {
      v = triangle(old_points[nodes[0]], old_points[nodes[1]], old_points[nodes[2]],
                   new_points[nodes[0]], new_points[nodes[1]], new_points[nodes[2]]);
    } else {
      Vec3 c0 = Vec3::Zero(), c1 = Vec3::Zero();
      for (Index n : nodes) {
        c0 += old_points[n];
        c1 += new_points[n];
      }
      c0 /= static_cast<double>(nodes.size());
      c1 /= static_cast<double>(nodes.size());
      for (std::size_t i = 0; i < nodes.size(); ++i) {
        const Index p = nodes[i], q = nodes[(i + 1) % nodes.size()];
        v += triangle(c0, old_points[p], old_points[q], c1, new_points[p], new_points[q]);
      }
    }
    swept[static_cast<std::size_t>(f)] = v;
  }
  return swept;
}

}  // namespace flapsim::cfd::mesh
