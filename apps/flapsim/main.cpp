// `flapsim`: one subcommand per tool (ARCHITECTURE.md §4). The CFD tier's subcommands are handed
// to flapsim-cfd (cli_app.hpp says why).

#include "cli_app.hpp"

int main(int argc, char** argv) {
  return flapsim::cli::run_app(argc, argv, nullptr);
}
