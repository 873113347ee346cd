#pragma once
/// Halo update of a vector laid out like a CsrPattern's columns (owned rows, then halo cells),
/// built from the pattern's RowLayout alone (no mesh needed).
#include "vtank/linalg/csr_pattern.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace vtank::linalg {

/// Point-to-point exchange that fills the halo entries x[n_rows + h] of a vector with the values
/// their owning ranks hold. Built once per pattern: every rank asks the owner of each of its halo
/// cells (found from the gathered row starts) for that cell. Construction and exchange() are
/// collective over the pattern's communicator; both are no-ops in serial.
class CsrHalo {
public:
  CsrHalo() = default;
  explicit CsrHalo(const CsrPattern &pattern);

  /// x: n_rows + n_halo entries; the halo entries are overwritten.
  void exchange(std::span<double> x) const { exchange(x, 1); }
  /// x: n_components consecutive values per row ((n_rows + n_halo) · n_components entries, row i
  /// component k at x[i · n_components + k]); one message per neighbour for all components.
  void exchange(std::span<double> x, int n_components) const;
  [[nodiscard]] bool empty() const { return neighbours_.empty(); }

private:
  struct Neighbour {
    int rank = -1;
    std::vector<std::int32_t> send_rows;  ///< owned rows whose values the neighbour needs
    std::vector<std::int32_t> recv_slots; ///< local indices (>= n_rows) filled from it
  };
  MPI_Comm comm_ = MPI_COMM_SELF;
  std::vector<Neighbour> neighbours_;
  mutable std::vector<double> send_buf_, recv_buf_;
  mutable std::vector<MPI_Request> requests_;
};

} // namespace vtank::linalg
