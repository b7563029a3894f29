// `flapsim mav CASE.yaml`: one whole-vehicle free flight into a run directory.

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "cli_common.hpp"
#include "flapsim/config/mav_case.hpp"
#include "flapsim/io/mav_run.hpp"

namespace flapsim::cli {

void register_mav(CLI::App& app) {
  auto* cmd = app.add_subcommand("mav", "Whole vehicle in free flight: body and two passively pitching wings");
  struct Opts {
    std::string case_file;
    CommonOptions common;
  };
  auto opts = std::make_shared<Opts>();
  cmd->add_option("CASE", opts->case_file, "Case file (YAML)")->required();
  opts->common.add_to(*cmd, "Run directory (default: runs/<case name>)");
  cmd->callback([opts] {
    const config::MavCase mc = config::load_mav_case(opts->case_file, opts->common.overrides());
    for (const auto& w : mc.warnings) spdlog::warn("{}", w);
    const std::string dir = opts->common.out.empty() ? "runs/" + mc.name : opts->common.out;
    Progress progress(mc.t_end, opts->common.quiet, "mav " + mc.name);
    const auto r = io::run_mav_case(mc, dir, [&](double t) { progress(t); });
    progress.done();
    if (!opts->common.quiet) {
      // The force over weight exists only with a weight (gravity may be 0: a load study).
      const auto over_weight = r.find("mean_wing_vertical_force_over_weight");
      const auto force = r.find("mean_wing_vertical_force[N]");
      const std::string vertical =
          over_weight != r.end() ? fmt::format("mean wing vertical force {:.3g} x weight", over_weight->second)
          : force != r.end()     ? fmt::format("mean wing vertical force {:.4g} N (no weight: gravity 0)", force->second)
                                 : std::string("no mean wing force (no time elapsed)");
      spdlog::info("{}: after {:g} s the body is at x_b = {:.4g} m, z_b = {:.4g} m, pitch {:.3g} rad; {}", mc.name,
                   mc.t_end, r.at("final_x_b[m]"), r.at("final_z_b[m]"), r.at("final_pitch_b[rad]"), vertical);
      spdlog::info("wrote {}/timeseries.csv, summary.json, case.yaml", dir);
    }
  });
}

}  // namespace flapsim::cli
