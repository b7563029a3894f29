#include "flapsim/cfd/parallel/communicator.hpp"

#include <chrono>
#include <cstdlib>
#include <numeric>
#include <thread>

#include <fmt/format.h>
#include <mpi.h>

#include "flapsim/cfd/linear/mpi_environment.hpp"
#include "flapsim/core/error.hpp"

namespace flapsim::cfd::parallel {

namespace {

void check(int code, const char* what) {
  if (code != MPI_SUCCESS) throw Error(fmt::format("MPI: {} failed (error {})", what, code));
}

// The communicator of all_reached_within(): created with the first call of any function here
// (MPI_Comm_dup is collective, so every rank must make it at the same point: at start-up).
MPI_Comm comm_for_errors = MPI_COMM_NULL;

// Registered with std::atexit after ensure_mpi()'s MPI_Finalize, so it runs before it.
void free_error_comm() {
  int finalised = 0;
  MPI_Finalized(&finalised);
  if (!finalised && comm_for_errors != MPI_COMM_NULL) MPI_Comm_free(&comm_for_errors);
}

MPI_Comm error_comm() {
  static const bool created = [] {
    linear::ensure_mpi();
    check(MPI_Comm_dup(MPI_COMM_WORLD, &comm_for_errors), "Comm_dup");
    std::atexit(free_error_comm);
    return true;
  }();
  (void)created;
  return comm_for_errors;
}

}  // namespace

int world_size() {
  if (!linear::launched_by_mpi_launcher()) return 1;  // a singleton: no MPI start-up to know it
  error_comm();
  int n = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &n);
  return n;
}

int world_rank() {
  if (!linear::launched_by_mpi_launcher()) return 0;
  error_comm();
  int r = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}

void all_gather(std::span<const double> mine, std::span<const int> counts, std::span<double> all) {
  const int ranks = world_size();
  if (static_cast<int>(counts.size()) != ranks)
    throw Error(fmt::format("all_gather: {} counts for {} ranks", counts.size(), ranks));
  std::vector<int> displacements(counts.size(), 0);
  std::exclusive_scan(counts.begin(), counts.end(), displacements.begin(), 0);
  if (static_cast<std::size_t>(displacements.back() + counts.back()) != all.size() ||
      static_cast<int>(mine.size()) != counts[static_cast<std::size_t>(world_rank())])
    throw Error("all_gather: the sizes of the parts do not add up");
  if (ranks == 1) {
    std::copy(mine.begin(), mine.end(), all.begin());
    return;
  }
  check(MPI_Allgatherv(mine.data(), static_cast<int>(mine.size()), MPI_DOUBLE, all.data(), counts.data(),
                       displacements.data(), MPI_DOUBLE, MPI_COMM_WORLD),
        "Allgatherv");
}

void all_gather_in_place(std::span<double> all, std::span<const int> start) {
  const int ranks = world_size();
  if (static_cast<int>(start.size()) != ranks + 1 || static_cast<std::size_t>(start.back()) != all.size())
    throw Error("all_gather_in_place: the ranges do not cover the vector");
  if (ranks == 1) return;
  thread_local std::vector<int> counts;
  counts.resize(static_cast<std::size_t>(ranks));
  for (int r = 0; r < ranks; ++r) counts[static_cast<std::size_t>(r)] = start[static_cast<std::size_t>(r) + 1] - start[static_cast<std::size_t>(r)];
  check(MPI_Allgatherv(MPI_IN_PLACE, 0, MPI_DATATYPE_NULL, all.data(), counts.data(), start.data(), MPI_DOUBLE,
                       MPI_COMM_WORLD),
        "Allgatherv");
}

double all_sum(double value) {
  if (world_size() == 1) return value;
  double sum = 0.0;
  check(MPI_Allreduce(&value, &sum, 1, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD), "Allreduce");
  return sum;
}

void all_sum(std::span<double> values) {
  if (world_size() == 1) return;
  check(MPI_Allreduce(MPI_IN_PLACE, values.data(), static_cast<int>(values.size()), MPI_DOUBLE, MPI_SUM,
                      MPI_COMM_WORLD),
        "Allreduce");
}

long all_max(long value) {
  if (world_size() == 1) return value;
  long max = 0;
  check(MPI_Allreduce(&value, &max, 1, MPI_LONG, MPI_MAX, MPI_COMM_WORLD), "Allreduce");
  return max;
}

bool all_reached_within(double seconds) {
  if (world_size() == 1) return true;
  MPI_Request request = MPI_REQUEST_NULL;
  if (MPI_Ibarrier(error_comm(), &request) != MPI_SUCCESS) return false;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  int done = 0;
  while (std::chrono::steady_clock::now() < deadline) {
    MPI_Test(&request, &done, MPI_STATUS_IGNORE);
    if (done) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

void abort_job(int code) {
  MPI_Abort(MPI_COMM_WORLD, code);
  std::abort();  // MPI_Abort does not return; this line keeps [[noreturn]] true if it did
}

}  // namespace flapsim::cfd::parallel
