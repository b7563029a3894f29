#include "flapsim/cfd/mesh/mesh.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <optional>
#include <unordered_map>

#include <fmt/format.h>

#include "flapsim/core/error.hpp"

namespace flapsim::cfd::mesh {

namespace {

constexpr Index kNone = -1;

/// Sorted node key of a face with at most four nodes (padded with kNone), for matching.
using FaceKey = std::array<Index, 4>;

FaceKey make_key(std::span<const Index> nodes) {
  FaceKey k{kNone, kNone, kNone, kNone};
  const std::size_t n = std::min<std::size_t>(nodes.size(), 4);
  for (std::size_t i = 0; i < n; ++i) {
    // Insertion sort of at most four values.
    Index v = nodes[i];
    std::size_t j = i;
    for (; j > 0 && k[j - 1] > v; --j) k[j] = k[j - 1];
    k[j] = v;
  }
  return k;
}

struct FaceKeyHash {
  std::size_t operator()(const FaceKey& k) const {
    std::size_t h = 1469598103934665603ull;
    for (Index v : k) h = (h ^ static_cast<std::size_t>(static_cast<std::uint32_t>(v))) * 1099511628211ull;
    return h;
  }
};

/// Area vector and centroid of a polygon (3D) or an edge (2D, normal (dy, -dx) in z = 0).
/// Polygons are split into triangles about the node average, the standard finite-volume
/// decomposition (Ferziger & Peric, Sec. 8.6), so warped faces keep a consistent area vector.
void face_geometry(int dimension, const std::vector<Vec3>& x, std::span<const Index> nodes,
                   Vec3& area_vector, Vec3& centroid) {
  if (dimension == 2) {
    const Vec3& a = x[nodes[0]];
    const Vec3& b = x[nodes[1]];
    area_vector = Vec3(b.y() - a.y(), a.x() - b.x(), 0.0);
    centroid = 0.5 * (a + b);
    return;
  }
  const std::size_t n = nodes.size();
  if (n == 3) {
    const Vec3& a = x[nodes[0]];
    area_vector = 0.5 * (x[nodes[1]] - a).cross(x[nodes[2]] - a);
    centroid = (a + x[nodes[1]] + x[nodes[2]]) / 3.0;
    return;
  }
  Vec3 centre = Vec3::Zero();
  for (Index v : nodes) centre += x[v];
  centre /= static_cast<double>(n);
  Vec3 sum_area = Vec3::Zero();
  Vec3 sum_moment = Vec3::Zero();
  double sum_weight = 0.0;
  std::array<Vec3, 16> tri_area;
  std::array<Vec3, 16> tri_centroid;
  const bool small = n <= tri_area.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& p = x[nodes[i]];
    const Vec3& q = x[nodes[(i + 1) % n]];
    const Vec3 a = 0.5 * (p - centre).cross(q - centre);
    sum_area += a;
    if (small) {
      tri_area[i] = a;
      tri_centroid[i] = (centre + p + q) / 3.0;
    }
  }
  area_vector = sum_area;
  const double norm = sum_area.norm();
  if (!small || norm == 0.0) {
    centroid = centre;
    return;
  }
  const Vec3 unit = sum_area / norm;
  for (std::size_t i = 0; i < n; ++i) {
    const double w = tri_area[i].dot(unit);
    sum_moment += w * tri_centroid[i];
    sum_weight += w;
  }
  centroid = sum_weight != 0.0 ? Vec3(sum_moment / sum_weight) : centre;
}

/// VTK node order of a hexahedron, prism or pyramid given by its faces (Fluent files list faces
/// only): a base face in its own order, then the node across the side edges from each base node
/// (or the apex). The topology is what matters; orientation is fixed geometrically later.
std::optional<std::pair<CellType, std::vector<Index>>> standard_shape(
    const std::vector<Index>& faces, const std::vector<Index>& offsets, const std::vector<Index>& nodes) {
  int tris = 0, quads = 0;
  for (Index f : faces) {
    const Index n = offsets[f + 1] - offsets[f];
    tris += n == 3;
    quads += n == 4;
  }
  const int n_faces = static_cast<int>(faces.size());
  CellType type;
  if (quads == 6 && n_faces == 6) type = CellType::hexa;
  else if (tris == 2 && quads == 3 && n_faces == 5) type = CellType::prism;
  else if (tris == 4 && quads == 1 && n_faces == 5) type = CellType::pyramid;
  else return std::nullopt;
  const Index base_size = type == CellType::prism ? 3 : 4;
  Index base = -1;
  for (Index f : faces)
    if (offsets[f + 1] - offsets[f] == base_size) {
      base = f;
      break;
    }
  std::vector<Index> order(nodes.begin() + offsets[base], nodes.begin() + offsets[base + 1]);
  auto in_base = [&](Index v) { return std::find(order.begin(), order.begin() + base_size, v) != order.begin() + base_size; };
  if (type == CellType::pyramid) {
    for (Index f : faces)
      for (Index i = offsets[f]; i < offsets[f + 1]; ++i)
        if (!in_base(nodes[i])) {
          order.push_back(nodes[i]);
          return std::make_pair(type, order);
        }
    return std::nullopt;
  }
  // For each base node, the other end of its edge that leaves the base.
  for (Index k = 0; k < base_size; ++k) {
    const Index v = order[static_cast<std::size_t>(k)];
    Index partner = -1;
    for (Index f : faces) {
      if (f == base) continue;
      const Index n = offsets[f + 1] - offsets[f];
      for (Index i = 0; i < n && partner < 0; ++i) {
        if (nodes[offsets[f] + i] != v) continue;
        for (Index nb : {nodes[offsets[f] + (i + 1) % n], nodes[offsets[f] + (i + n - 1) % n]})
          if (!in_base(nb)) partner = nb;
      }
      if (partner >= 0) break;
    }
    if (partner < 0) return std::nullopt;
    order.push_back(partner);
  }
  std::vector<Index> unique = order;
  std::sort(unique.begin(), unique.end());
  if (std::unique(unique.begin(), unique.end()) != unique.end()) return std::nullopt;
  return std::make_pair(type, order);
}

}  // namespace

