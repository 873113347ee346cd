#include "vtank/linalg/csr_pattern.hpp"

#include "vtank/core/error.hpp"

#include <algorithm>
#include <limits>
#include <numeric>
#include <string>

namespace vtank::linalg {

GlobalIndex CsrPattern::global_of(Index local) const {
  if (local < n_rows_) {
    return layout_.row_start + local;
  }
  return layout_.halo_global[static_cast<std::size_t>(local - n_rows_)];
}

bool CsrPattern::is_distributed() const {
  int initialised = 0;
  MPI_Initialized(&initialised);
  int size = 1;
  if (initialised)
    MPI_Comm_size(layout_.comm, &size);
  return size > 1;
}

CsrPattern::CsrPattern(Index n_owned, std::span<const Index> face_owner,
                       std::span<const Index> face_neighbour, RowLayout layout)
    : n_rows_(n_owned), n_global_(layout.n_global < 0 ? n_owned : layout.n_global),
      layout_(std::move(layout)) {
  if (face_owner.size() != face_neighbour.size()) {
    throw RunError("CsrPattern: owner and neighbour lists differ in length");
  }
  const Index n_local = n_owned + static_cast<Index>(layout_.halo_global.size());
  const auto n_rows = static_cast<std::size_t>(n_owned);
  // Count couplings per row, then fill (diagonal included), then sort and merge duplicates.
  std::vector<std::int64_t> count(n_rows + 1, 1);
  for (std::size_t f = 0; f < face_owner.size(); ++f) {
    const Index o = face_owner[f], n = face_neighbour[f];
    if (o < 0 || n < 0 || o >= n_local || n >= n_local || o == n) {
      throw RunError("CsrPattern: face " + std::to_string(f) + " has invalid cells " +
                     std::to_string(o) + ", " + std::to_string(n));
    }
    if (o < n_owned)
      ++count[static_cast<std::size_t>(o)];
    if (n < n_owned)
      ++count[static_cast<std::size_t>(n)];
  }
  std::vector<std::int64_t> start(n_rows + 1, 0);
  std::partial_sum(count.begin(), count.end() - 1, start.begin() + 1);
  if (start[n_rows] > std::numeric_limits<Position>::max()) {
    throw RunError("CsrPattern: " + std::to_string(start[n_rows]) +
                   " matrix entries on one rank exceed the 32-bit position range (" +
                   std::to_string(std::numeric_limits<Position>::max()) + "); run on more ranks");
  }
  std::vector<Index> raw(static_cast<std::size_t>(start[n_rows]));
  std::vector<std::int64_t> fill(start.begin(), start.end() - 1);
  for (Index i = 0; i < n_owned; ++i)
    raw[static_cast<std::size_t>(fill[static_cast<std::size_t>(i)]++)] = i;
  for (std::size_t f = 0; f < face_owner.size(); ++f) {
    const Index o = face_owner[f], n = face_neighbour[f];
    if (o < n_owned)
      raw[static_cast<std::size_t>(fill[static_cast<std::size_t>(o)]++)] = n;
    if (n < n_owned)
      raw[static_cast<std::size_t>(fill[static_cast<std::size_t>(n)]++)] = o;
  }
  // Global columns are kept only where they differ from the local ones or PETSc's MPIAIJ
  // assembly needs them.
  const bool keep_global = !layout_.halo_global.empty() || layout_.row_start != 0 ||
                           n_global_ != n_owned || is_distributed();
  row_ptr_.assign(n_rows + 1, 0);
  local_cols_.reserve(raw.size());
  if (keep_global)
    cols_.reserve(raw.size());
  d_nnz_.assign(n_rows, 0);
  o_nnz_.assign(n_rows, 0);
  diag_pos_.assign(n_rows, -1);
  for (std::size_t i = 0; i < n_rows; ++i) {
    auto first = raw.begin() + start[i], last = raw.begin() + start[i + 1];
    std::sort(first, last, [this](Index a, Index b) { return global_of(a) < global_of(b); });
    last = std::unique(first, last);
    for (auto it = first; it != last; ++it) {
      if (*it == static_cast<Index>(i))
        diag_pos_[i] = static_cast<Position>(local_cols_.size());
      local_cols_.push_back(*it);
      if (keep_global)
        cols_.push_back(global_of(*it));
      (*it < n_owned ? d_nnz_[i] : o_nnz_[i]) += 1;
    }
    row_ptr_[i + 1] = static_cast<Position>(local_cols_.size());
  }
  local_cols_.shrink_to_fit();
  cols_.shrink_to_fit();
  // Face coefficient positions by binary search in the (sorted) rows.
  auto find = [this](Index row, Index col) -> Position {
    const auto r = static_cast<std::size_t>(row);
    const auto b = local_cols_.begin() + row_ptr_[r], e = local_cols_.begin() + row_ptr_[r + 1];
    const GlobalIndex g = global_of(col);
    return static_cast<Position>(
        std::lower_bound(b, e, g, [this](Index a, GlobalIndex v) { return global_of(a) < v; }) -
        local_cols_.begin());
  };
  upper_pos_.assign(face_owner.size(), -1);
  lower_pos_.assign(face_owner.size(), -1);
  for (std::size_t f = 0; f < face_owner.size(); ++f) {
    const Index o = face_owner[f], n = face_neighbour[f];
    if (o < n_owned)
      upper_pos_[f] = find(o, n);
    if (n < n_owned)
      lower_pos_[f] = find(n, o);
  }
}

} // namespace vtank::linalg
