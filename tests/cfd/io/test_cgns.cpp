// CGNS reading and writing (src/flapsim/cfd/io/cgns_io.hpp): round trips of generated and
// hand-written meshes (fixed-type and MIXED sections, 2D and 3D, several zones), a structured
// zone with BCs written directly through the CGNS library, and corrupt/truncated files.
#include <gtest/gtest.h>

#include <cgnslib.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <unistd.h>

#include "flapsim/cfd/generate/box.hpp"
#include "flapsim/cfd/generate/o_grid.hpp"
#include "flapsim/cfd/io/cgns_io.hpp"
#include "flapsim/cfd/io/gmsh_reader.hpp"
#include "flapsim/cfd/mesh/mesh.hpp"
#include "flapsim/core/error.hpp"

namespace {

namespace fs = std::filesystem;
using namespace flapsim::cfd;
using flapsim::IoError;
using mesh::ElementBlock;
using mesh::Mesh;
using mesh::Vec3;

std::map<std::string, int> patch_sizes(const Mesh& m) {
  std::map<std::string, int> sizes;
  for (const auto& p : m.patches()) sizes[p.name] = p.size;
  return sizes;
}

std::map<std::string, int> patch_sizes(const ElementBlock& b) {
  std::map<std::string, int> sizes;
  for (auto p : b.boundary_face_patch) ++sizes[b.patch_names.at(p)];
  return sizes;
}

class CgnsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("flapsim_test_cgns_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(CgnsTest, RoundTripsHexBoxWithFields) {
  Mesh m = Mesh::from_elements(generate::box_3d(Vec3(0, 0, 0), Vec3(1, 2, 3), 3, 4, 5));
  m.set_name("background");
  io::CellField p{"p", 1, {}}, u{"U", 3, {}};
  for (mesh::Index c = 0; c < m.n_cells(); ++c) {
    p.values.push_back(c);
    for (int k = 0; k < 3; ++k) u.values.push_back(10.0 * c + k);
  }
  const fs::path file = dir_ / "box.cgns";
  const Mesh* blocks[] = {&m};
  const io::CellField fields[] = {p, u};
  io::write_cgns(file, blocks, fields);

  const auto read = io::read_cgns(file);
  ASSERT_EQ(read.size(), 1u);
  EXPECT_EQ(read[0].name, "background");
  EXPECT_EQ(read[0].dimension, 3);
  EXPECT_EQ(read[0].n_cells(), 60);
  EXPECT_EQ(read[0].points.size(), 120u);
  const Mesh back = Mesh::from_elements(read[0]);
  EXPECT_EQ(patch_sizes(back), patch_sizes(m));
  EXPECT_NEAR(back.total_volume(), 6.0, 1e-12);

  // The solution is in the file, at cell centres, with the vector split into UX, UY, UZ.
  int fn = 0, n_fields = 0;
  ASSERT_EQ(cg_open(file.string().c_str(), CG_MODE_READ, &fn), CG_OK);
  CGNS_ENUMT(GridLocation_t) location;
  char name[33];
  ASSERT_EQ(cg_sol_info(fn, 1, 1, 1, name, &location), CG_OK);
  EXPECT_EQ(location, CGNS_ENUMV(CellCenter));
  ASSERT_EQ(cg_nfields(fn, 1, 1, 1, &n_fields), CG_OK);
  EXPECT_EQ(n_fields, 4);
  std::vector<double> uy(60);
  const cgsize_t lo = 1, hi = 60;
  ASSERT_EQ(cg_field_read(fn, 1, 1, 1, "UY", CGNS_ENUMV(RealDouble), &lo, &hi, uy.data()), CG_OK);
  EXPECT_EQ(uy[7], 71.0);  // one cell type: cells keep their order
  cg_close(fn);
}

TEST_F(CgnsTest, RoundTripsMixedCellsAndMixedPatch) {
  // One cell of each 3D type; the "unassigned" patch has quads and triangles (a MIXED section).
  const Mesh m = Mesh::from_elements(io::read_gmsh(fs::path(FLAPSIM_TEST_DATA) / "mesh" /
                                                   "mixed_cells_v41.msh"));
  const fs::path file = dir_ / "mixed.cgns";
  const Mesh* blocks[] = {&m};
  io::write_cgns(file, blocks);
  const auto read = io::read_cgns(file);
  ASSERT_EQ(read.size(), 1u);
  EXPECT_EQ(read[0].n_cells(), 4);
  const Mesh back = Mesh::from_elements(read[0]);
  EXPECT_EQ(patch_sizes(back), patch_sizes(m));
  EXPECT_NEAR(back.total_volume(), 1.75, 1e-12);
}

TEST_F(CgnsTest, RoundTripsTwo2DZones) {
  Mesh a = Mesh::from_elements(generate::o_grid({}));
  Mesh b = Mesh::from_elements(generate::box_2d(-1, -1, 1, 1, 10, 10, true));
  b.set_name(a.name());  // a repeated zone name is replaced
  const fs::path file = dir_ / "two.cgns";
  const Mesh* blocks[] = {&a, &b};
  io::write_cgns(file, blocks);
  auto read = io::read_cgns(file);
  ASSERT_EQ(read.size(), 2u);
  EXPECT_NE(read[0].name, read[1].name);
  EXPECT_EQ(read[0].dimension, 2);
  // CGNS lists zones by name ("block_1" before "o_grid"), not in the order written.
  if (read[0].name != a.name()) std::swap(read[0], read[1]);
  EXPECT_EQ(read[0].name, a.name());
  EXPECT_EQ(read[1].name, "block_1");
  const Mesh a2 = Mesh::from_elements(read[0]), b2 = Mesh::from_elements(read[1]);
  EXPECT_EQ(a2.n_cells(), a.n_cells());
  EXPECT_EQ(b2.n_cells(), 200);
  EXPECT_EQ(patch_sizes(a2), patch_sizes(a));
  EXPECT_EQ(patch_sizes(b2), patch_sizes(b));
  EXPECT_NEAR(a2.total_volume(), a.total_volume(), 1e-14);
  EXPECT_NEAR(b2.total_volume(), 4.0, 1e-12);
}

// A structured 3 x 4 x 5 zone written directly with the CGNS library, with three BCs.
void write_structured(const fs::path& file) {
  int fn = 0, B = 0, Z = 0, C = 0, BC = 0;
  ASSERT_EQ(cg_open(file.string().c_str(), CG_MODE_WRITE, &fn), CG_OK);
  ASSERT_EQ(cg_base_write(fn, "Base", 3, 3, &B), CG_OK);
  cgsize_t size[9] = {3, 4, 5, 2, 3, 4, 0, 0, 0};
  ASSERT_EQ(cg_zone_write(fn, B, "blk", size, CGNS_ENUMV(Structured), &Z), CG_OK);
  std::vector<double> x, y, z;
  for (int k = 0; k < 5; ++k)
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 3; ++i) {
        x.push_back(0.5 * i);
        y.push_back(1.0 * j);
        z.push_back(0.25 * k);
      }
  ASSERT_EQ(cg_coord_write(fn, B, Z, CGNS_ENUMV(RealDouble), "CoordinateX", x.data(), &C), CG_OK);
  ASSERT_EQ(cg_coord_write(fn, B, Z, CGNS_ENUMV(RealDouble), "CoordinateY", y.data(), &C), CG_OK);
  ASSERT_EQ(cg_coord_write(fn, B, Z, CGNS_ENUMV(RealDouble), "CoordinateZ", z.data(), &C), CG_OK);
  // Whole i = 1 face by vertices.
  const cgsize_t inflow[6] = {1, 1, 1, 1, 4, 5};
  ASSERT_EQ(cg_boco_write(fn, B, Z, "inflow", CGNS_ENUMV(BCInflow), CGNS_ENUMV(PointRange), 2,
                          inflow, &BC), CG_OK);
  // Whole j = 1 face by face centres (cells i 1..2, k 1..4).
  const cgsize_t lower[6] = {1, 1, 1, 2, 1, 4};
  ASSERT_EQ(cg_boco_write(fn, B, Z, "lower", CGNS_ENUMV(BCWall), CGNS_ENUMV(PointRange), 2,
                          lower, &BC), CG_OK);
  ASSERT_EQ(cg_boco_gridlocation_write(fn, B, Z, BC, CGNS_ENUMV(JFaceCenter)), CG_OK);
  // Part of k = 5 by vertices: i 1..2 (one cell column), j 1..4 (3 faces).
  const cgsize_t part[6] = {1, 1, 5, 2, 4, 5};
  ASSERT_EQ(cg_boco_write(fn, B, Z, "part", CGNS_ENUMV(BCWall), CGNS_ENUMV(PointRange), 2, part,
                          &BC), CG_OK);
  ASSERT_EQ(cg_close(fn), CG_OK);
}

