// The thin-wing surface, prism layers and wing block (src/flapsim/cfd/generate/wing_*.hpp,
// prism_layers.hpp) against Steiner's formulas for the rounded solid, watertightness, exact
// volumes of the meshed region, and the finite-volume metrics the solver needs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <string>

#include "flapsim/aero/planform.hpp"
#include "flapsim/cfd/fvm/fv_geometry.hpp"
#include "flapsim/cfd/generate/prism_layers.hpp"
#include "flapsim/cfd/generate/wing_block.hpp"
#include "flapsim/cfd/generate/wing_surface.hpp"
#include "flapsim/cfd/mesh/mesh.hpp"
#include "flapsim/core/error.hpp"

namespace {

using namespace flapsim::cfd;
using flapsim::aero::Planform;
using mesh::Index;
using mesh::Vec3;
constexpr double pi = std::numbers::pi;

// MAV I wing (cases/wing/mav1_passive_p4.yaml): bio planform, 15.3 mm span, 4 mm chord.
Planform mav1() { return Planform::analytic(Planform::Shape::kBio, 15.3e-3, 4.0e-3, 0.8e-3, 0.6); }

// The surface as triangles (quads split on a diagonal): the same polyhedral surface the finite
// volumes see, up to the quads' slight non-planarity.
std::vector<std::array<Index, 3>> all_triangles(const generate::WingSurface& w) {
  std::vector<std::array<Index, 3>> t = w.triangles;
  for (const auto& q : w.quads) t.push_back({q[0], q[1], q[2]}), t.push_back({q[0], q[2], q[3]});
  return t;
}
double surface_area(const generate::WingSurface& w) {
  double a = 0;
  for (const auto& t : all_triangles(w))
    a += 0.5 * (w.points[t[1]] - w.points[t[0]]).cross(w.points[t[2]] - w.points[t[0]]).norm();
  return a;
}
double enclosed_volume(const generate::WingSurface& w) {  // divergence theorem
  double v = 0;
  for (const auto& t : all_triangles(w)) v += w.points[t[0]].dot(w.points[t[1]].cross(w.points[t[2]])) / 6.0;
  return v;
}

TEST(WingSurface, IsClosedAndOutwardAndMatchesSteinersFormulas) {
  for (const Planform& p :
       {mav1(), Planform::analytic(Planform::Shape::kRectangle, 2.0, 1.0, 0.25),
        Planform::analytic(Planform::Shape::kEllipse, 2.0, 1.0, 0.5)}) {
    generate::WingSurfaceParams sp;
    sp.thickness = 0.02 * p.section(0.5 * p.span()).chord();
    sp.size = p.span() / 40;
    sp.edge_segments = 16;
    const generate::WingSurface w = generate::wing_surface(p, sp);
    SCOPED_TRACE(p.shape_name());
    // Every edge in exactly two triangles, once each way: closed and consistently oriented.
    std::map<std::pair<Index, Index>, int> edges;
    for (const auto& t : w.triangles)
      for (int k = 0; k < 3; ++k) ++edges[{t[k], t[(k + 1) % 3]}];
    for (const auto& q : w.quads)
      for (int k = 0; k < 4; ++k) ++edges[{q[k], q[(k + 1) % 4]}];
    EXPECT_GT(w.quads.size(), w.triangles.size() / 4);
    for (const auto& [e, count] : edges) {
      ASSERT_EQ(count, 1);
      ASSERT_EQ(edges.count({e.second, e.first}), 1u);
    }
    // Outward: triangle normals agree with the exact point normals.
    Vec3 sum = Vec3::Zero();
    for (const auto& t : all_triangles(w)) {
      const Vec3 n = (w.points[t[1]] - w.points[t[0]]).cross(w.points[t[2]] - w.points[t[0]]);
      sum += n;
      for (Index k : t) ASSERT_GT(n.normalized().dot(w.normals[k]), 0.5);
    }
    EXPECT_LT(sum.norm(), 1e-12 * surface_area(w));
    // The polygonal half-round edge (16 segments) is within 0.7 % of the circle's length.
    const double a = 0.5 * sp.thickness;
    const double area = generate::rounded_wing_area(w.planform_area, w.outline_length, a);
    const double volume = generate::rounded_wing_volume(w.planform_area, w.outline_length, a);
    EXPECT_NEAR(surface_area(w) / area, 1.0, 1e-3);
    EXPECT_NEAR(enclosed_volume(w) / volume, 1.0, 1e-3);
    // The outline polygon converges to the planform's area.
    EXPECT_NEAR(w.planform_area / flapsim::aero::planform_moments(p).area, 1.0, 2e-3);
  }
}

TEST(WingSurface, BadParametersNameTheParameter) {
  generate::WingSurfaceParams sp;
  sp.size = 1e-3;
  EXPECT_THROW(generate::wing_surface(mav1(), sp), flapsim::ConfigError);
  sp.thickness = 1e-4;
  sp.size = 1.0;
  try {
    generate::wing_surface(mav1(), sp);
    FAIL();
  } catch (const flapsim::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("size"), std::string::npos) << e.what();
  }
}

