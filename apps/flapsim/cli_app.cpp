// The body of both flapsim executables' main (cli_app.hpp).

#include "cli_app.hpp"

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <system_error>

#include "cli_common.hpp"
#include "flapsim/core/error.hpp"
#include "flapsim/io/run_directory.hpp"

namespace flapsim::cli {

std::string cfd_tier_description(std::string_view name) {
  for (const auto& c : kCfdTierCommands)
    if (c.name == name) return std::string(c.description);
  throw std::logic_error("not a CFD-tier subcommand: " + std::string(name));
}

namespace {

/// flapsim-cfd beside the running executable (build tree and install prefix alike).
std::filesystem::path cfd_tier_executable() {
  std::error_code ec;
  const auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) throw Error("cannot locate the running executable (/proc/self/exe): " + ec.message());
  return self.parent_path() / "flapsim-cfd";
}

/// Replaces this process by flapsim-cfd with the same arguments; returns only on failure.
int exec_cfd_tier(char** argv) {
  const auto exe = cfd_tier_executable();
  ::execv(exe.c_str(), argv);
  const int err = errno;
  std::fprintf(stderr, "flapsim: error: '%s' needs the CFD tier's executable %s: %s\n", argv[1],
               exe.c_str(), std::strerror(err));
  return 1;
}

/// The CFD tier's subcommands as entries of `flapsim --help` and of the known-subcommand list
/// (run_app hands them to flapsim-cfd before parsing, so they need no options or callback).
void register_cfd_tier_entries(CLI::App& app) {
  for (const auto& c : kCfdTierCommands) app.add_subcommand(std::string(c.name), std::string(c.description));
}

}  // namespace

int run_app(int argc, char** argv, void (*register_linked_cfd_tier)(CLI::App&), const ParallelRun* parallel) {
  // The CFD tier's subcommands go to flapsim-cfd before anything is set up here.
  if (register_linked_cfd_tier == nullptr && argc > 1)
    for (const auto& c : kCfdTierCommands)
      if (c.name == argv[1]) return exec_cfd_tier(argv);

  auto logger = spdlog::stderr_color_mt("flapsim");
  logger->set_pattern("flapsim: %^%l%$: %v");
  spdlog::set_default_logger(logger);

  CLI::App app{"flapsim: design flapping-wing micro air vehicles (single wing and whole vehicle, QS aerodynamics; meshes, overset grids and flow for the CFD tier; sections coupled to the flow; QS calibration; design optimisation)"};
  app.set_version_flag("--version", io::version());
  app.require_subcommand(1);
  register_wing(app);
  register_mav(app);
  register_sweep(app);
  register_plot(app);
  if (register_linked_cfd_tier != nullptr) register_linked_cfd_tier(app);
  else register_cfd_tier_entries(app);
  register_optimize(app);
  // --quiet lowers the log level before any callback runs.
  app.parse_complete_callback([&app] {
    // The selected subcommand chain (e.g. mesh -> assemble): any level's --quiet counts.
    for (CLI::App* level = &app; level != nullptr;) {
      const auto subs = level->get_subcommands();
      level = subs.empty() ? nullptr : subs.front();
      if (level == nullptr) break;
      if (const auto* q = level->get_option_no_throw("--quiet"); q != nullptr && q->as<bool>())
        spdlog::set_level(spdlog::level::warn);
    }
  });
  // CLI11 reports a misspelt subcommand only as "A subcommand is required": name it.
  const auto known = [&app](const char* name) {
    for (const auto* sub : app.get_subcommands({}))
      if (sub->get_name() == name) return true;
    return false;
  };
  if (argc > 1 && argv[1][0] != '-' && !known(argv[1])) {
    std::string names;
    for (const auto* sub : app.get_subcommands({})) names += (names.empty() ? "" : ", ") + sub->get_name();
    std::fprintf(stderr, "flapsim: error: unknown subcommand '%s' (known: %s)\n", argv[1], names.c_str());
    return 1;
  }
  const int ranks = parallel != nullptr ? parallel->ranks() : 1;
  const int rank = parallel != nullptr ? parallel->rank() : 0;
  // Several ranks: rank 0 speaks for all when all failed; a rank that failed alone speaks for
  // itself and ends the job.
  if (rank != 0) spdlog::set_level(spdlog::level::off);  // rank 0 logs for the job
  // `kind`: "error: ", "internal error: " or "" (an interrupted run).
  const auto fail = [&](int status, const char* kind, const char* what) {
    const bool all = ranks == 1 || parallel->all_failed();
    if (rank == 0 || !all) {
      const std::string who = ranks > 1 && !all ? fmt::format("rank {} of {}: ", rank, ranks) : "";
      std::fputs(fmt::format("\nflapsim: {}{}{}\n", who, kind, what).c_str(), stderr);
      std::fflush(stderr);
    }
    if (!all) parallel->abort(status);
    return status;
  };
  try {
    if (ranks > 1 && argc > 1 && argv[1][0] != '-' &&
        std::find(std::begin(kParallelCommands), std::end(kParallelCommands), std::string_view(argv[1])) ==
            std::end(kParallelCommands))
      throw ConfigError(fmt::format("flapsim {} runs on one rank, this job has {}: of the subcommands only "
                                    "'flapsim cfd' runs on several (mpirun -np N flapsim cfd CASE.yaml)",
                                    argv[1], ranks));
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (rank != 0) return e.get_exit_code();
    return app.exit(e);
  } catch (const InterruptedError& e) {
    return fail(130, "", e.what());  // 130: the shell's code for a run stopped by SIGINT
  } catch (const Error& e) {
    return fail(1, "error: ", e.what());
  } catch (const std::exception& e) {
    return fail(2, "internal error: ", e.what());
  }
  return 0;
}

}  // namespace flapsim::cli
