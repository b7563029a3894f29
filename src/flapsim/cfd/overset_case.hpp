#pragma once
/// @file
/// Overset case files (`flapsim mesh assemble CASE.yaml`): blocks from mesh files or the
/// generators, their roles in the assembly and their prescribed motion. Layout in
/// docs/user-guide.md ("Overset cases").

#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "flapsim/cfd/block_motion.hpp"
#include "flapsim/cfd/mesh/motion.hpp"
#include "flapsim/cfd/overset/assembly.hpp"
#include "flapsim/config/node.hpp"

namespace flapsim::cfd {

/// One block of a case, built and ready for the assembly.
struct OversetBlockInput {
  std::string name;
  mesh::Mesh mesh;
  overset::BlockSpec spec;
  BlockMotion motion;
  mesh::Deformation deformation;  ///< empty: the block is rigid
  std::string source;  ///< "file <path>" or "generate <type>", for the summary
};

/// A parsed overset case.
struct OversetCase {
  std::string file;
  std::string name;
  std::map<std::string, std::string> overrides;
  config::Resolved resolved;
  std::vector<OversetBlockInput> blocks;  ///< the background first
  overset::AssemblyOptions options;
  std::vector<double> times;  ///< assembly times [s]
};

/// Choices of the block section's parser that differ between case kinds.
struct BlockParseOptions {
  bool background_may_move = false;  ///< a single-block flow case may move its only block
  /// Reads keys of its own from each block node (before unknown keys are rejected).
  std::function<void(const config::Node& block, OversetBlockInput& input)> extra;
};

/// Parses an `assembly:` section (method, interpolation and, if `orphans_key`, allow_orphans).
overset::AssemblyOptions parse_assembly_options(const config::Node& assembly, bool orphans_key);

/// Parses the `blocks:` mapping (files or generators, roles, motion); mesh paths are relative to
/// `base`. Shared by the overset and the flow case files.
std::vector<OversetBlockInput> load_overset_blocks(const config::Node& blocks,
                                                   const std::filesystem::path& base,
                                                   const BlockParseOptions& options);

/// Loads and validates a case: unknown keys, bad values and unreadable meshes are ConfigError /
/// IoError / MeshError naming the file, line and key. Mesh paths are relative to the case file.
OversetCase load_overset_case(const std::string& file,
                              const std::map<std::string, std::string>& overrides);

/// Builds the overset grid of a case (moves the meshes out of it).
std::unique_ptr<overset::OversetGrid> make_overset_grid(OversetCase& c);

}  // namespace flapsim::cfd
