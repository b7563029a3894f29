#include "flapsim/cfd/generate/wing_surface.hpp"

#include <gmsh.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <unordered_map>
#include <string>

#include "flapsim/cfd/io/gmsh_session.hpp"
#include "flapsim/core/error.hpp"

namespace flapsim::cfd::generate {
namespace {

using mesh::Index;
using mesh::Vec3;
using Vec2 = Eigen::Vector2d;
constexpr double pi = std::numbers::pi;

void require(bool ok, const std::string& message) {
  if (!ok) throw ConfigError("wing_surface: " + message);
}

double cross2(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }
Vec2 outward(const Vec2& edge) { return Vec2(edge.y(), -edge.x()).normalized(); }  // ccw loop
double turn(const Vec2& a, const Vec2& b) { return std::atan2(cross2(a, b), a.dot(b)); }

// The planform outline in wing axes (x = -xi toward the LE, y = r), counter-clockwise seen from
// +z and finely sampled: root edge (TE to LE), LE outboard, tip edge, TE inboard. Cosine
// clustering in r resolves the zero-chord ends of the bio and elliptic shapes.
std::vector<Vec2> fine_outline(const aero::Planform& p) {
  constexpr int n = 2000, n_edge = 200;
  const double r0 = p.root_station(), R = p.span();
  std::vector<double> r(n + 1);
  for (int k = 0; k <= n; ++k) r[k] = r0 + (R - r0) * 0.5 * (1.0 - std::cos(pi * k / n));
  auto le = [&](double s) { return Vec2(-p.section(s).xi_le, s); };
  auto te = [&](double s) { return Vec2(-p.section(s).xi_te, s); };
  std::vector<Vec2> out;
  for (int k = 0; k < n_edge; ++k) out.push_back(te(r0) + (le(r0) - te(r0)) * k / double(n_edge));
  for (int k = 0; k <= n; ++k) out.push_back(le(r[k]));
  for (int k = 1; k < n_edge; ++k) out.push_back(le(R) + (te(R) - le(R)) * k / double(n_edge));
  for (int k = n; k >= 1; --k) out.push_back(te(r[k]));
  // Zero-chord ends put LE and TE points on top of each other.
  const double tol = 1e-12 * (R + p.section(0.5 * (r0 + R)).chord());
  std::vector<Vec2> unique;
  for (const Vec2& x : out)
    if (unique.empty() || (x - unique.back()).norm() > tol) unique.push_back(x);
  while (unique.size() > 1 && (unique.front() - unique.back()).norm() <= tol) unique.pop_back();
  return unique;
}

// Resamples the fine loop: corners (a turn above 5 degrees at one fine vertex) are kept; between
// them the vertices are spaced evenly in arc length / size + turn / max_turn.
std::vector<Vec2> resample(const std::vector<Vec2>& fine, double size, double max_turn) {
  const std::size_t n = fine.size();
  std::vector<double> turn_at(n);
  for (std::size_t i = 0; i < n; ++i)
    turn_at[i] = turn(fine[i] - fine[(i + n - 1) % n], fine[(i + 1) % n] - fine[i]);
  constexpr double corner = 5.0 * pi / 180.0;
  std::vector<std::size_t> corners;
  for (std::size_t i = 0; i < n; ++i)
    if (std::abs(turn_at[i]) > corner) corners.push_back(i);
  if (corners.empty()) corners.push_back(0);
  std::vector<Vec2> out;
  for (std::size_t c = 0; c < corners.size(); ++c) {
    const std::size_t begin = corners[c];
    const std::size_t end = c + 1 < corners.size() ? corners[c + 1] : corners[0] + n;
    std::vector<double> cost{0.0};  // cumulative, at fine vertices begin..end
    for (std::size_t i = begin; i < end; ++i) {
      const double ds = (fine[(i + 1) % n] - fine[i % n]).norm();
      const double dturn = (i + 1 < end) ? std::abs(turn_at[(i + 1) % n]) : 0.0;
      cost.push_back(cost.back() + ds / size + dturn / max_turn);
    }
    const int segments = std::max(1, static_cast<int>(std::ceil(cost.back() - 1e-9)));
    out.push_back(fine[begin % n]);
    std::size_t i = 0;
    for (int s = 1; s < segments; ++s) {
      const double target = cost.back() * s / segments;
      while (cost[i + 1] < target) ++i;
      const double w = (target - cost[i]) / (cost[i + 1] - cost[i]);
      out.push_back((1 - w) * fine[(begin + i) % n] + w * fine[(begin + i + 1) % n]);
    }
  }
  return out;
}

// gmsh's triangulation of the polygon, whose vertices stay the boundary nodes: returns the
// interior points (appended to `points`) and triangles over indices into `points`.
std::vector<std::array<Index, 3>> triangulate(std::vector<Vec2>& points, double size) {
  const std::size_t m = points.size();
  std::vector<std::array<Index, 3>> triangles;
  io::GmshSession session("triangulating the wing planform");
  session.call([&] {
    namespace geo = gmsh::model::geo;
    gmsh::model::add("planform");
    std::vector<int> lines;
    for (std::size_t i = 0; i < m; ++i)
      geo::addPoint(points[i].x(), points[i].y(), 0.0, size, static_cast<int>(i + 1));
    for (std::size_t i = 0; i < m; ++i) {
      const int line = geo::addLine(static_cast<int>(i + 1), static_cast<int>((i + 1) % m + 1));
      geo::mesh::setTransfiniteCurve(line, 2);  // the outline vertices are the boundary nodes
      lines.push_back(line);
    }
    const int surface = geo::addPlaneSurface({geo::addCurveLoop(lines)});
    geo::synchronize();
    gmsh::option::setNumber("Mesh.MeshSizeMax", size);
    gmsh::option::setNumber("Mesh.MeshSizeFromCurvature", 0);
    gmsh::model::mesh::generate(2);

    std::vector<std::size_t> tags;
    std::vector<double> xyz, param;
    std::unordered_map<std::size_t, Index> index;
    for (std::size_t i = 0; i < m; ++i) {
      gmsh::model::mesh::getNodes(tags, xyz, param, 0, static_cast<int>(i + 1));
      if (tags.size() != 1) session.fail("outline vertex without its node");
      index[tags[0]] = static_cast<Index>(i);
    }
    gmsh::model::mesh::getNodes(tags, xyz, param, 2, surface, false, false);
    for (std::size_t k = 0; k < tags.size(); ++k) {
      index[tags[k]] = static_cast<Index>(points.size());
      points.emplace_back(xyz[3 * k], xyz[3 * k + 1]);
    }
    std::vector<std::size_t> element_tags, nodes;
    gmsh::model::mesh::getElementsByType(2, element_tags, nodes, surface);  // 3-node triangles
    for (std::size_t e = 0; e < element_tags.size(); ++e) {
      std::array<Index, 3> t{};
      for (int k = 0; k < 3; ++k) {
        const auto it = index.find(nodes[3 * e + k]);
        if (it == index.end()) session.fail("triangle node off the planform");
        t[k] = it->second;
      }
      triangles.push_back(t);
    }
  });
  if (triangles.empty()) throw IoError("triangulating the wing planform: gmsh made no triangles");
  return triangles;
}

// An outline vertex with one of its normals: one (the bisector) where the outline turns little
// or inwards, a fan (the spherical wedge of P + B_a) where it turns by more than one edge segment.
struct OutlineCopy {
  std::size_t vertex;
  Vec2 normal;
};

std::vector<OutlineCopy> outline_normals(const std::vector<Vec2>& outline, int edge_segments,
                                         double& concave_radius) {
  const std::size_t m = outline.size();
  const double fan_step = pi / edge_segments;
  std::vector<OutlineCopy> copies;
  concave_radius = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < m; ++i) {
    const Vec2 e_in = outline[i] - outline[(i + m - 1) % m], e_out = outline[(i + 1) % m] - outline[i];
    const Vec2 n_in = outward(e_in), n_out = outward(e_out);
    const double theta = turn(e_in, e_out);
    if (theta < 0) concave_radius = std::min(concave_radius, 0.5 * (e_in.norm() + e_out.norm()) / -theta);
    if (theta <= fan_step) {
      copies.push_back({i, (n_in + n_out).normalized()});
      continue;
    }
    const int fan = static_cast<int>(std::ceil(theta / fan_step));
    const double phi_in = std::atan2(n_in.y(), n_in.x());
    for (int j = 0; j <= fan; ++j) {
      const double phi = phi_in + theta * j / fan;
      copies.push_back({i, Vec2(std::cos(phi), std::sin(phi))});
    }
  }
  return copies;
}

// The flat faces z = +a then z = -a over gmsh's triangulation of the outline polygon (outline
// vertices first: face node v and v + returned count are vertex v's top and bottom nodes).
Index add_flat_faces(WingSurface& w, const std::vector<Vec2>& outline, double size, double a) {
  std::vector<Vec2> face = outline;  // outline vertices first, then gmsh's interior points
  const std::vector<std::array<Index, 3>> face_triangles = triangulate(face, size);
  const auto n_face = static_cast<Index>(face.size());
  for (int side = 0; side < 2; ++side)
    for (const Vec2& x : face) {
      w.points.emplace_back(x.x(), x.y(), side == 0 ? a : -a);
      w.normals.emplace_back(0.0, 0.0, side == 0 ? 1.0 : -1.0);
    }
  for (const auto& t : face_triangles) {
    w.triangles.push_back(t);
    w.triangles.push_back({t[0] + n_face, t[1] + n_face, t[2] + n_face});
  }
  return n_face;
}

// The half-round edge of radius a: for each outline copy, K - 1 arc nodes between its top and
// bottom face nodes; quads between consecutive copies, triangles where a fan meets its pole.
void add_rounded_edge(WingSurface& w, const std::vector<Vec2>& outline,
                      const std::vector<OutlineCopy>& copies, Index n_face, int K, double a) {
  const std::size_t nc = copies.size();
  std::vector<Index> arc_start(nc);
  for (std::size_t c = 0; c < nc; ++c) {
    arc_start[c] = static_cast<Index>(w.points.size());
    const Vec2 x = outline[copies[c].vertex], nrm = copies[c].normal;
    for (int k = 1; k < K; ++k) {
      const double psi = 0.5 * pi - pi * k / K;
      const Vec3 normal(std::cos(psi) * nrm.x(), std::cos(psi) * nrm.y(), std::sin(psi));
      w.points.push_back(Vec3(x.x(), x.y(), 0.0) + a * normal);
      w.normals.push_back(normal);
    }
  }
  auto node = [&](std::size_t c, int k) -> Index {  // arc node k: 0 top face vertex, K bottom
    const auto v = static_cast<Index>(copies[c].vertex);
    if (k == 0) return v;
    if (k == K) return v + n_face;
    return arc_start[c] + k - 1;
  };
  for (std::size_t c = 0; c < nc; ++c) {
    const std::size_t d = (c + 1) % nc;
    for (int k = 0; k < K; ++k) {
      const Index A = node(c, k), B = node(d, k), C = node(d, k + 1), D = node(c, k + 1);
      if (A == B)
        w.triangles.push_back({A, C, D});
      else if (C == D)
        w.triangles.push_back({A, B, C});
      else
        w.quads.push_back({A, B, C, D});
    }
  }
}

// Every face counter-clockwise seen from outside (gmsh's face triangles come either way).
void orient_outwards(WingSurface& w) {
  for (auto& t : w.triangles) {
    const Vec3 &x0 = w.points[t[0]], &x1 = w.points[t[1]], &x2 = w.points[t[2]];
    const Vec3 nsum = w.normals[t[0]] + w.normals[t[1]] + w.normals[t[2]];
    if ((x1 - x0).cross(x2 - x0).dot(nsum) < 0) std::swap(t[1], t[2]);
  }
  for (auto& q : w.quads) {
    const Vec3 area = (w.points[q[2]] - w.points[q[0]]).cross(w.points[q[3]] - w.points[q[1]]);
    const Vec3 nsum = w.normals[q[0]] + w.normals[q[1]] + w.normals[q[2]] + w.normals[q[3]];
    if (area.dot(nsum) < 0) std::swap(q[1], q[3]);
  }
}

}  // namespace

