// Legacy VTK reader and writer: the hand-written hex+wedge+pyramid+tet file (types, boundary
// faces by CELL_DATA patch, skipped attributes), the version 5.1 OFFSETS/CONNECTIVITY form, a
// big-endian BINARY file built here, a write/read round trip, and damaged copies.

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "flapsim/cfd/io/vtk_legacy.hpp"
#include "flapsim/cfd/mesh/mesh.hpp"
#include "io_test_util.hpp"

namespace {

using flapsim::IoError;
using flapsim::cfd::io::CellField;
using flapsim::cfd::io::read_vtk_legacy;
using flapsim::cfd::io::write_vtk_legacy;
using flapsim::cfd::mesh::CellType;
using flapsim::cfd::mesh::ElementBlock;
using flapsim::cfd::mesh::Mesh;
using namespace flapsim_test;

void expect_mixed_block(const ElementBlock& b) {
  EXPECT_EQ(b.dimension, 3);
  EXPECT_EQ(b.points.size(), 12u);
  ASSERT_EQ(b.n_cells(), 4);
  EXPECT_EQ(b.cell_types[0], CellType::hexa);
  EXPECT_EQ(b.cell_types[1], CellType::prism);
  EXPECT_EQ(b.cell_types[2], CellType::pyramid);
  EXPECT_EQ(b.cell_types[3], CellType::tetra);
  EXPECT_EQ(b.cell_node_offsets.back(), 8 + 6 + 5 + 4);
  EXPECT_NEAR(Mesh::from_elements(b).total_volume(), 2.0, 1e-12);
}

TEST(VtkLegacy, ReadsMixedCellsAndPatches) {
  const ElementBlock b = read_vtk_legacy(mesh_data("vtk_legacy_mixed.vtk"));
  expect_mixed_block(b);
  EXPECT_EQ(b.name, "vtk_legacy_mixed");
  // Two quads and a triangle are boundary faces; the vertex and the line are dropped.
  ASSERT_EQ(b.n_boundary_faces(), 3);
  EXPECT_EQ(patch_faces(b, "patch_1"), 2);
  EXPECT_EQ(patch_faces(b, "patch_2"), 1);
  const Mesh m = Mesh::from_elements(b);
  ASSERT_GE(m.find_patch("patch_1"), 0);
  EXPECT_EQ(m.patches()[static_cast<std::size_t>(m.find_patch("patch_1"))].size, 2);
}

TEST(VtkLegacy, Version51OffsetsAndConnectivity) {
  const fs::path file = fresh_dir("vtk51") / "v51.vtk";
  spit(file,
       "# vtk DataFile Version 5.1\nvtk output\nASCII\nDATASET UNSTRUCTURED_GRID\n"
       "POINTS 4 float\n0 0 0 1 0 0 0 1 0 0 0 1\n\nMETADATA\nINFORMATION 0\n\n"
       "CELLS 3 7\nOFFSETS vtktypeint64\n0 4 7\nCONNECTIVITY vtktypeint64\n0 1 2 3 0 2 1\n"
       "CELL_TYPES 2\n10\n5\n");
  const ElementBlock b = read_vtk_legacy(file);
  ASSERT_EQ(b.n_cells(), 1);
  EXPECT_EQ(b.cell_types[0], CellType::tetra);
  ASSERT_EQ(b.n_boundary_faces(), 1);
  EXPECT_EQ(b.patch_names[0], "vtk_boundary");
  EXPECT_NEAR(Mesh::from_elements(b).total_volume(), 1.0 / 6.0, 1e-12);
}

// Big-endian binary legacy file: a unit cube hex (float points) plus a boundary quad.
std::string binary_hex_file() {
  std::string s = "# vtk DataFile Version 3.0\nbinary test\nBINARY\nDATASET UNSTRUCTURED_GRID\n";
  auto be32 = [&](std::uint32_t v) {
    for (int k = 3; k >= 0; --k) s += static_cast<char>((v >> (8 * k)) & 0xff);
  };
  auto f32 = [&](float x) {
    std::uint32_t b;
    std::memcpy(&b, &x, 4);
    be32(b);
  };
  s += "POINTS 8 float\n";
  const float p[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                         {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  for (const auto& x : p)
    for (float v : x) f32(v);
  s += "\nCELLS 2 14\n";
  for (std::uint32_t v : {8u, 0u, 1u, 2u, 3u, 4u, 5u, 6u, 7u, 4u, 0u, 3u, 2u, 1u}) be32(v);
  s += "\nCELL_TYPES 2\n";
  be32(12);
  be32(9);
  s += "\nCELL_DATA 2\nSCALARS patch int\nLOOKUP_TABLE default\n";
  be32(0);
  be32(5);
  s += "\n";
  return s;
}

TEST(VtkLegacy, BinaryBigEndian) {
  const fs::path file = fresh_dir("vtk_binary") / "hex_binary.vtk";
  spit(file, binary_hex_file());
  const ElementBlock b = read_vtk_legacy(file);
  ASSERT_EQ(b.n_cells(), 1);
  EXPECT_EQ(b.cell_types[0], CellType::hexa);
  EXPECT_EQ(b.points[6], flapsim::cfd::mesh::Vec3(1, 1, 1));
  ASSERT_EQ(b.n_boundary_faces(), 1);
  EXPECT_EQ(b.patch_names[0], "patch_5");
  EXPECT_NEAR(Mesh::from_elements(b).total_volume(), 1.0, 1e-12);
}

TEST(VtkLegacy, MessagesNameFileAndLine) {
  std::string text = slurp(mesh_data("vtk_legacy_mixed.vtk"));
  const std::string hex_line = "8 0 1 2 3 4 5 6 7\n";
  const auto at = text.find(hex_line);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, hex_line.size(), "5 0 1 2 3 4\n");
  // The size of the list shrinks by 3 with the shorter cell.
  text.replace(text.find("CELLS 9 46"), 10, "CELLS 9 43");
  const long line = 1 + std::count(text.begin(), text.begin() + static_cast<long>(at), '\n');
  const fs::path file = fresh_dir("vtk_msg") / "mesh.vtk";
  spit(file, text);
  try {
    read_vtk_legacy(file);
    FAIL() << "no error";
  } catch (const IoError& e) {
    const std::string expected = "mesh.vtk:" + std::to_string(line) +
                                 ": expected 8 point indices for VTK_HEXAHEDRON, found 5";
    EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
  }
  spit(file, "# vtk DataFile Version 3.0\nx\nASCII\nDATASET POLYDATA\n");
  EXPECT_THROW(read_vtk_legacy(file), IoError);
  spit(file, "# vtk DataFile Version 3.0\nx\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 4 float\n"
             "0 0 0 1 0 0 0 1 0 0 0 1\nCELLS 1 5\n4 0 1 2 4\nCELL_TYPES 1\n10\n");
  try {
    read_vtk_legacy(file);
    FAIL() << "no error";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("point index 4 outside 0..3"), std::string::npos)
        << e.what();
  }
}

TEST(VtkLegacy, WriteReadRoundTrip) {
  const Mesh m = Mesh::from_elements(read_vtk_legacy(mesh_data("vtk_legacy_mixed.vtk")));
  const fs::path dir = fresh_dir("vtk_roundtrip");
  std::vector<CellField> fields(2);
  fields[0] = {"pressure", 1, std::vector<double>(static_cast<std::size_t>(m.n_cells()), 0.25)};
  fields[1] = {"velocity", 3, std::vector<double>(3 * static_cast<std::size_t>(m.n_cells()), 1.5)};
  write_vtk_legacy(dir / "out.vtk", m, fields);
  const ElementBlock b = read_vtk_legacy(dir / "out.vtk");
  ASSERT_EQ(b.n_cells(), m.n_cells());
  for (flapsim::cfd::mesh::Index c = 0; c < m.n_cells(); ++c)
    EXPECT_EQ(b.cell_types[static_cast<std::size_t>(c)], m.cell_type(c));
  EXPECT_NEAR(Mesh::from_elements(b).total_volume(), m.total_volume(), 1e-12);
  const std::string text = slurp(dir / "out.vtk");
  EXPECT_NE(text.find("velocity 3 4 double"), std::string::npos);

  fields[1].values.pop_back();
  try {
    write_vtk_legacy(dir / "bad.vtk", m, fields);
    FAIL() << "no error";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("velocity"), std::string::npos) << e.what();
  }
  EXPECT_THROW(write_vtk_legacy(dir / "no_such_dir" / "x.vtk", m), IoError);
}

TEST(VtkLegacy, TruncatedAndCorruptCopiesThrowIoError) {
  const fs::path dir = fresh_dir("vtk_cut");
  auto read = [](const fs::path& p) { (void)read_vtk_legacy(p); };
  const std::string text = slurp(mesh_data("vtk_legacy_mixed.vtk"));
  const int rejected = truncation_sweep(text, dir / "cut.vtk", read);
  // Cuts before POINT_DATA lose cells or types; later cuts can leave a valid file.
  const auto point_data = static_cast<int>(text.find("POINT_DATA"));
  EXPECT_GE(rejected, point_data - 3);
  corruption_sweep(text, dir / "cut.vtk", read);
  const std::string binary = binary_hex_file();
  const int bin_rejected = truncation_sweep(binary, dir / "cut_bin.vtk", read);
  EXPECT_GE(bin_rejected, static_cast<int>(binary.find("CELL_DATA")) - 2);
  corruption_sweep(binary, dir / "cut_bin.vtk", read);
}

}  // namespace