TEST_F(CgnsTest, ReadsStructuredZoneWithBcs) {
  const fs::path file = dir_ / "structured.cgns";
  write_structured(file);
  const auto read = io::read_cgns(file);
  ASSERT_EQ(read.size(), 1u);
  EXPECT_EQ(read[0].n_cells(), 24);
  const std::map<std::string, int> expected{{"inflow", 12}, {"lower", 8}, {"part", 3},
                                            {"kmax", 3},    {"imax", 12}, {"jmax", 8},
                                            {"kmin", 6}};
  EXPECT_EQ(patch_sizes(read[0]), expected);
  EXPECT_NEAR(Mesh::from_elements(read[0]).total_volume(), 1.0 * 3.0 * 1.0, 1e-12);
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void expect_io_error(const fs::path& p) {
  try {
    (void)io::read_cgns(p);
    ADD_FAILURE() << "no IoError for " << p;
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find(p.string()), std::string::npos) << e.what();
  }
}

TEST_F(CgnsTest, MissingGarbageAndTruncatedFilesThrow) {
  expect_io_error(dir_ / "missing.cgns");
  {
    std::ofstream(dir_ / "garbage.cgns") << "this is not a CGNS file\n";
  }
  expect_io_error(dir_ / "garbage.cgns");

  const Mesh m = Mesh::from_elements(generate::box_3d(Vec3(0, 0, 0), Vec3(1, 1, 1), 2, 2, 2));
  const fs::path good = dir_ / "good.cgns";
  const Mesh* blocks[] = {&m};
  io::write_cgns(good, blocks);
  write_structured(dir_ / "structured.cgns");
  for (const fs::path& source : {good, dir_ / "structured.cgns"}) {
    const std::string bytes = slurp(source);
    ASSERT_GT(bytes.size(), 1000u);
    // Cuts in the superblock, the metadata and the data.
    for (std::size_t n : {std::size_t{0}, std::size_t{7}, std::size_t{100}, std::size_t{600},
                          bytes.size() / 4, bytes.size() / 2, 3 * bytes.size() / 4,
                          bytes.size() - 200, bytes.size() - 1}) {
      const fs::path cut = dir_ / "cut.cgns";
      std::ofstream(cut, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(n));
      SCOPED_TRACE("cut at " + std::to_string(n));
      expect_io_error(cut);
    }
  }
}

TEST_F(CgnsTest, WriteErrorsThrow) {
  const Mesh m = Mesh::from_elements(generate::box_2d(0, 0, 1, 1, 2, 2));
  const Mesh* blocks[] = {&m};
  EXPECT_THROW(io::write_cgns(dir_ / "no_dir" / "x.cgns", blocks), IoError);
  const io::CellField bad[] = {{"p", 1, {1.0, 2.0}}};  // 4 cells
  EXPECT_THROW(io::write_cgns(dir_ / "x.cgns", blocks, bad), IoError);
  EXPECT_FALSE(fs::exists(dir_ / "x.cgns"));
}

}  // namespace
