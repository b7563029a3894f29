#pragma once
// Helpers of the mesh-file tests: data paths, temporary files, and the truncation/corruption
// sweeps that every reader must survive with an IoError naming the file.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>

#include "flapsim/cfd/mesh/element_block.hpp"
#include "flapsim/core/error.hpp"

namespace flapsim_test {

namespace fs = std::filesystem;

inline fs::path mesh_data(const std::string& name) {
  return fs::path(FLAPSIM_TEST_DATA) / "mesh" / name;
}

/// A fresh folder for one test (removed and recreated).
inline fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("flapsim_io_text_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

inline std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void spit(const fs::path& p, const std::string& content) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << content;
}

/// Outcome of reading one damaged copy: true if the reader threw an IoError naming the file.
/// Any other exception (or an IoError without the file name) is a test failure.
inline bool throws_io_error(const fs::path& file, const std::function<void(const fs::path&)>& read,
                            const std::string& what_was_done) {
  try {
    read(file);
  } catch (const flapsim::IoError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(file.filename().string()), std::string::npos)
        << what_was_done << ": message does not name the file: " << msg;
    return true;
  } catch (const std::exception& e) {
    ADD_FAILURE() << what_was_done << ": threw a non-IoError: " << e.what();
    return true;
  }
  return false;
}

/// Reads copies of `content` cut at every `step`-th byte; returns how many were rejected.
inline int truncation_sweep(const std::string& content, const fs::path& file,
                            const std::function<void(const fs::path&)>& read,
                            std::size_t step = 1) {
  int rejected = 0;
  for (std::size_t cut = 0; cut < content.size(); cut += step) {
    spit(file, content.substr(0, cut));
    rejected += throws_io_error(file, read, "cut at byte " + std::to_string(cut)) ? 1 : 0;
  }
  return rejected;
}

/// Replaces every `step`-th byte in turn by each of a few bad characters (and digits by huge or
/// negative numbers); the reader may accept some, but must never crash or throw anything else.
inline void corruption_sweep(const std::string& content, const fs::path& file,
                             const std::function<void(const fs::path&)>& read,
                             std::size_t step = 1) {
  const char* replacements[] = {"x", "-", "(", ")", "\n", "-1", "99999999999", "0"};
  for (std::size_t pos = 0; pos < content.size(); pos += step)
    for (const char* r : replacements) {
      std::string bad = content;
      bad.replace(pos, 1, r);
      spit(file, bad);
      (void)throws_io_error(file, read, "byte " + std::to_string(pos) + " -> '" + r + "'");
    }
}

/// Boundary faces of an element block in the patch called `name`.
inline long patch_faces(const flapsim::cfd::mesh::ElementBlock& b, const std::string& name) {
  long n = 0;
  for (auto p : b.boundary_face_patch) n += b.patch_names[static_cast<std::size_t>(p)] == name;
  return n;
}

}  // namespace flapsim_test
