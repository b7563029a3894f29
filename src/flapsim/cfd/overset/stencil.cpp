#include "flapsim/cfd/overset/stencil.hpp"

#include <cassert>
#include <cmath>

#include <Eigen/Dense>
#include <Eigen/Cholesky>

namespace flapsim::cfd::overset {

namespace {

// Returns true when a donor sits on the receiver (all weight on it: exact for any field).
bool inverse_distance(const Vec3& x, std::span<const Vec3> donors, std::span<double> w) {
  // A donor at the receiver's centroid takes the whole weight (the limit of d^-1).
  double sum = 0.0;
  double scale = 0.0;
  for (std::size_t k = 0; k < donors.size(); ++k) {
    w[k] = (donors[k] - x).norm();
    scale = std::max(scale, w[k]);
  }
  for (std::size_t k = 0; k < donors.size(); ++k) {
    if (w[k] <= 1e-12 * scale) {
      std::fill(w.begin(), w.end(), 0.0);
      w[k] = 1.0;
      return true;
    }
    w[k] = 1.0 / w[k];
    sum += w[k];
  }
  for (double& v : w) v /= sum;
  return false;
}

}  // namespace

bool stencil_weights(InterpolationScheme scheme, int dimension, const Vec3& x,
                     std::span<const Vec3> donors, std::span<double> weights) {
  assert(weights.size() == donors.size() && !donors.empty());
  if (inverse_distance(x, donors, weights) || scheme == InterpolationScheme::inverse_distance)
    return true;
  const std::size_t n = donors.size();
  const int m = dimension + 1;
  if (n < static_cast<std::size_t>(m)) return false;
  // Lagrange solution of the constrained minimum: w_k = omega_k c_k^T G^-1 e1 with
  // c_k = [1, (x_k - x)/h], G = sum omega_k c_k c_k^T (4 x 4 at most: no allocation).
  // Offsets are scaled by the stencil size h so that G is well conditioned.
  double h = 0.0;  // the largest donor distance: 1 / (smallest inverse-distance weight)
  for (const auto& d : donors) h = std::max(h, (d - x).squaredNorm());
  h = std::sqrt(h);
  if (h == 0.0) return false;
  Eigen::Matrix4d g = Eigen::Matrix4d::Zero();
  auto column = [&](std::size_t k) {
    Eigen::Vector4d c;
    c << 1.0, (donors[k] - x) / h;
    if (dimension == 2) c(3) = 0.0;
    return c;
  };
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector4d c = column(k);
    g.noalias() += weights[k] * c * c.transpose();
  }
  if (dimension == 2) g(3, 3) = 1.0;  // unused row
  // G is symmetric positive semi-definite and scaled to O(1): a robust LDL^T solves G y = e1,
  // and a vanishing pivot means donors on a line (2D) or in a plane (3D).
  const Eigen::LDLT<Eigen::Matrix4d> ldlt(g);
  const Eigen::Vector4d pivots = ldlt.vectorD();
  if (ldlt.info() != Eigen::Success || !(pivots.minCoeff() > 1e-12 * pivots.maxCoeff())) return false;
  const Eigen::Vector4d y = ldlt.solve(Eigen::Vector4d::UnitX());
  for (std::size_t k = 0; k < n; ++k) weights[k] *= column(k).dot(y);
  return true;
}

}  // namespace flapsim::cfd::overset
