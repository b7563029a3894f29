#include "flapsim/cfd/io/gmsh_reader.hpp"

#include <gmsh.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <optional>
#include <span>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "flapsim/cfd/io/gmsh_session.hpp"
#include "flapsim/core/error.hpp"

namespace flapsim::cfd::io {
namespace {

using mesh::CellType;
using mesh::Index;

// gmsh's linear element type ids (gmsh's GmshDefines.h: MSH_LIN_2 = 1, MSH_TRI_3 = 2, ...).
constexpr int gmsh_line = 1, gmsh_tri = 2, gmsh_quad = 3, gmsh_tet = 4, gmsh_hex = 5,
              gmsh_prism = 6, gmsh_pyramid = 7;

// Linear gmsh cells have VTK's node order (the prism too: triangles 0-1-2 and 3-4-5 with edges
// 0-3, 1-4, 2-5, checked against gmsh's MPrism), so nodes are copied as they are.
std::optional<CellType> cell_type_of(int gmsh_type) {
  switch (gmsh_type) {
    case gmsh_tri: return CellType::triangle;
    case gmsh_quad: return CellType::quad;
    case gmsh_tet: return CellType::tetra;
    case gmsh_hex: return CellType::hexa;
    case gmsh_prism: return CellType::prism;
    case gmsh_pyramid: return CellType::pyramid;
    default: return std::nullopt;
  }
}

int gmsh_type_of(CellType t) {
  switch (t) {
    case CellType::triangle: return gmsh_tri;
    case CellType::quad: return gmsh_quad;
    case CellType::tetra: return gmsh_tet;
    case CellType::hexa: return gmsh_hex;
    case CellType::prism: return gmsh_prism;
    case CellType::pyramid: return gmsh_pyramid;
    default: return 0;
  }
}

struct ElementProperties {
  std::string name;
  int dim = 0;
  int order = 0;
  int n_nodes = 0;
};

ElementProperties properties(const GmshSession& session, int type) {
  ElementProperties p;
  session.call([&] {
    std::vector<double> local_coords;
    int n_primary = 0;
    gmsh::model::mesh::getElementProperties(type, p.name, p.dim, p.order, p.n_nodes, local_coords,
                                            n_primary);
  });
  return p;
}

Index checked_index(const GmshSession& session, std::size_t n, const char* what) {
  if (n > static_cast<std::size_t>(std::numeric_limits<Index>::max()))
    session.fail(std::string("too many ") + what + " for 32-bit indices");
  return static_cast<Index>(n);
}

// Maps gmsh node tags (any positive numbers) to positions in gmsh's node list.
class TagMap {
 public:
  TagMap(const std::vector<std::size_t>& tags) {
    std::size_t max_tag = 0;
    for (std::size_t t : tags) max_tag = std::max(max_tag, t);
    // Dense lookup when tags are nearly contiguous (the usual case), a hash map otherwise.
    if (max_tag <= 2 * tags.size() + 1024) {
      dense_.assign(max_tag + 1, -1);
      for (std::size_t i = 0; i < tags.size(); ++i) dense_[tags[i]] = static_cast<long>(i);
    } else {
      for (std::size_t i = 0; i < tags.size(); ++i) sparse_[tags[i]] = static_cast<long>(i);
    }
  }
  /// Position of the node with this tag, or -1.
  long find(std::size_t tag) const {
    if (!dense_.empty() || sparse_.empty()) return tag < dense_.size() ? dense_[tag] : -1;
    auto it = sparse_.find(tag);
    return it == sparse_.end() ? -1 : it->second;
  }