Index Mesh::face_patch(Index f) const {
  if (f < n_internal_faces_) return kNone;
  for (std::size_t p = 0; p < patches_.size(); ++p)
    if (f >= patches_[p].start && f < patches_[p].start + patches_[p].size) return static_cast<Index>(p);
  return kNone;
}

Index Mesh::find_patch(std::string_view patch_name) const {
  for (std::size_t p = 0; p < patches_.size(); ++p)
    if (patches_[p].name == patch_name) return static_cast<Index>(p);
  return kNone;
}

double Mesh::total_volume() const {
  return std::accumulate(cell_volumes_.begin(), cell_volumes_.end(), 0.0);
}

Mesh Mesh::from_elements(const ElementBlock& block) {
  const Index n_cells = block.n_cells();
  const Index n_points = static_cast<Index>(block.points.size());
  if (block.dimension != 2 && block.dimension != 3)
    throw MeshError(fmt::format("mesh '{}': dimension {} (must be 2 or 3)", block.name,
                                block.dimension));
  if (block.cell_node_offsets.size() != static_cast<std::size_t>(n_cells) + 1)
    throw MeshError(fmt::format("mesh '{}': cell offsets do not match the cell count", block.name));
  if (n_cells == 0) throw MeshError(fmt::format("mesh '{}' has no cells", block.name));

  // Every local face of every cell, bucketed by its smallest node: a linear-time face match
  // (a global sort of 18 M face records for a 3 M-cell hex mesh costs seconds).
  struct LocalFace {
    Index cell;
    std::int8_t local;
  };
  std::vector<Index> bucket_start(static_cast<std::size_t>(n_points) + 1, 0);
  std::vector<LocalFace> records;
  records.reserve(static_cast<std::size_t>(n_cells) * (block.dimension == 3 ? 6 : 4));
  std::int8_t table[6][4];
  auto cell_nodes = [&](Index c) {
    return std::span<const Index>(block.cell_nodes.data() + block.cell_node_offsets[c],
                                  static_cast<std::size_t>(block.cell_node_offsets[c + 1] -
                                                           block.cell_node_offsets[c]));
  };
  // Node list of local face `l` of cell c into `out`; returns its node count.
  auto local_face_nodes = [&](Index c, int l, std::array<Index, 4>& out) -> int {
    const auto nodes = cell_nodes(c);
    const CellType t = block.cell_types[c];
    if (t == CellType::polygon) {
      out[0] = nodes[static_cast<std::size_t>(l)];
      out[1] = nodes[(static_cast<std::size_t>(l) + 1) % nodes.size()];
      return 2;
    }
    local_faces(t, table);
    int m = 0;
    for (; m < 4 && table[l][m] >= 0; ++m) out[m] = nodes[static_cast<std::size_t>(table[l][m])];
    return m;
  };
  for (Index c = 0; c < n_cells; ++c) {
    const CellType t = block.cell_types[c];
    const auto nodes = cell_nodes(c);
    if (cell_dimension(t) != block.dimension || t == CellType::polyhedron)
      throw MeshError(fmt::format("mesh '{}': cell {} is a {} in a {}D mesh", block.name, c,
                                  cell_type_name(t), block.dimension));
    const int expected = cell_node_count(t);
    if ((expected > 0 && static_cast<int>(nodes.size()) != expected) ||
        (t == CellType::polygon && nodes.size() < 3))
      throw MeshError(fmt::format("mesh '{}': cell {} ({}) has {} nodes", block.name, c,
                                  cell_type_name(t), nodes.size()));
    for (Index v : nodes)
      if (v < 0 || v >= n_points)
        throw MeshError(fmt::format("mesh '{}': cell {} refers to node {} of {}", block.name, c,
                                    v, n_points));
    const int n_local = t == CellType::polygon ? static_cast<int>(nodes.size()) : local_faces(t, table);
    for (int l = 0; l < n_local; ++l) {
      std::array<Index, 4> fn{};
      const int m = local_face_nodes(c, l, fn);
      ++bucket_start[static_cast<std::size_t>(*std::min_element(fn.begin(), fn.begin() + m)) + 1];
      records.push_back({c, static_cast<std::int8_t>(l)});
    }
  }
  std::partial_sum(bucket_start.begin(), bucket_start.end(), bucket_start.begin());
  std::vector<Index> fill(bucket_start.begin(), bucket_start.end() - 1);
  std::vector<Index> bucketed(records.size());
  std::vector<FaceKey> keys(records.size());
  for (std::size_t r = 0; r < records.size(); ++r) {
    std::array<Index, 4> fn{};
    const int m = local_face_nodes(records[r].cell, records[r].local, fn);
    keys[r] = make_key(std::span<const Index>(fn.data(), static_cast<std::size_t>(m)));
    bucketed[static_cast<std::size_t>(fill[static_cast<std::size_t>(keys[r][0])]++)] =
        static_cast<Index>(r);
  }

  // Boundary faces named by the file, looked up by node key.
  std::unordered_map<FaceKey, Index, FaceKeyHash> named;
  named.reserve(block.boundary_face_patch.size());
  for (Index b = 0; b < block.n_boundary_faces(); ++b) {
    const auto begin = block.boundary_face_offsets[b], end = block.boundary_face_offsets[b + 1];
    if (end - begin < 2 || end - begin > 4)
      throw MeshError(fmt::format("mesh '{}': boundary face {} has {} nodes", block.name, b,
                                  end - begin));
    named.emplace(make_key(std::span<const Index>(block.boundary_face_nodes.data() + begin,
                                                  static_cast<std::size_t>(end - begin))),
                  block.boundary_face_patch[b]);
  }

  std::vector<std::string> patch_names = block.patch_names;
  std::vector<Index> face_offsets{0}, face_nodes, owner, neighbour, patch;
  face_offsets.reserve(records.size() / 2 + 16);
  face_nodes.reserve(records.size() * 2);
  owner.reserve(records.size() / 2 + 16);
  neighbour.reserve(records.size() / 2 + 16);
  patch.reserve(records.size() / 2 + 16);
  std::vector<char> used(records.size(), 0);
  for (Index v = 0; v < n_points; ++v) {
    const Index b0 = bucket_start[static_cast<std::size_t>(v)], b1 = bucket_start[static_cast<std::size_t>(v) + 1];
    for (Index i = b0; i < b1; ++i) {
      const Index r = bucketed[static_cast<std::size_t>(i)];
      if (used[static_cast<std::size_t>(r)]) continue;
      used[static_cast<std::size_t>(r)] = 1;
      Index match = kNone;
      for (Index j = i + 1; j < b1; ++j) {
        const Index s = bucketed[static_cast<std::size_t>(j)];
        if (used[static_cast<std::size_t>(s)] || keys[static_cast<std::size_t>(s)] != keys[static_cast<std::size_t>(r)]) continue;
        if (match != kNone)
          throw MeshError(fmt::format("mesh '{}': a face of cell {} is shared by more than two "
                                      "cells", block.name, records[static_cast<std::size_t>(r)].cell));
        match = s;
        used[static_cast<std::size_t>(s)] = 1;
      }
      std::array<Index, 4> fn{};
      const auto& rec = records[static_cast<std::size_t>(r)];
      const int m = local_face_nodes(rec.cell, rec.local, fn);
      face_nodes.insert(face_nodes.end(), fn.begin(), fn.begin() + m);
      face_offsets.push_back(static_cast<Index>(face_nodes.size()));
      owner.push_back(rec.cell);
      if (match != kNone) {
        neighbour.push_back(records[static_cast<std::size_t>(match)].cell);
        patch.push_back(kNone);
      } else {
        neighbour.push_back(kNone);
        auto it = named.find(keys[static_cast<std::size_t>(r)]);
        patch.push_back(it != named.end() ? it->second : kNone);
      }
    }
  }
  Mesh mesh;
  mesh.name_ = block.name;
  mesh.dimension_ = block.dimension;
  mesh.points_ = block.points;
  mesh.cell_types_ = block.cell_types;
  mesh.cell_node_offsets_ = block.cell_node_offsets;
  mesh.cell_nodes_ = block.cell_nodes;
  mesh.finish(face_offsets, face_nodes, owner, neighbour, patch, std::move(patch_names),
              block.default_patch);
  return mesh;
}

