#include "flapsim/cfd/generate/o_grid.hpp"

#include <gmsh.h>

#include <cmath>
#include <numbers>
#include <string>

#include "flapsim/cfd/io/gmsh_reader.hpp"
#include "flapsim/cfd/io/gmsh_session.hpp"
#include "flapsim/core/error.hpp"

namespace flapsim::cfd::generate {
namespace {

void require(bool ok, const std::string& message) {
  if (!ok) throw ConfigError(message);
}

void check_common(const char* fn, const mesh::Vec3& centre, int n_around, int n_radial,
                  double growth) {
  const std::string f = fn;
  require(centre.allFinite() && centre.z() == 0.0, f + ": centre must be finite with z = 0");
  require(n_around >= 8 && n_around % 4 == 0,
          f + ": n_around must be a multiple of 4 and at least 8 (got " +
              std::to_string(n_around) + ")");
  require(n_radial >= 2, f + ": n_radial must be at least 2 (got " + std::to_string(n_radial) + ")");
  require(std::isfinite(growth) && growth > 0.0, f + ": growth must be positive");
}

// Wall and outer curves, each as an ellipse (x, y semi-axes in the rotated frame).
struct Ring {
  double a, b;
};

mesh::ElementBlock generate(const char* fn, const mesh::Vec3& centre, double angle, Ring wall,
                            Ring outer, int n_around, int n_radial, double growth) {
  io::GmshSession session(std::string("generating ") + fn);
  session.call([&] {
    namespace geo = gmsh::model::geo;
    gmsh::model::add(fn);
    const double c = std::cos(angle), s = std::sin(angle);
    auto point = [&](double u, double v) {
      return geo::addPoint(centre.x() + c * u - s * v, centre.y() + s * u + c * v, 0.0);
    };
    const int centre_tag = geo::addPoint(centre.x(), centre.y(), 0.0);
    // Quarter points at parametric angles 0, pi/2, pi, 3pi/2 of each ring.
    int wall_pt[4], outer_pt[4];
    for (int k = 0; k < 4; ++k) {
      const double t = k * std::numbers::pi / 2;
      const double ct = std::round(std::cos(t)), st = std::round(std::sin(t));
      wall_pt[k] = point(wall.a * ct, wall.b * st);
      outer_pt[k] = point(outer.a * ct, outer.b * st);
    }
    // Quarter arcs (circle arcs where the ring is round; an ellipse arc needs a point on the
    // major axis).
    auto arc = [&](const Ring& r, const int (&pt)[4], int k) {
      if (r.a == r.b) return geo::addCircleArc(pt[k], centre_tag, pt[(k + 1) % 4]);
      const int major = r.a > r.b ? pt[0] : pt[1];
      return geo::addEllipseArc(pt[k], centre_tag, major, pt[(k + 1) % 4]);
    };
    int wall_arc[4], outer_arc[4], radial[4];
    for (int k = 0; k < 4; ++k) {
      wall_arc[k] = arc(wall, wall_pt, k);
      outer_arc[k] = arc(outer, outer_pt, k);
      radial[k] = geo::addLine(wall_pt[k], outer_pt[k]);  // wall outwards: growth > 1 grows out
    }
    std::vector<int> surfaces;
    for (int k = 0; k < 4; ++k) {
      const int loop =
          geo::addCurveLoop({wall_arc[k], radial[(k + 1) % 4], -outer_arc[k], -radial[k]});
      surfaces.push_back(geo::addPlaneSurface({loop}));
    }
    for (int k = 0; k < 4; ++k) {
      geo::mesh::setTransfiniteCurve(wall_arc[k], n_around / 4 + 1);
      geo::mesh::setTransfiniteCurve(outer_arc[k], n_around / 4 + 1);
      geo::mesh::setTransfiniteCurve(radial[k], n_radial + 1, "Progression", growth);
      geo::mesh::setTransfiniteSurface(surfaces[k]);
      geo::mesh::setRecombine(2, surfaces[k]);
    }
    geo::synchronize();
    const int wall_group =
        gmsh::model::addPhysicalGroup(1, {wall_arc[0], wall_arc[1], wall_arc[2], wall_arc[3]});
    gmsh::model::setPhysicalName(1, wall_group, "wall");
    const int outer_group =
        gmsh::model::addPhysicalGroup(1, {outer_arc[0], outer_arc[1], outer_arc[2], outer_arc[3]});
    gmsh::model::setPhysicalName(1, outer_group, "outer");
    const int cells = gmsh::model::addPhysicalGroup(2, surfaces);
    gmsh::model::setPhysicalName(2, cells, "cells");
    gmsh::model::mesh::generate(2);
  });
  return io::detail::element_block_from_gmsh_model(session, fn);
}

}  // namespace

mesh::ElementBlock o_grid(const OGridParams& p) {
  require(std::isfinite(p.radius) && p.radius > 0.0, "o_grid: radius must be positive");
  require(std::isfinite(p.outer_radius) && p.outer_radius > p.radius,
          "o_grid: outer_radius must exceed radius");
  check_common("o_grid", p.centre, p.n_around, p.n_radial, p.growth);
  return generate("o_grid", p.centre, 0.0, {p.radius, p.radius}, {p.outer_radius, p.outer_radius},
                  p.n_around, p.n_radial, p.growth);
}

mesh::ElementBlock ellipse_o_grid(const EllipseOGridParams& p) {
  require(std::isfinite(p.semi_axis_a) && p.semi_axis_a > 0.0,
          "ellipse_o_grid: semi_axis_a must be positive");
  require(std::isfinite(p.semi_axis_b) && p.semi_axis_b > 0.0,
          "ellipse_o_grid: semi_axis_b must be positive");
  require(std::isfinite(p.angle), "ellipse_o_grid: angle must be finite");
  const Ring wall{p.semi_axis_a, p.semi_axis_b};
  const Ring outer = p.outer_ellipse
                         ? Ring{p.outer_radius, p.outer_radius * p.semi_axis_b / p.semi_axis_a}
                         : Ring{p.outer_radius, p.outer_radius};
  // The outer ring must enclose the wall (scaled ellipse: outer_radius > a; circle: > max(a, b)).
  require(std::isfinite(p.outer_radius) && outer.a > wall.a && outer.b > wall.b,
          "ellipse_o_grid: outer_radius must exceed the ellipse's semi-axes");
  check_common("ellipse_o_grid", p.centre, p.n_around, p.n_radial, p.growth);
  return generate("ellipse_o_grid", p.centre, p.angle, wall, outer, p.n_around, p.n_radial,
                  p.growth);
}

}  // namespace flapsim::cfd::generate
