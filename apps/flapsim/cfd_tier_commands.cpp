// The CFD tier's subcommands, registered in-process by flapsim-cfd (cli_app.hpp).

#include "cli_app.hpp"
#include "cli_common.hpp"

namespace flapsim::cli {

void register_cfd_tier(CLI::App& app) {
  register_mesh(app);
  register_cfd(app);
  register_fsi(app);
  register_calibrate(app);
}

}  // namespace flapsim::cli
