#pragma once
/// @file
/// Host-cell search: which cell of a mesh contains a point (spec/cfd.md §5.3). The neighbour walk
/// of Löhner is linear in the distance walked and needs no set-up; a bounding-box tree (Boost's
/// R-tree) is the fallback when a walk is blocked by a boundary (a hole, a concave outline).

#include <memory>
#include <vector>

#include "flapsim/cfd/mesh/mesh.hpp"
#include "flapsim/cfd/mesh/motion.hpp"

namespace flapsim::cfd::overset {

using mesh::Index;
using mesh::Mesh;
using mesh::Vec3;
using mesh::Patch;

/// Whether x lies in cell c: on the inner side of every face plane, to a tolerance relative to
/// the cell's size (so a point on a shared face is in both cells). Exact for convex cells with
/// planar faces.
bool cell_contains(const Mesh& mesh, Index c, const Vec3& x, double relative_tolerance = 1e-10);

/// Host by testing every cell: the reference the tests compare the walk with. -1 if none.
Index brute_force_host(const Mesh& mesh, const Vec3& x);

/// Counters of the searches, for the benchmark and the assembly summary.
struct SearchStats {
  long walks = 0;
  long steps = 0;
  long tree_queries = 0;
};

/// Locates points in one mesh. Holds a reference to the mesh: the mesh must outlive it.
class CellLocator {
 public:
  explicit CellLocator(const Mesh& mesh);
  ~CellLocator();
  CellLocator(CellLocator&&) noexcept;
  CellLocator& operator=(CellLocator&&) noexcept;

  /// Host cell of x, walking from `start` (a previous host or a neighbour's host is a good start;
  /// -1 starts at cell 0); falls back to the tree when the walk is blocked. -1 if x is outside
  /// the mesh.
  Index locate(const Vec3& x, Index start, SearchStats* stats = nullptr) const;
  /// The walk alone: the host, or -1 if the walk reached a boundary it cannot cross. The host
  /// contains x to a millionth of its size (float planes: see donor_search.cpp).
  Index walk(const Vec3& x, Index start, long* steps = nullptr) const;

  /// Tells the locator the block moved rigidly from its tree's pose (the tree is then queried
  /// in its own frame, no rebuild); `deformed` discards the tree.
  void moved(const mesh::RigidPose& pose, bool deformed);

  /// Bytes of the walk's face planes (the tree, built only on demand, is not counted).
  std::size_t memory_bytes() const;

 private:
  struct Tree;
  /// Outward unit normal n and distance d of a face plane from its cell's centroid: x is inside
  /// the face when n . (x - centroid) <= d.
  struct FacePlane {
    float nx, ny, nz, d;
  };
  void build_planes() const;
  Index locate_by_tree(const Vec3& x) const;
  const Mesh* mesh_;
  long max_steps_;
  mutable std::vector<FacePlane> planes_;  ///< per cell-face slot (the mesh's cell_faces order)
  mutable std::vector<Vec3> centres_;      ///< cell centroids in the planes' frame
  mutable mesh::RigidPose plane_pose_;     ///< pose when the planes were built
  mutable bool planes_valid_ = false;
  mesh::RigidPose pose_;       ///< current pose of the block
  mutable mesh::RigidPose tree_pose_;  ///< pose when the tree was built
  mutable std::unique_ptr<Tree> tree_;
};

}  // namespace flapsim::cfd::overset
