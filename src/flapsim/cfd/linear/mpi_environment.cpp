#include "flapsim/cfd/linear/mpi_environment.hpp"

#include <cstdlib>
#include <mutex>
#include <vector>

#include <HYPRE_utilities.h>
#include <mpi.h>

#include "flapsim/core/error.hpp"

// LeakSanitizer cannot be told about Open MPI's init/finalize leaks through a suppression file:
// they are allocated in dlopen'ed MCA components that MPI_Finalize dlclose's, and the fast
// unwinder records a frame or two without module names (tests/lsan.supp). Allocations made
// inside exactly these two calls are excluded instead; everything else stays checked.
#if defined(__SANITIZE_ADDRESS__)
#define FLAPSIM_HAS_LSAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define FLAPSIM_HAS_LSAN 1
#endif
#endif
#ifdef FLAPSIM_HAS_LSAN
#include <sanitizer/lsan_interface.h>
#endif

namespace flapsim::cfd::linear {

namespace {

bool initialised_elsewhere = false;

// Allocations in its scope are not reported as leaks (sanitizer builds only; see above).
struct LeaksIgnored {
#ifdef FLAPSIM_HAS_LSAN
  LeaksIgnored() {
    __lsan_disable();
  }
  ~LeaksIgnored() {
    __lsan_enable();
  }
#endif
};

// The MCA defaults for a singleton: (name, value) pairs.
constexpr const char* singleton_defaults[][2] = {
    // No orted daemon: Open MPI's singleton otherwise forks one (~0.15 s).
    {"OMPI_MCA_ess_singleton_isolated", "1"},
    // One process talks only to itself: skip probing UCX/libfabric/PSM (the cm PML and its
    // MTLs, ~0.2 s) and shared memory (vader warns when /dev/shm is small, as in containers).
    {"OMPI_MCA_pml", "ob1"},
    {"OMPI_MCA_btl", "self"},
    // hwloc (Open MPI's topology discovery) need not enumerate OpenCL devices or GL displays.
    // Their plugins load libOpenCL, which has thread-local storage; dlclose'd by MPI_Finalize,
    // it leaves a stale TLS block that crashes LeakSanitizer's exit-time scan (5 runs in 6).
    {"HWLOC_PLUGINS_BLACKLIST", "hwloc_opencl,hwloc_gl"},
};

// Sets those of singleton_defaults the user has not set; returns how many were set, which
// restore_environment() removes again once MPI_Init has read them (a child process that runs
// mpirun must not inherit btl=self).
std::vector<const char*> quiet_fast_singleton_defaults() {
  std::vector<const char*> set;
  if (launched_by_mpi_launcher()) return set;
  for (const auto& [name, value] : singleton_defaults) {
    if (std::getenv(name) != nullptr) continue;
    setenv(name, value, 0);
    set.push_back(name);
  }
  return set;
}

void restore_environment(const std::vector<const char*>& set) {
  for (const char* name : set) unsetenv(name);
}

void finalise() {
  int finalised = 0;
  MPI_Finalized(&finalised);
  if (finalised) return;  // someone else's MPI, already shut down: hypre needs no cleanup then
  HYPRE_Finalize();
  if (!initialised_elsewhere) {
    [[maybe_unused]] const LeaksIgnored open_mpi_leaks;
    MPI_Finalize();
  }
}

}  // namespace

// Environment variables set by mpirun/mpiexec (Open MPI, MPICH/Hydra) or by srun (PMI/PMIx):
// with any of them the process is one rank of a launched job, not a singleton.
bool launched_by_mpi_launcher() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "OMPI_UNIVERSE_SIZE", "PMIX_RANK", "PMI_RANK",
                           "PMI_SIZE", "PMI_FD", "MPI_LOCALNRANKS"})
    if (std::getenv(name) != nullptr) return true;
  return false;
}

void ensure_mpi() {
  static std::once_flag once;
  std::call_once(once, [] {
    int initialised = 0;
    MPI_Initialized(&initialised);
    if (initialised) {
      initialised_elsewhere = true;
    } else {
      const auto defaults_set = quiet_fast_singleton_defaults();
      // SERIALIZED: solvers may run on any thread, never two at once.
      int provided = 0;
      int status = MPI_SUCCESS;
      {
        [[maybe_unused]] const LeaksIgnored open_mpi_leaks;
        status = MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SERIALIZED, &provided);
      }
      restore_environment(defaults_set);
      if (status != MPI_SUCCESS) throw Error("MPI_Init_thread failed (needed by hypre)");
    }
    if (HYPRE_Init() != 0) throw Error("HYPRE_Init failed");
    std::atexit(finalise);
  });
}

}  // namespace flapsim::cfd::linear
