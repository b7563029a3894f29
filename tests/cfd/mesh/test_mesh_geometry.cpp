// Geometry of the face-based mesh: volumes, areas and centroids of every cell type against
// hand-computed values, closed cells, outward normals, face matching and renumbering.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "flapsim/cfd/mesh/mesh.hpp"
#include "flapsim/cfd/mesh/structured.hpp"
#include "flapsim/core/error.hpp"

using namespace flapsim::cfd::mesh;

namespace {

ElementBlock single_cell(int dim, CellType type, std::vector<Vec3> points) {
  ElementBlock b;
  b.name = std::string("one");
  b.dimension = dim;
  b.points = std::move(points);
  std::vector<Index> nodes(b.points.size());
  for (std::size_t i = 0; i < nodes.size(); ++i) nodes[i] = static_cast<Index>(i);
  b.add_cell(type, nodes);
  return b;
}

// Sum of the outward area vectors of a cell: zero for a closed cell.
Vec3 closure(const Mesh& m, Index c) {
  Vec3 s = Vec3::Zero();
  for (Index f : m.cell_faces(c)) s += (m.face_owner(f) == c ? 1.0 : -1.0) * m.face_area_vector(f);
  return s;
}

// Every face points out of its owner: its area vector has a positive component along the line
// from the owner's centroid to the face centroid.
void expect_outward(const Mesh& m) {
  for (Index f = 0; f < m.n_faces(); ++f)
    EXPECT_GT(m.face_area_vector(f).dot(m.face_centroid(f) - m.cell_centroid(m.face_owner(f))), 0.0)
        << "face " << f;
}

// Random affine map x -> A x + b with det A > 0: volumes scale by det A, centroids map.
struct Affine {
  Eigen::Matrix3d a;
  Vec3 b;
  Vec3 operator()(const Vec3& x) const { return a * x + b; }
};
Affine random_affine(unsigned seed, bool planar) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  Affine t{Eigen::Matrix3d::Identity(), Vec3(u(rng), u(rng), planar ? 0.0 : u(rng))};
  for (int i = 0; i < (planar ? 2 : 3); ++i)
    for (int j = 0; j < (planar ? 2 : 3); ++j) t.a(i, j) += u(rng);
  return t;
}

}  // namespace