 private:
  std::vector<long> dense_;
  std::unordered_map<std::size_t, long> sparse_;
};

}  // namespace

namespace detail {

mesh::ElementBlock element_block_from_gmsh_model(const GmshSession& session, std::string name) {
  std::vector<std::size_t> node_tags;
  std::vector<double> coords;
  session.call([&] {
    std::vector<double> parametric;
    gmsh::model::mesh::getNodes(node_tags, coords, parametric, -1, -1, false, false);
  });
  if (node_tags.empty()) session.fail("no nodes (empty or truncated file?)");
  if (coords.size() != 3 * node_tags.size()) session.fail("node coordinates do not match nodes");
  const TagMap tag_map(node_tags);

  std::vector<int> types;
  std::vector<std::vector<std::size_t>> element_tags, element_nodes;
  session.call([&] { gmsh::model::mesh::getElements(types, element_tags, element_nodes, -1, -1); });

  int dim = 0;
  for (int type : types) dim = std::max(dim, properties(session, type).dim);
  if (dim < 2) session.fail("no 2D or 3D elements (empty or truncated file?)");

  mesh::ElementBlock block;
  block.name = std::move(name);
  block.dimension = dim;
  std::vector<Index> new_index(node_tags.size(), -1);  // gmsh node position -> block node
  std::vector<long> cell_node_pos;  // gmsh node positions of the cells, in order
  std::vector<Index> nodes;
  auto node_position = [&](std::size_t tag) {
    const long pos = tag_map.find(tag);
    if (pos < 0) session.fail("element refers to missing node " + std::to_string(tag));
    return pos;
  };

  for (std::size_t t = 0; t < types.size(); ++t) {
    const ElementProperties p = properties(session, types[t]);
    if (p.dim != dim) continue;
    if (p.order > 1) session.fail("second-order elements are not supported (" + p.name + ")");
    const std::optional<CellType> cell_type = cell_type_of(types[t]);
    if (!cell_type) session.fail("unsupported element type " + p.name);
    const std::size_t n = static_cast<std::size_t>(p.n_nodes);
    if (element_nodes[t].size() != n * element_tags[t].size())
      session.fail("element node lists do not match element type " + p.name);
    for (std::size_t e = 0; e < element_tags[t].size(); ++e) {
      nodes.clear();
      for (std::size_t k = 0; k < n; ++k) {
        const long pos = node_position(element_nodes[t][e * n + k]);
        if (new_index[pos] < 0)
          new_index[pos] = checked_index(session, cell_node_pos.size(), "nodes"),
          cell_node_pos.push_back(pos);
        nodes.push_back(new_index[pos]);
      }
      block.add_cell(*cell_type, nodes);
    }
  }
  checked_index(session, block.cell_types.size(), "cells");

  block.points.reserve(cell_node_pos.size());
  for (long pos : cell_node_pos)
    block.points.emplace_back(coords[3 * pos], coords[3 * pos + 1], coords[3 * pos + 2]);
  if (dim == 2) {
    // 2D blocks lie in z = 0; a mesh in another plane z = const is moved there.
    double zmin = block.points[0].z(), zmax = zmin, extent = 0.0;
    for (const auto& p : block.points) {
      zmin = std::min(zmin, p.z());
      zmax = std::max(zmax, p.z());
      extent = std::max({extent, std::abs(p.x() - block.points[0].x()),
                         std::abs(p.y() - block.points[0].y())});
    }
    if (zmax - zmin > 1e-10 * extent)
      session.fail("2D mesh does not lie in a plane z = const (z from " + std::to_string(zmin) +
                   " to " + std::to_string(zmax) + ")");
    for (auto& p : block.points) p.z() = 0.0;
  }

  // Boundary faces: elements of dimension dim-1 in physical groups. An element in several groups
  // goes to the first only (the mesh wants each boundary face once).
  gmsh::vectorpair groups;
  session.call([&] { gmsh::model::getPhysicalGroups(groups, dim - 1); });
  std::unordered_set<std::size_t> taken;
  for (const auto& [group_dim, group_tag] : groups) {
    std::string patch_name;
    std::vector<int> entities;
    session.call([&, gd = group_dim, gt = group_tag] {
      gmsh::model::getPhysicalName(gd, gt, patch_name);
      gmsh::model::getEntitiesForPhysicalGroup(gd, gt, entities);
    });
    if (patch_name.empty()) patch_name = "physical_" + std::to_string(group_tag);
    Index patch = -1;  // created with its first face: a group whose faces are all taken adds none
    for (int entity : entities) {
      std::vector<int> face_types;
      std::vector<std::vector<std::size_t>> face_tags, face_nodes;
      session.call([&, gd = group_dim] {
        gmsh::model::mesh::getElements(face_types, face_tags, face_nodes, gd, entity);
      });
      for (std::size_t t = 0; t < face_types.size(); ++t) {
        const ElementProperties p = properties(session, face_types[t]);
        if (p.order > 1) session.fail("second-order elements are not supported (" + p.name + ")");
        const bool ok = dim == 2 ? face_types[t] == gmsh_line
                                 : (face_types[t] == gmsh_tri || face_types[t] == gmsh_quad);
        if (!ok) session.fail("unsupported boundary element type " + p.name);
        const std::size_t n = static_cast<std::size_t>(p.n_nodes);
        if (face_nodes[t].size() != n * face_tags[t].size())
          session.fail("element node lists do not match element type " + p.name);
        for (std::size_t e = 0; e < face_tags[t].size(); ++e) {
          if (!taken.insert(face_tags[t][e]).second) continue;
          nodes.clear();
          for (std::size_t k = 0; k < n; ++k) {
            const long pos = node_position(face_nodes[t][e * n + k]);
            if (new_index[pos] < 0)
              session.fail("boundary element " + std::to_string(face_tags[t][e]) + " of '" +
                           patch_name + "' uses a node of no cell");
            nodes.push_back(new_index[pos]);
          }
          if (patch < 0) patch = block.patch_index(patch_name);
          block.add_boundary_face(patch, nodes);
        }
      }
    }
  }
  return block;
}

}  // namespace detail

mesh::ElementBlock read_gmsh(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext != ".msh") throw IoError("'" + file + "': not a .msh file");
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw IoError("cannot read '" + file + "': no such file");
  GmshSession session("reading '" + file + "'");
  // merge, not open: open ignores a missing file and would treat a .geo as a project.
  session.call([&] { gmsh::merge(file); });
  return detail::element_block_from_gmsh_model(session, path.stem().string());
}

