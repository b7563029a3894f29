#include "flapsim/cfd/generate/wing_block.hpp"

#include <gmsh.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <string>

#include <fmt/format.h>

#include "flapsim/cfd/generate/prism_layers.hpp"
#include "flapsim/cfd/generate/wing_surface.hpp"
#include "flapsim/cfd/io/gmsh_reader.hpp"
#include "flapsim/cfd/io/gmsh_session.hpp"
#include "flapsim/core/error.hpp"

namespace flapsim::cfd::generate {
namespace {

using mesh::Index;
using mesh::Vec3;

void require(bool ok, const std::string& message) {
  if (!ok) throw ConfigError("wing_block: " + message);
}

// gmsh entity tags: the discrete top-layer surface and the prism region get small tags, the
// built-in box starts at 1001, so the two never collide.
constexpr int kTopSurface = 1, kWallSurface = 2, kPrismVolume = 2, kBox = 1001;

// The box [lo, hi] in gmsh's built-in kernel; returns its six surfaces.
std::vector<int> add_box(const Vec3& lo, const Vec3& hi, double size) {
  namespace geo = gmsh::model::geo;
  auto corner = [&](int i, int j, int k) { return kBox + i + 2 * j + 4 * k; };
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i)
        geo::addPoint(i ? hi.x() : lo.x(), j ? hi.y() : lo.y(), k ? hi.z() : lo.z(), size,
                      corner(i, j, k));
  std::map<std::pair<int, int>, int> lines;
  int next_line = kBox;
  auto line = [&](int a, int b) {  // signed tag of the line a -> b
    if (auto it = lines.find({a, b}); it != lines.end()) return it->second;
    if (auto it = lines.find({b, a}); it != lines.end()) return -it->second;
    const int tag = geo::addLine(a, b, next_line++);
    lines[{a, b}] = tag;
    return tag;
  };
  std::vector<int> surfaces;
  int next_surface = kBox;
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side) {
      std::array<int, 4> c{};
      for (int q = 0; q < 4; ++q) {
        std::array<int, 3> ijk{};
        ijk[axis] = side;
        ijk[(axis + 1) % 3] = (q == 1 || q == 2) ? 1 : 0;
        ijk[(axis + 2) % 3] = (q >= 2) ? 1 : 0;
        c[q] = corner(ijk[0], ijk[1], ijk[2]);
      }
      const int loop = geo::addCurveLoop({line(c[0], c[1]), line(c[1], c[2]), line(c[2], c[3]),
                                          line(c[3], c[0])},
                                         next_surface);
      surfaces.push_back(geo::addPlaneSurface({loop}, next_surface++));
    }
  return surfaces;
}

// The resolved sizes of the block (defaults filled in), checked against each other.
WingBlockInfo resolve_sizes(const aero::Planform& planform, const WingBlockParams& p,
                            std::vector<double>& heights) {
  require(std::isfinite(p.cells_per_chord) && p.cells_per_chord >= 2 && p.cells_per_chord <= 1000,
          "cells_per_chord must be in [2, 1000]");
  require(p.layers >= 1 && p.layers <= 100, "layers must be in [1, 100]");
  require(std::isfinite(p.growth) && p.growth >= 1 && p.growth <= 3, "growth must be in [1, 3]");
  require(std::isfinite(p.first_layer) && p.first_layer >= 0, "first_layer must not be negative");
  require(std::isfinite(p.margin) && p.margin >= 0, "margin must not be negative");
  require(std::isfinite(p.far_size) && p.far_size >= 0, "far_size must not be negative");
  WingBlockInfo info;
  const double mean_chord = aero::planform_moments(planform).mean_chord;
  info.surface_size = mean_chord / p.cells_per_chord;
  info.first_layer = p.first_layer > 0
                         ? p.first_layer
                         : 0.5 * info.surface_size / std::pow(p.growth, p.layers - 1);
  info.margin = p.margin > 0 ? p.margin : mean_chord;
  info.far_size = p.far_size > 0 ? p.far_size : 4 * info.surface_size;
  heights = geometric_layer_heights(info.first_layer, p.growth, p.layers);
  info.layer_thickness = heights.back();
  require(info.margin > info.layer_thickness + 2 * info.surface_size,
          fmt::format("margin {:.4g} m leaves no room for tetrahedra beyond the {:.4g} m of prism "
                      "layers: give a margin above {:.4g} m or thinner layers",
                      info.margin, info.layer_thickness,
                      info.layer_thickness + 2 * info.surface_size));
  return info;
}

