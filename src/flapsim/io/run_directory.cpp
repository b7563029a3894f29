#include "flapsim/io/run_directory.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>

#include "flapsim/core/error.hpp"

namespace flapsim::io {

namespace fs = std::filesystem;

void prepare_run_directory(const std::string& dir, const std::string& case_file) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw IoError(fmt::format("{}: cannot create run directory: {}", dir, ec.message()));
  fs::copy_file(case_file, fs::path(dir) / "case.yaml", fs::copy_options::overwrite_existing, ec);
  if (ec) throw IoError(fmt::format("{}: cannot copy the case file into {}: {}", case_file, dir,
                                    ec.message()));
}

void write_summary(const std::string& dir, const nlohmann::json& summary) {
  const fs::path final_path = fs::path(dir) / "summary.json";
  const fs::path tmp = fs::path(dir) / "summary.json.tmp";
  {
    std::ofstream out(tmp);
    if (!out) throw IoError(fmt::format("{}: cannot write", tmp.string()));
    out << summary.dump(2) << "\n";
    if (!out) throw IoError(fmt::format("{}: write failed", tmp.string()));
  }
  std::error_code ec;
  fs::rename(tmp, final_path, ec);
  if (ec) throw IoError(fmt::format("{}: cannot write: {}", final_path.string(), ec.message()));
}

std::string version() { return FLAPSIM_VERSION; }

}  // namespace flapsim::io
