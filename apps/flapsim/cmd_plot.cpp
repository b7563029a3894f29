// `flapsim plot RUN_DIR`: PNG figures of a run or a sweep (matplotlib).

#include "cli_common.hpp"
#include "flapsim/core/error.hpp"

namespace flapsim::cli {

void register_plot(CLI::App& app) {
  auto* cmd = app.add_subcommand("plot", "PNG figures of a run, sweep or overset-assembly directory");
  struct Opts {
    std::string run_dir;
    CommonOptions common;
  };
  auto opts = std::make_shared<Opts>();
  cmd->add_option("RUN_DIR", opts->run_dir, "Run or sweep directory")->required();
  opts->common.add_to(*cmd, "Directory for the PNGs (default: RUN_DIR/plots)");
  cmd->callback([opts] {
    if (!opts->common.sets.empty()) throw ConfigError("flapsim plot takes no --set");
    if (run_plot_script(opts->run_dir, opts->common.out, opts->common.quiet) != 0)
      throw IoError("plotting failed (see the message above)");
  });
}

}  // namespace flapsim::cli