Mesh Mesh::from_faces(const FaceBlock& block) {
  const Index n_faces = block.n_faces();
  const Index n_points = static_cast<Index>(block.points.size());
  if (block.dimension != 2 && block.dimension != 3)
    throw MeshError(fmt::format("mesh '{}': dimension {} (must be 2 or 3)", block.name,
                                block.dimension));
  if (block.n_cells <= 0) throw MeshError(fmt::format("mesh '{}' has no cells", block.name));
  std::vector<Index> offsets = block.face_offsets, nodes = block.face_nodes;
  std::vector<Index> owner(static_cast<std::size_t>(n_faces)), neighbour(static_cast<std::size_t>(n_faces)), patch = block.face_patch;
  std::vector<std::vector<Index>> faces_of_cell(static_cast<std::size_t>(block.n_cells));
  for (Index f = 0; f < n_faces; ++f) {
    const Index n = offsets[f + 1] - offsets[f];
    if (n < 2 || (block.dimension == 2 && n != 2))
      throw MeshError(fmt::format("mesh '{}': face {} has {} nodes", block.name, f, n));
    for (Index i = offsets[f]; i < offsets[f + 1]; ++i)
      if (nodes[i] < 0 || nodes[i] >= n_points)
        throw MeshError(fmt::format("mesh '{}': face {} refers to node {} of {}", block.name, f,
                                    nodes[i], n_points));
    Index c0 = block.face_cell0[f], c1 = block.face_cell1[f];
    if (c0 < 0) std::swap(c0, c1);
    if (c0 < 0 || c0 >= block.n_cells || c1 < -1 || c1 >= block.n_cells || c0 == c1)
      throw MeshError(fmt::format("mesh '{}': face {} has cells {} and {} (of {})", block.name, f,
                                  block.face_cell0[f], block.face_cell1[f], block.n_cells));
    owner[f] = c0;
    neighbour[f] = c1;
    faces_of_cell[static_cast<std::size_t>(c0)].push_back(f);
    if (c1 >= 0) faces_of_cell[static_cast<std::size_t>(c1)].push_back(f);
  }
  Mesh mesh;
  mesh.name_ = block.name;
  mesh.dimension_ = block.dimension;
  mesh.points_ = block.points;
  // Cell node lists: polygons in boundary order (chained edges, counter-clockwise), tetrahedra
  // with positive orientation, other cells as the set of their face nodes (VTK polyhedra).
  for (Index c = 0; c < block.n_cells; ++c) {
    const auto& fc = faces_of_cell[static_cast<std::size_t>(c)];
    if (fc.size() < static_cast<std::size_t>(block.dimension + 1))
      throw MeshError(fmt::format("mesh '{}': cell {} has only {} faces", block.name, c, fc.size()));
    std::vector<Index> cn;
    CellType type = block.dimension == 2 ? CellType::polygon : CellType::polyhedron;
    if (block.dimension == 2) {
      std::vector<std::array<Index, 2>> edges;
      for (Index f : fc) edges.push_back({nodes[offsets[f]], nodes[offsets[f] + 1]});
      cn.push_back(edges[0][0]);
      Index next = edges[0][1];
      std::vector<char> taken(edges.size(), 0);
      taken[0] = 1;
      for (std::size_t step = 1; step < edges.size(); ++step) {
        cn.push_back(next);
        bool found = false;
        for (std::size_t e = 0; e < edges.size() && !found; ++e) {
          if (taken[e]) continue;
          if (edges[e][0] == next || edges[e][1] == next) {
            next = edges[e][0] == next ? edges[e][1] : edges[e][0];
            taken[e] = 1;
            found = true;
          }
        }
        if (!found)
          throw MeshError(fmt::format("mesh '{}': the edges of cell {} do not form a closed "
                                      "polygon", block.name, c));
      }
      if (next != cn[0])
        throw MeshError(fmt::format("mesh '{}': the edges of cell {} do not form a closed "
                                    "polygon", block.name, c));
      double signed_area = 0.0;
      for (std::size_t i = 0; i < cn.size(); ++i) {
        const Vec3& p = block.points[cn[i]];
        const Vec3& q = block.points[cn[(i + 1) % cn.size()]];
        signed_area += p.x() * q.y() - q.x() * p.y();
      }
      if (signed_area < 0) std::reverse(cn.begin(), cn.end());
      if (cn.size() == 3) type = CellType::triangle;
      if (cn.size() == 4) type = CellType::quad;
    } else {
      for (Index f : fc) cn.insert(cn.end(), nodes.begin() + offsets[f], nodes.begin() + offsets[f + 1]);
      std::sort(cn.begin(), cn.end());
      cn.erase(std::unique(cn.begin(), cn.end()), cn.end());
      if (cn.size() == 4 && fc.size() == 4) {
        type = CellType::tetra;
        const Vec3 a = block.points[cn[1]] - block.points[cn[0]];
        const Vec3 b = block.points[cn[2]] - block.points[cn[0]];
        const Vec3 d = block.points[cn[3]] - block.points[cn[0]];
        if (a.cross(b).dot(d) < 0) std::swap(cn[1], cn[2]);
      } else if (const auto standard = standard_shape(fc, offsets, nodes)) {
        type = standard->first;
        cn = standard->second;
      }
    }
    mesh.cell_types_.push_back(type);
    mesh.cell_nodes_.insert(mesh.cell_nodes_.end(), cn.begin(), cn.end());
    mesh.cell_node_offsets_.push_back(static_cast<Index>(mesh.cell_nodes_.size()));
  }
  mesh.finish(offsets, nodes, owner, neighbour, patch, block.patch_names, "unassigned");
  return mesh;
}