namespace {

// Adds the cells or faces of one entity, grouped by gmsh type, numbering elements from
// `next_tag`. `nodes_of(i)` and `type_of(i)` describe item i of `count`.
template <class NodesOf, class TypeOf>
void add_elements(const GmshSession& session, int entity, std::size_t count,
                  NodesOf nodes_of, TypeOf type_of, std::size_t& next_tag) {
  std::unordered_map<int, std::pair<std::vector<std::size_t>, std::vector<std::size_t>>> by_type;
  for (std::size_t i = 0; i < count; ++i) {
    const int type = type_of(i);
    auto& [tags, nodes] = by_type[type];
    tags.push_back(next_tag++);
    for (Index n : nodes_of(i)) nodes.push_back(static_cast<std::size_t>(n) + 1);
  }
  std::vector<int> order;
  for (const auto& kv : by_type) order.push_back(kv.first);
  std::sort(order.begin(), order.end());  // deterministic files
  for (int type : order) {
    auto& [tags, nodes] = by_type[type];
    session.call([&] { gmsh::model::mesh::addElementsByType(entity, type, tags, nodes); });
  }
}

struct FaceSource {
  std::vector<std::string> names;
  std::vector<std::vector<std::span<const Index>>> faces;  // per patch
};

void write_model(const std::filesystem::path& path, const std::string& name, int dim,
                 const std::vector<mesh::Vec3>& points, Index n_cells,
                 const std::function<CellType(Index)>& cell_type,
                 const std::function<std::span<const Index>(Index)>& cell_nodes,
                 const FaceSource& faces, const GmshWriteOptions& options) {
  const std::string file = path.string();
  if (options.version != 4.1 && options.version != 2.2)
    throw ConfigError("gmsh file version " + std::to_string(options.version) +
                      " (supported: 4.1, 2.2)");
  GmshSession session("writing '" + file + "'");
  for (Index c = 0; c < n_cells; ++c)
    if (gmsh_type_of(cell_type(c)) == 0)
      session.fail(std::string("a ") + std::string(mesh::cell_type_name(cell_type(c))) +
                   " cell cannot be written to a .msh file");
  session.call([&] {
    gmsh::model::add(name.empty() ? "flapsim" : name);
    gmsh::model::addDiscreteEntity(dim, 1);
    std::vector<std::size_t> tags(points.size());
    std::vector<double> xyz(3 * points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
      tags[i] = i + 1;
      for (int k = 0; k < 3; ++k) xyz[3 * i + k] = points[i][k];
    }
    gmsh::model::mesh::addNodes(dim, 1, tags, xyz);
  });
  std::size_t next_tag = 1;
  add_elements(
      session, 1, static_cast<std::size_t>(n_cells),
      [&](std::size_t i) { return cell_nodes(static_cast<Index>(i)); },
      [&](std::size_t i) { return gmsh_type_of(cell_type(static_cast<Index>(i))); }, next_tag);
  session.call([&] {
    gmsh::model::addPhysicalGroup(dim, {1}, 1);
    gmsh::model::setPhysicalName(dim, 1, "cells");
  });
  for (std::size_t p = 0; p < faces.names.size(); ++p) {
    const int entity = static_cast<int>(p) + 1;
    const auto& list = faces.faces[p];
    for (const auto& f : list)
      if (dim == 2 ? f.size() != 2 : (f.size() != 3 && f.size() != 4))
        session.fail("patch '" + faces.names[p] + "' has a " + std::to_string(f.size()) +
                     "-node face, not representable in a .msh file");
    session.call([&] { gmsh::model::addDiscreteEntity(dim - 1, entity); });
    add_elements(
        session, entity, list.size(), [&](std::size_t i) { return list[i]; },
        [&](std::size_t i) {
          return dim == 2 ? gmsh_line : (list[i].size() == 3 ? gmsh_tri : gmsh_quad);
        },
        next_tag);
    session.call([&] {
      gmsh::model::addPhysicalGroup(dim - 1, {entity}, entity);
      gmsh::model::setPhysicalName(dim - 1, entity, faces.names[p]);
    });
  }
  session.call([&] {
    gmsh::option::setNumber("Mesh.MshFileVersion", options.version);
    gmsh::option::setNumber("Mesh.Binary", options.binary ? 1 : 0);
    gmsh::option::setNumber("Mesh.SaveAll", 0);  // everything is in a physical group
    gmsh::write(file);
  });
}

}  // namespace

