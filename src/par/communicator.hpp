#pragma once
/// Thin wrapper of an MPI communicator with a serial stub (no MPI calls at all when serial).
/// Every collective must be called by all ranks of the communicator in the same order.
#include <mpi.h>

#include <cstdint>
#include <span>
#include <vector>

namespace vtank::par {

/// Reduction operations of Communicator::allreduce.
enum class ReduceOp { sum, min, max };

/// One neighbour of a point-to-point exchange: the rank, what is sent to it, and room for what it
/// sends back (the receiver must know the size in advance; sizes must match on both sides).
struct ExchangeBuffer {
  int rank = -1;
  std::vector<double> send;
  std::vector<double> recv;
};

/// An MPI communicator (or the serial stub: rank 0 of 1, collectives are identities).
/// Copies share the underlying MPI communicator (they do not duplicate it).
class Communicator {
public:
  /// The serial stub; usable without MPI_Init.
  Communicator() = default;
  /// MPI_COMM_WORLD when MPI is initialised, else the serial stub.
  [[nodiscard]] static Communicator world();
  /// The serial stub.
  [[nodiscard]] static Communicator serial() { return {}; }

  [[nodiscard]] int rank() const { return rank_; }
  [[nodiscard]] int size() const { return size_; }
  [[nodiscard]] bool is_serial() const { return size_ == 1; }
  [[nodiscard]] bool is_root() const { return rank_ == 0; }

  /// Global reduction of one value (all ranks receive the result).
  [[nodiscard]] double allreduce(double value, ReduceOp op) const;
  [[nodiscard]] std::int64_t allreduce(std::int64_t value, ReduceOp op) const;
  /// Element-wise in-place global reduction of an array.
  void allreduce(std::span<double> values, ReduceOp op) const;
  void allreduce(std::span<std::int64_t> values, ReduceOp op) const;
  [[nodiscard]] double sum(double v) const { return allreduce(v, ReduceOp::sum); }
  [[nodiscard]] double min(double v) const { return allreduce(v, ReduceOp::min); }
  [[nodiscard]] double max(double v) const { return allreduce(v, ReduceOp::max); }
  [[nodiscard]] std::int64_t sum(std::int64_t v) const { return allreduce(v, ReduceOp::sum); }

  void barrier() const;
  /// Broadcasts from `root` to all ranks (in place; the size must already match on every rank).
  void broadcast(std::span<double> values, int root = 0) const;
  void broadcast(std::span<std::int32_t> values, int root = 0) const;
  void broadcast(std::span<std::int64_t> values, int root = 0) const;
  /// Gathers variable-length int64 arrays on every rank (concatenated in rank order).
  [[nodiscard]] std::vector<std::int64_t> allgatherv(std::span<const std::int64_t> mine) const;
  /// Gathers one value from every rank on `root` (empty elsewhere).
  [[nodiscard]] std::vector<double> gather(double value, int root = 0) const;

  /// Non-blocking sends/receives with every listed neighbour, then waits for all of them.
  /// Message sizes are recv.size() on the receiving side; a mismatch is a RunError.
  void neighbour_exchange(std::span<ExchangeBuffer> buffers, int tag = 7) const;

  /// The MPI communicator for MPI-based libraries (PETSc): MPI_COMM_SELF for the stub (only
  /// valid once MPI is initialised).
  [[nodiscard]] MPI_Comm mpi_comm() const { return mpi_ ? comm_ : MPI_COMM_SELF; }

private:
  int rank_ = 0;
  int size_ = 1;
  bool mpi_ = false;
  MPI_Comm comm_ = MPI_COMM_NULL;
};

/// To be called before MPI_Init (MpiSession and the PETSc session do): in a process that no
/// launcher started (no mpirun/srun environment) Open MPI's singleton start forks an orted
/// daemon, ≈ 0.2 s of wall time per serial run here (docs/flow-performance.md, seventh round);
/// this asks it not to (OMPI_MCA_ess_singleton_isolated, Open MPI ≥ 4.0; a serial run spawns no
/// processes, so it needs no daemon), and selects the ob1 point-to-point layer
/// (OMPI_MCA_pml): the default also opens the cm layer, whose Omni-Path library polls for its
/// hardware for another ≈ 0.2 s (docs/flow-performance.md, eighth round). An isolated singleton
/// always calls itself job 1, rank 0, so concurrent serial runs would share one session
/// directory and race on it; each process gets a session base of its own
/// (OMPI_MCA_orte_tmpdir_base = $TMPDIR/vtank-mpi-XXXXXX, removed at exit). A setting of the
/// user's own is kept; other MPI libraries ignore the variables. No-op once MPI is initialised.
void isolate_singleton_start();

/// Whether a launcher (mpirun/mpiexec, srun, a PMI or PMIx server) started this process: its
/// environment names the job size or this process's rank.
[[nodiscard]] bool started_by_launcher();

/// RAII MPI_Init/MPI_Finalize for executables (no-op if MPI is already initialised).
class MpiSession {
public:
  /// What a process that no launcher started does (started_by_launcher() false).
  enum class Serial {
    start_mpi,  ///< starts MPI as an isolated singleton (isolate_singleton_start)
    without_mpi ///< leaves MPI uninitialised: Communicator::world() is the serial stub, and a
                ///< library that needs MPI later (PETSc) starts it itself
  };
  MpiSession(int *argc, char ***argv, Serial serial = Serial::start_mpi);
  ~MpiSession();
  MpiSession(const MpiSession &) = delete;
  MpiSession &operator=(const MpiSession &) = delete;

private:
  bool owns_ = false;
};

} // namespace vtank::par