void Mesh::finish(std::vector<Index>& face_offsets, std::vector<Index>& face_nodes,
                  std::vector<Index>& owner, std::vector<Index>& neighbour,
                  std::vector<Index>& patch, std::vector<std::string> patch_names,
                  const std::string& default_patch) {
  const std::size_t n_faces = owner.size();
  // Boundary faces no patch names go to the default patch.
  Index unassigned = kNone;
  for (std::size_t f = 0; f < n_faces; ++f) {
    if (neighbour[f] == kNone && (patch[f] < 0 || patch[f] >= static_cast<Index>(patch_names.size()))) {
      if (unassigned == kNone) {
        auto it = std::find(patch_names.begin(), patch_names.end(), default_patch);
        if (it == patch_names.end()) it = patch_names.insert(patch_names.end(), default_patch);
        unassigned = static_cast<Index>(it - patch_names.begin());
      }
      patch[f] = unassigned;
    }
    if (neighbour[f] != kNone && owner[f] > neighbour[f]) std::swap(owner[f], neighbour[f]);
  }
  // Interior faces in (owner, neighbour) order: the upper-triangular order of the FV matrix.
  // Boundary faces after them, grouped by patch.
  std::vector<Index> order(n_faces);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](Index a, Index b) {
    const bool ba = neighbour[a] == kNone, bb = neighbour[b] == kNone;
    if (ba != bb) return bb;
    if (!ba) return owner[a] != owner[b] ? owner[a] < owner[b] : neighbour[a] < neighbour[b];
    return patch[a] != patch[b] ? patch[a] < patch[b] : (owner[a] != owner[b] ? owner[a] < owner[b] : a < b);
  });
  face_node_offsets_.assign(1, 0);
  face_node_offsets_.reserve(n_faces + 1);
  face_nodes_.clear();
  face_nodes_.reserve(face_nodes.size());
  face_owner_.clear();
  face_owner_.reserve(n_faces);
  face_neighbour_.clear();
  n_internal_faces_ = 0;
  for (Index f : order) {
    face_nodes_.insert(face_nodes_.end(), face_nodes.begin() + face_offsets[f],
                       face_nodes.begin() + face_offsets[f + 1]);
    face_node_offsets_.push_back(static_cast<Index>(face_nodes_.size()));
    face_owner_.push_back(owner[f]);
    if (neighbour[f] != kNone) {
      face_neighbour_.push_back(neighbour[f]);
      ++n_internal_faces_;
    }
  }
  patches_.clear();
  for (std::size_t p = 0; p < patch_names.size(); ++p) patches_.push_back({patch_names[p], 0, 0});
  Index f_new = n_internal_faces_;
  for (std::size_t i = static_cast<std::size_t>(n_internal_faces_); i < n_faces; ++i, ++f_new) {
    Patch& pt = patches_[static_cast<std::size_t>(patch[order[i]])];
    if (pt.size == 0) pt.start = f_new;
    ++pt.size;
  }
  // Empty patches are kept (a file may declare them) but placed at the end of the face range.
  for (auto& pt : patches_)
    if (pt.size == 0) pt.start = static_cast<Index>(n_faces);
  face_nodes.clear();
  face_offsets.clear();
  build_cell_faces();
  orient_faces();
  update_geometry();
  check_volumes();
}


