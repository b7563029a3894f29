#pragma once
/// @file
/// Face-based unstructured mesh of one block (2D or 3D, any cell types), the data model of the
/// CFD tier (spec/cfd.md §5.1).
///
/// Storage follows the owner/neighbour convention: faces 0 .. n_internal_faces()-1 are interior,
/// with owner < neighbour; boundary faces follow, grouped by patch. Every face's nodes are ordered
/// so that its area vector points out of its owner. 2D meshes lie in the plane z = 0: faces are
/// edges, "volumes" are areas per unit depth and face "areas" are lengths.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "flapsim/cfd/mesh/element_block.hpp"

namespace flapsim::cfd::mesh {

/// A named range of boundary faces.
struct Patch {
  std::string name;
  Index start = 0;  ///< first face
  Index size = 0;
};

/// Face-based mesh with its geometry. Built once from a file's description; points move with
/// the block (move_points), after which the geometry is recomputed.
class Mesh {
 public:
  Mesh() = default;

  /// Builds faces by matching the cells' local faces; boundary faces take the patch of the
  /// file's boundary face with the same nodes, else block.default_patch ("unassigned"). Throws MeshError on cells with
  /// bad node indices, faces shared by more than two cells, or degenerate cells.
  static Mesh from_elements(const ElementBlock& block);
  /// Builds the mesh of a face-based description (Fluent).
  static Mesh from_faces(const FaceBlock& block);

  const std::string& name() const { return name_; }
  void set_name(std::string name) { name_ = std::move(name); }
  int dimension() const { return dimension_; }

  Index n_points() const { return static_cast<Index>(points_.size()); }
  Index n_cells() const { return static_cast<Index>(cell_types_.size()); }
  Index n_faces() const { return static_cast<Index>(face_owner_.size()); }
  Index n_internal_faces() const { return n_internal_faces_; }

  const std::vector<Vec3>& points() const { return points_; }
  CellType cell_type(Index c) const { return cell_types_[c]; }
  /// Nodes of a cell in its type's order (polygon: boundary order; polyhedron: unordered set).
  std::span<const Index> cell_nodes(Index c) const {
    return {cell_nodes_.data() + cell_node_offsets_[c],
            static_cast<std::size_t>(cell_node_offsets_[c + 1] - cell_node_offsets_[c])};
  }
  std::span<const Index> cell_faces(Index c) const {
    return {cell_faces_.data() + cell_face_offsets_[c],
            static_cast<std::size_t>(cell_face_offsets_[c + 1] - cell_face_offsets_[c])};
  }
  /// The cell across each of cell_faces(c), in the same order (-1 for boundary faces): cell
  /// adjacency without a second indirection through the face arrays (walks, flood fills).
  std::span<const Index> cell_neighbours(Index c) const {
    return {cell_neighbours_.data() + cell_face_offsets_[c],
            static_cast<std::size_t>(cell_face_offsets_[c + 1] - cell_face_offsets_[c])};
  }
  /// Position of cell c's first face in the cell-face (and cell-neighbour) arrays; c = n_cells()
  /// gives their length. Lets other structures store data per cell-face slot.
  Index cell_face_offset(Index c) const { return cell_face_offsets_[c]; }
  std::span<const Index> face_nodes(Index f) const {
    return {face_nodes_.data() + face_node_offsets_[f],
            static_cast<std::size_t>(face_node_offsets_[f + 1] - face_node_offsets_[f])};
  }
  Index face_owner(Index f) const { return face_owner_[f]; }
  /// Neighbour cell of an interior face, -1 on the boundary.
  Index face_neighbour(Index f) const { return f < n_internal_faces_ ? face_neighbour_[f] : -1; }
  /// The cell across face f from cell c (-1 on the boundary).
  Index across(Index f, Index c) const {
    if (f >= n_internal_faces_) return -1;
    return face_owner_[f] == c ? face_neighbour_[f] : face_owner_[f];
  }
  bool is_boundary_face(Index f) const { return f >= n_internal_faces_; }
  /// Patch index of a boundary face (-1 for interior faces).
  Index face_patch(Index f) const;

