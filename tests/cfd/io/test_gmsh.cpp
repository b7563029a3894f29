// gmsh .msh reading and writing (src/flapsim/cfd/io/gmsh_reader.hpp): hand-written files of
// both format generations, write/read round trips in every format, and bad files (missing,
// garbage, truncated at every byte) that must give an IoError naming the file, never a crash.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <unistd.h>

#include "flapsim/cfd/io/gmsh_reader.hpp"
#include "flapsim/cfd/mesh/mesh.hpp"
#include "flapsim/core/error.hpp"

// gmsh 4.8 leaks the elements it has read when a truncated $Elements section makes it give up
// (GModel::_readMSH2, MElementFactory::create; seen under LeakSanitizer). Those leaks are in
// gmsh, not flapsim, so this binary tells LeakSanitizer to ignore allocations made inside libgmsh.
// Without -fsanitize the function is never called.
extern "C" const char* __lsan_default_suppressions() { return "leak:libgmsh.so\n"; }

namespace {

namespace fs = std::filesystem;
using flapsim::IoError;
using flapsim::cfd::io::GmshWriteOptions;
using flapsim::cfd::io::read_gmsh;
using flapsim::cfd::io::write_gmsh;
using flapsim::cfd::mesh::CellType;
using flapsim::cfd::mesh::ElementBlock;
using flapsim::cfd::mesh::Mesh;

const fs::path data_dir = fs::path(FLAPSIM_TEST_DATA) / "mesh";

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void spit(const fs::path& p, const std::string& s) {
  std::ofstream out(p, std::ios::binary);
  out.write(s.data(), static_cast<std::streamsize>(s.size()));
}

// Faces per patch name.
std::map<std::string, int> patch_sizes(const ElementBlock& b) {
  std::map<std::string, int> sizes;
  for (auto p : b.boundary_face_patch) ++sizes[b.patch_names.at(p)];
  return sizes;
}

int count_type(const ElementBlock& b, CellType t) {
  return static_cast<int>(std::count(b.cell_types.begin(), b.cell_types.end(), t));
}

class GmshTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("flapsim_test_gmsh_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

// Expects read_gmsh(p) to throw an IoError whose message names p and contains `what`.
void expect_io_error(const fs::path& p, const std::string& what = "") {
  try {
    (void)read_gmsh(p);
    ADD_FAILURE() << "no IoError for " << p;
  } catch (const IoError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(p.string()), std::string::npos) << msg;
    EXPECT_NE(msg.find(what), std::string::npos) << msg;
  }
}

TEST_F(GmshTest, ReadsHandWrittenMsh22In2D) {
  const ElementBlock b = read_gmsh(data_dir / "two_quads_two_tris_v22.msh");
  EXPECT_EQ(b.dimension, 2);
  EXPECT_EQ(b.points.size(), 8u);
  EXPECT_EQ(b.n_cells(), 4);
  EXPECT_EQ(count_type(b, CellType::quad), 2);
  EXPECT_EQ(count_type(b, CellType::triangle), 2);
  const std::map<std::string, int> expected{{"inlet", 1}, {"outlet", 1}, {"walls", 6}};
  EXPECT_EQ(patch_sizes(b), expected);
  for (const auto& p : b.points) EXPECT_EQ(p.z(), 0.0);
  // Renumbered: node tags 10..80 become 0..7.
  EXPECT_EQ(*std::max_element(b.cell_nodes.begin(), b.cell_nodes.end()), 7);

  const Mesh m = Mesh::from_elements(b);
  EXPECT_NEAR(m.total_volume(), 3.0, 1e-12);
  EXPECT_EQ(m.find_patch("unassigned"), -1);  // every boundary edge is in a physical line
}

TEST_F(GmshTest, ReadsHandWrittenMsh41MixedIn3D) {
  const ElementBlock b = read_gmsh(data_dir / "mixed_cells_v41.msh");
  EXPECT_EQ(b.dimension, 3);
  EXPECT_EQ(b.points.size(), 12u);
  ASSERT_EQ(b.n_cells(), 4);
  EXPECT_EQ(count_type(b, CellType::hexa), 1);
  EXPECT_EQ(count_type(b, CellType::prism), 1);
  EXPECT_EQ(count_type(b, CellType::pyramid), 1);
  EXPECT_EQ(count_type(b, CellType::tetra), 1);
  // "bottom_again" shares its entity with "bottom": its faces are not listed twice.
  const std::map<std::string, int> expected{{"bottom", 2}, {"cap", 4}, {"physical_7", 3}};
  EXPECT_EQ(patch_sizes(b), expected);

  // The mesh matches the cells' faces pairwise: a wrong prism node order would leave the
  // hex-prism and prism-tet faces unmatched (extra boundary faces) or give a wrong volume.
  const Mesh m = Mesh::from_elements(b);
  EXPECT_NEAR(m.total_volume(), 1.75, 1e-12);
  EXPECT_EQ(m.n_internal_faces(), 3);  // hex-prism, hex-pyramid, prism-tet
  const auto unassigned = m.find_patch("unassigned");
  ASSERT_GE(unassigned, 0);
  // 6+5+5+4 faces, 3 shared twice, 9 in physical groups.
  EXPECT_EQ(m.patches()[unassigned].size, 20 - 2 * 3 - 9);
}

TEST_F(GmshTest, RoundTripsEveryFormat) {
  const ElementBlock original = read_gmsh(data_dir / "mixed_cells_v41.msh");
  const Mesh mesh = Mesh::from_elements(original);
  for (double version : {4.1, 2.2}) {
    for (bool binary : {false, true}) {
      SCOPED_TRACE("version " + std::to_string(version) + (binary ? " binary" : " ascii"));
      const GmshWriteOptions options{version, binary};
      const fs::path from_block = dir_ / "block.msh";
      write_gmsh(from_block, original, options);
      const ElementBlock b = read_gmsh(from_block);
      EXPECT_EQ(b.points.size(), original.points.size());
      EXPECT_EQ(b.cell_types, original.cell_types);
      EXPECT_EQ(b.cell_nodes, original.cell_nodes);
      EXPECT_EQ(patch_sizes(b), patch_sizes(original));
      EXPECT_NEAR(Mesh::from_elements(b).total_volume(), 1.75, 1e-12);

      const fs::path from_mesh = dir_ / "mesh.msh";
      write_gmsh(from_mesh, mesh, options);
      const ElementBlock c = read_gmsh(from_mesh);
      EXPECT_EQ(c.n_cells(), 4);
      const Mesh m = Mesh::from_elements(c);
      EXPECT_NEAR(m.total_volume(), 1.75, 1e-12);
      ASSERT_EQ(m.patches().size(), mesh.patches().size());
      for (const auto& p : mesh.patches()) {
        const auto i = m.find_patch(p.name);
        ASSERT_GE(i, 0) << p.name;
        EXPECT_EQ(m.patches()[i].size, p.size) << p.name;
      }
    }
  }
}

TEST_F(GmshTest, MissingFileAndWrongExtensionThrow) {
  expect_io_error(dir_ / "does_not_exist.msh", "no such file");
  spit(dir_ / "script.geo", "Point(1) = {0, 0, 0};\n");
  expect_io_error(dir_ / "script.geo", "not a .msh file");
  EXPECT_THROW(write_gmsh(dir_ / "no_such_dir" / "x.msh", read_gmsh(data_dir / "mixed_cells_v41.msh")),
               IoError);
}

TEST_F(GmshTest, GarbageThrows) {
  spit(dir_ / "garbage.msh", "garbage\x01\x02 hello\n");
  expect_io_error(dir_ / "garbage.msh");
  spit(dir_ / "empty.msh", "");
  expect_io_error(dir_ / "empty.msh");
  spit(dir_ / "no_elements.msh",
       "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n2\n1 0 0 0\n2 1 0 0\n$EndNodes\n"
       "$Elements\n1\n1 1 2 1 1 1 2\n$EndElements\n");
  expect_io_error(dir_ / "no_elements.msh", "no 2D or 3D elements");
}

// Every prefix of a valid file either throws an IoError naming the file or (when the cut only
// removed trailing text) reads the whole mesh: never a crash and never a partial mesh.
void check_truncations(const fs::path& source, const fs::path& dir, std::size_t step) {
  const std::string text = slurp(source);
  const ElementBlock full = read_gmsh(source);
  const fs::path cut = dir / ("cut_" + source.filename().string());
  int errors = 0;
  for (std::size_t n = 0; n < text.size(); n += step) {
    spit(cut, text.substr(0, n));
    try {
      const ElementBlock b = read_gmsh(cut);
      EXPECT_EQ(b.cell_nodes, full.cell_nodes) << "partial mesh read from a cut at " << n;
      EXPECT_EQ(b.boundary_face_nodes, full.boundary_face_nodes) << "cut at " << n;
    } catch (const IoError& e) {
      ++errors;
      EXPECT_NE(std::string(e.what()).find(cut.string()), std::string::npos) << e.what();
    }
  }
  EXPECT_GT(errors, 0);
}

TEST_F(GmshTest, TruncatedAsciiFilesThrow) {
  check_truncations(data_dir / "two_quads_two_tris_v22.msh", dir_, 1);
  check_truncations(data_dir / "mixed_cells_v41.msh", dir_, 1);
}

TEST_F(GmshTest, TruncatedBinaryFilesThrow) {
  const ElementBlock b = read_gmsh(data_dir / "mixed_cells_v41.msh");
  for (double version : {4.1, 2.2}) {
    const fs::path p = dir_ / ("binary_" + std::to_string(version).substr(0, 3) + ".msh");
    write_gmsh(p, b, {version, true});
    check_truncations(p, dir_, 1);
  }
}

TEST_F(GmshTest, SecondOrderElementsThrow) {
  spit(dir_ / "tri6.msh",
       "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n6\n1 0 0 0\n2 1 0 0\n3 0 1 0\n"
       "4 0.5 0 0\n5 0.5 0.5 0\n6 0 0.5 0\n$EndNodes\n$Elements\n1\n1 9 2 1 1 1 2 3 4 5 6\n"
       "$EndElements\n");
  expect_io_error(dir_ / "tri6.msh", "second-order elements are not supported");
}

TEST_F(GmshTest, TwoDimensionalMeshMustBePlanar) {
  const std::string text = slurp(data_dir / "two_quads_two_tris_v22.msh");
  // All z = 0.5: accepted and moved to z = 0.
  std::string shifted = text;
  for (const char* node : {"10 0 0 0", "20 1 0 0", "30 2 0 0", "40 3 0 0", "50 0 1 0",
                           "60 1 1 0", "70 2 1 0", "80 3 1 0"}) {
    const std::string s = node;
    shifted.replace(shifted.find(s), s.size(), s.substr(0, s.size() - 1) + "0.5");
  }
  spit(dir_ / "shifted.msh", shifted);
  const ElementBlock b = read_gmsh(dir_ / "shifted.msh");
  for (const auto& p : b.points) EXPECT_EQ(p.z(), 0.0);
  // One node out of the plane: rejected.
  std::string bent = text;
  bent.replace(bent.find("70 2 1 0"), 8, "70 2 1 0.25");
  spit(dir_ / "bent.msh", bent);
  expect_io_error(dir_ / "bent.msh", "plane");
}

TEST_F(GmshTest, ConcurrentReadsAreSerialised) {
  // gmsh is one global model; the session mutex must keep two threads' reads apart.
  std::vector<std::thread> threads;
  std::vector<int> cells(4, -1);
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      const auto file = t % 2 ? "two_quads_two_tris_v22.msh" : "mixed_cells_v41.msh";
      for (int k = 0; k < 5; ++k) cells[t] = read_gmsh(data_dir / file).dimension;
    });
  for (auto& th : threads) th.join();
  EXPECT_EQ(cells, (std::vector<int>{3, 2, 3, 2}));
}

}  // namespace
