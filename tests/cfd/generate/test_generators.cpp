// Mesh generators (src/flapsim/cfd/generate/): counts, patches and the volumes of the built
// meshes against the analytic domains.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <string>

#include "flapsim/cfd/generate/box.hpp"
#include "flapsim/cfd/generate/o_grid.hpp"
#include "flapsim/cfd/generate/plate_wing.hpp"
#include "flapsim/cfd/mesh/mesh.hpp"
#include "flapsim/core/error.hpp"

// gmsh 4.8 leaks on some of its error paths (see tests/cfd/io/test_gmsh.cpp); ignore
// allocations inside libgmsh under LeakSanitizer.
extern "C" const char* __lsan_default_suppressions() { return "leak:libgmsh.so\n"; }

namespace {

using namespace flapsim::cfd;
using flapsim::ConfigError;
using mesh::CellType;
using mesh::ElementBlock;
using mesh::Mesh;
using mesh::Vec3;
constexpr double pi = std::numbers::pi;

std::map<std::string, int> patch_sizes(const ElementBlock& b) {
  std::map<std::string, int> sizes;
  for (auto p : b.boundary_face_patch) ++sizes[b.patch_names.at(p)];
  return sizes;
}

bool all_of_type(const ElementBlock& b, CellType t) {
  return std::all_of(b.cell_types.begin(), b.cell_types.end(), [t](CellType c) { return c == t; });
}

// Expects `f` to throw a ConfigError whose message contains `what`.
template <class F>
void expect_config_error(F f, const std::string& what) {
  try {
    f();
    ADD_FAILURE() << "no ConfigError for " << what;
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
  }
}

TEST(Box, QuadsIn2D) {
  const ElementBlock b = generate::box_2d(0.0, -1.0, 2.0, 0.5, 8, 4);
  EXPECT_EQ(b.dimension, 2);
  EXPECT_EQ(b.n_cells(), 32);
  EXPECT_EQ(b.points.size(), 45u);
  EXPECT_TRUE(all_of_type(b, CellType::quad));
  const std::map<std::string, int> expected{{"left", 4}, {"right", 4}, {"bottom", 8}, {"top", 8}};
  EXPECT_EQ(patch_sizes(b), expected);
  const Mesh m = Mesh::from_elements(b);
  EXPECT_NEAR(m.total_volume(), 3.0, 1e-12);
  EXPECT_EQ(m.find_patch("unassigned"), -1);
  // Cartesian: every cell has the same area.
  for (double v : m.cell_volumes()) EXPECT_NEAR(v, 3.0 / 32, 1e-12);
}

TEST(Box, TrianglesIn2D) {
  const ElementBlock b = generate::box_2d(0.0, 0.0, 1.0, 1.0, 5, 3, true);
  EXPECT_TRUE(all_of_type(b, CellType::triangle));
  EXPECT_EQ(b.n_cells(), 30);
  const std::map<std::string, int> expected{{"left", 3}, {"right", 3}, {"bottom", 5}, {"top", 5}};
  EXPECT_EQ(patch_sizes(b), expected);
  EXPECT_NEAR(Mesh::from_elements(b).total_volume(), 1.0, 1e-12);
}

TEST(Box, HexesIn3D) {
  const ElementBlock b = generate::box_3d(Vec3(0, 0, 0), Vec3(1, 2, 3), 3, 4, 5);
  EXPECT_EQ(b.dimension, 3);
  EXPECT_EQ(b.n_cells(), 60);
  EXPECT_EQ(b.points.size(), 4u * 5 * 6);
  EXPECT_TRUE(all_of_type(b, CellType::hexa));
  const std::map<std::string, int> expected{{"xmin", 20}, {"xmax", 20}, {"ymin", 15},
                                            {"ymax", 15}, {"zmin", 12}, {"zmax", 12}};
  EXPECT_EQ(patch_sizes(b), expected);
  const Mesh m = Mesh::from_elements(b);
  EXPECT_NEAR(m.total_volume(), 6.0, 1e-12);
  EXPECT_EQ(m.find_patch("unassigned"), -1);
  for (double v : m.cell_volumes()) EXPECT_NEAR(v, 0.1, 1e-12);
}

TEST(Box, TetsIn3D) {
  const ElementBlock b = generate::box_3d(Vec3(-1, -1, -1), Vec3(1, 1, 1), 2, 2, 2, true);
  EXPECT_TRUE(all_of_type(b, CellType::tetra));
  EXPECT_EQ(b.n_cells(), 8 * 6);
  const auto sizes = patch_sizes(b);
  for (const char* side : {"xmin", "xmax", "ymin", "ymax", "zmin", "zmax"})
    EXPECT_EQ(sizes.at(side), 8) << side;
  const Mesh m = Mesh::from_elements(b);
  EXPECT_NEAR(m.total_volume(), 8.0, 1e-12);
  EXPECT_EQ(m.find_patch("unassigned"), -1);
}

TEST(Box, BadParametersNameTheParameter) {
  expect_config_error([] { generate::box_2d(0, 0, 0, 1, 2, 2); }, "x1");
  expect_config_error([] { generate::box_2d(0, 0, 1, 1, 0, 2); }, "nx");
  expect_config_error([] { generate::box_3d(Vec3(0, 0, 0), Vec3(1, 1, -1), 2, 2, 2); }, "hi.z");
  expect_config_error([] { generate::box_3d(Vec3(0, 0, 0), Vec3(1, 1, 1), 2, 2, 0); }, "nz");
}

// Area of the annulus polygon: both rings are regular n-gons (nodes at uniform angles).
double polygon_annulus(int n, double r, double R) {
  return 0.5 * n * std::sin(2 * pi / n) * (R * R - r * r);
}

TEST(OGrid, CircleCountsPatchesAndExactPolygonArea) {
  generate::OGridParams p;
  p.centre = Vec3(0.3, -0.2, 0.0);
  p.radius = 0.1;
  p.outer_radius = 0.5;
  p.n_around = 32;
  p.n_radial = 8;
  p.growth = 1.2;
  const ElementBlock b = generate::o_grid(p);
  EXPECT_EQ(b.dimension, 2);
  EXPECT_EQ(b.n_cells(), 32 * 8);
  EXPECT_EQ(b.points.size(), 32u * 9);
  EXPECT_TRUE(all_of_type(b, CellType::quad));
  const std::map<std::string, int> expected{{"wall", 32}, {"outer", 32}};
  EXPECT_EQ(patch_sizes(b), expected);
  const Mesh m = Mesh::from_elements(b);
  EXPECT_EQ(m.find_patch("unassigned"), -1);
  EXPECT_NEAR(m.total_volume(), polygon_annulus(32, 0.1, 0.5), 1e-12);

  // Radial spacing along the ray y = centre.y, x > centre.x grows by `growth` outwards.
  std::vector<double> radii;
  for (const Vec3& q : b.points)
    if (std::abs(q.y() - p.centre.y()) < 1e-12 && q.x() > p.centre.x()) radii.push_back(q.x() - p.centre.x());
  std::sort(radii.begin(), radii.end());
  ASSERT_EQ(radii.size(), 9u);
  EXPECT_NEAR(radii.front(), 0.1, 1e-12);
  EXPECT_NEAR(radii.back(), 0.5, 1e-12);
  for (std::size_t k = 2; k < radii.size(); ++k)
    EXPECT_NEAR((radii[k] - radii[k - 1]) / (radii[k - 1] - radii[k - 2]), 1.2, 1e-6);
}

TEST(OGrid, AreaConvergesWithinTheChordErrorBound) {
  // pi (R^2 - r^2) - A = pi (R^2 - r^2) (1 - sin(x) / x), x = 2 pi / n, and 1 - sin(x)/x <= x^2/6.
  const double r = 0.05, R = 0.25, exact = pi * (R * R - r * r);
  double previous = 0.0;
  for (int n : {16, 32, 64}) {
    generate::OGridParams p;
    p.n_around = n;
    p.n_radial = 6;
    const double area = Mesh::from_elements(generate::o_grid(p)).total_volume();
    const double x = 2 * pi / n, error = exact - area;
    EXPECT_GT(error, 0.0);
    EXPECT_LE(error, exact * x * x / 6) << n;
    if (previous > 0.0) {
      EXPECT_NEAR(previous / error, 4.0, 0.1) << n;  // second order in 1/n
    }
    previous = error;
  }
}

TEST(OGrid, RotatedEllipseInCircleAndInScaledEllipse) {
  generate::EllipseOGridParams p;
  p.centre = Vec3(1.0, 2.0, 0.0);
  p.semi_axis_a = 0.1;
  p.semi_axis_b = 0.03;
  p.angle = 0.3;
  p.outer_radius = 0.5;
  p.n_around = 48;
  p.n_radial = 10;
  for (bool outer_ellipse : {false, true}) {
    p.outer_ellipse = outer_ellipse;
    const ElementBlock b = generate::ellipse_o_grid(p);
    EXPECT_EQ(b.n_cells(), 48 * 10);
    const std::map<std::string, int> expected{{"wall", 48}, {"outer", 48}};
    EXPECT_EQ(patch_sizes(b), expected);
    // Wall nodes lie on the rotated ellipse.
    const auto wall = static_cast<mesh::Index>(
        std::find(b.patch_names.begin(), b.patch_names.end(), "wall") - b.patch_names.begin());
    for (mesh::Index f = 0; f < b.n_boundary_faces(); ++f) {
      if (b.boundary_face_patch[f] != wall) continue;
      for (mesh::Index k = b.boundary_face_offsets[f]; k < b.boundary_face_offsets[f + 1]; ++k) {
        const Vec3 d = b.points[b.boundary_face_nodes[k]] - p.centre;
        const double u = std::cos(p.angle) * d.x() + std::sin(p.angle) * d.y();
        const double v = -std::sin(p.angle) * d.x() + std::cos(p.angle) * d.y();
        EXPECT_NEAR(u * u / 0.01 + v * v / 0.0009, 1.0, 1e-9);
      }
    }
    // gmsh spaces the nodes evenly along each arc, so the rings are inscribed polygons: the
    // mesh area must be the outer polygon's minus the wall polygon's (shoelace over the
    // patch nodes sorted by angle), and close to the exact pi (a_o b_o - a b).
    auto polygon_area = [&](const std::string& patch) {
      const auto k = static_cast<mesh::Index>(
          std::find(b.patch_names.begin(), b.patch_names.end(), patch) - b.patch_names.begin());
      std::vector<std::pair<double, Vec3>> ring;
      std::vector<bool> seen(b.points.size(), false);
      for (mesh::Index f = 0; f < b.n_boundary_faces(); ++f)
        if (b.boundary_face_patch[f] == k)
          for (mesh::Index n = b.boundary_face_offsets[f]; n < b.boundary_face_offsets[f + 1]; ++n)
            if (!seen[b.boundary_face_nodes[n]]) {
              seen[b.boundary_face_nodes[n]] = true;
              const Vec3 d = b.points[b.boundary_face_nodes[n]] - p.centre;
              ring.emplace_back(std::atan2(d.y(), d.x()), d);
            }
      std::sort(ring.begin(), ring.end(), [](const auto& u, const auto& v) { return u.first < v.first; });
      double area = 0.0;
      for (std::size_t i = 0; i < ring.size(); ++i) {
        const Vec3& u = ring[i].second;
        const Vec3& v = ring[(i + 1) % ring.size()].second;
        area += 0.5 * (u.x() * v.y() - u.y() * v.x());
      }
      EXPECT_EQ(ring.size(), 48u);
      return area;
    };
    const double area = Mesh::from_elements(b).total_volume();
    EXPECT_NEAR(area, polygon_area("outer") - polygon_area("wall"), 1e-12);
    const double outer_ab = outer_ellipse ? 0.5 * 0.5 * 0.03 / 0.1 : 0.25;
    const double exact = pi * (outer_ab - 0.1 * 0.03);
    EXPECT_LT(std::abs(area - exact), 0.01 * exact);
  }
}

TEST(OGrid, BadParametersNameTheParameter) {
  generate::OGridParams p;
  p.radius = -1;
  expect_config_error([&] { generate::o_grid(p); }, "radius");
  p = {};
  p.outer_radius = 0.01;
  expect_config_error([&] { generate::o_grid(p); }, "outer_radius");
  p = {};
  p.n_around = 30;
  expect_config_error([&] { generate::o_grid(p); }, "n_around");
  p = {};
  p.n_radial = 1;
  expect_config_error([&] { generate::o_grid(p); }, "n_radial");
  p = {};
  p.growth = 0.0;
  expect_config_error([&] { generate::o_grid(p); }, "growth");
  generate::EllipseOGridParams e;
  e.semi_axis_b = 0.0;
  expect_config_error([&] { generate::ellipse_o_grid(e); }, "semi_axis_b");
  e = {};
  e.outer_radius = 0.04;
  expect_config_error([&] { generate::ellipse_o_grid(e); }, "outer_radius");
}

TEST(PlateWing, TetsWithWallAndOuterAndExactVolume) {
  generate::PlateWingParams p;
  p.wall_size = 0.25;
  p.far_size = 0.8;
  const ElementBlock b = generate::plate_wing(p);
  EXPECT_EQ(b.dimension, 3);
  EXPECT_TRUE(all_of_type(b, CellType::tetra));
  EXPECT_GT(b.n_cells(), 500);
  EXPECT_LT(b.n_cells(), 8000);
  const auto sizes = patch_sizes(b);
  EXPECT_EQ(sizes.size(), 2u);
  EXPECT_GE(sizes.at("wall"), 12);
  EXPECT_GE(sizes.at("outer"), 12);
  const Mesh m = Mesh::from_elements(b);
  EXPECT_EQ(m.find_patch("unassigned"), -1);
  const double box = 3.0 * 2.0 * 3.5, plate = 1.0 * 0.04 * 2.0;
  EXPECT_NEAR(m.total_volume(), box - plate, 1e-10 * box);
  // Wall faces lie on the plate's surface.
  const auto wall = m.patches()[m.find_patch("wall")];
  for (mesh::Index f = wall.start; f < wall.start + wall.size; ++f) {
    const Vec3 c = m.face_centroid(f);
    EXPECT_LE(std::abs(c.x()), 0.5 + 1e-12);
    EXPECT_LE(std::abs(c.y()), 0.02 + 1e-12);
    EXPECT_LE(std::abs(c.z()), 1.0 + 1e-12);
  }
  // Finer at the plate: more cells with a smaller wall size.
  p.wall_size = 0.15;
  EXPECT_GT(generate::plate_wing(p).n_cells(), b.n_cells());
}

TEST(PlateWing, BadParametersNameTheParameter) {
  generate::PlateWingParams p;
  p.thickness = 0.0;
  expect_config_error([&] { generate::plate_wing(p); }, "thickness");
  p = {};
  p.span = 10.0;
  expect_config_error([&] { generate::plate_wing(p); }, "inside");
  p = {};
  p.wall_size = -0.1;
  expect_config_error([&] { generate::plate_wing(p); }, "wall_size");
}

}  // namespace