// The surface that bounds gmsh's tetrahedra: the top layer's triangles, and for each of its quads
// (gmsh meshes tetrahedra from triangles only) a pyramid's four sides; apex q is point n + q.
struct TopSurface {
  std::vector<Vec3> points;
  std::vector<std::array<Index, 3>> triangles;
};
TopSurface top_surface(const WingSurface& surface, const PrismLayers& layers) {
  const Index n = layers.points_per_layer;
  TopSurface top{{layers.points.end() - n, layers.points.end()}, surface.triangles};
  for (const auto& q : surface.quads) {
    Vec3 centre = Vec3::Zero(), normal = Vec3::Zero();
    double edge = 0;
    for (int k = 0; k < 4; ++k) {
      centre += 0.25 * top.points[q[k]];
      normal += surface.normals[q[k]];
      edge += 0.25 * (top.points[q[(k + 1) % 4]] - top.points[q[k]]).norm();
    }
    const auto apex = static_cast<Index>(top.points.size());
    top.points.push_back(centre + 0.5 * edge * normal.normalized());
    for (int k = 0; k < 4; ++k) top.triangles.push_back({q[k], q[(k + 1) % 4], apex});
  }
  return top;
}

void add_nodes(int dim, int tag, const Vec3* x, Index count, std::size_t first_tag) {
  std::vector<std::size_t> tags(static_cast<std::size_t>(count));
  std::vector<double> xyz;
  xyz.reserve(3 * tags.size());
  for (Index i = 0; i < count; ++i) {
    tags[static_cast<std::size_t>(i)] = first_tag + static_cast<std::size_t>(i);
    xyz.insert(xyz.end(), {x[i].x(), x[i].y(), x[i].z()});
  }
  gmsh::model::mesh::addNodes(dim, tag, tags, xyz);
}

// gmsh's tetrahedra between the top surface (a discrete surface, node tags 1..) and the box;
// returns the box's six surfaces. Inside a session.
std::vector<int> mesh_tetrahedra(const TopSurface& top, const WingBlockInfo& info) {
  namespace geo = gmsh::model::geo;
  gmsh::model::addDiscreteEntity(2, kTopSurface);
  add_nodes(2, kTopSurface, top.points.data(), static_cast<Index>(top.points.size()), 1);
  std::vector<std::size_t> nodes;
  for (const auto& t : top.triangles)
    for (Index k : t) nodes.push_back(1 + static_cast<std::size_t>(k));
  gmsh::model::mesh::addElementsByType(kTopSurface, 2, {}, nodes);  // 3-node triangles
  const std::vector<int> box = add_box(info.box_lo, info.box_hi, info.far_size);
  const int outer_loop = geo::addSurfaceLoop(box, kBox);
  const int inner_loop = geo::addSurfaceLoop({kTopSurface}, kBox + 1);
  geo::addVolume({outer_loop, inner_loop}, kBox);
  geo::synchronize();
  gmsh::option::setNumber("Mesh.MeshSizeMax", info.far_size);
  gmsh::option::setNumber("Mesh.MeshSizeFromCurvature", 0);
  gmsh::option::setNumber("Mesh.MeshSizeExtendFromBoundary", 1);
  gmsh::model::mesh::generate(3);
  return box;
}

// gmsh renumbers nodes while meshing: the top surface's tags found again by their (unchanged)
// coordinates; also returns the largest tag in use. Inside a session.
std::vector<std::size_t> retag_top_surface(const io::GmshSession& session, const TopSurface& top,
                                           std::size_t& max_tag) {
  std::map<std::array<double, 3>, Index> index;
  for (std::size_t i = 0; i < top.points.size(); ++i)
    index[{top.points[i].x(), top.points[i].y(), top.points[i].z()}] = static_cast<Index>(i);
  std::vector<std::size_t> tags;
  std::vector<double> xyz, param;
  gmsh::model::mesh::getNodes(tags, xyz, param, -1, -1, false, false);
  std::vector<std::size_t> top_tag(top.points.size(), 0);
  max_tag = 0;
  for (std::size_t k = 0; k < tags.size(); ++k) {
    max_tag = std::max(max_tag, tags[k]);
    const auto it = index.find({xyz[3 * k], xyz[3 * k + 1], xyz[3 * k + 2]});
    if (it != index.end()) top_tag[static_cast<std::size_t>(it->second)] = tags[k];
  }
  if (std::count(top_tag.begin(), top_tag.end(), std::size_t{0}) > 0)
    session.fail("a node of the top prism layer is missing after meshing");
  return top_tag;
}

