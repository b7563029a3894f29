// VTK XML (.vtu) reader and writer, and the .pvd collection: the ascii 2D and binary 3D data
// files, round trips (fixed cells, polygons; polyhedra written with their face streams),
// refused variants (compressed, appended, malformed XML) and damaged copies.

#include <gtest/gtest.h>

#include <boost/property_tree/ptree.hpp>
#include <boost/property_tree/xml_parser.hpp>
#include <string>
#include <vector>

#include "flapsim/cfd/io/vtk_legacy.hpp"
#include "flapsim/cfd/io/vtu.hpp"
#include "flapsim/cfd/mesh/mesh.hpp"
#include "io_test_util.hpp"

namespace {

using flapsim::IoError;
using flapsim::cfd::io::CellField;
using flapsim::cfd::io::PvdWriter;
using flapsim::cfd::io::read_vtk_legacy;
using flapsim::cfd::io::read_vtu;
using flapsim::cfd::io::write_vtu;
using flapsim::cfd::mesh::CellType;
using flapsim::cfd::mesh::ElementBlock;
using flapsim::cfd::mesh::FaceBlock;
using flapsim::cfd::mesh::Index;
using flapsim::cfd::mesh::Mesh;
using flapsim::cfd::mesh::Vec3;
using namespace flapsim_test;

std::string error_of(const fs::path& file) {
  try {
    (void)read_vtu(file);
  } catch (const IoError& e) {
    return e.what();
  }
  return "no error";
}

TEST(Vtu, ReadsAscii2d) {
  const ElementBlock b = read_vtu(mesh_data("vtu_2d_ascii.vtu"));
  EXPECT_EQ(b.dimension, 2);
  EXPECT_EQ(b.points.size(), 6u);
  ASSERT_EQ(b.n_cells(), 3);
  EXPECT_EQ(b.cell_types[0], CellType::quad);
  EXPECT_EQ(b.cell_types[1], CellType::triangle);
  EXPECT_EQ(b.cell_types[2], CellType::triangle);
  ASSERT_EQ(b.n_boundary_faces(), 3);
  EXPECT_EQ(patch_faces(b, "patch_7"), 2);
  EXPECT_EQ(patch_faces(b, "patch_8"), 1);
  EXPECT_NEAR(Mesh::from_elements(b).total_volume(), 2.0, 1e-12);
}

TEST(Vtu, ReadsBinaryUInt32Headers) {
  const ElementBlock b = read_vtu(mesh_data("vtu_3d_binary.vtu"));
  EXPECT_EQ(b.dimension, 3);
  ASSERT_EQ(b.n_cells(), 4);
  EXPECT_EQ(b.cell_types[0], CellType::hexa);
  EXPECT_EQ(b.cell_types[1], CellType::prism);
  EXPECT_EQ(b.cell_types[2], CellType::pyramid);
  EXPECT_EQ(b.cell_types[3], CellType::tetra);
  EXPECT_FLOAT_EQ(static_cast<float>(b.points[11].x()), 1.2f);
  EXPECT_EQ(patch_faces(b, "patch_3"), 1);
  EXPECT_EQ(patch_faces(b, "patch_4"), 1);
  EXPECT_NEAR(Mesh::from_elements(b).total_volume(), 2.0, 1e-6);  // float32 points
}

void expect_round_trip(const Mesh& m, const fs::path& file) {
  std::vector<CellField> fields(1);
  fields[0] = {"id", 1, {}};
  for (Index c = 0; c < m.n_cells(); ++c) fields[0].values.push_back(c);
  write_vtu(file, m, fields);
  const ElementBlock b = read_vtu(file);
  ASSERT_EQ(b.n_cells(), m.n_cells());
  EXPECT_EQ(b.points.size(), m.points().size());
  for (Index c = 0; c < m.n_cells(); ++c)
    EXPECT_EQ(b.cell_types[static_cast<std::size_t>(c)], m.cell_type(c));
  EXPECT_NEAR(Mesh::from_elements(b).total_volume(), m.total_volume(), 1e-12);
}

TEST(Vtu, WriteReadRoundTrip) {
  const fs::path dir = fresh_dir("vtu_roundtrip");
  expect_round_trip(Mesh::from_elements(read_vtk_legacy(mesh_data("vtk_legacy_mixed.vtk"))),
                    dir / "mixed.vtu");
  expect_round_trip(Mesh::from_elements(read_vtu(mesh_data("vtu_2d_ascii.vtu"))), dir / "2d.vtu");
  // The written file is base64 binary with UInt64 headers.
  const std::string text = slurp(dir / "mixed.vtu");
  EXPECT_NE(text.find("header_type=\"UInt64\""), std::string::npos);
  EXPECT_EQ(text.find("format=\"ascii\""), std::string::npos);
}

// A 2D face description: from_faces makes a polygon of the six-edge cell (a 1 x 2 rectangle
// with two mid-side nodes) and a quad of the other; the polygon is written as VTK_POLYGON.
TEST(Vtu, PolygonsRoundTrip) {
  FaceBlock f;
  f.dimension = 2;
  f.points = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 0), Vec3(2, 1, 0), Vec3(1, 1, 0),
              Vec3(1, 2, 0), Vec3(0, 2, 0), Vec3(0, 1, 0)};
  f.n_cells = 2;
  // Cell 0: 0-1-4-5-6-7 (area 2); cell 1: square 1-2-3-4 (area 1).
  const Index wall = f.patch_index("wall");
  auto edge = [&](Index a, Index b, Index c0, Index c1) {
    const Index n[2] = {a, b};
    f.add_face(n, c0, c1, c1 < 0 ? wall : -1);
  };
  edge(0, 1, 0, -1);
  edge(1, 4, 0, 1);
  edge(4, 5, 0, -1);
  edge(5, 6, 0, -1);
  edge(6, 7, 0, -1);
  edge(7, 0, 0, -1);
  edge(1, 2, 1, -1);
  edge(2, 3, 1, -1);
  edge(3, 4, 1, -1);
  const Mesh m = Mesh::from_faces(f);
  ASSERT_EQ(m.cell_type(0), CellType::polygon);
  EXPECT_NEAR(m.total_volume(), 3.0, 1e-12);
  const fs::path file = fresh_dir("vtu_polygons") / "poly.vtu";
  write_vtu(file, m);
  const ElementBlock b = read_vtu(file);
  ASSERT_EQ(b.n_cells(), 2);
  EXPECT_EQ(b.cell_types[0], CellType::polygon);
  EXPECT_EQ(b.cell_node_offsets[1], 6);
  EXPECT_NEAR(Mesh::from_elements(b).total_volume(), 3.0, 1e-12);
}

