#include "vtank/par/communicator.hpp"

#include "vtank/core/error.hpp"

#include <algorithm>
#include <string>

namespace vtank::par {
namespace {

MPI_Op mpi_op(ReduceOp op) {
  switch (op) {
  case ReduceOp::sum:
    return MPI_SUM;
  case ReduceOp::min:
    return MPI_MIN;
  case ReduceOp::max:
    return MPI_MAX;
  }
  return MPI_SUM;
}

void check(int code, const char *what) {
  if (code != MPI_SUCCESS) {
    throw RunError(std::string("MPI call failed: ") + what);
  }
}

} // namespace

Communicator Communicator::world() {
  int initialised = 0;
  MPI_Initialized(&initialised);
  int finalised = 0;
  MPI_Finalized(&finalised);
  Communicator c;
  if (initialised == 0 || finalised != 0) {
    return c;
  }
  c.comm_ = MPI_COMM_WORLD;
  MPI_Comm_rank(c.comm_, &c.rank_);
  MPI_Comm_size(c.comm_, &c.size_);
  c.mpi_ = c.size_ > 1;
  return c;
}

double Communicator::allreduce(double value, ReduceOp op) const {
  allreduce(std::span<double>(&value, 1), op);
  return value;
}

std::int64_t Communicator::allreduce(std::int64_t value, ReduceOp op) const {
  allreduce(std::span<std::int64_t>(&value, 1), op);
  return value;
}

void Communicator::allreduce(std::span<double> values, ReduceOp op) const {
  if (!mpi_ || values.empty()) {
    return;
  }
  check(MPI_Allreduce(MPI_IN_PLACE, values.data(), static_cast<int>(values.size()), MPI_DOUBLE,
                      mpi_op(op), comm_),
        "MPI_Allreduce");
}

void Communicator::allreduce(std::span<std::int64_t> values, ReduceOp op) const {
  if (!mpi_ || values.empty()) {
    return;
  }
  check(MPI_Allreduce(MPI_IN_PLACE, values.data(), static_cast<int>(values.size()), MPI_INT64_T,
                      mpi_op(op), comm_),
        "MPI_Allreduce");
}

void Communicator::barrier() const {
  if (mpi_) {
    check(MPI_Barrier(comm_), "MPI_Barrier");
  }
}

void Communicator::broadcast(std::span<double> values, int root) const {
  if (mpi_ && !values.empty()) {
    check(MPI_Bcast(values.data(), static_cast<int>(values.size()), MPI_DOUBLE, root, comm_),
          "MPI_Bcast");
  }
}

void Communicator::broadcast(std::span<std::int32_t> values, int root) const {
  if (mpi_ && !values.empty()) {
    check(MPI_Bcast(values.data(), static_cast<int>(values.size()), MPI_INT32_T, root, comm_),
          "MPI_Bcast");
  }
}

void Communicator::broadcast(std::span<std::int64_t> values, int root) const {
  if (mpi_ && !values.empty()) {
    check(MPI_Bcast(values.data(), static_cast<int>(values.size()), MPI_INT64_T, root, comm_),
          "MPI_Bcast");
  }
}

std::vector<std::int64_t> Communicator::allgatherv(std::span<const std::int64_t> mine) const {
  if (!mpi_) {
    return {mine.begin(), mine.end()};
  }
  int count = static_cast<int>(mine.size());
  std::vector<int> counts(static_cast<std::size_t>(size_));
  check(MPI_Allgather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, comm_), "MPI_Allgather");
  std::vector<int> displs(counts.size(), 0);
  for (std::size_t r = 1; r < counts.size(); ++r) {
    displs[r] = displs[r - 1] + counts[r - 1];
  }
  std::vector<std::int64_t> all(static_cast<std::size_t>(displs.back() + counts.back()));
  check(MPI_Allgatherv(mine.data(), count, MPI_INT64_T, all.data(), counts.data(), displs.data(),
                       MPI_INT64_T, comm_),
        "MPI_Allgatherv");
  return all;
}

std::vector<double> Communicator::gather(double value, int root) const {
  if (!mpi_) {
    return {value};
  }
  std::vector<double> all(rank_ == root ? static_cast<std::size_t>(size_) : 0U);
  check(MPI_Gather(&value, 1, MPI_DOUBLE, all.data(), 1, MPI_DOUBLE, root, comm_), "MPI_Gather");
  return all;
}

void Communicator::neighbour_exchange(std::span<ExchangeBuffer> buffers, int tag) const {
  if (buffers.empty()) {
    return;
  }
  if (!mpi_) {
    // Serial: the only possible neighbour is this rank itself (periodic-like self exchange).
    for (auto &b : buffers) {
      if (b.rank != 0 || b.send.size() != b.recv.size()) {
        throw RunError("serial neighbour exchange with rank " + std::to_string(b.rank));
      }
      b.recv = b.send;
    }
    return;
  }
  std::vector<MPI_Request> requests(2 * buffers.size());
  for (std::size_t i = 0; i < buffers.size(); ++i) {
    auto &b = buffers[i];
    check(MPI_Irecv(b.recv.data(), static_cast<int>(b.recv.size()), MPI_DOUBLE, b.rank, tag, comm_,
                    &requests[2 * i]),
          "MPI_Irecv");
  }
  for (std::size_t i = 0; i < buffers.size(); ++i) {
    auto &b = buffers[i];
    check(MPI_Isend(b.send.data(), static_cast<int>(b.send.size()), MPI_DOUBLE, b.rank, tag, comm_,
                    &requests[2 * i + 1]),
          "MPI_Isend");
  }
  std::vector<MPI_Status> statuses(requests.size());
  check(MPI_Waitall(static_cast<int>(requests.size()), requests.data(), statuses.data()),
        "MPI_Waitall");
  for (std::size_t i = 0; i < buffers.size(); ++i) {
    int received = 0;
    MPI_Get_count(&statuses[2 * i], MPI_DOUBLE, &received);
    if (received != static_cast<int>(buffers[i].recv.size())) {
      throw RunError("neighbour exchange with rank " + std::to_string(buffers[i].rank) +
                     ": expected " + std::to_string(buffers[i].recv.size()) + " values, got " +
                     std::to_string(received));
    }
  }
}

MpiSession::MpiSession(int *argc, char ***argv, Serial serial) {
  int initialised = 0;
  MPI_Initialized(&initialised);
  if (initialised == 0 && (serial == Serial::start_mpi || started_by_launcher())) {
    isolate_singleton_start();
    MPI_Init(argc, argv);
    owns_ = true;
  }
}

MpiSession::~MpiSession() {
  if (owns_) {
    MPI_Finalize();
  }
}

} // namespace vtank::par
