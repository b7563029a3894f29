// `flapsim wing CASE.yaml`: one single-wing run into a run directory.

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "cli_common.hpp"
#include "flapsim/config/wing_case.hpp"
#include "flapsim/io/wing_run.hpp"

namespace flapsim::cli {

void register_wing(CLI::App& app) {
  auto* cmd = app.add_subcommand("wing", "Single wing with passive (or prescribed) pitching");
  struct Opts {
    std::string case_file;
    CommonOptions common;
  };
  auto opts = std::make_shared<Opts>();
  cmd->add_option("CASE", opts->case_file, "Case file (YAML)")->required();
  opts->common.add_to(*cmd, "Run directory (default: runs/<case name>)");
  cmd->callback([opts] {
    const config::WingCase wc = config::load_wing_case(opts->case_file, opts->common.overrides());
    for (const auto& w : wc.warnings) spdlog::warn("{}", w);
    const std::string dir = opts->common.out.empty() ? "runs/" + wc.name : opts->common.out;
    Progress progress(wc.run.t_end, opts->common.quiet, "wing " + wc.name);
    const wing::WingResults r = io::run_wing_case(wc, dir, [&](double t) { progress(t); });
    progress.done();
    if (!opts->common.quiet) {
      const auto v = [&](const char* k) {
        const auto it = r.values.find(k);
        return it == r.values.end() ? std::nan("") : it->second;
      };
      spdlog::info("{}: mean lift {:.4g} mN ({:.4g} mg), mean power {:.4g} mW, pitch amplitude "
                   "{:.3g} deg over {:g}-{:g} ms",
                   wc.name, v("mean_lift[N]") * 1e3, v("mean_lift[mg]"), v("mean_power[W]") * 1e3,
                   v("pitch_amplitude[rad]") * 57.29577951308232, r.window_start * 1e3,
                   r.window_end * 1e3);
      spdlog::info("wrote {}/timeseries.csv, summary.json, case.yaml", dir);
    }
  });
}

}  // namespace flapsim::cli
