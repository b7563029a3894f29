#pragma once
/// @file
/// Per-face metrics of the finite-volume operators, derived from the mesh geometry and rebuilt
/// whenever the mesh moves: the centroid-line weight and offset of Eq. (4.17), the normal
/// distance of Eq. (4.6) and the tangential offsets of its non-orthogonal correction, and the
/// least-squares gradient matrices.
#include <vector>

#include <Eigen/Dense>

#include "flapsim/cfd/mesh/mesh.hpp"

namespace flapsim::cfd::fvm {

using mesh::Index;
using mesh::Vec3;
using Mat3 = Eigen::Matrix3d;

/// Metrics of every face. For interior faces P = owner, N = neighbour, d = x_N - x_P; for
/// boundary faces N is the face centroid e (d = x_e - x_P).
struct FvGeometry {
  std::vector<Vec3> normal;      ///< unit normal n, out of the owner
  std::vector<double> area;      ///< A
  std::vector<double> d_dot_n;   ///< d . n (> 0 for a valid mesh)
  std::vector<double> lambda;    ///< Eq. (4.17) weight of N: (x_e - x_P).d / d.d (boundary: 1)
  std::vector<Vec3> r_e_prime_e;  ///< Eq. (4.17) x_e - (x_P + lambda d) (boundary: 0)
  std::vector<Vec3> t_owner;      ///< Eq. (4.6) r_P' - r_P: tangential part of x_e - x_P
  std::vector<Vec3> t_neighbour;  ///< Eq. (4.6) r_N' - r_N (interior faces)
  std::vector<Mat3> lsq_inverse;  ///< per cell: (sum w d d^T)^-1 of the least-squares gradient
  int dimension = 3;
  Index skewness_limited_faces = 0;  ///< faces whose r_e'e the limit below scaled down
  double worst_non_orthogonality = 0;  ///< largest angle between d and n over all faces [rad]

  /// Computes every metric; throws MeshError naming the face if d . n <= 0 (a cell centroid
  /// on the wrong side of its face).
  ///
  /// `skewness_limit` bounds the skewness corrections of Eq. (4.17). The face values there use
  /// the previous iteration's gradients, and the Gauss gradient built from them feeds back into
  /// itself with the gain sum_f A_f |r_e'e| (|1 - lambda| + |lambda|) / V per cell. On skewed
  /// cells (gmsh's tetrahedra, pyramids: above 1) that lagged iteration grows instead of
  /// converging and SIMPLE diverges with it. Where a cell's gain exceeds the limit, its faces'
  /// r_e'e are scaled down to meet it (the smaller factor of a face's two cells); cells below
  /// it, and regular or mildly skewed meshes, keep the exact (4.17). Infinity: no limit.
  /// The same into `g`, whose storage is reused (a moving grid's every step: no allocation).
  static void rebuild(const mesh::Mesh& mesh, double skewness_limit, FvGeometry& g);
  static FvGeometry build(const mesh::Mesh& mesh, double skewness_limit);
  /// Without a skewness limit.
  static FvGeometry build(const mesh::Mesh& mesh);
};

/// Largest |r_e'e| / |d| over the interior faces: how far face centroids are from the centroid
/// lines (0 on a regular grid).
double max_skewness(const mesh::Mesh& mesh, const FvGeometry& geometry);

}  // namespace flapsim::cfd::fvm