void Mesh::build_cell_faces() {
  const Index nc = n_cells();
  cell_face_offsets_.assign(static_cast<std::size_t>(nc) + 1, 0);
  for (Index f = 0; f < n_faces(); ++f) {
    ++cell_face_offsets_[static_cast<std::size_t>(face_owner_[f]) + 1];
    if (f < n_internal_faces_) ++cell_face_offsets_[static_cast<std::size_t>(face_neighbour_[f]) + 1];
  }
  std::partial_sum(cell_face_offsets_.begin(), cell_face_offsets_.end(), cell_face_offsets_.begin());
  cell_faces_.assign(static_cast<std::size_t>(cell_face_offsets_.back()), 0);
  std::vector<Index> fill(cell_face_offsets_.begin(), cell_face_offsets_.end() - 1);
  cell_neighbours_.assign(cell_faces_.size(), -1);
  for (Index f = 0; f < n_faces(); ++f) {
    const auto k = static_cast<std::size_t>(fill[static_cast<std::size_t>(face_owner_[f])]++);
    cell_faces_[k] = f;
    if (f < n_internal_faces_) {
      cell_neighbours_[k] = face_neighbour_[f];
      const auto l = static_cast<std::size_t>(fill[static_cast<std::size_t>(face_neighbour_[f])]++);
      cell_faces_[l] = f;
      cell_neighbours_[l] = face_owner_[f];
    }
  }
}

