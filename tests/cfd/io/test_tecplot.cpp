// Tecplot ASCII writer: zone header, degenerate bricks/quads, cell-centred fields in BLOCK
// order, 1-based connectivity; refusal of polyhedra and of bad fields.

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "flapsim/cfd/io/tecplot_writer.hpp"
#include "flapsim/cfd/io/vtk_legacy.hpp"
#include "flapsim/cfd/io/vtu.hpp"
#include "flapsim/cfd/mesh/mesh.hpp"
#include "io_test_util.hpp"

namespace {

using flapsim::IoError;
using flapsim::cfd::io::CellField;
using flapsim::cfd::io::read_vtk_legacy;
using flapsim::cfd::io::read_vtu;
using flapsim::cfd::io::write_tecplot;
using flapsim::cfd::mesh::CellType;
using flapsim::cfd::mesh::FaceBlock;
using flapsim::cfd::mesh::Index;
using flapsim::cfd::mesh::Mesh;
using flapsim::cfd::mesh::Vec3;
using namespace flapsim_test;

// The whitespace-separated tokens after the zone line.
std::vector<std::string> body_tokens(const std::string& text) {
  std::istringstream in(text.substr(text.find('\n', text.find("ZONE")) + 1));
  std::vector<std::string> t;
  for (std::string s; in >> s;) t.push_back(s);
  return t;
}

TEST(Tecplot, Writes3dBricks) {
  const Mesh m = Mesh::from_elements(read_vtk_legacy(mesh_data("vtk_legacy_mixed.vtk")));
  ASSERT_EQ(m.n_cells(), 4);
  std::vector<CellField> fields = {{"p", 1, {1, 2, 3, 4}},
                                   {"u", 3, {1, 0, 0, 2, 0, 0, 3, 0, 0, 4, 0, 0}}};
  const fs::path file = fresh_dir("tecplot3d") / "mesh.dat";
  write_tecplot(file, m, fields);
  const std::string text = slurp(file);
  EXPECT_NE(text.find("VARIABLES = \"X\" \"Y\" \"Z\" \"p\" \"u_x\" \"u_y\" \"u_z\""),
            std::string::npos) << text;
  EXPECT_NE(text.find("NODES=12, ELEMENTS=4, DATAPACKING=BLOCK, ZONETYPE=FEBRICK, "
                      "VARLOCATION=([4-7]=CELLCENTERED)"), std::string::npos) << text;
  const auto tok = body_tokens(text);
  // 3 x 12 coordinates, 4 x 4 field values, 4 x 8 node numbers.
  ASSERT_EQ(tok.size(), 36u + 16u + 32u);
  EXPECT_EQ(tok[36 + 3], "4");      // p of cell 3
  EXPECT_EQ(tok[36 + 4 + 1], "2");  // u_x of cell 1
  // The tet (cell 3, nodes 5 9 6 11 0-based) is the brick 6 10 7 7 12 12 12 12.
  const std::vector<std::string> tet(tok.end() - 8, tok.end());
  EXPECT_EQ(tet, (std::vector<std::string>{"6", "10", "7", "7", "12", "12", "12", "12"}));
  // The pyramid repeats its apex four times.
  const std::vector<std::string> pyr(tok.end() - 16, tok.end() - 8);
  EXPECT_EQ(pyr[4], pyr[7]);
  EXPECT_EQ(pyr[4], "11");
}

TEST(Tecplot, Writes2dQuadsWithTrianglesCollapsed) {
  const Mesh m = Mesh::from_elements(read_vtu(mesh_data("vtu_2d_ascii.vtu")));
  const fs::path file = fresh_dir("tecplot2d") / "mesh2d.dat";
  write_tecplot(file, m);
  const std::string text = slurp(file);
  EXPECT_NE(text.find("ZONETYPE=FEQUADRILATERAL"), std::string::npos);
  EXPECT_EQ(text.find("VARLOCATION"), std::string::npos);
  const auto tok = body_tokens(text);
  ASSERT_EQ(tok.size(), 2u * 6u + 3u * 4u);
  for (Index c = 0; c < m.n_cells(); ++c) {
    const std::size_t at = 12 + 4 * static_cast<std::size_t>(c);
    if (m.cell_type(c) == CellType::triangle) EXPECT_EQ(tok[at + 2], tok[at + 3]);
    else EXPECT_NE(tok[at + 2], tok[at + 3]);
  }
}

TEST(Tecplot, RefusesPolyhedraAndBadFields) {
  FaceBlock f;
  f.dimension = 3;
  f.points = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0),
              Vec3(0, 0, 1), Vec3(1, 0, 1), Vec3(1, 1, 1), Vec3(0, 1, 1)};
  f.n_cells = 1;
  // The bottom face split into two triangles: seven faces, no standard cell shape.
  const std::vector<std::vector<Index>> faces = {{0, 3, 2}, {0, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                                 {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  for (const auto& n : faces) f.add_face(n, 0, -1, -1);
  const Mesh poly = Mesh::from_faces(f);
  const fs::path dir = fresh_dir("tecplot_refuse");
  try {
    write_tecplot(dir / "poly.dat", poly);
    FAIL() << "no error";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("Tecplot writer: polyhedral cells are not supported, "
                                         "write .vtu"), std::string::npos) << e.what();
  }
  const Mesh m = Mesh::from_elements(read_vtu(mesh_data("vtu_2d_ascii.vtu")));
  std::vector<CellField> bad = {{"temperature", 2, {1, 2, 3}}};
  try {
    write_tecplot(dir / "bad.dat", m, bad);
    FAIL() << "no error";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("temperature"), std::string::npos) << e.what();
  }
  EXPECT_THROW(write_tecplot(dir / "missing" / "x.dat", m), IoError);
}

}  // namespace
