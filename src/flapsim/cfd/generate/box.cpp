#include "flapsim/cfd/generate/box.hpp"

#include <gmsh.h>

#include <cmath>
#include <string>

#include "flapsim/cfd/io/gmsh_reader.hpp"
#include "flapsim/cfd/io/gmsh_session.hpp"
#include "flapsim/core/error.hpp"

namespace flapsim::cfd::generate {
namespace {

void require(bool ok, const std::string& message) {
  if (!ok) throw ConfigError(message);
}

void check_counts(const char* fn, std::initializer_list<std::pair<const char*, int>> counts) {
  for (const auto& [name, n] : counts)
    require(n >= 1, std::string(fn) + ": " + name + " must be at least 1 (got " +
                        std::to_string(n) + ")");
}

// Base rectangle in the plane z, transfinite (and recombined unless simplex); returns the
// surface tag, its four lines in `lines` (bottom, right, top, left).
int add_rectangle(double x0, double y0, double x1, double y1, double z, int nx, int ny,
                  bool simplex, int (&lines)[4]) {
  namespace geo = gmsh::model::geo;
  const int p[4] = {geo::addPoint(x0, y0, z), geo::addPoint(x1, y0, z), geo::addPoint(x1, y1, z),
                    geo::addPoint(x0, y1, z)};
  for (int k = 0; k < 4; ++k) lines[k] = geo::addLine(p[k], p[(k + 1) % 4]);
  const int loop = geo::addCurveLoop({lines[0], lines[1], lines[2], lines[3]});
  const int surface = geo::addPlaneSurface({loop});
  geo::mesh::setTransfiniteCurve(lines[0], nx + 1);
  geo::mesh::setTransfiniteCurve(lines[2], nx + 1);
  geo::mesh::setTransfiniteCurve(lines[1], ny + 1);
  geo::mesh::setTransfiniteCurve(lines[3], ny + 1);
  geo::mesh::setTransfiniteSurface(surface);
  if (!simplex) geo::mesh::setRecombine(2, surface);
  return surface;
}

void add_named_group(int dim, const std::vector<int>& tags, const std::string& name) {
  const int group = gmsh::model::addPhysicalGroup(dim, tags);
  gmsh::model::setPhysicalName(dim, group, name);
}

}  // namespace

mesh::ElementBlock box_2d(double x0, double y0, double x1, double y1, int nx, int ny,
                          bool simplex) {
  require(x1 > x0, "box_2d: x1 must exceed x0");
  require(y1 > y0, "box_2d: y1 must exceed y0");
  check_counts("box_2d", {{"nx", nx}, {"ny", ny}});
  io::GmshSession session("generating box_2d");
  session.call([&] {
    gmsh::model::add("box_2d");
    int lines[4];
    const int surface = add_rectangle(x0, y0, x1, y1, 0.0, nx, ny, simplex, lines);
    gmsh::model::geo::synchronize();
    add_named_group(1, {lines[3]}, "left");
    add_named_group(1, {lines[1]}, "right");
    add_named_group(1, {lines[0]}, "bottom");
    add_named_group(1, {lines[2]}, "top");
    add_named_group(2, {surface}, "cells");
    gmsh::model::mesh::generate(2);
  });
  return io::detail::element_block_from_gmsh_model(session, "box_2d");
}

mesh::ElementBlock box_3d(const mesh::Vec3& lo, const mesh::Vec3& hi, int nx, int ny, int nz,
                          bool simplex) {
  for (int k = 0; k < 3; ++k)
    require(hi[k] > lo[k], std::string("box_3d: hi.") + "xyz"[k] + " must exceed lo." + "xyz"[k]);
  check_counts("box_3d", {{"nx", nx}, {"ny", ny}, {"nz", nz}});
  io::GmshSession session("generating box_3d");
  session.call([&] {
    gmsh::model::add("box_3d");
    int lines[4];
    const int base = add_rectangle(lo.x(), lo.y(), hi.x(), hi.y(), lo.z(), nx, ny, simplex, lines);
    // Extruded in nz layers: recombined quads give hexes, triangles without recombination tets.
    gmsh::vectorpair out;
    gmsh::model::geo::extrude({{2, base}}, 0.0, 0.0, hi.z() - lo.z(), out, {nz}, {}, !simplex);
    gmsh::model::geo::synchronize();
    // Sides found by their bounding boxes (robust to gmsh's ordering of extrusion results).
    const char* names[3][2] = {{"xmin", "xmax"}, {"ymin", "ymax"}, {"zmin", "zmax"}};
    std::vector<int> side[3][2];
    gmsh::vectorpair surfaces;
    gmsh::model::getEntities(surfaces, 2);
    const double eps = 1e-9 * (hi - lo).norm();
    for (const auto& [dim, tag] : surfaces) {
      double b[6];
      gmsh::model::getBoundingBox(dim, tag, b[0], b[1], b[2], b[3], b[4], b[5]);
      for (int k = 0; k < 3; ++k) {
        if (std::abs(b[k + 3] - b[k]) > eps) continue;
        side[k][std::abs(b[k] - lo[k]) <= eps ? 0 : 1].push_back(tag);
      }
    }
    for (int k = 0; k < 3; ++k)
      for (int s = 0; s < 2; ++s) add_named_group(2, side[k][s], names[k][s]);
    std::vector<int> volumes;
    for (const auto& [dim, tag] : out)
      if (dim == 3) volumes.push_back(tag);
    add_named_group(3, volumes, "cells");
    gmsh::model::mesh::generate(3);
  });
  return io::detail::element_block_from_gmsh_model(session, "box_3d");
}

}  // namespace flapsim::cfd::generate
