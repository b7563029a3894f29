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
  build_planes();
}
CellLocator::~CellLocator() = default;
CellLocator::CellLocator(CellLocator&&) noexcept = default;
CellLocator& CellLocator::operator=(CellLocator&&) noexcept = default;

void CellLocator::build_planes() const {
  // Outward unit normal and centroid-to-plane distance of every cell face slot, contiguous per
  // cell, in the frame of the current pose: a walk step reads 2 cache lines instead of the ~12
  // the face arrays would cost. Floats are enough: the test is relative to the cell (see walk).
  const Mesh& m = *mesh_;
  planes_.resize(static_cast<std::size_t>(m.cell_face_offset(m.n_cells())));
  centres_.resize(static_cast<std::size_t>(m.n_cells()));
  for (Index c = 0; c < m.n_cells(); ++c) {
    const Vec3& xc = m.cell_centroid(c);
    centres_[static_cast<std::size_t>(c)] = xc;
    const auto faces = m.cell_faces(c);
    for (std::size_t k = 0; k < faces.size(); ++k) {
      const Index f = faces[k];
      Vec3 n = m.face_area_vector(f).normalized();
      if (m.face_owner(f) != c) n = -n;
      const double d = n.dot(m.face_centroid(f) - xc);
      planes_[static_cast<std::size_t>(m.cell_face_offset(c)) + k] = {
          static_cast<float>(n.x()), static_cast<float>(n.y()), static_cast<float>(n.z()), static_cast<float>(d)};
    }
  }
  plane_pose_ = pose_;
  planes_valid_ = true;
}

Index CellLocator::walk(const Vec3& x, Index start, long* steps) const {
  const Mesh& m = *mesh_;
  if (!planes_valid_) build_planes();
  // The query in the frame the planes were built in (rigid motion moves the query, not them).
  const Vec3 q = plane_pose_.apply(pose_.inverse(x));
  Index c = (start >= 0 && start < m.n_cells()) ? start : 0;
  for (long step = 0; step < max_steps_; ++step) {
    if (steps) ++*steps;
    const Vec3 r = q - centres_[static_cast<std::size_t>(c)];
    const float rx = static_cast<float>(r.x()), ry = static_cast<float>(r.y()), rz = static_cast<float>(r.z());
    const Index first = m.cell_face_offset(c);
    const auto neighbours = m.cell_neighbours(c);
    // Outside a face when beyond its plane by more than 1e-6 of the centroid's distance to it:
    // containment to a millionth of the cell size, well above float round-off (1e-7).
    float best = 0.0f;
    Index best_next = -1;
    bool inside = true;
    for (std::size_t k = 0; k < neighbours.size(); ++k) {
      const FacePlane& p = planes_[static_cast<std::size_t>(first) + k];
      const float beyond = p.nx * rx + p.ny * ry + p.nz * rz - p.d;
      if (beyond <= 1e-6f * p.d) continue;
      inside = false;
      if (neighbours[k] >= 0 && beyond > best) {
        best = beyond;
        best_next = neighbours[k];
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
  if (deformed) {
    tree_.reset();
    planes_valid_ = false;
  }
}

std::size_t CellLocator::memory_bytes() const {
  return planes_.capacity() * sizeof(FacePlane) + centres_.capacity() * sizeof(Vec3);
}

}  // namespace flapsim::cfd::overset