TEST(MeshGeometry, UnitCellsOfEveryTypeHaveTheirAnalyticVolumeAndCentroid) {
  struct Case {
    int dim;
    CellType type;
    std::vector<Vec3> points;
    double volume;
    Vec3 centroid;
  };
  const std::vector<Case> cases = {
      {2, CellType::triangle, {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, 0.5, {1.0 / 3, 1.0 / 3, 0}},
      {2, CellType::quad, {{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {0, 1, 0}}, 2.0, {1, 0.5, 0}},
      {2, CellType::polygon, {{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {1, 3, 0}, {0, 2, 0}}, 5.0,
       {1, (4.0 * 1 + 1.0 * (2 + 1.0 / 3)) / 5.0, 0}},
      {3, CellType::tetra, {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, 1.0 / 6, {0.25, 0.25, 0.25}},
      {3, CellType::hexa,
       {{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {0, 1, 0}, {0, 0, 3}, {2, 0, 3}, {2, 1, 3}, {0, 1, 3}},
       6.0, {1, 0.5, 1.5}},
      {3, CellType::prism, {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 2}, {1, 0, 2}, {0, 1, 2}}, 1.0,
       {1.0 / 3, 1.0 / 3, 1.0}},
      {3, CellType::pyramid, {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5, 0.5, 1}}, 1.0 / 3,
       {0.5, 0.5, 0.25}},
  };
  for (const auto& cs : cases) {
    for (unsigned seed = 0; seed < 4; ++seed) {
      // Seed 0: the cell as given; otherwise a random affine image (volume scales by det A).
      Affine t = seed == 0 ? Affine{Eigen::Matrix3d::Identity(), Vec3::Zero()}
                           : random_affine(seed, cs.dim == 2);
      std::vector<Vec3> pts;
      for (const auto& p : cs.points) pts.push_back(t(p));
      const Mesh m = Mesh::from_elements(single_cell(cs.dim, cs.type, pts));
      ASSERT_EQ(m.n_cells(), 1);
      const double det = cs.dim == 2 ? t.a.topLeftCorner<2, 2>().determinant() : t.a.determinant();
      EXPECT_NEAR(m.cell_volume(0), cs.volume * std::abs(det), 1e-12) << cell_type_name(cs.type);
      EXPECT_LT((m.cell_centroid(0) - t(cs.centroid)).norm(), 1e-12) << cell_type_name(cs.type);
      EXPECT_LT(closure(m, 0).norm(), 1e-12) << cell_type_name(cs.type);
      expect_outward(m);
    }
  }
}

TEST(MeshGeometry, MirroredNodeOrderStillGivesPositiveVolumesAndOutwardFaces) {
  // A hex given with its top and bottom swapped (a left-handed node order, as some writers emit).
  const Mesh m = Mesh::from_elements(single_cell(
      3, CellType::hexa,
      {{0, 0, 3}, {2, 0, 3}, {2, 1, 3}, {0, 1, 3}, {0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {0, 1, 0}}));
  EXPECT_NEAR(m.cell_volume(0), 6.0, 1e-12);
  expect_outward(m);
}

TEST(MeshGeometry, StructuredBoxHasExactVolumeClosedCellsAndMatchedFaces) {
  const int ni = 5, nj = 4, nk = 3;
  const Mesh m = Mesh::from_elements(structured_block("box", ni, nj, nk, [](int i, int j, int k) {
    return Vec3(0.5 * i + 0.05 * j * j, 0.3 * j, 0.2 * k + 0.01 * i);
  }));
  const int nc = (ni - 1) * (nj - 1) * (nk - 1);
  ASSERT_EQ(m.n_cells(), nc);
  // Interior faces: (ni-2)(nj-1)(nk-1) + ... ; boundary: 2 * (sum of side products).
  const int interior = (ni - 2) * (nj - 1) * (nk - 1) + (ni - 1) * (nj - 2) * (nk - 1) +
                       (ni - 1) * (nj - 1) * (nk - 2);
  EXPECT_EQ(m.n_internal_faces(), interior);
  EXPECT_EQ(m.n_faces() - m.n_internal_faces(),
            2 * ((nj - 1) * (nk - 1) + (ni - 1) * (nk - 1) + (ni - 1) * (nj - 1)));
  ASSERT_EQ(m.patches().size(), 6u);
  EXPECT_EQ(m.patches()[m.find_patch("imin")].size, (nj - 1) * (nk - 1));
  EXPECT_EQ(m.patches()[m.find_patch("kmax")].size, (ni - 1) * (nj - 1));
  // The sheared box (planar faces) has volume 2 * 0.9 * 0.4 plus the shear's zero net change.
  double volume = 0.0;
  for (Index c = 0; c < m.n_cells(); ++c) {
    volume += m.cell_volume(c);
    EXPECT_LT(closure(m, c).norm(), 1e-12);
  }
  // x-shear by 0.05 j^2 and z-shear by 0.01 i keep the volume of each column (Cavalieri).
  EXPECT_NEAR(volume, 2.0 * 0.9 * 0.4, 1e-12);
  EXPECT_NEAR(m.total_volume(), volume, 1e-15);
  expect_outward(m);
  for (Index f = 0; f < m.n_internal_faces(); ++f) EXPECT_LT(m.face_owner(f), m.face_neighbour(f));
}

TEST(MeshGeometry, WholeBoundaryAreaVectorsSumToZero) {
  const Mesh m = Mesh::from_elements(structured_block("annulus", 33, 6, 1, [](int i, int j, int) {
    const double a = 2.0 * M_PI * i / 32.0, r = 1.0 + 0.2 * j;
    return Vec3(r * std::cos(a), r * std::sin(a), 0.0);
  }));
  // The periodic seam is not merged here: imin and imax are two coincident boundaries.
  Vec3 s = Vec3::Zero();
  for (Index f = m.n_internal_faces(); f < m.n_faces(); ++f) s += m.face_area_vector(f);
  EXPECT_LT(s.norm(), 1e-12);
  // Polygonal annulus area: 32 * 0.5 sin(2 pi / 32) (R^2 - r^2).
  EXPECT_NEAR(m.total_volume(), 16.0 * std::sin(2.0 * M_PI / 32.0) * (4.0 - 1.0), 1e-12);
}

TEST(MeshGeometry, FaceBasedBuildEqualsElementBasedBuild) {
  const Mesh e = Mesh::from_elements(structured_block("q", 4, 3, 1, [](int i, int j, int) {
    return Vec3(i + 0.1 * j, j + 0.05 * i * i, 0.0);
  }));
  FaceBlock fb;
  fb.name = e.name();  // (assigning a literal trips GCC 12 bug 105329 under -Werror)
  fb.dimension = 2;
  fb.points = e.points();
  fb.n_cells = e.n_cells();
  for (Index f = 0; f < e.n_faces(); ++f) {
    auto nodes = std::vector<Index>(e.face_nodes(f).begin(), e.face_nodes(f).end());
    std::reverse(nodes.begin(), nodes.end());  // the other orientation: must be fixed
    const Index p = e.face_patch(f);
    fb.add_face(nodes, e.face_owner(f), e.face_neighbour(f),
                p < 0 ? -1 : fb.patch_index(e.patches()[p].name));
  }
  const Mesh m = Mesh::from_faces(fb);
  ASSERT_EQ(m.n_cells(), e.n_cells());
  EXPECT_EQ(m.n_internal_faces(), e.n_internal_faces());
  for (Index c = 0; c < m.n_cells(); ++c) {
    EXPECT_NEAR(m.cell_volume(c), e.cell_volume(c), 1e-14);
    EXPECT_EQ(m.cell_type(c), CellType::quad);
  }
  expect_outward(m);
}

TEST(MeshGeometry, RenumberingPermutesCellsAndKeepsGeometry) {
  Mesh m = Mesh::from_elements(structured_block("b", 4, 4, 4, [](int i, int j, int k) {
    return Vec3(i, j * 1.5, k * 0.5 + 0.1 * i);
  }));
  const Mesh ref = m;
  std::vector<Index> perm(static_cast<std::size_t>(m.n_cells()));
  std::iota(perm.begin(), perm.end(), 0);
  std::shuffle(perm.begin(), perm.end(), std::mt19937(3));
  m.renumber_cells(perm);
  for (Index c = 0; c < ref.n_cells(); ++c) {
    EXPECT_NEAR(m.cell_volume(perm[static_cast<std::size_t>(c)]), ref.cell_volume(c), 1e-14);
    EXPECT_LT((m.cell_centroid(perm[static_cast<std::size_t>(c)]) - ref.cell_centroid(c)).norm(), 1e-14);
  }
  EXPECT_EQ(m.n_internal_faces(), ref.n_internal_faces());
  for (Index f = 0; f < m.n_internal_faces(); ++f) EXPECT_LT(m.face_owner(f), m.face_neighbour(f));
  expect_outward(m);
}

TEST(MeshGeometry, BadConnectivityIsAMeshErrorNamingTheCell) {
  ElementBlock b = single_cell(3, CellType::tetra, {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}});
  b.cell_nodes[2] = 9;
  try {
    (void)Mesh::from_elements(b);
    FAIL() << "expected MeshError";
  } catch (const flapsim::MeshError& e) {
    EXPECT_NE(std::string(e.what()).find("cell 0"), std::string::npos) << e.what();
  }
  // A flat tetrahedron has zero volume.
  EXPECT_THROW((void)Mesh::from_elements(single_cell(
                   3, CellType::tetra, {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}})),
               flapsim::MeshError);
  // Three tets on one face.
  ElementBlock c = single_cell(3, CellType::tetra, {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1},
                                                     {0, 0, -1}, {1, 1, 1}});
  const Index t2[4] = {0, 1, 2, 4}, t3[4] = {0, 1, 2, 5};
  c.add_cell(CellType::tetra, t2);
  c.add_cell(CellType::tetra, t3);
  EXPECT_THROW((void)Mesh::from_elements(c), flapsim::MeshError);
}

TEST(MeshGeometry, FaceBasedHexPrismPyramidGetTheirTypeAndAUsableNodeOrder) {
  // A hex, a prism on top of it and a pyramid beside it, described by faces only (as Fluent
  // does): the rebuilt node lists must be the VTK topology, so an element build from them gives
  // the same cells.
  ElementBlock e;
  e.name = std::string("mixed");
  e.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1},
              {0, 1, 1}, {0.5, 0, 1.7}, {0.5, 1, 1.7}, {1.8, 0.5, 0.5}};
  const Index hex[8] = {0, 1, 2, 3, 4, 5, 6, 7};
  const Index prism[6] = {4, 5, 8, 7, 6, 9};
  const Index pyramid[5] = {1, 2, 6, 5, 10};
  e.add_cell(CellType::hexa, hex);
  e.add_cell(CellType::prism, prism);
  e.add_cell(CellType::pyramid, pyramid);
  const Mesh ref = Mesh::from_elements(e);
  FaceBlock fb;
  fb.name = ref.name();
  fb.points = ref.points();
  fb.n_cells = ref.n_cells();
  for (Index f = 0; f < ref.n_faces(); ++f) {
    std::vector<Index> nodes(ref.face_nodes(f).begin(), ref.face_nodes(f).end());
    if (f % 2) std::reverse(nodes.begin(), nodes.end());
    std::rotate(nodes.begin(), nodes.begin() + 1, nodes.end());
    fb.add_face(nodes, ref.face_owner(f), ref.face_neighbour(f), -1);
  }
  const Mesh m = Mesh::from_faces(fb);
  ElementBlock again;
  again.name = m.name();
  again.points = m.points();
  for (Index c = 0; c < m.n_cells(); ++c) again.add_cell(m.cell_type(c), m.cell_nodes(c));
  const Mesh rebuilt = Mesh::from_elements(again);
  EXPECT_EQ(m.cell_type(0), CellType::hexa);
  EXPECT_EQ(m.cell_type(1), CellType::prism);
  EXPECT_EQ(m.cell_type(2), CellType::pyramid);
  EXPECT_EQ(rebuilt.n_internal_faces(), ref.n_internal_faces());
  for (Index c = 0; c < ref.n_cells(); ++c) {
    EXPECT_NEAR(m.cell_volume(c), ref.cell_volume(c), 1e-14);
    EXPECT_NEAR(rebuilt.cell_volume(c), ref.cell_volume(c), 1e-14);
  }
}