  const std::vector<Patch>& patches() const { return patches_; }
  /// Index of the patch with this name, or -1.
  Index find_patch(std::string_view patch_name) const;

  // Geometry (recomputed by update_geometry).
  const Vec3& cell_centroid(Index c) const { return cell_centroids_[c]; }
  double cell_volume(Index c) const { return cell_volumes_[c]; }
  const Vec3& face_centroid(Index f) const { return face_centroids_[f]; }
  /// Area vector S_f = A_f n_f, n_f pointing out of the owner.
  const Vec3& face_area_vector(Index f) const { return face_area_vectors_[f]; }
  double face_area(Index f) const { return face_area_vectors_[f].norm(); }
  const std::vector<Vec3>& cell_centroids() const { return cell_centroids_; }
  const std::vector<Vec3>& face_centroids() const { return face_centroids_; }
  const std::vector<Vec3>& face_area_vectors() const { return face_area_vectors_; }
  const std::vector<double>& cell_volumes() const { return cell_volumes_; }
  double total_volume() const;

  /// Replaces the node positions (same count) and recomputes the geometry. Throws MeshError
  /// (and keeps the old positions) if a cell would be inverted or degenerate.
  void move_points(std::vector<Vec3> points);
  /// Replaces the node positions by their image under x -> rotation x + translation (the caller
  /// guarantees it) and maps the geometry instead of recomputing it: a rigidly moving block's
  /// update costs a few matrix-vector products per cell (volumes do not change).
  void move_points_rigidly(std::vector<Vec3> points, const Eigen::Matrix3d& rotation,
                           const Vec3& translation);
  /// Puts back a rigid placement exactly as move_points_rigidly left it (restart files,
  /// snapshots): the nodes and the mapped geometry, whose round-off depends on the path of
  /// placements that led there. Throws MeshError for arrays of the wrong sizes.
  void restore_rigid_placement(std::vector<Vec3> points, std::vector<Vec3> face_centroids,
                               std::vector<Vec3> face_area_vectors, std::vector<Vec3> cell_centroids);
  /// Recomputes centroids, volumes, area vectors from the points.
  void update_geometry();

  /// Renumbers cells: new index of old cell c is new_index[c]. Faces are reordered to keep the
  /// owner < neighbour and patch-grouped order.
  void renumber_cells(std::span<const Index> new_index);

  /// Bytes held by this mesh (capacity of every array), for the memory report.
  std::size_t memory_bytes() const;

 private:
  /// Orders, orients and indexes the faces (neighbour -1 and patch -1..: see mesh.cpp), then
  /// computes the geometry. Shared by both builders.
  void finish(std::vector<Index>& face_offsets, std::vector<Index>& face_nodes,
              std::vector<Index>& owner, std::vector<Index>& neighbour,
              std::vector<Index>& patch, std::vector<std::string> patch_names,
              const std::string& default_patch);
  void orient_faces();
  void build_cell_faces();
  void check_volumes() const;

  std::string name_;
  int dimension_ = 3;
  std::vector<Vec3> points_;
  std::vector<CellType> cell_types_;
  std::vector<Index> cell_node_offsets_{0};
  std::vector<Index> cell_nodes_;
  std::vector<Index> cell_face_offsets_{0};
  std::vector<Index> cell_faces_;
  std::vector<Index> cell_neighbours_;  ///< parallel to cell_faces_
  std::vector<Index> face_node_offsets_{0};
  std::vector<Index> face_nodes_;
  std::vector<Index> face_owner_;
  std::vector<Index> face_neighbour_;  ///< size n_internal_faces_
  Index n_internal_faces_ = 0;
  std::vector<Patch> patches_;
  std::vector<Vec3> cell_centroids_;
  std::vector<double> cell_volumes_;
  std::vector<Vec3> face_centroids_;
  std::vector<Vec3> face_area_vectors_;
};

}  // namespace flapsim::cfd::mesh
