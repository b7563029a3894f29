#pragma once
/// @file
/// The ranks of a parallel run (MPI_COMM_WORLD under `mpirun -np N`), with MPI kept out of the
/// headers: the few collective operations the solver layers need. A plain run is one rank, and
/// every function here is then a copy or a no-op beside the one-time MPI start-up
/// (linear::ensure_mpi()).
#include <span>
#include <vector>

namespace flapsim::cfd::parallel {

/// The number of ranks of the run, and this process's rank (0 .. world_size() - 1).
int world_size();
int world_rank();
/// Whether this rank writes the run's files and prints its messages (rank 0).
inline bool is_writer() { return world_rank() == 0; }

/// Every rank's `mine` concatenated in rank order into `all` (whose size is the sum of
/// `counts`, counts[r] the size of rank r's part), on every rank (MPI_Allgatherv).
void all_gather(std::span<const double> mine, std::span<const int> counts, std::span<double> all);
/// The same in place: rank r's values are all[start[r] .. start[r + 1]) (start: size ranks + 1),
/// and every rank ends with every rank's.
void all_gather_in_place(std::span<double> all, std::span<const int> start);
/// Sum and maximum over the ranks, on every rank.
double all_sum(double value);
/// Element-wise sums over the ranks, in place (one reduction for several values).
void all_sum(std::span<double> values);
long all_max(long value);

/// Ends a run that failed on some ranks: waits up to `seconds` for every rank to reach this
/// call (an error every rank raised alike: a bad case, a diverging step), and returns true when
/// they did; otherwise (a rank failed alone, the others wait in a collective operation that will
/// never finish) returns false, and the caller aborts the job (MPI_Abort). Uses a communicator
/// of its own, so it cannot be confused with the solvers' collective calls. One rank: true.
bool all_reached_within(double seconds);
/// MPI_Abort of the whole job with `code` (after a rank failed alone); does not return.
[[noreturn]] void abort_job(int code);

}  // namespace flapsim::cfd::parallel
