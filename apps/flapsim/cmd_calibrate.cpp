// `flapsim calibrate CASE.yaml [RUN_DIR...]`: fits the QS coefficient set to force histories of
// wing runs, coupled CFD sections or measured CSV files, and writes a preset cases can name
// (issue 12, item 7).

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <spdlog/spdlog.h>

#include "cli_app.hpp"
#include "cli_common.hpp"
#include "flapsim/calibrate/io/calibrate_run.hpp"

namespace flapsim::cli {

namespace {

struct CalibrateArgs {
  std::string case_file;
  std::vector<std::string> runs;
  CommonOptions common;
};

}  // namespace

void register_calibrate(CLI::App& app) {
  auto args = std::make_shared<CalibrateArgs>();
  auto* cmd = app.add_subcommand("calibrate", cfd_tier_description("calibrate"));
  cmd->add_option("CASE", args->case_file, "Calibration case file (YAML)")->required();
  cmd->add_option("RUNS", args->runs, "More histories: run directories of flapsim wing or flapsim fsi");
  args->common.add_to(*cmd, "Run directory (default: runs/<case name>)");
  cmd->callback([args] {
    const calibrate::CalibrationCase c =
        calibrate::load_calibration_case(args->case_file, args->common.overrides(), args->runs);
    const std::string dir = args->common.out.empty() ? "runs/" + c.name : args->common.out;
    if (!args->common.quiet)
      spdlog::info("{}: fitting {} to {} histor{}", c.name, fmt::join(c.settings.free, ", "), c.sources.size(),
                   c.sources.size() == 1 ? "y" : "ies");
    const auto s = calibrate::io::run_calibration(c, dir);
    if (args->common.quiet) return;
    const auto& r = s["results"];
    for (const auto& name : c.settings.free) {
      const auto& p = r["parameters"][name];
      spdlog::info("  {:>10} = {:<12.6g} ± {:.3g}   (start {:.6g})", name, p["value"].get<double>(),
                   p["std_error"].get<double>(), p["start"].get<double>());
    }
    for (const auto& ch : r["channels"])
      spdlog::info("  {} {}: rms error {:.3g} % of the data's rms (start {:.3g} %), mean {:.5g} vs data {:.5g} {}",
                   ch["history"].get<std::string>(), ch["channel"].get<std::string>(),
                   ch["relative_rms_error[%]"].get<double>(), ch["relative_rms_error_start[%]"].get<double>(),
                   ch["mean_fit"].get<double>(), ch["mean_data"].get<double>(), ch["unit"].get<std::string>());
    if (!r["at_bound"].empty())
      spdlog::warn("{} ended on the bound 0 (CD_max, CD0, C_rd and C_add stay non-negative): the data ask for less "
                   "than the model allows", fmt::join(r["at_bound"].get<std::vector<std::string>>(), ", "));
    spdlog::info("{} after {} iterations; wrote {}/preset.yaml, fit_<history>.csv, summary.json",
                 r["stop_reason"].get<std::string>(), r["iterations"].get<int>(), dir);
  });
}

}  // namespace flapsim::cli
