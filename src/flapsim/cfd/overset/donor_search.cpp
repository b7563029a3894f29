#include "flapsim/cfd/overset/donor_search.hpp"

#include <cmath>
#include <limits>
#include <vector>

#include <boost/geometry.hpp>
#include <boost/geometry/index/rtree.hpp>

namespace flapsim::cfd::overset {

namespace bg = boost::geometry;
namespace bgi = boost::geometry::index;
using BoxPoint = bg::model::point<double, 3, bg::cs::cartesian>;
using Box = bg::model::box<BoxPoint>;
using TreeValue = std::pair<Box, Index>;

struct CellLocator::Tree {
  bgi::rtree<TreeValue, bgi::rstar<16>> rtree;
};

namespace {

double cell_size(const Mesh& mesh, Index c) {
  return std::pow(mesh.cell_volume(c), 1.0 / mesh.dimension());
}

// Signed distance of x outside the plane of face f of cell c (positive: outside the cell).
inline double outside_distance(const Mesh& mesh, Index c, Index f, const Vec3& x) {
  const Vec3& s = mesh.face_area_vector(f);
  const double d = s.dot(x - mesh.face_centroid(f)) / s.norm();
  return mesh.face_owner(f) == c ? d : -d;
}

}  // namespace

bool cell_contains(const Mesh& mesh, Index c, const Vec3& x, double relative_tolerance) {
  const double tol = relative_tolerance * cell_size(mesh, c);
  for (Index f : mesh.cell_faces(c))
    if (outside_distance(mesh, c, f, x) > tol) return false;
  return true;
}

Index brute_force_host(const Mesh& mesh, const Vec3& x) {
  for (Index c = 0; c < mesh.n_cells(); ++c)
    if (cell_contains(mesh, c, x)) return c;
  return -1;
}

CellLocator::CellLocator(const Mesh& mesh) : mesh_(&mesh) {
  // A walk crosses at most a few times the cells along a diameter; beyond that it is cycling
  // around a non-convex obstacle and the tree takes over.
  const double diameter_cells = std::pow(static_cast<double>(mesh.n_cells()), 1.0 / mesh.dimension());
  max_steps_ = 100 + static_cast<long>(8.0 * diameter_cells);
  // One absolute tolerance per mesh (a pow() per walk step would cost more than the step).
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const auto& x : mesh.points()) {
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  tolerance_ = 1e-12 * (hi - lo).norm();
}
CellLocator::~CellLocator() = default;
CellLocator::CellLocator(CellLocator&&) noexcept = default;
CellLocator& CellLocator::operator=(CellLocator&&) noexcept = default;

Index CellLocator::walk(const Vec3& x, Index start, long* steps) const {
  const Mesh& m = *mesh_;
  Index c = (start >= 0 && start < m.n_cells()) ? start : 0;
  for (long step = 0; step < max_steps_; ++step) {
    if (steps) ++*steps;
    const double tol = tolerance_;
    double best = tol;
    Index best_next = -1;
    bool inside = true;
    const auto faces = m.cell_faces(c);
    const auto neighbours = m.cell_neighbours(c);
    for (std::size_t k = 0; k < faces.size(); ++k) {
      const double d = outside_distance(m, c, faces[k], x);
      if (d <= tol) continue;
      inside = false;
      const Index nb = neighbours[k];
      if (nb >= 0 && d > best) {
        best = d;
        best_next = nb;
      }
    }
    if (inside) return c;
    if (best_next < 0) return -1;  // only boundary faces separate x from c
    c = best_next;
  }
  return -1;
}

Index CellLocator::locate(const Vec3& x, Index start, SearchStats* stats) const {
  long steps = 0;
  const Index host = walk(x, start, &steps);
  if (stats) {
    ++stats->walks;
    stats->steps += steps;
  }
  if (host >= 0) return host;
  if (stats) ++stats->tree_queries;
  return locate_by_tree(x);
}

Index CellLocator::locate_by_tree(const Vec3& x) const {
  const Mesh& m = *mesh_;
  if (!tree_) {
    std::vector<TreeValue> boxes;
    boxes.reserve(static_cast<std::size_t>(m.n_cells()));
    for (Index c = 0; c < m.n_cells(); ++c) {
      Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
      for (Index v : m.cell_nodes(c)) {
        lo = lo.cwiseMin(m.points()[v]);
        hi = hi.cwiseMax(m.points()[v]);
      }
      const double pad = 1e-9 * (hi - lo).norm();
      boxes.emplace_back(Box(BoxPoint(lo.x() - pad, lo.y() - pad, lo.z() - pad),
                             BoxPoint(hi.x() + pad, hi.y() + pad, hi.z() + pad)),
                         c);
    }
    tree_ = std::make_unique<Tree>(Tree{bgi::rtree<TreeValue, bgi::rstar<16>>(boxes)});
    tree_pose_ = pose_;
  }
  const Vec3 q = tree_pose_.apply(pose_.inverse(x));
  std::vector<TreeValue> candidates;
  tree_->rtree.query(bgi::intersects(BoxPoint(q.x(), q.y(), q.z())), std::back_inserter(candidates));
  for (const auto& [box, c] : candidates)
    if (cell_contains(m, c, x)) return c;
  return -1;
}

void CellLocator::moved(const mesh::RigidPose& pose, bool deformed) {
  pose_ = pose;
  if (deformed) tree_.reset();
}

}  // namespace flapsim::cfd::overset
