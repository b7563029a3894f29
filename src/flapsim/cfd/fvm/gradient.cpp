#include "flapsim/cfd/fvm/gradient.hpp"

#include <algorithm>
#include <limits>

namespace flapsim::cfd::fvm {

namespace {

// Calls f for the interior faces in `faces`, or for all of them.
template <class F>
void for_interior_faces(const mesh::Mesh& m, std::span<const Index> faces, F&& f) {
  if (faces.empty())
    for (Index i = 0; i < m.n_internal_faces(); ++i) f(i);
  else
    for (const Index i : faces) f(i);
}

// Calls f for the cells in `cells`, or for all of them.
template <class F>
void for_cells(const mesh::Mesh& m, std::span<const Index> cells, F&& f) {
  if (cells.empty())
    for (Index c = 0; c < m.n_cells(); ++c) f(c);
  else
    for (const Index c : cells) f(c);
}

}  // namespace

void gauss_gradient(const mesh::Mesh& m, const FvGeometry& g, std::span<const double> phi,
                    std::span<const double> boundary, std::span<const Vec3> previous,
                    bool high_order, std::vector<Vec3>& gradient, std::span<const Index> faces,
                    std::span<const Index> cells) {
  const Index nc = m.n_cells();
  const Index ni = m.n_internal_faces();
  // A subset of cells: only theirs are zeroed and exact (the faces reach others, whose values
  // are then left partial for the caller to replace).
  if (cells.empty() || static_cast<Index>(gradient.size()) != nc)
    gradient.assign(static_cast<std::size_t>(nc), Vec3::Zero());
  else
    for (const Index c : cells) gradient[c].setZero();
  for_interior_faces(m, faces, [&](Index f) {
    const Index p = m.face_owner(f);
    const Index n = m.face_neighbour(f);
    const double phi_f = face_value(g, f, phi[p], phi[n], previous[p], previous[n], high_order);
    const Vec3 flux = phi_f * m.face_area_vector(f);
    gradient[p] += flux;
    gradient[n] -= flux;
  });
  for (Index f = ni; f < m.n_faces(); ++f)
    gradient[m.face_owner(f)] += boundary[f - ni] * m.face_area_vector(f);
  for_cells(m, cells, [&](Index c) { gradient[c] /= m.cell_volume(c); });
}

void least_squares_gradient(const mesh::Mesh& m, const FvGeometry& g, std::span<const double> phi,
                            std::span<const double> boundary, std::vector<Vec3>& gradient,
                            std::span<const Index> faces, std::span<const Index> cells) {
  const Index nc = m.n_cells();
  const Index ni = m.n_internal_faces();
  std::vector<Vec3> rhs(static_cast<std::size_t>(nc), Vec3::Zero());
  for_interior_faces(m, faces, [&](Index f) {
    const Index p = m.face_owner(f);
    const Index n = m.face_neighbour(f);
    const Vec3 d = m.cell_centroid(n) - m.cell_centroid(p);
    const Vec3 r = d * ((phi[n] - phi[p]) / d.squaredNorm());
    rhs[p] += r;
    rhs[n] += r;  // (-d)(phi_p - phi_n) = d (phi_n - phi_p)
  });
  for (Index f = ni; f < m.n_faces(); ++f) {
    const Index p = m.face_owner(f);
    const Vec3 d = m.face_centroid(f) - m.cell_centroid(p);
    rhs[p] += d * ((boundary[f - ni] - phi[p]) / d.squaredNorm());
  }
  gradient.resize(static_cast<std::size_t>(nc));
  for_cells(m, cells, [&](Index c) { gradient[c] = g.lsq_inverse[c] * rhs[c]; });
}

void limit_gradient(const mesh::Mesh& m, std::span<const double> phi,
                    std::span<const double> boundary, std::vector<Vec3>& gradient,
                    std::span<const Index> faces, std::span<const Index> cells) {
  const Index nc = m.n_cells();
  const Index ni = m.n_internal_faces();
  std::vector<double> lo(phi.begin(), phi.end()), hi(phi.begin(), phi.end());
  for_interior_faces(m, faces, [&](Index f) {
    const Index p = m.face_owner(f);
    const Index n = m.face_neighbour(f);
    lo[p] = std::min(lo[p], phi[n]);
    hi[p] = std::max(hi[p], phi[n]);
    lo[n] = std::min(lo[n], phi[p]);
    hi[n] = std::max(hi[n], phi[p]);
  });
  for (Index f = ni; f < m.n_faces(); ++f) {
    const Index p = m.face_owner(f);
    lo[p] = std::min(lo[p], boundary[f - ni]);
    hi[p] = std::max(hi[p], boundary[f - ni]);
  }
  std::vector<double> psi(static_cast<std::size_t>(nc), 1.0);
  auto limit = [&](Index c, const Vec3& xf) {
    const double delta = gradient[c].dot(xf - m.cell_centroid(c));
    const double tiny = 1e-300;
    double r = 1.0;
    if (delta > tiny) r = (hi[c] - phi[c]) / delta;
    else if (delta < -tiny) r = (lo[c] - phi[c]) / delta;
    psi[c] = std::min(psi[c], std::min(1.0, r));
  };
  for_interior_faces(m, faces, [&](Index f) {
    limit(m.face_owner(f), m.face_centroid(f));
    limit(m.face_neighbour(f), m.face_centroid(f));
  });
  for (Index f = ni; f < m.n_faces(); ++f) limit(m.face_owner(f), m.face_centroid(f));
  for_cells(m, cells, [&](Index c) { gradient[c] *= psi[c]; });
}

}  // namespace flapsim::cfd::fvm