void Mesh::orient_faces() {
  // Cell node averages lie inside convex cells; a face whose area vector points from its owner's
  // average toward the neighbour's (or, on the boundary, away from the owner's) is outward.
  const Index nc = n_cells();
  std::vector<Vec3> centre(static_cast<std::size_t>(nc), Vec3::Zero());
  for (Index c = 0; c < nc; ++c) {
    const auto nodes = cell_nodes(c);
    for (Index v : nodes) centre[static_cast<std::size_t>(c)] += points_[v];
    centre[static_cast<std::size_t>(c)] /= static_cast<double>(nodes.size());
  }
  for (Index f = 0; f < n_faces(); ++f) {
    Vec3 s, x;
    const auto nodes = face_nodes(f);
    face_geometry(dimension_, points_, nodes, s, x);
    const Vec3 d = f < n_internal_faces_ ? Vec3(centre[static_cast<std::size_t>(face_neighbour_[f])] -
                                                centre[static_cast<std::size_t>(face_owner_[f])])
                                         : Vec3(x - centre[static_cast<std::size_t>(face_owner_[f])]);
    if (s.dot(d) < 0.0)
      std::reverse(face_nodes_.begin() + face_node_offsets_[f],
                   face_nodes_.begin() + face_node_offsets_[f + 1]);
  }
}

