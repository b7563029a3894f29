// flapsim command line: one subcommand per tool (ARCHITECTURE.md §4).

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <cstdio>
#include <string>

#include "cli_common.hpp"
#include "flapsim/core/error.hpp"
#include "flapsim/io/run_directory.hpp"

int main(int argc, char** argv) {
  auto logger = spdlog::stderr_color_mt("flapsim");
  logger->set_pattern("flapsim: %^%l%$: %v");
  spdlog::set_default_logger(logger);

  CLI::App app{"flapsim: design flapping-wing micro air vehicles (single wing and whole vehicle, QS aerodynamics; meshes, overset grids and flow for the CFD tier; sections coupled to the flow; QS calibration; design optimisation)"};
  app.set_version_flag("--version", flapsim::io::version());
  app.require_subcommand(1);
  flapsim::cli::register_wing(app);
  flapsim::cli::register_mav(app);
  flapsim::cli::register_sweep(app);
  flapsim::cli::register_plot(app);
  flapsim::cli::register_mesh(app);
  flapsim::cli::register_cfd(app);
  flapsim::cli::register_fsi(app);
  flapsim::cli::register_calibrate(app);
  flapsim::cli::register_optimize(app);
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
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const flapsim::Error& e) {
    std::fprintf(stderr, "\nflapsim: error: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "\nflapsim: internal error: %s\n", e.what());
    return 2;
  }
  return 0;
}
