// `flapsim optimize STUDY.yaml`: a design optimisation over the keys of a wing or vehicle case,
// one run directory per evaluation (io/optimize.hpp).

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <filesystem>

#include "cli_common.hpp"
#include "flapsim/io/optimize.hpp"

namespace flapsim::cli {

void register_optimize(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "optimize", "Design optimisation of a wing or vehicle case (NLopt: COBYLA, Nelder-Mead, BOBYQA)");
  struct Opts {
    std::string study;
    CommonOptions common;
  };
  auto opts = std::make_shared<Opts>();
  cmd->add_option("STUDY", opts->study, "Study file (YAML, kind: optimize)")->required();
  opts->common.add_to(*cmd, "Output directory (default: runs/optimize-<study stem>)");
  cmd->callback([opts] {
    const io::OptimizeStudy st = io::load_optimize_study(opts->study, opts->common.overrides());
    const std::string dir = opts->common.out.empty()
                                ? "runs/optimize-" + std::filesystem::path(opts->study).stem().string()
                                : opts->common.out;
    const bool quiet = opts->common.quiet;
    const auto progress = [&](const io::OptimizeEvaluation& e, int index) {
      if (quiet) return;
      std::string x;
      for (std::size_t i = 0; i < e.x.size(); ++i)
        x += fmt::format("{}{} = {:.6g}", i ? ", " : "", st.variables[i].key, e.x[i]);
      if (e.status == "ok")
        spdlog::info("evaluation {}: {} -> {:.6g}{}", index, x, e.objective, e.feasible ? "" : " (infeasible)");
      else
        spdlog::info("evaluation {}: {} -> failed: {}", index, x, e.message);
    };
    const io::OptimizeResult r = io::run_optimization(st, dir, progress);
    const io::OptimizeEvaluation& b = r.evaluations[static_cast<std::size_t>(r.best)];
    if (!quiet) {
      std::string x;
      for (std::size_t i = 0; i < b.x.size(); ++i)
        x += fmt::format("{}{} = {:.6g}", i ? ", " : "", st.variables[i].key, b.x[i]);
      spdlog::info("{}: best after {} evaluations ({}): {}, objective {:.6g}; wrote {}/summary.json",
                   st.name, r.evaluations.size(), r.stop_reason, x, b.objective, dir);
    }
  });
}

}  // namespace flapsim::cli
