// `flapsim-cfd`: the whole command line with the CFD tier linked in; `flapsim` executes it for
// mesh, cfd, fsi and calibrate (cli_app.hpp).

#include "cli_app.hpp"

int main(int argc, char** argv) {
  return flapsim::cli::run_app(argc, argv, &flapsim::cli::register_cfd_tier);
}
