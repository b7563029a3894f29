// Fluent ASCII .msh reader: the hand-written 2D quad and 3D hex+prism meshes (counts, types,
// zones to patches, hex/decimal zone ids, volumes through Mesh::from_faces), polygonal faces,
// binary sections, messages with file and line, and damaged copies.

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "flapsim/cfd/io/fluent_reader.hpp"
#include "flapsim/cfd/mesh/mesh.hpp"
#include "io_test_util.hpp"

namespace {

using flapsim::IoError;
using flapsim::cfd::io::read_fluent_msh;
using flapsim::cfd::mesh::CellType;
using flapsim::cfd::mesh::FaceBlock;
using flapsim::cfd::mesh::Index;
using flapsim::cfd::mesh::Mesh;
using namespace flapsim_test;

long count_patch(const FaceBlock& b, const std::string& name) {
  const auto it = std::find(b.patch_names.begin(), b.patch_names.end(), name);
  if (it == b.patch_names.end()) return -1;
  const auto p = static_cast<Index>(it - b.patch_names.begin());
  return std::count(b.face_patch.begin(), b.face_patch.end(), p);
}

TEST(Fluent, Reads2dQuads) {
  const FaceBlock b = read_fluent_msh(mesh_data("fluent_2d_quads.msh"));
  EXPECT_EQ(b.dimension, 2);
  EXPECT_EQ(b.name, "fluent_2d_quads");
  ASSERT_EQ(b.points.size(), 9u);
  EXPECT_DOUBLE_EQ(b.points[8].x(), 2.0);
  EXPECT_DOUBLE_EQ(b.points[8].y(), 2.0);
  EXPECT_DOUBLE_EQ(b.points[8].z(), 0.0);
  EXPECT_EQ(b.n_cells, 4);
  ASSERT_EQ(b.cell_types.size(), 4u);
  for (CellType t : b.cell_types) EXPECT_EQ(t, CellType::quad);
  ASSERT_EQ(b.n_faces(), 12);
  EXPECT_EQ(b.face_offsets.back(), 24);
  // First interior face "2 5 1 2": 0-based nodes 1, 4 between cells 0 and 1.
  EXPECT_EQ(b.face_nodes[0], 1);
  EXPECT_EQ(b.face_nodes[1], 4);
  EXPECT_EQ(b.face_cell0[0], 0);
  EXPECT_EQ(b.face_cell1[0], 1);
  EXPECT_EQ(std::count(b.face_patch.begin(), b.face_patch.end(), -1), 4);
  // Zone b (hex) is named by "(45 (11 wall walls)())" (decimal).
  ASSERT_EQ(b.patch_names.size(), 3u);
  EXPECT_EQ(b.patch_names[0], "inlet");
  EXPECT_EQ(count_patch(b, "inlet"), 2);
  EXPECT_EQ(count_patch(b, "outlet"), 2);
  EXPECT_EQ(count_patch(b, "walls"), 4);
  for (Index f = 0; f < b.n_faces(); ++f) EXPECT_EQ(b.face_patch[f] < 0, b.face_cell1[f] >= 0);

  const Mesh m = Mesh::from_faces(b);
  EXPECT_EQ(m.n_cells(), 4);
  EXPECT_EQ(m.n_internal_faces(), 4);
  EXPECT_NEAR(m.total_volume(), 4.0, 1e-12);
}

TEST(Fluent, Reads3dHexAndPrism) {
  const FaceBlock b = read_fluent_msh(mesh_data("fluent_3d_mixed.msh"));
  EXPECT_EQ(b.dimension, 3);
  EXPECT_EQ(b.points.size(), 10u);
  EXPECT_EQ(b.n_cells, 2);
  ASSERT_EQ(b.cell_types.size(), 2u);
  EXPECT_EQ(b.cell_types[0], CellType::hexa);
  EXPECT_EQ(b.cell_types[1], CellType::prism);
  ASSERT_EQ(b.n_faces(), 10);
  // 1 + 5 quads (4 nodes), then the mixed zone: 2 quads, 2 triangles.
  EXPECT_EQ(b.face_offsets.back(), 6 * 4 + 2 * 4 + 2 * 3);
  EXPECT_EQ(std::count(b.face_patch.begin(), b.face_patch.end(), -1), 1);
  EXPECT_EQ(count_patch(b, "hex_walls"), 5);    // named by section 39 with a body
  EXPECT_EQ(count_patch(b, "prism_walls"), 4);  // zone a = (45 (10 ...))
  EXPECT_EQ(b.patch_names.size(), 2u);

  const Mesh m = Mesh::from_faces(b);
  EXPECT_EQ(m.n_cells(), 2);
  EXPECT_NEAR(m.total_volume(), 1.5, 1e-12);
}

// A unit cube given as one polyhedral cell with polygonal faces (face type 5), no zone names.
TEST(Fluent, PolygonalFacesAndPolyhedron) {
  const fs::path dir = fresh_dir("fluent_poly");
  const fs::path file = dir / "cube_poly.msh";
  spit(file,
       "(2 3)\n(10 (1 1 8 1 3)(\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1))\n"
       "(12 (2 1 1 1 7))\n"
       "(13 (3 1 6 3 5)(\n4 1 4 3 2 1 0\n4 5 6 7 8 1 0\n4 1 2 6 5 1 0\n"
       "4 2 3 7 6 1 0\n4 3 4 8 7 1 0\n4 4 1 5 8 1 0))\n");
  const FaceBlock b = read_fluent_msh(file);
  EXPECT_EQ(b.n_cells, 1);
  ASSERT_EQ(b.cell_types.size(), 1u);
  EXPECT_EQ(b.cell_types[0], CellType::polyhedron);
  ASSERT_EQ(b.patch_names.size(), 1u);
  EXPECT_EQ(b.patch_names[0], "zone_3");
  EXPECT_EQ(count_patch(b, "zone_3"), 6);
  EXPECT_NEAR(Mesh::from_faces(b).total_volume(), 1.0, 1e-12);
}

TEST(Fluent, BinarySectionsAreRefused) {
  const fs::path file = fresh_dir("fluent_binary") / "binary.msh";
  spit(file, "(2 3)\n(3010 (1 1 8 1 3)(\x01\x02\x03))\n");
  try {
    read_fluent_msh(file);
    FAIL() << "no error";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("binary Fluent sections are not supported"),
              std::string::npos) << e.what();
  }
}

