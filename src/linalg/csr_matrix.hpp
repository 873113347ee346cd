#pragma once
/// Values of an assembled sparse matrix over a shared CsrPattern.
#include "vtank/linalg/csr_pattern.hpp"

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

namespace vtank::linalg {

/// A square sparse matrix: the owned rows of this rank on a CsrPattern that is built once and
/// shared by every matrix of the same mesh. Values are written by the FV assembly.
class CsrMatrix {
public:
  explicit CsrMatrix(std::shared_ptr<const CsrPattern> pattern);

  [[nodiscard]] const CsrPattern &pattern() const { return *pattern_; }
  [[nodiscard]] const std::shared_ptr<const CsrPattern> &shared_pattern() const { return pattern_; }
  /// Writable values; counts as a modification (state() changes).
  [[nodiscard]] std::span<double> values() {
    dirty_ = true;
    return values_;
  }
  [[nodiscard]] std::span<const double> values() const { return values_; }
  [[nodiscard]] Index n_rows() const { return pattern_->n_rows(); }

  void set_zero();
  /// Adds to a(i, i).
  void add_diag(Index i, double v) {
    values_[static_cast<std::size_t>(pattern_->diag_pos(i))] += v;
    dirty_ = true;
  }
  /// Adds a(owner, neighbour) and a(neighbour, owner) of face f (rows that are halo cells skipped).
  void add_face(Index f, double upper, double lower);
  [[nodiscard]] double diag(Index i) const {
    return values_[static_cast<std::size_t>(pattern_->diag_pos(i))];
  }

  /// y = A x on this rank, x holding owned then halo values (halo values must be current).
  void multiply(std::span<const double> x, std::span<double> y) const;
  /// Changed by every modification, unique across all matrices of the process (so a solver
  /// never mistakes a new matrix at a recycled address for the one it saw last).
  [[nodiscard]] std::uint64_t state() const {
    if (dirty_)
      touch();
    return state_;
  }
  void mark_modified() { dirty_ = true; }

private:
  void touch() const;
  std::shared_ptr<const CsrPattern> pattern_;
  std::vector<double> values_;
  mutable std::uint64_t state_ = 0;
  mutable bool dirty_ = true;
};

} // namespace vtank::linalg
