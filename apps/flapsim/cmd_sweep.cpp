// `flapsim sweep CASE.yaml --vary key=v1,v2 [--vary ...]`: a grid of runs in parallel, one table.

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <filesystem>
#include <thread>

#include "cli_common.hpp"
#include "flapsim/core/error.hpp"
#include "flapsim/io/sweep.hpp"

namespace flapsim::cli {

void register_sweep(CLI::App& app) {
  auto* cmd = app.add_subcommand("sweep", "Parameter grid of wing or vehicle runs, in parallel");
  struct Opts {
    std::string case_file;
    std::vector<std::string> vary;
    int jobs = 0;
    bool keep_runs = false;
    CommonOptions common;
  };
  auto opts = std::make_shared<Opts>();
  cmd->add_option("CASE", opts->case_file, "Case file (YAML)")->required();
  cmd->add_option("--vary,-v", opts->vary, "Varied key and values: key=v1,v2,...")
      ->required()
      ->type_name("KEY=V1,V2,...");
  cmd->add_option("--jobs,-j", opts->jobs, "Threads (default: all cores)");
  cmd->add_flag("--runs", opts->keep_runs, "Also write one run directory per cell");
  opts->common.add_to(*cmd, "Output directory (default: runs/sweep-<case stem>)");
  cmd->callback([opts] {
    std::vector<io::SweepAxis> axes;
    for (const auto& v : opts->vary) axes.push_back(io::parse_sweep_axis(v));
    const auto base = opts->common.overrides();
    const std::string stem = std::filesystem::path(opts->case_file).stem().string();
    const std::string dir = opts->common.out.empty() ? "runs/sweep-" + stem : opts->common.out;
    const int jobs = opts->jobs > 0 ? opts->jobs
                                    : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    std::vector<std::string> units;
    for (const auto& a : axes) units.push_back(io::sweep_unit(opts->case_file, a, base));
    const auto cells =
        io::run_sweep(opts->case_file, base, axes, jobs, opts->keep_runs ? dir + "/runs" : "");
    io::write_sweep_tables(dir, opts->case_file, axes, cells, units);
    int failed = 0;
    for (const auto& c : cells) failed += c.status != "ok";
    if (!opts->common.quiet)
      spdlog::info("{} cells on {} threads ({} failed); wrote {}/sweep.csv and sweep.md",
                   cells.size(), jobs, failed, dir);
    if (failed > 0)
      throw SimulationError(fmt::format("{} of {} sweep cells failed; see {}/sweep.md", failed,
                                        cells.size(), dir));
  });
}

}  // namespace flapsim::cli