// The wall, the layers below the top and their cells (prisms, hexahedra, the pyramids), added
// after meshing so that gmsh leaves them alone. Inside a session.
void add_layers(const WingSurface& surface, const PrismLayers& layers,
                const std::vector<std::size_t>& top_tag, std::size_t max_tag) {
  const Index n = layers.points_per_layer;
  const int top = layers.layers;
  auto tag_of = [&](int l, Index k) {  // node k of layer l
    return l == top ? top_tag[static_cast<std::size_t>(k)]
                    : max_tag + 1 + static_cast<std::size_t>(l) * n + static_cast<std::size_t>(k);
  };
  gmsh::model::addDiscreteEntity(2, kWallSurface);
  add_nodes(2, kWallSurface, layers.points.data(), n, tag_of(0, 0));
  gmsh::model::addDiscreteEntity(3, kPrismVolume);
  for (int l = 1; l < top; ++l)
    add_nodes(3, kPrismVolume, layers.points.data() + static_cast<std::size_t>(l) * n, n, tag_of(l, 0));
  auto elements = [&](int entity, int type, const auto& cells) {
    std::vector<std::size_t> nodes;
    for (const auto& cell : cells)
      for (Index k : cell) nodes.push_back(tag_of(static_cast<int>(k / n), k % n));
    gmsh::model::mesh::addElementsByType(entity, type, {}, nodes);
  };
  elements(kWallSurface, 2, surface.triangles);  // 3-node triangles, 4-node quads
  elements(kWallSurface, 3, surface.quads);
  elements(kPrismVolume, 6, layers.prisms);      // 6-node prisms, 8-node hexahedra
  elements(kPrismVolume, 5, layers.hexahedra);
  std::vector<std::size_t> pyramid_nodes;        // 5-node pyramids
  for (std::size_t q = 0; q < surface.quads.size(); ++q) {
    for (Index k : surface.quads[q]) pyramid_nodes.push_back(top_tag[static_cast<std::size_t>(k)]);
    pyramid_nodes.push_back(top_tag[static_cast<std::size_t>(n) + q]);
  }
  gmsh::model::mesh::addElementsByType(kPrismVolume, 7, {}, pyramid_nodes);
}

}  // namespace

mesh::ElementBlock wing_block(const aero::Planform& planform, const WingBlockParams& p,
                              WingBlockInfo* info_out) {
  std::vector<double> heights;
  WingBlockInfo info = resolve_sizes(planform, p, heights);
  WingSurfaceParams sp;
  sp.thickness = p.thickness;
  sp.size = info.surface_size;
  sp.edge_segments = p.edge_segments;
  const WingSurface surface = wing_surface(planform, sp);
  if (info.layer_thickness >= surface.concave_radius)
    throw MeshError(fmt::format(
        "wing_block: the planform outline curves inwards with radius {:.4g} m, less than the "
        "{:.4g} m of prism layers: they would fold; use fewer or thinner layers",
        surface.concave_radius, info.layer_thickness));
  info.planform_area = surface.planform_area;
  info.outline_length = surface.outline_length;
  const PrismLayers layers = extrude_prism_layers(surface.points, surface.normals,
                                                  surface.triangles, surface.quads, heights);
  const TopSurface top = top_surface(surface, layers);
  Vec3 lo = surface.points[0], hi = lo;
  for (const Vec3& x : surface.points) lo = lo.cwiseMin(x), hi = hi.cwiseMax(x);
  info.box_lo = lo - Vec3::Constant(info.margin);
  info.box_hi = hi + Vec3::Constant(info.margin);

  io::GmshSession session("generating the wing block");
  session.call([&] {
    gmsh::model::add("wing_block");
    const std::vector<int> box = mesh_tetrahedra(top, info);
    std::size_t max_tag = 0;
    const std::vector<std::size_t> top_tag = retag_top_surface(session, top, max_tag);
    add_layers(surface, layers, top_tag, max_tag);
    gmsh::model::setPhysicalName(2, gmsh::model::addPhysicalGroup(2, {kWallSurface}), "wall");
    if (p.side_patches) {
      const char* names[6] = {"xmin", "xmax", "ymin", "ymax", "zmin", "zmax"};
      for (int k = 0; k < 6; ++k)
        gmsh::model::setPhysicalName(2, gmsh::model::addPhysicalGroup(2, {box[k]}), names[k]);
    } else {
      gmsh::model::setPhysicalName(2, gmsh::model::addPhysicalGroup(2, box), "outer");
    }
    gmsh::model::setPhysicalName(3, gmsh::model::addPhysicalGroup(3, {kBox, kPrismVolume}), "cells");
  });
  mesh::ElementBlock block = io::detail::element_block_from_gmsh_model(session, "wing");
  info.prisms = static_cast<int>(layers.prisms.size());
  info.hexahedra = static_cast<int>(layers.hexahedra.size());
  info.pyramids = static_cast<int>(surface.quads.size());
  info.tetrahedra = block.n_cells() - info.prisms - info.hexahedra - info.pyramids;
  if (info_out) *info_out = info;
  return block;
}

}  // namespace flapsim::cfd::generate
