#include "vtank/linalg/csr_halo.hpp"

#include "vtank/core/error.hpp"

#include <algorithm>
#include <map>

namespace vtank::linalg {
namespace {

void mpi_check(int rc, const char *what) {
  if (rc != MPI_SUCCESS)
    throw RunError(std::string("CsrHalo: ") + what + " failed");
}

} // namespace

CsrHalo::CsrHalo(const CsrPattern &pattern) : comm_(pattern.layout().comm) {
  if (!pattern.is_distributed())
    return;
  int size = 1;
  mpi_check(MPI_Comm_size(comm_, &size), "MPI_Comm_size");
  const auto &layout = pattern.layout();
  std::vector<std::int64_t> starts(static_cast<std::size_t>(size));
  std::int64_t mine = layout.row_start;
  mpi_check(MPI_Allgather(&mine, 1, MPI_INT64_T, starts.data(), 1, MPI_INT64_T, comm_),
            "MPI_Allgather");
  // Requests grouped by the owner rank of each halo cell (starts are increasing by rank).
  std::map<int, Neighbour> by_rank;
  std::map<int, std::vector<std::int64_t>> wanted;
  for (std::size_t h = 0; h < layout.halo_global.size(); ++h) {
    const std::int64_t g = layout.halo_global[h];
    const auto it = std::upper_bound(starts.begin(), starts.end(), g);
    const int owner = static_cast<int>(it - starts.begin()) - 1;
    if (owner < 0)
      throw RunError("CsrHalo: halo cell with a negative global index");
    by_rank[owner].rank = owner;
    by_rank[owner].recv_slots.push_back(static_cast<std::int32_t>(pattern.n_rows()) +
                                        static_cast<std::int32_t>(h));
    wanted[owner].push_back(g);
  }
  std::vector<int> send_counts(static_cast<std::size_t>(size), 0), recv_counts(send_counts);
  for (const auto &[r, list] : wanted)
    send_counts[static_cast<std::size_t>(r)] = static_cast<int>(list.size());
  mpi_check(MPI_Alltoall(send_counts.data(), 1, MPI_INT, recv_counts.data(), 1, MPI_INT, comm_),
            "MPI_Alltoall");
  std::vector<int> sdispl(send_counts.size(), 0), rdispl(send_counts.size(), 0);
  for (std::size_t r = 1; r < send_counts.size(); ++r) {
    sdispl[r] = sdispl[r - 1] + send_counts[r - 1];
    rdispl[r] = rdispl[r - 1] + recv_counts[r - 1];
  }
  std::vector<std::int64_t> out(static_cast<std::size_t>(sdispl.back() + send_counts.back()));
  std::vector<std::int64_t> in(static_cast<std::size_t>(rdispl.back() + recv_counts.back()));
  for (const auto &[r, list] : wanted)
    std::copy(list.begin(), list.end(), out.begin() + sdispl[static_cast<std::size_t>(r)]);
  mpi_check(MPI_Alltoallv(out.data(), send_counts.data(), sdispl.data(), MPI_INT64_T, in.data(),
                          recv_counts.data(), rdispl.data(), MPI_INT64_T, comm_),
            "MPI_Alltoallv");
  for (int r = 0; r < size; ++r) {
    const auto ru = static_cast<std::size_t>(r);
    for (int k = 0; k < recv_counts[ru]; ++k) {
      const std::int64_t local = in[static_cast<std::size_t>(rdispl[ru] + k)] - layout.row_start;
      if (local < 0 || local >= pattern.n_rows())
        throw RunError("CsrHalo: a rank asked for a row this rank does not own");
      by_rank[r].rank = r;
      by_rank[r].send_rows.push_back(static_cast<std::int32_t>(local));
    }
  }
  for (auto &[r, nb] : by_rank)
    neighbours_.push_back(std::move(nb));
}

void CsrHalo::exchange(std::span<double> x, int n_components) const {
  if (neighbours_.empty())
    return;
  const auto nc = static_cast<std::size_t>(n_components);
  std::size_t n_send = 0, n_recv = 0;
  for (const auto &nb : neighbours_) {
    n_send += nc * nb.send_rows.size();
    n_recv += nc * nb.recv_slots.size();
  }
  send_buf_.resize(n_send);
  recv_buf_.resize(n_recv);
  auto &requests = requests_; // kept between calls: no allocation per exchange
  requests.clear();
  requests.reserve(2 * neighbours_.size());
  std::size_t so = 0, ro = 0;
  for (const auto &nb : neighbours_) {
    if (!nb.recv_slots.empty()) {
      requests.emplace_back();
      mpi_check(MPI_Irecv(recv_buf_.data() + ro, static_cast<int>(nc * nb.recv_slots.size()),
                          MPI_DOUBLE, nb.rank, 31, comm_, &requests.back()),
                "MPI_Irecv");
      ro += nc * nb.recv_slots.size();
    }
  }
  for (const auto &nb : neighbours_) {
    if (nb.send_rows.empty())
      continue;
    for (std::size_t j = 0; j < nb.send_rows.size(); ++j)
      for (std::size_t k = 0; k < nc; ++k)
        send_buf_[so + nc * j + k] = x[nc * static_cast<std::size_t>(nb.send_rows[j]) + k];
    requests.emplace_back();
    mpi_check(MPI_Isend(send_buf_.data() + so, static_cast<int>(nc * nb.send_rows.size()),
                        MPI_DOUBLE, nb.rank, 31, comm_, &requests.back()),
              "MPI_Isend");
    so += nc * nb.send_rows.size();
  }
  mpi_check(MPI_Waitall(static_cast<int>(requests.size()), requests.data(), MPI_STATUSES_IGNORE),
            "MPI_Waitall");
  ro = 0;
  for (const auto &nb : neighbours_) {
    for (std::size_t j = 0; j < nb.recv_slots.size(); ++j)
      for (std::size_t k = 0; k < nc; ++k)
        x[nc * static_cast<std::size_t>(nb.recv_slots[j]) + k] = recv_buf_[ro + nc * j + k];
    ro += nc * nb.recv_slots.size();
  }
}

} // namespace vtank::linalg
