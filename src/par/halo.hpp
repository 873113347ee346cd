#pragma once
/// Halo (ghost) exchange for cell fields in domain decomposition: each rank sends the values of
/// some of its owned cells to each neighbour rank, which stores them in its halo cells.
#include "vtank/par/communicator.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace vtank::par {

/// One neighbour rank of the halo pattern: local cells whose values are sent to it, and local
/// halo slots that receive its values (both in the same order as on the partner's side).
struct HaloNeighbour {
  int rank = -1;
  std::vector<std::int32_t> send_cells;
  std::vector<std::int32_t> recv_cells;
};

/// The communication pattern of a decomposed mesh (empty in serial).
class HaloPattern {
public:
  HaloPattern() = default;
  HaloPattern(Communicator comm, std::vector<HaloNeighbour> neighbours)
      : comm_(comm), neighbours_(std::move(neighbours)) {}

  [[nodiscard]] const Communicator &comm() const { return comm_; }
  [[nodiscard]] const std::vector<HaloNeighbour> &neighbours() const { return neighbours_; }
  [[nodiscard]] bool empty() const { return neighbours_.empty(); }

  /// Fills the halo entries of a cell field stored as `n_components` consecutive doubles per cell
  /// (cell c, component k at data[c * n_components + k]; a std::vector<Vec3> qualifies).
  void exchange(std::span<double> data, int n_components = 1) const;

private:
  Communicator comm_;
  std::vector<HaloNeighbour> neighbours_;
};

} // namespace vtank::par
