#include "flapsim/cfd/parallel/halo_exchange.hpp"

#include <algorithm>
#include <numeric>

#include <fmt/format.h>
#include <mpi.h>

#include "flapsim/core/error.hpp"

namespace flapsim::cfd::parallel {

namespace {

void check(int code, const char* what) {
  if (code != MPI_SUCCESS) throw Error(fmt::format("MPI: {} failed (error {})", what, code));
}

}  // namespace

HaloExchange::HaloExchange(const RowDistribution& rows, std::span<const int> halo)
    : n_owned_(static_cast<int>(rows.owned_cells().size())), halo_(halo.begin(), halo.end()) {
  const int ranks = rows.ranks();
  for (int c : halo_)
    if (rows.owner(c) == rows.rank()) throw Error(fmt::format("halo exchange: cell {} is this rank's own", c));
  std::sort(halo_.begin(), halo_.end(), [&](int a, int b) {
    return rows.owner(a) != rows.owner(b) ? rows.owner(a) < rows.owner(b) : a < b;
  });
  // What this rank needs from each rank, as their global rows.
  std::vector<int> need_count(static_cast<std::size_t>(ranks), 0);
  for (int c : halo_) ++need_count[static_cast<std::size_t>(rows.owner(c))];
  std::vector<int> need_rows(halo_.size());
  for (std::size_t i = 0; i < halo_.size(); ++i) need_rows[i] = rows.global_of_cell()[static_cast<std::size_t>(halo_[i])];
  for (int r = 0, start = 0; r < ranks; ++r) {
    const int n = need_count[static_cast<std::size_t>(r)];
    if (n > 0) {
      recv_ranks_.push_back(r);
      recv_start_.push_back(start);
    }
    start += n;
  }
  recv_start_.push_back(static_cast<int>(halo_.size()));
  if (ranks == 1) {
    send_start_.push_back(0);
    return;
  }
  // Tell the owners (counts, then the rows), and learn what they need from this rank.
  std::vector<int> give_count(static_cast<std::size_t>(ranks), 0);
  check(MPI_Alltoall(need_count.data(), 1, MPI_INT, give_count.data(), 1, MPI_INT, MPI_COMM_WORLD), "Alltoall");
  std::vector<int> need_displ(static_cast<std::size_t>(ranks), 0), give_displ(static_cast<std::size_t>(ranks), 0);
  std::exclusive_scan(need_count.begin(), need_count.end(), need_displ.begin(), 0);
  std::exclusive_scan(give_count.begin(), give_count.end(), give_displ.begin(), 0);
  std::vector<int> give_rows(static_cast<std::size_t>(give_displ.back() + give_count.back()));
  check(MPI_Alltoallv(need_rows.data(), need_count.data(), need_displ.data(), MPI_INT, give_rows.data(),
                      give_count.data(), give_displ.data(), MPI_INT, MPI_COMM_WORLD),
        "Alltoallv");
  const int first = rows.row_start()[static_cast<std::size_t>(rows.rank())];
  for (int r = 0; r < ranks; ++r) {
    const int n = give_count[static_cast<std::size_t>(r)];
    if (n == 0) continue;
    send_ranks_.push_back(r);
    send_start_.push_back(static_cast<int>(send_local_.size()));
    for (int k = 0; k < n; ++k) {
      const int local = give_rows[static_cast<std::size_t>(give_displ[static_cast<std::size_t>(r)] + k)] - first;
      if (local < 0 || local >= n_owned_) throw Error("halo exchange: a rank asked for a row this rank does not own");
      send_local_.push_back(local);
    }
  }
  send_start_.push_back(static_cast<int>(send_local_.size()));
  send_buffer_.resize(send_local_.size());
}

void HaloExchange::exchange(std::span<double> values) const {
  if (values.size() != static_cast<std::size_t>(n_owned_) + halo_.size())
    throw Error(fmt::format("halo exchange: {} values for {} owned and {} halo cells", values.size(), n_owned_,
                            halo_.size()));
  if (recv_ranks_.empty() && send_ranks_.empty()) return;
  for (std::size_t i = 0; i < send_local_.size(); ++i) send_buffer_[i] = values[static_cast<std::size_t>(send_local_[i])];
  transfer(values.data() + n_owned_);
}

void HaloExchange::exchange_rows(std::span<double> all, int first) const {
  if (recv_ranks_.empty() && send_ranks_.empty()) return;
  for (std::size_t i = 0; i < send_local_.size(); ++i)
    send_buffer_[i] = all[static_cast<std::size_t>(first + send_local_[i])];
  recv_buffer_.resize(halo_.size());
  transfer(recv_buffer_.data());
  for (std::size_t i = 0; i < halo_.size(); ++i) all[static_cast<std::size_t>(halo_[i])] = recv_buffer_[i];
}

void HaloExchange::transfer(double* halo) const {
  static_assert(sizeof(MPI_Request) == sizeof(void*));
  requests_.assign(recv_ranks_.size() + send_ranks_.size(), nullptr);
  auto* requests = reinterpret_cast<MPI_Request*>(requests_.data());
  for (std::size_t i = 0; i < recv_ranks_.size(); ++i)
    check(MPI_Irecv(halo + recv_start_[i], recv_start_[i + 1] - recv_start_[i], MPI_DOUBLE, recv_ranks_[i], 7,
                    MPI_COMM_WORLD, &requests[i]),
          "Irecv");
  for (std::size_t i = 0; i < send_ranks_.size(); ++i)
    check(MPI_Isend(send_buffer_.data() + send_start_[i], send_start_[i + 1] - send_start_[i], MPI_DOUBLE,
                    send_ranks_[i], 7, MPI_COMM_WORLD, &requests[recv_ranks_.size() + i]),
          "Isend");
  check(MPI_Waitall(static_cast<int>(requests_.size()), requests, MPI_STATUSES_IGNORE), "Waitall");
}

}  // namespace flapsim::cfd::parallel
