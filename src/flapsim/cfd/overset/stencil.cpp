#include "flapsim/cfd/overset/stencil.hpp"

#include <cassert>
#include <cmath>

#include <Eigen/Dense>

namespace flapsim::cfd::overset {

namespace {

void inverse_distance(const Vec3& x, std::span<const Vec3> donors, std::span<double> w) {
  // A donor at the receiver's centroid takes the whole weight (the limit of d^-1).
  double sum = 0.0;
  double scale = 0.0;
  for (const auto& d : donors) scale = std::max(scale, (d - x).norm());
  for (std::size_t k = 0; k < donors.size(); ++k) {
    const double dist = (donors[k] - x).norm();
    if (dist <= 1e-12 * scale) {
      std::fill(w.begin(), w.end(), 0.0);
      w[k] = 1.0;
      return;
    }
    w[k] = 1.0 / dist;
    sum += w[k];
  }
  for (double& v : w) v /= sum;
}

}  // namespace

bool stencil_weights(InterpolationScheme scheme, int dimension, const Vec3& x,
                     std::span<const Vec3> donors, std::span<double> weights) {
  assert(weights.size() == donors.size() && !donors.empty());
  inverse_distance(x, donors, weights);
  if (scheme == InterpolationScheme::inverse_distance) return true;
  const int n = static_cast<int>(donors.size());
  const int m = dimension + 1;
  if (n < m) return false;
  // Lagrange solution of the constrained minimum: w = W C^T (C W C^T)^-1 e1, with C's rows
  // [1 ... 1] and the donor offsets, W = diag(inverse-distance weights). Offsets are scaled by
  // the stencil size so the small system is well conditioned.
  double h = 0.0;
  for (const auto& d : donors) h = std::max(h, (d - x).norm());
  if (h == 0.0) return false;
  Eigen::MatrixXd c(m, n);
  for (int k = 0; k < n; ++k) {
    c(0, k) = 1.0;
    for (int i = 0; i < dimension; ++i) c(i + 1, k) = (donors[static_cast<std::size_t>(k)][i] - x[i]) / h;
  }
  const Eigen::Map<const Eigen::VectorXd> w_idw(weights.data(), n);
  const Eigen::VectorXd omega = w_idw;
  const Eigen::MatrixXd g = c * omega.asDiagonal() * c.transpose();
  Eigen::FullPivLU<Eigen::MatrixXd> lu(g);
  lu.setThreshold(1e-10);
  if (lu.rank() < m) return false;  // donors on a line (2D) or plane (3D)
  Eigen::VectorXd e = Eigen::VectorXd::Zero(m);
  e(0) = 1.0;
  const Eigen::VectorXd w = omega.asDiagonal() * (c.transpose() * lu.solve(e));
  for (int k = 0; k < n; ++k) weights[static_cast<std::size_t>(k)] = w(k);
  return true;
}

}  // namespace flapsim::cfd::overset