// A unit cube with a split face, a polyhedron: written with faces/faceoffsets; the reader refuses it clearly.
TEST(Vtu, PolyhedraAreWrittenWithFaceStreams) {
  FaceBlock f;
  f.dimension = 3;
  f.points = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0),
              Vec3(0, 0, 1), Vec3(1, 0, 1), Vec3(1, 1, 1), Vec3(0, 1, 1)};
  f.n_cells = 1;
  const Index p = f.patch_index("wall");
  // The bottom face split into two triangles: seven faces, no standard cell shape.
  const std::vector<std::vector<Index>> faces = {{0, 3, 2}, {0, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                                 {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  for (const auto& n : faces) f.add_face(n, 0, -1, p);
  const Mesh m = Mesh::from_faces(f);
  ASSERT_EQ(m.cell_type(0), CellType::polyhedron);
  const fs::path file = fresh_dir("vtu_polyhedra") / "cube.vtu";
  write_vtu(file, m);
  // Decode the written arrays with an independent reading of the XML.
  boost::property_tree::ptree tree;
  boost::property_tree::read_xml(file.string(), tree);
  int found = 0;
  for (const auto& [key, da] : tree.get_child("VTKFile.UnstructuredGrid.Piece.Cells")) {
    if (key != "DataArray") continue;
    const std::string name = da.get<std::string>("<xmlattr>.Name");
    found += name == "faces" || name == "faceoffsets";
  }
  EXPECT_EQ(found, 2);
  EXPECT_NE(error_of(file).find("VTK_POLYHEDRON"), std::string::npos) << error_of(file);
}

TEST(Vtu, RefusesCompressedAppendedAndMalformed) {
  const fs::path dir = fresh_dir("vtu_refuse");
  std::string text = slurp(mesh_data("vtu_2d_ascii.vtu"));
  std::string compressed = text;
  compressed.replace(compressed.find("byte_order"), 10,
                     "compressor=\"vtkZLibDataCompressor\" byte_order");
  spit(dir / "z.vtu", compressed);
  EXPECT_NE(error_of(dir / "z.vtu").find("compressor"), std::string::npos);
  spit(dir / "a.vtu", text.substr(0, text.find("</VTKFile>")) +
                          "<AppendedData encoding=\"raw\">_\x01\x02</AppendedData></VTKFile>\n");
  EXPECT_NE(error_of(dir / "a.vtu").find("appended data"), std::string::npos);
  std::string broken = text;
  // (Boost's parser does not check closing tag names: an unquoted attribute is malformed.)
  broken.replace(broken.find("<Points>"), 8, "<Points x=1>");
  spit(dir / "broken.vtu", broken);
  EXPECT_NE(error_of(dir / "broken.vtu").find("broken.vtu:15:"), std::string::npos)
      << error_of(dir / "broken.vtu");
  EXPECT_NE(error_of(dir / "broken.vtu").find("malformed XML"), std::string::npos);
  std::string short_conn = text;
  short_conn.replace(short_conn.find("4 7 10 12 14 16"), 15, "4 7 10 12 14 17");
  spit(dir / "short.vtu", short_conn);
  EXPECT_NE(error_of(dir / "short.vtu").find("connectivity"), std::string::npos)
      << error_of(dir / "short.vtu");
}

TEST(Vtu, WriterChecksFieldsAndPath) {
  const Mesh m = Mesh::from_elements(read_vtu(mesh_data("vtu_2d_ascii.vtu")));
  const fs::path dir = fresh_dir("vtu_writer");
  std::vector<CellField> fields = {{"vorticity", 1, {1.0, 2.0}}};
  try {
    write_vtu(dir / "f.vtu", m, fields);
    FAIL() << "no error";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("vorticity"), std::string::npos);
  }
  EXPECT_FALSE(fs::exists(dir / "f.vtu"));
  EXPECT_THROW(write_vtu(dir / "missing" / "f.vtu", m), IoError);
}

TEST(Vtu, PvdCollectionIsValidAfterEveryAdd) {
  const fs::path dir = fresh_dir("pvd");
  PvdWriter pvd(dir / "run.pvd");
  auto datasets = [&]() {
    boost::property_tree::ptree tree;
    boost::property_tree::read_xml((dir / "run.pvd").string(), tree);
    std::vector<std::pair<double, std::string>> out;
    for (const auto& [key, ds] : tree.get_child("VTKFile.Collection"))
      if (key == "DataSet")
        out.emplace_back(ds.get<double>("<xmlattr>.timestep"), ds.get<std::string>("<xmlattr>.file"));
    return out;
  };
  EXPECT_TRUE(datasets().empty());
  pvd.add(0.0, "fields/step_0000.vtu");
  pvd.add(0.125, "fields/step_0001.vtu");
  const auto ds = datasets();
  ASSERT_EQ(ds.size(), 2u);
  EXPECT_EQ(ds[1].first, 0.125);
  EXPECT_EQ(ds[1].second, "fields/step_0001.vtu");
  EXPECT_FALSE(fs::exists(dir / "run.pvd.tmp"));
  EXPECT_THROW(PvdWriter(dir / "missing" / "run.pvd"), IoError);
}

TEST(Vtu, TruncatedAndCorruptCopiesThrowIoError) {
  const fs::path dir = fresh_dir("vtu_cut");
  auto read = [](const fs::path& p) { (void)read_vtu(p); };
  for (const char* name : {"vtu_2d_ascii.vtu", "vtu_3d_binary.vtu"}) {
    const std::string text = slurp(mesh_data(name));
    const int rejected = truncation_sweep(text, dir / name, read);
    EXPECT_GE(rejected, static_cast<int>(text.rfind("</VTKFile>"))) << name;
    corruption_sweep(text, dir / name, read, 2);
  }
}

}  // namespace
