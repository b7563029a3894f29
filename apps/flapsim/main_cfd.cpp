// `flapsim-cfd`: the whole command line with the CFD tier linked in; `flapsim` executes it for
// mesh, cfd, fsi and calibrate (cli_app.hpp).

#include "cli_app.hpp"
#include "flapsim/cfd/parallel/communicator.hpp"

namespace {

namespace parallel = flapsim::cfd::parallel;

// An error on a rank: every rank raised one when all of them reach this in time. They compute
// alike, so an error of the case or of the run reaches all of them at once, and rank 0, which
// first writes the failed run's files, comes last: it waits 5 s for the others, they wait up to
// 120 s for it (the last fields of a large mesh).
bool all_failed() { return parallel::all_reached_within(parallel::world_rank() == 0 ? 5.0 : 120.0); }
void abort_job(int status) { parallel::abort_job(status); }

const flapsim::cli::ParallelRun kParallel{&parallel::world_size, &parallel::world_rank, &all_failed, &abort_job};

}  // namespace

int main(int argc, char** argv) {
  return flapsim::cli::run_app(argc, argv, &flapsim::cli::register_cfd_tier, &kParallel);
}
