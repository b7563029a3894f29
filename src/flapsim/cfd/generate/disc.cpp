#include "flapsim/cfd/generate/disc.hpp"

#include <gmsh.h>

#include <cmath>
#include <string>

#include "flapsim/cfd/io/gmsh_reader.hpp"
#include "flapsim/cfd/io/gmsh_session.hpp"
#include "flapsim/core/error.hpp"

namespace flapsim::cfd::generate {

mesh::ElementBlock disc(const DiscParams& p) {
  if (!(std::isfinite(p.radius) && p.radius > 0.0))
    throw ConfigError("disc: radius must be positive");
  if (!(p.centre.allFinite() && p.centre.z() == 0.0))
    throw ConfigError("disc: centre must be finite with z = 0");
  if (p.n_around < 8 || p.n_around % 4 != 0)
    throw ConfigError("disc: n_around must be a multiple of 4 and at least 8 (got " +
                      std::to_string(p.n_around) + ")");
  io::GmshSession session("generating disc");
  session.call([&] {
    namespace geo = gmsh::model::geo;
    gmsh::model::add("disc");
    const int centre = geo::addPoint(p.centre.x(), p.centre.y(), 0.0);
    int pt[4], arc[4];
    for (int k = 0; k < 4; ++k) {
      const double t = k * M_PI / 2;
      pt[k] = geo::addPoint(p.centre.x() + p.radius * std::round(std::cos(t)),
                            p.centre.y() + p.radius * std::round(std::sin(t)), 0.0);
    }
    for (int k = 0; k < 4; ++k) {
      arc[k] = geo::addCircleArc(pt[k], centre, pt[(k + 1) % 4]);
      geo::mesh::setTransfiniteCurve(arc[k], p.n_around / 4 + 1);
    }
    const int surface = geo::addPlaneSurface({geo::addCurveLoop({arc[0], arc[1], arc[2], arc[3]})});
    geo::synchronize();
    const int outer = gmsh::model::addPhysicalGroup(1, {arc[0], arc[1], arc[2], arc[3]});
    gmsh::model::setPhysicalName(1, outer, "outer");
    const int cells = gmsh::model::addPhysicalGroup(2, {surface});
    gmsh::model::setPhysicalName(2, cells, "cells");
    gmsh::model::mesh::generate(2);
  });
  return io::detail::element_block_from_gmsh_model(session, "disc");
}

}  // namespace flapsim::cfd::generate
