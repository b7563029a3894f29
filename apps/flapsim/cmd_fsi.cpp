// `flapsim fsi CASE.yaml`: a 2D wing section or the wing tier's 3D wing whose pitch is driven by
// the flow's hinge moment (staggered or strongly coupled; issue 12). Progress on stderr; results
// in the run directory.

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <iostream>

#include "cli_app.hpp"
#include "cli_common.hpp"
#include "flapsim/core/error.hpp"
#include "flapsim/fsi/io/fsi_run.hpp"

namespace flapsim::cli {

namespace {

struct FsiArgs {
  std::string case_file;
  std::string restart;
  CommonOptions common;
};

}  // namespace

void register_fsi(CLI::App& app) {
  auto args = std::make_shared<FsiArgs>();
  auto* cmd = app.add_subcommand("fsi", cfd_tier_description("fsi"));
  cmd->add_option("CASE", args->case_file, "Coupled case file (YAML)")->required();
  args->common.add_to(*cmd, "Run directory (default: runs/<case name>)");
  cmd->add_option("--restart", args->restart,
                  "Continue the run in this directory from its checkpoint.h5 (same case; a later time.end may be set)");
  cmd->callback([args] {
    const fsi::FsiCase c = fsi::load_fsi_case(args->case_file, args->common.overrides());
    if (!args->restart.empty() && !args->common.out.empty() && args->restart != args->common.out)
      throw ConfigError("--restart continues a run in its own directory: give --restart DIR without --out");
    const std::string dir = !args->restart.empty() ? args->restart
                            : args->common.out.empty() ? "runs/" + c.name : args->common.out;
    const bool quiet = args->common.quiet;
    if (!quiet) {
      long cells = 0;
      for (const auto& b : c.flow.blocks) cells += b.mesh.n_cells();
      const char* scheme = c.coupling.scheme == fsi::CouplingScheme::strong ? "strong" : "staggered";
      spdlog::info("{}: {} in block '{}', {} cells, {} coupling, {:.4g} s in steps of {:.4g} s", c.name,
                   c.wing ? "3D wing" : "section", c.wing_block, cells, scheme, c.end_time - c.flow.start_time,
                   c.time_step);
    }
    const auto s = fsi::io::run_fsi_case(std::move(c), dir, [quiet](const std::string& line) {
      if (!quiet) std::cerr << line << "\n";
    }, !args->restart.empty());
    if (!quiet) {
      const auto& r = s["results"];
      if (r.contains("mean_lift[N/m]"))
        spdlog::info("over {} cycles: mean lift {:.5g} N/m, mean drag {:.5g} N/m, pitch amplitude {:.4g} deg",
                     r["averaged_cycles"].get<double>(), r["mean_lift[N/m]"].get<double>(),
                     r["mean_drag[N/m]"].get<double>(), r["pitch_amplitude[rad]"].get<double>() * 57.29577951308232);
      if (r.contains("mean_lift[N]")) {
        spdlog::info("over {} cycles: mean lift {:.5g} mN ({:.4g} mg), pitch amplitude {:.4g} deg",
                     r["averaged_cycles"].get<double>(), 1e3 * r["mean_lift[N]"].get<double>(),
                     r["mean_lift[mg]"].get<double>(), r["pitch_amplitude[rad]"].get<double>() * 57.29577951308232);
        if (r.contains("qs_mean_lift[mg]"))
          spdlog::info("the QS loads along the same motion: mean lift {:.4g} mg ({:+.3g} %)",
                       r["qs_mean_lift[mg]"].get<double>(), r["qs_minus_cfd_mean_lift[%]"].get<double>());
      }
      if (r.contains("pitch_frequency[Hz]"))
        spdlog::info("pitch oscillation frequency {:.5g} Hz", r["pitch_frequency[Hz]"].get<double>());
      if (r["steps_not_converged"].get<long>() > 0)
        spdlog::warn("{} of {} flow steps stopped at flow.solver.outer_iterations before the tolerance: raise "
                     "--set flow.solver.outer_iterations",
                     r["steps_not_converged"].get<long>(), r["steps"].get<long>());
      if (r.contains("coupling_fraction"))
        spdlog::info("{:.3g} sub-iterations per step; the coupling's own cost is {:.2f} % of the run",
                     r["subiterations_mean"].get<double>(), 100.0 * r["coupling_fraction"].get<double>());
      spdlog::info("finished in {:.3g} s; wrote {}/timeseries.csv, forces.csv, residuals.csv, <block>.pvd, summary.json",
                   s["wall_time[s]"].get<double>(), dir);
    }
  });
}

}  // namespace flapsim::cli
