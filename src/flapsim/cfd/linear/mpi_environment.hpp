#pragma once
/// @file
/// MPI and hypre start-up. hypre (hypre_amg.cpp) needs MPI initialised even on one
/// rank; flapsim runs as a plain executable, so nobody else initialises it.

namespace flapsim::cfd::linear {

/// Initialises MPI (MPI_Init_thread, MPI_THREAD_SERIALIZED) unless it already is, and hypre
/// (HYPRE_Init), once per process; registers HYPRE_Finalize and, when it initialised MPI,
/// MPI_Finalize with std::atexit (MPI initialised by someone else is theirs to finalise).
/// Thread-safe; cheap after the first call.
///
/// Started without a launcher (no mpirun/srun), Open MPI 4.1 runs as a singleton, which by
/// default forks an `orted` daemon and probes the fabric transports (UCX, libfabric, PSM) and
/// shared memory (which warns when a container's /dev/shm is small):
/// ensure_mpi() took 0.43 s that way on the 2-core Debian 12 machine. For that case it sets
/// these MCA defaults, with setenv without overwrite, so a user's setting wins:
/// ess_singleton_isolated=1 (no orted), pml=ob1 and btl=self (one process talks only to
/// itself), and HWLOC_PLUGINS_BLACKLIST=hwloc_opencl,hwloc_gl (no GPU/display enumeration). Then
/// the first call takes 55 ms and prints nothing. The variables are removed again after MPI_Init
/// (child processes do not inherit them). Under a launcher nothing is changed.
void ensure_mpi();

/// Whether this process was started by an MPI launcher (mpirun/mpiexec, srun): the environment
/// variables they set. Without one the process is a singleton, one rank, and need not start MPI
/// to know it.
bool launched_by_mpi_launcher();

}  // namespace flapsim::cfd::linear
