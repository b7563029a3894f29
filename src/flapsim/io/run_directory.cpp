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

nlohmann::json summary_head(const std::string& kind, const std::string& status,
                            const std::string& message, const std::string& case_file,
                            const std::map<std::string, std::string>& overrides,
                            const nlohmann::json& resolved, const std::string& name,
                            const std::map<std::string, std::string>& units, double wall_seconds) {
  nlohmann::json s;
  s["flapsim_version"] = version();
  s["kind"] = kind;
  s["status"] = status;
  if (!message.empty()) s["message"] = message;
  s["case_file"] = case_file;
  s["overrides"] = overrides;  // case.yaml is the file as given; these were applied on top
  s["case"] = resolved;
  s["case"]["name"] = name;
  s["units"] = units;
  s["wall_time[s]"] = wall_seconds;
  return s;
}

std::string version() { return FLAPSIM_VERSION; }

}  // namespace flapsim::io
