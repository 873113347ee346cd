#pragma once
/// Sparsity pattern of a cell-centred finite-volume matrix in compressed sparse row (CSR) form,
/// built once from face (LDU-like) addressing; the values are updated at every assembly.
#include "vtank/core/types.hpp"

#include <mpi.h>

#include <cstdint>
#include <span>
#include <vector>

namespace vtank::linalg {

/// Global index of a matrix row/column across all ranks.
using GlobalIndex = std::int64_t;
/// Position of an entry in a rank's value array (CSR offsets, face positions). 32 bits: one rank
/// holds at most 2³¹ − 1 entries (≈ 300 M cells of hexahedra); the constructor checks.
using Position = std::int32_t;

/// Row distribution across MPI ranks. Rows are the owned cells of this rank; they are the global
/// rows [row_start, row_start + n_owned). Halo (ghost) cells are numbered after the owned cells
/// locally and carry their global index in `halo_global`.
struct RowLayout {
  MPI_Comm comm = MPI_COMM_SELF;        ///< communicator of the distributed matrix
  GlobalIndex row_start = 0;            ///< global index of the first owned row
  GlobalIndex n_global = -1;            ///< total rows on all ranks (-1: = n_owned, serial)
  std::vector<GlobalIndex> halo_global; ///< global index of each local halo cell
};

/// CSR pattern: row i (owned cell) holds the diagonal and one column per face neighbour.
/// Columns of a row are sorted by global index. For every face the positions of its two
/// off-diagonal coefficients are stored (or -1 where the row is a halo cell, not assembled here).
/// Memory: 4 B per row (offsets) + 4 B per row (diagonal) + 8 B per face (positions) + 4 B per
/// entry (local columns), plus 8 B per entry of global columns on distributed/halo patterns only.
class CsrPattern {
public:
  /// face_owner/face_neighbour: local cell indices of the faces coupling two cells (internal and
  /// processor faces). Indices >= n_owned are halo cells. Duplicate couplings are merged.
  CsrPattern(Index n_owned, std::span<const Index> face_owner,
             std::span<const Index> face_neighbour, RowLayout layout = {});

  [[nodiscard]] Index n_rows() const { return n_rows_; }
  [[nodiscard]] Index n_halo() const { return static_cast<Index>(layout_.halo_global.size()); }
  [[nodiscard]] std::int64_t nnz() const { return static_cast<std::int64_t>(local_cols_.size()); }
  [[nodiscard]] GlobalIndex n_global_rows() const { return n_global_; }
  [[nodiscard]] const RowLayout &layout() const { return layout_; }
  [[nodiscard]] bool is_distributed() const;

  /// row_ptr (n_rows + 1 entries), global column of each entry, local column of each entry.
  [[nodiscard]] std::span<const Position> row_ptr() const { return row_ptr_; }
  /// Global columns, stored only for patterns with halo cells or on several ranks (where the
  /// PETSc MPIAIJ assembly needs them); empty for a serial pattern, whose global columns are the
  /// local ones (local_cols()). global_col(k) works for both.
  [[nodiscard]] std::span<const GlobalIndex> global_cols() const { return cols_; }
  [[nodiscard]] GlobalIndex global_col(std::int64_t k) const {
    return cols_.empty() ? static_cast<GlobalIndex>(local_cols_[static_cast<std::size_t>(k)])
                         : cols_[static_cast<std::size_t>(k)];
  }
  [[nodiscard]] std::span<const Index> local_cols() const { return local_cols_; }
  /// Position of the diagonal entry of row i.
  [[nodiscard]] std::int64_t diag_pos(Index i) const {
    return diag_pos_[static_cast<std::size_t>(i)];
  }
  /// Position of a(owner, neighbour) of face f, -1 if the owner is a halo cell.
  [[nodiscard]] std::int64_t upper_pos(Index f) const {
    return upper_pos_[static_cast<std::size_t>(f)];
  }
  /// Position of a(neighbour, owner) of face f, -1 if the neighbour is a halo cell.
  [[nodiscard]] std::int64_t lower_pos(Index f) const {
    return lower_pos_[static_cast<std::size_t>(f)];
  }
  [[nodiscard]] Index n_faces() const { return static_cast<Index>(upper_pos_.size()); }
  /// Entries per row in the diagonal (owned columns) and off-diagonal (halo columns) blocks,
  /// as PETSc's MPIAIJ preallocation wants them.
  [[nodiscard]] const std::vector<int> &d_nnz() const { return d_nnz_; }
  [[nodiscard]] const std::vector<int> &o_nnz() const { return o_nnz_; }
  /// Global index of a local cell (owned or halo).
  [[nodiscard]] GlobalIndex global_of(Index local) const;

private:
  Index n_rows_;
  GlobalIndex n_global_;
  RowLayout layout_;
  std::vector<Position> row_ptr_;
  std::vector<GlobalIndex> cols_; ///< empty when serial (see global_cols())
  std::vector<Index> local_cols_;
  std::vector<Position> diag_pos_, upper_pos_, lower_pos_;
  std::vector<int> d_nnz_, o_nnz_;
};

} // namespace vtank::linalg
