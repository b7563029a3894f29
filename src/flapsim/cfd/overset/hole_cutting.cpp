#include "flapsim/cfd/overset/hole_cutting.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "flapsim/core/error.hpp"

namespace flapsim::cfd::overset {

HoleCutMethod parse_hole_cut_method(const std::string& text, const std::string& key) {
  if (text == "distance") return HoleCutMethod::distance;
  if (text == "box-pruned") return HoleCutMethod::box_pruned;
  if (text == "search") return HoleCutMethod::search;
  throw ConfigError(fmt::format("{}: unknown hole-cutting method '{}' (distance, box-pruned, "
                                "search)", key, text));
}

std::string hole_cut_method_name(HoleCutMethod m) {
  switch (m) {
    case HoleCutMethod::distance: return "distance";
    case HoleCutMethod::box_pruned: return "box-pruned";
    case HoleCutMethod::search: return "search";
  }
  return "unknown";
}

namespace {

Index outer_patch_of(const Mesh& child, const CutSpec& spec) {
  const Index p = child.find_patch(spec.outer_patch);
  if (p < 0 || child.patches()[static_cast<std::size_t>(p)].size == 0)
    throw MeshError(fmt::format("block '{}' has no outer boundary patch '{}' to cut with",
                                child.name(), spec.outer_patch));
  return p;
}

std::string where(const Vec3& x) { return fmt::format("({:.6g}, {:.6g}, {:.6g})", x.x(), x.y(), x.z()); }

double face_size(const Mesh& m, Index f) {
  return m.dimension() == 2 ? m.face_area(f) : std::sqrt(m.face_area(f));
}

/// Points on face f of the child, n per edge length (n >= 2), for a coarse b_out (§5.5, last
/// paragraph: auxiliary points between face centroids).
void face_samples(const Mesh& m, Index f, int n, std::vector<Vec3>& out) {
  const auto nodes = m.face_nodes(f);
  const auto& x = m.points();
  if (m.dimension() == 2) {
    for (int i = 0; i < n; ++i) {
      const double t = (i + 0.5) / n;
      out.push_back((1.0 - t) * x[nodes[0]] + t * x[nodes[1]]);
    }
    return;
  }
  Vec3 centre = Vec3::Zero();
  for (Index v : nodes) centre += x[v];
  centre /= static_cast<double>(nodes.size());
  for (std::size_t e = 0; e < nodes.size(); ++e) {
    const Vec3& p = x[nodes[e]];
    const Vec3& q = x[nodes[(e + 1) % nodes.size()]];
    for (int i = 0; i < n; ++i)
      for (int j = 0; i + j < n; ++j) {
        const double a = (i + 1.0 / 3.0) / n, b = (j + 1.0 / 3.0) / n;
        out.push_back(centre + a * (p - centre) + b * (q - centre));
      }
  }
}

std::vector<Index> cut_by_distance(const Mesh& parent, const Mesh& child, Index outer,
                                   const CutSpec& spec, bool box_pruned) {
  const Patch& patch = child.patches()[static_cast<std::size_t>(outer)];
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (Index f = patch.start; f < patch.start + patch.size; ++f)
    for (Index v : child.face_nodes(f)) {
      lo = lo.cwiseMin(child.points()[v]);
      hi = hi.cwiseMax(child.points()[v]);
    }
  std::vector<Index> hidden;
  for (Index c = 0; c < parent.n_cells(); ++c) {
    const Vec3& x = parent.cell_centroid(c);
    if (box_pruned && ((x.array() < lo.array()).any() || (x.array() > hi.array()).any())) continue;
    if (depth_inside(child, outer, x) >= spec.transition_width) hidden.push_back(c);
  }
  return hidden;
}

CutResult cut_by_search(const Mesh& parent, const CellLocator& locator, const Mesh& child,
                        Index outer, const CutSpec& spec, const std::vector<Index>& previous) {
  const Patch& patch = child.patches()[static_cast<std::size_t>(outer)];
  CutResult r;
  r.point_hosts.reserve(static_cast<std::size_t>(patch.size));
  r.point_faces.reserve(static_cast<std::size_t>(patch.size));
  // Steps 1-2: push each b_out face centroid inward by d0 and find its host, walking from the
  // previous face's host (consecutive faces of a patch are neighbours) or last step's host.
  std::vector<char> red(static_cast<std::size_t>(parent.n_cells()), 0);
  Index start = -1;
  std::vector<Vec3> samples;
  auto locate = [&](const Vec3& p, Index f, Index from) {
    const Index host = locator.locate(p, from);
    if (host < 0)
      throw MeshError(fmt::format("hole cutting: block '{}' reaches outside block '{}': point "
                                  "{} of its outer boundary '{}' (pushed in by d0 = {:.4g} m) "
                                  "has no host (topology of Fig. 4.7d is not supported)",
                                  child.name(), parent.name(), where(p), spec.outer_patch,
                                  spec.transition_width));
    red[static_cast<std::size_t>(host)] = 1;
    r.point_hosts.push_back(host);
    r.point_faces.push_back(f);
    return host;
  };
  std::size_t k = 0;
  for (Index f = patch.start; f < patch.start + patch.size; ++f) {
    const Vec3 n = child.face_area_vector(f).normalized();
    const Vec3 shift = -spec.transition_width * n;
    const Index from = k < previous.size() ? previous[k] : start;
    start = locate(child.face_centroid(f) + shift, f, from);
    ++k;
    int subdivisions = spec.auxiliary_points;
    const double fs2 = 2.0 * face_size(child, f);
    if (subdivisions < 0 && (parent.dimension() == 2 ? fs2 * fs2 : fs2 * fs2 * fs2) <= parent.cell_volume(start)) {
      subdivisions = 0;  // b_out finer than half the parent here: centroids suffice
    } else if (subdivisions < 0) {
      const double h_parent = std::pow(parent.cell_volume(start), 1.0 / parent.dimension());
      // Samples at most half a parent cell apart: centroids a parent cell apart can straddle a
      // parent cell and leave a face-connected gap in the red layer.
      subdivisions = static_cast<int>(std::ceil(fs2 / h_parent));
      if (subdivisions > 16) subdivisions = 16;
    }
    if (subdivisions >= 2) {
      samples.clear();
      face_samples(child, f, subdivisions, samples);
      for (const Vec3& p : samples) {
        const Index from2 = k < previous.size() ? previous[k] : start;
        locate(p + shift, f, from2);
        ++k;
      }
    }
  }
  r.points = static_cast<long>(r.point_hosts.size());

  // Step 4: a seed inside the red layer — next to the wall if the block has one (Fig. 4.8e),
  // else the host of the block's centroid.
  Index seed = -1;
  const Index wall = spec.wall_patch.empty() ? -1 : child.find_patch(spec.wall_patch);
  if (!spec.wall_patch.empty() && wall < 0)
    throw MeshError(fmt::format("block '{}' has no wall patch '{}'", child.name(), spec.wall_patch));
  if (wall >= 0) {
    // Candidates just across the wall, into the body, spread over the wall: the first whose
    // host is not red and that lies deeper than d0 plus a parent cell inside b_out is the seed
    // (near a spot where the wall comes within d0 of b_out, a point past the wall can lie
    // outside b_h). One depth evaluation costs a pass over b_out, so candidates are lazy.
    const Patch& w = child.patches()[static_cast<std::size_t>(wall)];
    const Index n_candidates = std::min<Index>(w.size, 64);
    // Without such a candidate (a thin overlap), the deepest one beyond d0.
    Index fallback = -1;
    double fallback_depth = spec.transition_width;
    for (Index i = 0; i < n_candidates && seed < 0; ++i) {
      const Index f = w.start + static_cast<Index>((static_cast<long long>(i) * w.size) / n_candidates);
      const Vec3 p = child.face_centroid(f) + 1e-3 * face_size(child, f) * child.face_area_vector(f).normalized();
      const Index host = locator.locate(p, start);
      if (host < 0 || red[static_cast<std::size_t>(host)]) continue;
      const double h_host = std::pow(parent.cell_volume(host), 1.0 / parent.dimension());
      const double depth = depth_inside(child, outer, p);
      if (depth > spec.transition_width + h_host) seed = host;
      else if (depth > fallback_depth) {
        fallback = host;
        fallback_depth = depth;
      }
    }
    if (seed < 0) seed = fallback;
  } else {
    Vec3 centroid = Vec3::Zero();
    double volume = 0.0;
    for (Index c = 0; c < child.n_cells(); ++c) {
      centroid += child.cell_volume(c) * child.cell_centroid(c);
      volume += child.cell_volume(c);
    }
    centroid /= volume;
    const Index host = locator.locate(centroid, start);
    if (host >= 0 && !red[static_cast<std::size_t>(host)]) seed = host;
  }
  if (seed < 0)
    throw MeshError(fmt::format("hole cutting of block '{}' by block '{}': no seed cell inside "
                                "the red layer (the transition width d0 = {:.4g} m leaves no "
                                "parent cell between the pushed boundary and the {}); reduce "
                                "d0 or refine the parent", parent.name(), child.name(),
                                spec.transition_width, wall >= 0 ? "wall" : "block centroid"));
  r.seed = seed;

  // Steps 3 and 5: flood fill (the renumbering traversal of Table 4.1) not crossing red cells.
  std::vector<char>& state = red;  // 1 = red, 2 = hidden
  std::vector<Index> stack{seed};
  state[static_cast<std::size_t>(seed)] = 2;
  while (!stack.empty()) {
    const Index c = stack.back();
    stack.pop_back();
    r.hidden.push_back(c);
    const auto neighbours = parent.cell_neighbours(c);
    for (std::size_t k = 0; k < neighbours.size(); ++k) {
      const Index nb = neighbours[k];
      if (nb < 0) {
        const Index f = parent.cell_faces(c)[k];
        const Index p = parent.face_patch(f);
        throw MeshError(fmt::format(
            "hole cutting of block '{}' by block '{}' failed: the hidden region leaked to the "
            "boundary '{}' of '{}' at {} after {} cells — the red layer is not closed (b_out "
            "coarser than the parent: set auxiliary_points, or the seed is outside b_out)",
            parent.name(), child.name(), parent.patches()[static_cast<std::size_t>(p)].name,
            parent.name(), where(parent.face_centroid(f)), r.hidden.size()));
      }
      if (state[static_cast<std::size_t>(nb)] == 0) {
        state[static_cast<std::size_t>(nb)] = 2;
        stack.push_back(nb);
      }
    }
  }
  std::sort(r.hidden.begin(), r.hidden.end());
  return r;
}

}  // namespace

double depth_inside(const Mesh& child, Index outer_patch, const Vec3& x) {
  const Patch& patch = child.patches()[static_cast<std::size_t>(outer_patch)];
  double best = std::numeric_limits<double>::infinity();
  Index nearest = -1;
  for (Index f = patch.start; f < patch.start + patch.size; ++f) {
    const double d2 = (child.face_centroid(f) - x).squaredNorm();
    if (d2 < best) {
      best = d2;
      nearest = f;
    }
  }
  return child.face_area_vector(nearest).normalized().dot(child.face_centroid(nearest) - x);
}

CutResult cut_hole(HoleCutMethod method, const Mesh& parent, const CellLocator& parent_locator,
                   const Mesh& child, const CutSpec& spec, const std::vector<Index>& previous_hosts) {
  if (!(spec.transition_width >= 0.0) || !std::isfinite(spec.transition_width))
    throw ConfigError(fmt::format("block '{}': transition width d0 = {} must be >= 0",
                                  child.name(), spec.transition_width));
  const Index outer = outer_patch_of(child, spec);
  if (method == HoleCutMethod::search)
    return cut_by_search(parent, parent_locator, child, outer, spec, previous_hosts);
  CutResult r;
  r.hidden = cut_by_distance(parent, child, outer, spec, method == HoleCutMethod::box_pruned);
  return r;
}

}  // namespace flapsim::cfd::overset