TEST(PrismLayers, GrowGeometricallyAndRefuseToFold) {
  const auto h = generate::geometric_layer_heights(0.1, 2.0, 3);
  ASSERT_EQ(h.size(), 4u);
  EXPECT_DOUBLE_EQ(h[3], 0.7);
  // A square of two triangles, normals tilted inwards in x: the layers narrow it and, past
  // its half width, fold.
  const std::vector<Vec3> x{{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
  std::vector<Vec3> n;
  for (const Vec3& p : x) n.push_back(Vec3(-p.x(), 0.0, 1.0).normalized());
  const std::vector<std::array<Index, 3>> t{{0, 1, 2}, {0, 2, 3}};
  const auto layers = generate::extrude_prism_layers(x, n, t, {}, {0.0, 0.5});
  EXPECT_EQ(layers.prisms.size(), 2u);
  EXPECT_EQ(layers.points.size(), 8u);
  EXPECT_NEAR(layers.points[4].x(), -1 + 0.5 / std::sqrt(2.0), 1e-14);
  try {
    generate::extrude_prism_layers(x, n, t, {}, {0.0, 0.5, 2.0});
    FAIL();
  } catch (const flapsim::MeshError& e) {
    EXPECT_NE(std::string(e.what()).find("layer 2 folds"), std::string::npos) << e.what();
  }
}

TEST(WingBlock, Mav1WingFillsTheBoxWithValidPrismsAndTetrahedra) {
  generate::WingBlockParams p;
  p.thickness = 0.1e-3;
  p.cells_per_chord = 10;
  generate::WingBlockInfo info;
  const mesh::ElementBlock b = generate::wing_block(mav1(), p, &info);
  EXPECT_GT(info.prisms, 0);
  EXPECT_EQ(info.hexahedra, p.layers * info.pyramids);
  EXPECT_GT(info.tetrahedra, info.prisms / 4);
  EXPECT_EQ(b.n_cells(), info.prisms + info.hexahedra + info.pyramids + info.tetrahedra);
  const mesh::Mesh m = mesh::Mesh::from_elements(b);
  EXPECT_EQ(m.find_patch("unassigned"), -1);
  ASSERT_GE(m.find_patch("wall"), 0);
  ASSERT_GE(m.find_patch("outer"), 0);
  // The cells fill the box minus the (polyhedral) wing: exact up to round-off.
  generate::WingSurfaceParams sp;
  sp.thickness = p.thickness;
  sp.size = info.surface_size;
  const generate::WingSurface w = generate::wing_surface(mav1(), sp);
  const Vec3 box = info.box_hi - info.box_lo;
  EXPECT_NEAR(m.total_volume(), box.prod() - enclosed_volume(w), 1e-9 * box.prod());
  double wall_area = 0;
  const auto wall = m.patches()[m.find_patch("wall")];
  for (Index f = wall.start; f < wall.start + wall.size; ++f) wall_area += m.face_area(f);
  EXPECT_NEAR(wall_area, surface_area(w), 1e-9 * wall_area);  // quads are nearly planar
  // The solver's metrics: every owner-to-neighbour line crosses its face forwards (built without
  // throwing), and the prisms' faces are nearly orthogonal: report the worst angle.
  const fvm::FvGeometry g = fvm::FvGeometry::build(m);
  double worst_angle = 0;
  for (Index f = 0; f < m.n_faces(); ++f) {
    const Vec3 x_n = m.is_boundary_face(f) ? m.face_centroid(f) : m.cell_centroid(m.face_neighbour(f));
    const double d = (x_n - m.cell_centroid(m.face_owner(f))).norm();
    const double ang = std::acos(std::min(1.0, g.d_dot_n[f] / d));
    worst_angle = std::max(worst_angle, ang);
  }
  std::printf("wing block: %d prisms, %d hexahedra, %d pyramids, %d tets, worst non-orthogonality %.1f deg, skewness %.2f\n",
              info.prisms, info.hexahedra, info.pyramids, info.tetrahedra, worst_angle * 180 / pi, fvm::max_skewness(m, g));
  EXPECT_LT(worst_angle, 70 * pi / 180);  // OpenFOAM's checkMesh warns above 70 degrees
}

TEST(WingBlock, BadParametersNameTheParameterOrTheFold) {
  generate::WingBlockParams p;
  p.thickness = 0.1e-3;
  p.margin = 0.1e-3;
  try {
    generate::wing_block(mav1(), p);
    FAIL();
  } catch (const flapsim::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("margin"), std::string::npos) << e.what();
  }
  p = {};
  EXPECT_THROW(generate::wing_block(mav1(), p), flapsim::ConfigError);  // no thickness
  // A planform with a notch: its concave corner is sharper than the layers are thick.
  const Planform notched = Planform::table({0.0, 0.5, 1.0}, {0.4, 0.1, 0.4}, {0.2, 0.05, 0.2});
  p.thickness = 0.01;
  p.layers = 12;
  p.first_layer = 0.01;
  p.margin = 1.0;
  try {
    generate::wing_block(notched, p);
    FAIL();
  } catch (const flapsim::MeshError& e) {
    EXPECT_NE(std::string(e.what()).find("fold"), std::string::npos) << e.what();
  }
}

}  // namespace
