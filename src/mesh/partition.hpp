#pragma once
/// Domain decomposition at start-up: every rank holds (or generates, or reads) the whole mesh,
/// the root partitions its cell graph (METIS k-way, Karypis & Kumar 1998) and broadcasts the
/// result, and each rank keeps its cells plus one layer of halo cells (see poly_mesh.hpp).
#include "vtank/mesh/poly_mesh.hpp"
#include "vtank/par/communicator.hpp"

#include <vector>

namespace vtank::mesh {

enum class PartitionMethod {
  metis, ///< METIS_PartGraphKway on the face graph (min edge cut)
  slabs  ///< equal-count slabs along the longest bounding-box axis (deterministic, for tests)
};

/// Rank of every cell of `global` for `n_parts` parts. Throws InputError when a part would be
/// empty (more parts than cells).
[[nodiscard]] std::vector<int> partition_cells(const PolyMesh &global, int n_parts,
                                               PartitionMethod method = PartitionMethod::metis);

/// This rank's local mesh: owned cells in ascending global order, the faces touching them
/// (internal, boundary and "procBoundary<me>to<other>" processor patches, faces in ascending
/// global order), the halo layer (ordered by owner rank, then global id) and the exchange
/// pattern. All ranks keep every global patch (possibly empty) in the same order, then their
/// processor patches by neighbour rank.
[[nodiscard]] PolyMesh extract_local_mesh(const PolyMesh &global, const std::vector<int> &cell_rank,
                                          const par::Communicator &comm);

/// Collective: partition on the root, broadcast, extract. Returns `global` itself in serial.
[[nodiscard]] PolyMesh distribute(const PolyMesh &global, const par::Communicator &comm,
                                  PartitionMethod method = PartitionMethod::metis);
/// As above, consuming the whole mesh: in serial it is moved into the result (no copy), in
/// parallel it is freed before returning, so that only this rank's part stays in memory.
[[nodiscard]] PolyMesh distribute(PolyMesh &&global, const par::Communicator &comm,
                                  PartitionMethod method = PartitionMethod::metis);

} // namespace vtank::mesh
