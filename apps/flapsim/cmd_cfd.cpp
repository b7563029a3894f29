// `flapsim cfd CASE.yaml`: incompressible flow on a (moving) block, steady or unsteady (the
// OgFSI solver, issue 5). Progress with residuals on stderr; results in the run directory.

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <iostream>

#include "cli_app.hpp"
#include "cli_common.hpp"
#include "flapsim/cfd/io/flow_run.hpp"
#include "flapsim/cfd/parallel/communicator.hpp"
#include "flapsim/core/error.hpp"

namespace flapsim::cli {

namespace {

struct CfdArgs {
  std::string case_file;
  std::string restart;
  CommonOptions common;
};

}  // namespace

void register_cfd(CLI::App& app) {
  auto args = std::make_shared<CfdArgs>();
  auto* cmd = app.add_subcommand("cfd", cfd_tier_description("cfd"));
  cmd->add_option("CASE", args->case_file, "Flow case file (YAML)")->required();
  args->common.add_to(*cmd, "Run directory (default: runs/<case name>)");
  cmd->add_option("--restart", args->restart,
                  "Continue the run in this directory from its checkpoint.h5 (same case; a later time.end may be set)");
  cmd->callback([args] {
    cfd::FlowCase c = cfd::load_flow_case(args->case_file, args->common.overrides());
    if (!args->restart.empty() && !args->common.out.empty() && args->restart != args->common.out)
      throw ConfigError("--restart continues a run in its own directory: give --restart DIR without --out");
    const std::string dir = !args->restart.empty() ? args->restart
                            : args->common.out.empty() ? "runs/" + c.name : args->common.out;
    if (!args->common.quiet) {
      long cells = 0;
      for (const auto& b : c.blocks) cells += b.mesh.n_cells();
      spdlog::info("{}: {} block(s), {} cells ({}D), {}", c.name, c.blocks.size(), cells,
                   c.blocks.front().mesh.dimension(),
                   c.model.discretisation.time == cfd::fvm::TimeScheme::steady ? "steady" : "unsteady");
    }
    // Rank 0 reports for a parallel run.
    const bool quiet = args->common.quiet || !cfd::parallel::is_writer();
    const std::size_t n_blocks = c.blocks.size();
    const auto r = cfd::io::run_flow_case(std::move(c), dir, [quiet](const std::string& line) {
      if (!quiet) std::cerr << line << "\n";
    }, {.restart = !args->restart.empty()});
    if (!quiet) {
      for (const auto& [patch, f] : r["forces"].items()) {
        if (f.contains("cd"))
          spdlog::info("{}: cd = {:.5g}, cl = {:.5g}", patch, f["cd"].get<double>(), f["cl"].get<double>());
      }
      if (r["linear_solves_not_converged"].get<long>() > 0)
        spdlog::warn("{} linear solves missed their tolerance (see summary.json; a finer or better "
                     "shaped mesh, or another linear solver, may help)",
                     r["linear_solves_not_converged"].get<long>());
      if (r.contains("steps_not_converged") && r["steps_not_converged"].get<long>() > 0)
        spdlog::warn("{} of {} time steps stopped at solver.outer_iterations before solver.tolerance: their "
                     "iteration error does not fall with the time step; raise solver.outer_iterations",
                     r["steps_not_converged"].get<long>(), r["steps"].get<long>());
      if (r["mesh_quality"]["chained_donors"].get<long>() > 0)
        spdlog::warn("{} fringe cells interpolate from cells that are themselves fringe cells: the overlap of "
                     "the blocks is thinner than their cells, which can make the solution grow; widen the "
                     "child's transition_width (about three background cells) or refine its outer cells",
                     r["mesh_quality"]["chained_donors"].get<long>());
      if (r.contains("strouhal")) spdlog::info("Strouhal number {:.4g}", r["strouhal"].get<double>());
      if (r.contains("motion_assembly_fraction") && n_blocks > 1)
        spdlog::info("grid motion and overset assembly: {:.1f} % of the run time",
                     100.0 * r["motion_assembly_fraction"].get<double>());
      spdlog::info("{} in {:.3g} s; wrote {}/<block>.pvd, residuals.csv, forces.csv, summary.json",
                   r["mode"] == "steady" ? (r["converged"].get<bool>() ? "converged" : "not converged (iteration limit)")
                                         : (r["converged"].get<bool>() ? "finished (last step converged)"
                                                                       : "finished (last step at the outer-iteration limit)"),
                   r["wall_time_s"].get<double>(), dir);
    }
  });
}

}  // namespace flapsim::cli