void write_gmsh(const std::filesystem::path& path, const mesh::ElementBlock& block,
                const GmshWriteOptions& options) {
  FaceSource faces;
  faces.names = block.patch_names;
  faces.faces.resize(block.patch_names.size());
  for (Index f = 0; f < block.n_boundary_faces(); ++f) {
    const Index p = block.boundary_face_patch[f];
    if (p < 0 || p >= static_cast<Index>(faces.names.size()))
      throw IoError("writing '" + path.string() + "': boundary face with a bad patch index");
    faces.faces[p].emplace_back(block.boundary_face_nodes.data() + block.boundary_face_offsets[f],
                                static_cast<std::size_t>(block.boundary_face_offsets[f + 1] -
                                                         block.boundary_face_offsets[f]));
  }
  write_model(
      path, block.name, block.dimension, block.points, block.n_cells(),
      [&](Index c) { return block.cell_types[c]; },
      [&](Index c) {
        return std::span<const Index>(
            block.cell_nodes.data() + block.cell_node_offsets[c],
            static_cast<std::size_t>(block.cell_node_offsets[c + 1] - block.cell_node_offsets[c]));
      },
      faces, options);
}

void write_gmsh(const std::filesystem::path& path, const mesh::Mesh& mesh,
                const GmshWriteOptions& options) {
  FaceSource faces;
  for (const mesh::Patch& patch : mesh.patches()) {
    faces.names.push_back(patch.name);
    auto& list = faces.faces.emplace_back();
    for (Index f = patch.start; f < patch.start + patch.size; ++f) list.push_back(mesh.face_nodes(f));
  }
  write_model(
      path, mesh.name(), mesh.dimension(), mesh.points(), mesh.n_cells(),
      [&](Index c) { return mesh.cell_type(c); }, [&](Index c) { return mesh.cell_nodes(c); },
      faces, options);
}

}  // namespace flapsim::cfd::io
