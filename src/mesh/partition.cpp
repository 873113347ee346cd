#include "vtank/mesh/partition.hpp"

#include "vtank/core/error.hpp"

#include <metis.h>

#include <algorithm>
#include <map>
#include <numeric>

namespace vtank::mesh {
namespace {

std::size_t uz(Index i) { return static_cast<std::size_t>(i); }

std::vector<int> metis_parts(const PolyMesh &m, int n_parts) {
  const auto n = uz(m.n_cells());
  std::vector<idx_t> xadj(n + 1, 0);
  for (Index f = 0; f < m.n_internal_faces(); ++f) {
    ++xadj[uz(m.owner(f)) + 1];
    ++xadj[uz(m.neighbour(f)) + 1];
  }
  for (std::size_t c = 0; c < n; ++c) {
    xadj[c + 1] += xadj[c];
  }
  std::vector<idx_t> adjncy(static_cast<std::size_t>(xadj.back()));
  std::vector<idx_t> fill(xadj.begin(), xadj.end() - 1);
  for (Index f = 0; f < m.n_internal_faces(); ++f) {
    adjncy[static_cast<std::size_t>(fill[uz(m.owner(f))]++)] = m.neighbour(f);
    adjncy[static_cast<std::size_t>(fill[uz(m.neighbour(f))]++)] = m.owner(f);
  }
  idx_t nvtxs = static_cast<idx_t>(n);
  idx_t ncon = 1;
  idx_t nparts = n_parts;
  idx_t objval = 0;
  idx_t options[METIS_NOPTIONS];
  METIS_SetDefaultOptions(options);
  options[METIS_OPTION_SEED] = 1;
  options[METIS_OPTION_CONTIG] = 0;
  std::vector<idx_t> part(n, 0);
  const int status =
      METIS_PartGraphKway(&nvtxs, &ncon, xadj.data(), adjncy.data(), nullptr, nullptr, nullptr,
                          &nparts, nullptr, nullptr, options, &objval, part.data());
  if (status != METIS_OK) {
    throw RunError("METIS_PartGraphKway failed with status " + std::to_string(status));
  }
  return {part.begin(), part.end()};
}

std::vector<int> slab_parts(const PolyMesh &m, int n_parts) {
  Vec3 lo = Vec3::Constant(1e300);
  Vec3 hi = Vec3::Constant(-1e300);
  for (Index c = 0; c < m.n_cells(); ++c) {
    lo = lo.cwiseMin(m.cell_centre(c));
    hi = hi.cwiseMax(m.cell_centre(c));
  }
  Index axis = 0;
  (hi - lo).maxCoeff(&axis);
  std::vector<Index> order(uz(m.n_cells()));
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](Index a, Index b) {
    return m.cell_centre(a)[axis] < m.cell_centre(b)[axis];
  });
  std::vector<int> part(order.size());
  for (std::size_t i = 0; i < order.size(); ++i) {
    part[uz(order[i])] = static_cast<int>(i * static_cast<std::size_t>(n_parts) / order.size());
  }
  return part;
}

} // namespace

std::vector<int> partition_cells(const PolyMesh &global, int n_parts, PartitionMethod method) {
  if (n_parts < 1 || n_parts > global.n_cells()) {
    throw InputError("cannot split " + std::to_string(global.n_cells()) + " cells into " +
                     std::to_string(n_parts) + " parts");
  }
  if (n_parts == 1) {
    return std::vector<int>(uz(global.n_cells()), 0);
  }
  auto part =
      method == PartitionMethod::metis ? metis_parts(global, n_parts) : slab_parts(global, n_parts);
  std::vector<Index> count(static_cast<std::size_t>(n_parts), 0);
  for (int p : part) {
    ++count[static_cast<std::size_t>(p)];
  }
  for (int p = 0; p < n_parts; ++p) {
    if (count[static_cast<std::size_t>(p)] == 0) {
      throw InputError("partition " + std::to_string(p) + " of " + std::to_string(n_parts) +
                       " is empty (too many ranks for " + std::to_string(global.n_cells()) +
                       " cells)");
    }
  }
  return part;
}

PolyMesh distribute(const PolyMesh &global, const par::Communicator &comm, PartitionMethod method) {
  if (comm.is_serial()) {
    return global;
  }
  // Partition on the root; a failure there is reported on every rank (no rank left waiting).
  std::vector<std::int32_t> part(uz(global.n_cells()) + 1, 0);
  std::string failure;
  if (comm.is_root()) {
    try {
      const auto p = partition_cells(global, comm.size(), method);
      std::copy(p.begin(), p.end(), part.begin());
    } catch (const InputError &e) {
      failure = e.what();
      part.back() = 1;
    }
  }
  comm.broadcast(std::span<std::int32_t>(part));
  if (part.back() != 0) {
    throw InputError(comm.is_root() ? failure : "mesh partitioning failed on rank 0");
  }
  part.pop_back();
  return extract_local_mesh(global, {part.begin(), part.end()}, comm);
}

PolyMesh distribute(PolyMesh &&global, const par::Communicator &comm, PartitionMethod method) {
  if (comm.is_serial()) {
    return std::move(global);
  }
  PolyMesh local = distribute(static_cast<const PolyMesh &>(global), comm, method);
  global = PolyMesh();
  return local;
}

} // namespace vtank::mesh