TEST(Fluent, MessageNamesFileAndLine) {
  std::string text = slurp(mesh_data("fluent_2d_quads.msh"));
  const std::string good = "8 9 4 0))";
  const auto at = text.find(good);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, good.size(), "8 f 4 0))");  // node 15 of 9
  const long line = 1 + std::count(text.begin(), text.begin() + static_cast<long>(at), '\n');
  const fs::path file = fresh_dir("fluent_line") / "bad_node.msh";
  spit(file, text);
  try {
    read_fluent_msh(file);
    FAIL() << "no error";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("bad_node.msh:" + std::to_string(line) + ":"),
              std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("node index 15"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_fluent_msh(fresh_dir("fluent_missing") / "missing.msh"), IoError);
}

TEST(Fluent, TruncatedAndCorruptCopiesThrowIoError) {
  for (const char* name : {"fluent_2d_quads.msh", "fluent_3d_mixed.msh"}) {
    const std::string text = slurp(mesh_data(name));
    const fs::path file = fresh_dir("fluent_cut") / name;
    auto read = [](const fs::path& p) { (void)read_fluent_msh(p); };
    const int rejected = truncation_sweep(text, file, read);
    // Only cuts between complete sections near the end can give a readable (smaller) mesh.
    EXPECT_GT(rejected, static_cast<int>(text.size() * 8 / 10)) << name;
    // Anything before the last face section's closing is incomplete.
    const auto last_face_end = text.rfind("))");
    for (std::size_t cut : {std::size_t{1}, text.size() / 3, text.size() / 2, last_face_end})
      EXPECT_TRUE(throws_io_error((spit(file, text.substr(0, cut)), file), read, "cut")) << cut;
    corruption_sweep(text, file, read);
  }
}

}  // namespace