void Mesh::update_geometry() {
  const Index nf = n_faces(), nc = n_cells();
  face_area_vectors_.resize(static_cast<std::size_t>(nf));
  face_centroids_.resize(static_cast<std::size_t>(nf));
  for (Index f = 0; f < nf; ++f)
    face_geometry(dimension_, points_, face_nodes(f), face_area_vectors_[static_cast<std::size_t>(f)],
                  face_centroids_[static_cast<std::size_t>(f)]);
  // Cells as tetrahedra (3D) or triangles (2D) from an interior estimate to every triangle of
  // the faces' node-average fans: the exact volume and centroid of the triangulated cell, the
  // same triangulation the swept volumes use, so the discrete GCL holds to round-off.
  cell_volumes_.resize(static_cast<std::size_t>(nc));
  cell_centroids_.resize(static_cast<std::size_t>(nc));
  for (Index c = 0; c < nc; ++c) {
    const auto faces = cell_faces(c);
    Vec3 estimate = Vec3::Zero();
    for (Index f : faces) estimate += face_centroids_[static_cast<std::size_t>(f)];
    estimate /= static_cast<double>(faces.size());
    double volume = 0.0;
    Vec3 moment = Vec3::Zero();
    for (Index f : faces) {
      const double sign = face_owner_[f] == c ? 1.0 : -1.0;
      const auto nodes = face_nodes(f);
      if (dimension_ == 2) {
        const Vec3& a = points_[nodes[0]];
        const Vec3& b = points_[nodes[1]];
        const double v = sign * 0.5 * face_area_vectors_[static_cast<std::size_t>(f)].dot(a - estimate);
        volume += v;
        moment += v * (estimate + a + b) / 3.0;
        continue;
      }
      const std::size_t n = nodes.size();
      if (n == 3) {
        const Vec3& a = points_[nodes[0]];
        const double v = sign * face_area_vectors_[static_cast<std::size_t>(f)].dot(a - estimate) / 3.0;
        volume += v;
        moment += v * (estimate + a + points_[nodes[1]] + points_[nodes[2]]) / 4.0;
        continue;
      }
      Vec3 centre = Vec3::Zero();
      for (Index v : nodes) centre += points_[v];
      centre /= static_cast<double>(n);
      for (std::size_t i = 0; i < n; ++i) {
        const Vec3& p = points_[nodes[i]];
        const Vec3& q = points_[nodes[(i + 1) % n]];
        const double v = sign * (p - estimate).cross(q - estimate).dot(centre - estimate) / 6.0;
        volume += v;
        moment += v * (estimate + centre + p + q) / 4.0;
      }
    }
    cell_volumes_[static_cast<std::size_t>(c)] = volume;
    cell_centroids_[static_cast<std::size_t>(c)] = volume != 0.0 ? Vec3(moment / volume) : estimate;
  }
}

void Mesh::check_volumes() const {
  for (Index c = 0; c < n_cells(); ++c) {
    const double v = cell_volumes_[static_cast<std::size_t>(c)];
    if (!(v > 0.0) || !std::isfinite(v)) {
      const Vec3& x = cell_centroids_[static_cast<std::size_t>(c)];
      throw MeshError(fmt::format("mesh '{}': cell {} ({}) near ({:.6g}, {:.6g}, {:.6g}) has "
                                  "volume {:.3g}: degenerate or inverted", name_, c,
                                  cell_type_name(cell_types_[static_cast<std::size_t>(c)]), x.x(), x.y(), x.z(), v));
    }
  }
}

void Mesh::move_points(std::vector<Vec3> points) {
  if (points.size() != points_.size())
    throw MeshError(fmt::format("mesh '{}': move_points got {} points for {}", name_,
                                points.size(), points_.size()));
  // A motion that inverts a cell is refused and leaves the mesh as it was.
  std::swap(points_, points);
  update_geometry();
  try {
    check_volumes();
  } catch (const MeshError&) {
    std::swap(points_, points);
    update_geometry();
    throw;
  }
}

