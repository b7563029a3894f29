#include "flapsim/cfd/generate/prism_layers.hpp"

#include <cmath>
#include <string>

#include <fmt/format.h>

#include "flapsim/core/error.hpp"

namespace flapsim::cfd::generate {

using mesh::Index;
using mesh::Vec3;

std::vector<double> geometric_layer_heights(double first, double growth, int count) {
  if (!(std::isfinite(first) && first > 0)) throw ConfigError("prism layers: first height must be positive");
  if (!(std::isfinite(growth) && growth >= 1)) throw ConfigError("prism layers: growth must be >= 1");
  if (count < 1 || count > 200) throw ConfigError("prism layers: count must be in [1, 200]");
  std::vector<double> h{0.0};
  double dh = first;
  for (int l = 0; l < count; ++l, dh *= growth) h.push_back(h.back() + dh);
  return h;
}

namespace {

// Area vector of a triangle or quad of `x` (a quad's from its diagonals).
template <std::size_t N>
Vec3 area_vector(const std::vector<Vec3>& x, const std::array<Index, N>& f, Index offset) {
  if constexpr (N == 3)
    return 0.5 * (x[f[1] + offset] - x[f[0] + offset]).cross(x[f[2] + offset] - x[f[0] + offset]);
  else
    return 0.5 * (x[f[2] + offset] - x[f[0] + offset]).cross(x[f[3] + offset] - x[f[1] + offset]);
}

template <std::size_t N>
void check_layers(const PrismLayers& out, const std::vector<Vec3>& wall,
                  const std::vector<std::array<Index, N>>& faces,
                  const std::vector<double>& heights) {
  for (int l = 1; l <= out.layers; ++l)
    for (const auto& f : faces) {
      const Index b = l * out.points_per_layer;
      if (area_vector(out.points, f, b).dot(area_vector(wall, f, 0)) > 0) continue;
      Vec3 c = Vec3::Zero();
      for (Index k : f) c += out.points[k + b] / static_cast<double>(N);
      throw MeshError(fmt::format(
          "prism layers: layer {} folds near ({:.4g}, {:.4g}, {:.4g}) at {:.4g} from the wall: "
          "layers thicker than the surface's concave radius there; use fewer or thinner layers",
          l, c.x(), c.y(), c.z(), heights[l]));
    }
}

}  // namespace

PrismLayers extrude_prism_layers(const std::vector<Vec3>& points, const std::vector<Vec3>& normals,
                                 const std::vector<std::array<Index, 3>>& triangles,
                                 const std::vector<std::array<Index, 4>>& quads,
                                 const std::vector<double>& heights) {
  if (normals.size() != points.size()) throw MeshError("prism layers: one normal per point expected");
  if (heights.size() < 2 || heights.front() != 0.0)
    throw MeshError("prism layers: heights must start at 0 and give at least one layer");
  PrismLayers out;
  out.points_per_layer = static_cast<Index>(points.size());
  out.layers = static_cast<int>(heights.size()) - 1;
  out.points.reserve(points.size() * heights.size());
  for (double h : heights)
    for (std::size_t i = 0; i < points.size(); ++i) out.points.push_back(points[i] + h * normals[i]);
  const Index n = out.points_per_layer;
  for (int l = 0; l < out.layers; ++l) {
    const Index b = l * n, t = b + n;
    for (const auto& f : triangles)
      out.prisms.push_back({f[0] + b, f[1] + b, f[2] + b, f[0] + t, f[1] + t, f[2] + t});
    for (const auto& f : quads)
      out.hexahedra.push_back(
          {f[0] + b, f[1] + b, f[2] + b, f[3] + b, f[0] + t, f[1] + t, f[2] + t, f[3] + t});
  }
  check_layers(out, points, triangles, heights);
  check_layers(out, points, quads, heights);
  return out;
}

}  // namespace flapsim::cfd::generate
