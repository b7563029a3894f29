#pragma once
/// @file
/// Interpolation weights of a fringe cell from its donors (spec/cfd.md §2, "host, donor,
/// stencil"): the dissertation's first-order inverse-distance weights, and a linear variant.

#include <span>

#include "flapsim/cfd/mesh/element_block.hpp"

namespace flapsim::cfd::overset {

using mesh::Vec3;

/// How donor values are combined at a receiver.
enum class InterpolationScheme {
  inverse_distance,  ///< w_k = d_k^-1 / sum d_l^-1 (spec/cfd.md §2, reconstructed form)
  linear,            ///< exact for linear fields: min sum w_k^2 / w_idw_k s.t. sum w_k = 1,
                     ///< sum w_k (x_k - x) = 0 (a least-squares fit through the donors)
};

/// Fills `weights` (one per donor) for a receiver at x. The linear scheme needs dimension + 1
/// donors not on one line/plane; without them it falls back to inverse distance and returns
/// false. Weights always sum to 1.
bool stencil_weights(InterpolationScheme scheme, int dimension, const Vec3& x,
                     std::span<const Vec3> donors, std::span<double> weights);

}  // namespace flapsim::cfd::overset
