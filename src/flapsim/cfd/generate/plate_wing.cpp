#include "flapsim/cfd/generate/plate_wing.hpp"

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

void require_positive(double v, const char* name) {
  require(std::isfinite(v) && v > 0.0, std::string("plate_wing: ") + name + " must be positive");
}

}  // namespace

mesh::ElementBlock plate_wing(const PlateWingParams& p) {
  require_positive(p.chord, "chord");
  require_positive(p.span, "span");
  require_positive(p.thickness, "thickness");
  require_positive(p.wall_size, "wall_size");
  require_positive(p.far_size, "far_size");
  require(p.centre.allFinite() && p.box_lo.allFinite() && p.box_hi.allFinite(),
          "plate_wing: centre, box_lo and box_hi must be finite");
  const mesh::Vec3 half(p.chord / 2, p.thickness / 2, p.span / 2);
  const mesh::Vec3 plate_lo = p.centre - half, plate_hi = p.centre + half;
  for (int k = 0; k < 3; ++k)
    require(p.box_lo[k] < plate_lo[k] && plate_hi[k] < p.box_hi[k],
            std::string("plate_wing: the plate must lie strictly inside [box_lo, box_hi] (") +
                "xyz"[k] + ")");

  io::GmshSession session("generating plate_wing");
  session.call([&] {
    namespace occ = gmsh::model::occ;
    gmsh::model::add("plate_wing");
    const mesh::Vec3 box_size = p.box_hi - p.box_lo, plate_size = plate_hi - plate_lo;
    const int box = occ::addBox(p.box_lo.x(), p.box_lo.y(), p.box_lo.z(), box_size.x(),
                                box_size.y(), box_size.z());
    const int plate = occ::addBox(plate_lo.x(), plate_lo.y(), plate_lo.z(), plate_size.x(),
                                  plate_size.y(), plate_size.z());
    gmsh::vectorpair out;
    std::vector<gmsh::vectorpair> out_map;
    occ::cut({{3, box}}, {{3, plate}}, out, out_map);
    occ::synchronize();

    // Plate entities (inside the plate's bounding box, up to round-off) get wall_size; the box's
    // get far_size. Sizes at points extend into the volume, grading the tets outwards.
    const double eps = 1e-7 * box_size.norm();
    auto on_plate = [&](int dim, int tag) {
      double b[6];
      gmsh::model::getBoundingBox(dim, tag, b[0], b[1], b[2], b[3], b[4], b[5]);
      for (int k = 0; k < 3; ++k)
        if (b[k] < plate_lo[k] - eps || b[k + 3] > plate_hi[k] + eps) return false;
      return true;
    };
    gmsh::vectorpair points;
    gmsh::model::getEntities(points, 0);
    for (const auto& pt : points)
      gmsh::model::mesh::setSize({pt}, on_plate(pt.first, pt.second) ? p.wall_size : p.far_size);
    gmsh::option::setNumber("Mesh.MeshSizeFromCurvature", 0);
    gmsh::option::setNumber("Mesh.MeshSizeExtendFromBoundary", 1);
    gmsh::option::setNumber("Mesh.MeshSizeMax", p.far_size);

    std::vector<int> wall, outer, volumes;
    gmsh::vectorpair surfaces;
    gmsh::model::getEntities(surfaces, 2);
    for (const auto& [dim, tag] : surfaces) (on_plate(dim, tag) ? wall : outer).push_back(tag);
    for (const auto& [dim, tag] : out)
      if (dim == 3) volumes.push_back(tag);
    const int wall_group = gmsh::model::addPhysicalGroup(2, wall);
    gmsh::model::setPhysicalName(2, wall_group, "wall");
    const int outer_group = gmsh::model::addPhysicalGroup(2, outer);
    gmsh::model::setPhysicalName(2, outer_group, "outer");
    const int cells = gmsh::model::addPhysicalGroup(3, volumes);
    gmsh::model::setPhysicalName(3, cells, "cells");
    gmsh::model::mesh::generate(3);
  });
  return io::detail::element_block_from_gmsh_model(session, "plate_wing");
}

}  // namespace flapsim::cfd::generate