void Mesh::move_points_rigidly(std::vector<Vec3> points, const Eigen::Matrix3d& rotation,
                               const Vec3& translation) {
  if (points.size() != points_.size())
    throw MeshError(fmt::format("mesh '{}': move_points_rigidly got {} points for {}", name_,
                                points.size(), points_.size()));
  points_ = std::move(points);
  for (auto& x : face_centroids_) x = rotation * x + translation;
  for (auto& s : face_area_vectors_) s = rotation * s;
  for (auto& x : cell_centroids_) x = rotation * x + translation;
}

void Mesh::restore_rigid_placement(std::vector<Vec3> points, std::vector<Vec3> face_centroids,
                                   std::vector<Vec3> face_area_vectors, std::vector<Vec3> cell_centroids) {
  if (points.size() != points_.size() || face_centroids.size() != face_centroids_.size() ||
      face_area_vectors.size() != face_area_vectors_.size() || cell_centroids.size() != cell_centroids_.size())
    throw MeshError(fmt::format("mesh '{}': a rigid placement of {} points, {} faces and {} cells for {}, {} and {}",
                                name_, points.size(), face_centroids.size(), cell_centroids.size(),
                                points_.size(), face_centroids_.size(), cell_centroids_.size()));
  points_ = std::move(points);
  face_centroids_ = std::move(face_centroids);
  face_area_vectors_ = std::move(face_area_vectors);
  cell_centroids_ = std::move(cell_centroids);
}

void Mesh::renumber_cells(std::span<const Index> new_index) {
  const Index nc = n_cells();
  if (static_cast<Index>(new_index.size()) != nc)
    throw MeshError(fmt::format("mesh '{}': renumbering of {} cells given for {}", name_,
                                new_index.size(), nc));
  std::vector<Index> old_of(static_cast<std::size_t>(nc), kNone);
  for (Index c = 0; c < nc; ++c) {
    const Index n = new_index[static_cast<std::size_t>(c)];
    if (n < 0 || n >= nc || old_of[static_cast<std::size_t>(n)] != kNone)
      throw MeshError(fmt::format("mesh '{}': renumbering is not a permutation", name_));
    old_of[static_cast<std::size_t>(n)] = c;
  }
  std::vector<CellType> types(static_cast<std::size_t>(nc));
  std::vector<Index> offsets{0}, nodes;
  nodes.reserve(cell_nodes_.size());
  for (Index n = 0; n < nc; ++n) {
    const Index c = old_of[static_cast<std::size_t>(n)];
    types[static_cast<std::size_t>(n)] = cell_types_[static_cast<std::size_t>(c)];
    const auto cn = cell_nodes(c);
    nodes.insert(nodes.end(), cn.begin(), cn.end());
    offsets.push_back(static_cast<Index>(nodes.size()));
  }
  cell_types_ = std::move(types);
  cell_node_offsets_ = std::move(offsets);
  cell_nodes_ = std::move(nodes);
  std::vector<Index> owner(face_owner_.size()), neighbour(face_owner_.size(), kNone),
      patch(face_owner_.size(), kNone);
  for (Index f = 0; f < n_faces(); ++f) {
    owner[static_cast<std::size_t>(f)] = new_index[static_cast<std::size_t>(face_owner_[f])];
    if (f < n_internal_faces_)
      neighbour[static_cast<std::size_t>(f)] = new_index[static_cast<std::size_t>(face_neighbour_[f])];
    else
      patch[static_cast<std::size_t>(f)] = face_patch(f);
  }
  std::vector<std::string> names;
  for (const auto& p : patches_) names.push_back(p.name);
  std::vector<Index> face_offsets = std::move(face_node_offsets_), face_nodes = std::move(face_nodes_);
  finish(face_offsets, face_nodes, owner, neighbour, patch, std::move(names), "unassigned");
}

std::size_t Mesh::memory_bytes() const {
  auto bytes = [](const auto& v) { return v.capacity() * sizeof(v[0]); };
  return bytes(points_) + bytes(cell_types_) + bytes(cell_node_offsets_) + bytes(cell_nodes_) +
         bytes(cell_face_offsets_) + bytes(cell_faces_) + bytes(cell_neighbours_) + bytes(face_node_offsets_) +
         bytes(face_nodes_) + bytes(face_owner_) + bytes(face_neighbour_) +
         bytes(cell_centroids_) + bytes(cell_volumes_) + bytes(face_centroids_) +
         bytes(face_area_vectors_);
}

}  // namespace flapsim::cfd::mesh