double rounded_wing_area(double s, double l, double a) { return 2 * s + pi * l * a + 4 * pi * a * a; }
double rounded_wing_volume(double s, double l, double a) {
  return 2 * a * s + 0.5 * pi * a * a * l + 4.0 / 3.0 * pi * a * a * a;
}

WingSurface wing_surface(const aero::Planform& planform, const WingSurfaceParams& p) {
  require(std::isfinite(p.thickness) && p.thickness > 0, "thickness must be positive");
  require(std::isfinite(p.size) && p.size > 0, "size must be positive");
  require(p.size < planform.span() - planform.root_station(), "size must be below the span");
  require(p.edge_segments >= 2 && p.edge_segments <= 64, "edge_segments must be in [2, 64]");
  require(p.max_turn > 0 && p.max_turn <= pi / 4, "max_turn must be in (0, 45 deg]");
  const double a = 0.5 * p.thickness;
  const int K = p.edge_segments;

  std::vector<Vec2> outline = resample(fine_outline(planform), p.size, p.max_turn);
  const std::size_t m = outline.size();
  require(m >= 3, "the planform outline has fewer than 3 vertices");

  WingSurface w;
  for (std::size_t i = 0; i < m; ++i) {
    const Vec2 &x0 = outline[i], &x1 = outline[(i + 1) % m];
    w.planform_area += 0.5 * cross2(x0, x1);
    w.outline_length += (x1 - x0).norm();
  }
  require(w.planform_area > 0, "the planform has no area");
  const std::vector<OutlineCopy> copies = outline_normals(outline, K, w.concave_radius);
  const Index n_face = add_flat_faces(w, outline, p.size, a);
  add_rounded_edge(w, outline, copies, n_face, K, a);
  orient_outwards(w);
  return w;
}

}  // namespace flapsim::cfd::generate
