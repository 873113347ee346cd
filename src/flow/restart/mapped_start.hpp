#pragma once
/// A mapped start (`[initial] map_from`, docs/flow.md): u and p of a checkpoint of another run,
/// on another mesh or rank count, interpolated to the cell centres of this one (FieldMapper);
/// the face fluxes are rebuilt from the mapped u (IncompressibleSolver::initialise_fluxes).
#include "vtank/flow/incompressible_solver.hpp"

#include <cstdint>
#include <string>

namespace vtank::flow {

struct MappedStartReport {
  std::int64_t source_cells = 0, target_cells = 0;
  std::int64_t outside = 0;          ///< target centres outside the source mesh (all ranks)
  double max_outside_distance = 0.0; ///< from their nearest source centre [m]
  double source_time = 0.0;          ///< time of the checkpoint [s]
  std::int64_t source_step = 0;
};

/// Collective: rebuilds the source mesh from the checkpoint's manifest ([mesh] table), maps u
/// and p onto the owned cells of a freshly constructed `solver`, rebuilds the fluxes, and with
/// `source_time` starts a transient solver at the checkpoint's time (else at 0). InputError
/// naming the checkpoint file when it cannot be read.
MappedStartReport map_checkpoint(const std::string &checkpoint_dir, IncompressibleSolver &solver,
                                 bool source_time);

} // namespace vtank::flow
