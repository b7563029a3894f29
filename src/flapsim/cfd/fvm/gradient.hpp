#pragma once
/// @file
/// Cell gradients of cell-centred fields: Gauss's theorem (Eq. 4.7) with the face values of
/// Eq. (4.16) or (4.17), and weighted least squares; the face interpolation itself; a
/// Barth-Jespersen limiter for the bounded convection scheme.
#include <span>
#include <vector>

#include "flapsim/cfd/fvm/fv_geometry.hpp"

namespace flapsim::cfd::fvm {

/// Value of a field at interior face f. high_order: Eq. (4.17), the distance weight along the
/// centroid line plus the gradient (interpolated to e') times r_e'e; else the midpoint mean of
/// Eq. (4.16).
inline double face_value(const FvGeometry& g, Index f, double phi_p, double phi_n,
                         const Vec3& grad_p, const Vec3& grad_n, bool high_order) {
  if (!high_order) return 0.5 * (phi_p + phi_n);
  const double lam = g.lambda[f];
  return (1.0 - lam) * phi_p + lam * phi_n +
         ((1.0 - lam) * grad_p + lam * grad_n).dot(g.r_e_prime_e[f]);
}

/// Eq. (4.7): grad phi_c = sum_j phi_j S_j / V_c. Interior face values from face_value() with
/// `previous` as the gradients of the correction term; `boundary` holds phi on the boundary
/// faces (index f - n_internal_faces). `faces`, `cells`: the interior faces to sum over and the
/// cells to compute (a parallel run's rank: those of its own cells, whose gradients are then
/// exact and the others' not); empty: all.
void gauss_gradient(const mesh::Mesh& mesh, const FvGeometry& g, std::span<const double> phi,
                    std::span<const double> boundary, std::span<const Vec3> previous,
                    bool high_order, std::vector<Vec3>& gradient, std::span<const Index> faces = {},
                    std::span<const Index> cells = {});

/// Least squares over the face neighbours and boundary faces, weights 1/|d|^2: exact for linear
/// fields on any mesh.
void least_squares_gradient(const mesh::Mesh& mesh, const FvGeometry& g,
                            std::span<const double> phi, std::span<const double> boundary,
                            std::vector<Vec3>& gradient, std::span<const Index> faces = {},
                            std::span<const Index> cells = {});

/// Scales each cell's gradient so that the reconstruction at its face centroids stays within the
/// range of the cell and its neighbours (Barth & Jespersen 1989): the linear-upwind scheme stays
/// bounded.
void limit_gradient(const mesh::Mesh& mesh, std::span<const double> phi,
                    std::span<const double> boundary, std::vector<Vec3>& gradient,
                    std::span<const Index> faces = {}, std::span<const Index> cells = {});

}  // namespace flapsim::cfd::fvm
