#pragma once
/// Checkpoint/restart: every rank writes its arrays bit-for-bit (binary doubles) with a
/// checksum; the checkpoint directory appears atomically (written as <dir>.partial, then renamed
/// by the root rank after all ranks finished), so a crash never leaves a half-written checkpoint
/// under the final name. Restart needs the same rank count and decomposition (checked through
/// the global cell ids) and reproduces the saved values exactly.
#include "vtank/mesh/poly_mesh.hpp"
#include "vtank/par/communicator.hpp"

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace vtank::io {

struct Checkpoint {
  double time = 0.0;     ///< simulated time [s]
  std::int64_t step = 0; ///< time step counter
  /// Named arrays of this rank (cell fields, old time levels, body states ...), any sizes.
  std::vector<std::pair<std::string, std::vector<double>>> arrays;
  /// The array called `name`; throws InputError when absent.
  [[nodiscard]] const std::vector<double> &array(const std::string &name) const;
};

/// Collective: writes `data` of every rank into directory `dir` (replacing an older one).
void write_checkpoint(const std::string &dir, const par::Communicator &comm,
                      const mesh::PolyMesh &mesh, const Checkpoint &data);

/// Collective: reads this rank's part of the checkpoint in `dir`. Throws InputError naming the
/// file when it is missing, corrupt (checksum), or from another rank count or decomposition.
[[nodiscard]] Checkpoint read_checkpoint(const std::string &dir, const par::Communicator &comm,
                                         const mesh::PolyMesh &mesh);

} // namespace vtank::io
