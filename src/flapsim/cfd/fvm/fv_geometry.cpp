#include "flapsim/cfd/fvm/fv_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "flapsim/core/error.hpp"

namespace flapsim::cfd::fvm {

FvGeometry FvGeometry::build(const mesh::Mesh& m) {
  return build(m, std::numeric_limits<double>::infinity());
}

FvGeometry FvGeometry::build(const mesh::Mesh& m, double skewness_limit) {
  FvGeometry g;
  rebuild(m, skewness_limit, g);
  return g;
}

void FvGeometry::rebuild(const mesh::Mesh& m, double skewness_limit, FvGeometry& g) {
  g.dimension = m.dimension();
  g.skewness_limited_faces = 0;
  const Index nf = m.n_faces();
  const Index nc = m.n_cells();
  g.normal.resize(nf);
  g.area.resize(nf);
  g.d_dot_n.resize(nf);
  g.lambda.resize(nf);
  g.r_e_prime_e.assign(nf, Vec3::Zero());
  g.t_owner.resize(nf);
  g.t_neighbour.assign(nf, Vec3::Zero());
  // The least-squares normal matrices are summed in lsq_inverse and inverted in place below.
  std::vector<Mat3>& lsq = g.lsq_inverse;
  lsq.assign(static_cast<std::size_t>(nc), Mat3::Zero());
  double worst_cos = 1.0;
  for (Index f = 0; f < nf; ++f) {
    const Vec3& s = m.face_area_vector(f);
    const double a = s.norm();
    const Vec3 n = s / a;
    const Index p = m.face_owner(f);
    const Vec3& xp = m.cell_centroid(p);
    const Vec3& xe = m.face_centroid(f);
    const Index nb = m.face_neighbour(f);
    const Vec3 xn = nb >= 0 ? m.cell_centroid(nb) : xe;
    const Vec3 d = xn - xp;
    const double dn = d.dot(n);
    if (!(dn > 1e-12 * d.norm()))
      throw MeshError(fmt::format("mesh '{}': face {} has d.n = {:.3g} (cell centroid {} is not "
                                  "behind the face)", m.name(), f, dn, p));
    g.normal[f] = n;
    g.area[f] = a;
    g.d_dot_n[f] = dn;
    worst_cos = std::min(worst_cos, dn / d.norm());  // one acos at the end, not one per face
    const Vec3 r1 = xe - xp;
    g.t_owner[f] = r1 - r1.dot(n) * n;
    const double w = 1.0 / d.squaredNorm();
    lsq[p] += w * d * d.transpose();
    if (nb >= 0) {
      const double lam = r1.dot(d) / d.squaredNorm();
      g.lambda[f] = lam;
      g.r_e_prime_e[f] = xe - (xp + lam * d);
      const Vec3 r2 = xe - xn;
      g.t_neighbour[f] = r2 - r2.dot(n) * n;
      lsq[nb] += w * d * d.transpose();
    } else {
      g.lambda[f] = 1.0;
    }
  }
  g.worst_non_orthogonality = std::acos(std::clamp(worst_cos, -1.0, 1.0));
  if (std::isfinite(skewness_limit)) {
    // Gain of each cell's lagged-gradient iteration, then the scale its faces need.
    std::vector<double> gain(static_cast<std::size_t>(nc), 0.0);
    for (Index f = 0; f < m.n_internal_faces(); ++f) {
      const double lam = g.lambda[f];
      const double w = g.area[f] * g.r_e_prime_e[f].norm() * (std::abs(1.0 - lam) + std::abs(lam));
      gain[m.face_owner(f)] += w;
      gain[m.face_neighbour(f)] += w;
    }
    for (Index c = 0; c < nc; ++c) gain[c] /= m.cell_volume(c);
    for (Index f = 0; f < m.n_internal_faces(); ++f) {
      const double worst = std::max(gain[m.face_owner(f)], gain[m.face_neighbour(f)]);
      if (worst <= skewness_limit) continue;
      g.r_e_prime_e[f] *= skewness_limit / worst;
      ++g.skewness_limited_faces;
    }
  }
  for (Index c = 0; c < nc; ++c) {
    Mat3 a = lsq[c];
    // A 2D mesh has no extent in z: the identity there keeps the matrix invertible and the
    // z-derivative zero.
    if (g.dimension == 2) a(2, 2) = 1.0;
    g.lsq_inverse[c] = a.inverse();
  }
}

double max_skewness(const mesh::Mesh& m, const FvGeometry& g) {
  double worst = 0.0;
  for (Index f = 0; f < m.n_internal_faces(); ++f) {
    const double d = (m.cell_centroid(m.face_neighbour(f)) - m.cell_centroid(m.face_owner(f))).norm();
    worst = std::max(worst, g.r_e_prime_e[f].norm() / d);
  }
  return worst;
}

}  // namespace flapsim::cfd::fvm
