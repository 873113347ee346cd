#include "vtank/linalg/csr_matrix.hpp"

#include "vtank/core/error.hpp"

#include <algorithm>
#include <atomic>

namespace vtank::linalg {

CsrMatrix::CsrMatrix(std::shared_ptr<const CsrPattern> pattern)
    : pattern_(std::move(pattern)), values_(static_cast<std::size_t>(pattern_->nnz()), 0.0) {}

void CsrMatrix::touch() const {
  static std::atomic<std::uint64_t> counter{0};
  state_ = ++counter;
  dirty_ = false;
}

void CsrMatrix::set_zero() {
  std::fill(values_.begin(), values_.end(), 0.0);
  dirty_ = true;
}

void CsrMatrix::add_face(Index f, double upper, double lower) {
  const auto u = pattern_->upper_pos(f), l = pattern_->lower_pos(f);
  if (u >= 0)
    values_[static_cast<std::size_t>(u)] += upper;
  if (l >= 0)
    values_[static_cast<std::size_t>(l)] += lower;
  dirty_ = true;
}

void CsrMatrix::multiply(std::span<const double> x, std::span<double> y) const {
  const auto rp = pattern_->row_ptr();
  const auto cols = pattern_->local_cols();
  if (y.size() < static_cast<std::size_t>(n_rows()) ||
      x.size() < static_cast<std::size_t>(n_rows() + pattern_->n_halo())) {
    throw RunError("CsrMatrix::multiply: vector sizes do not match the matrix");
  }
  for (Index i = 0; i < n_rows(); ++i) {
    double s = 0.0;
    for (auto k = rp[static_cast<std::size_t>(i)]; k < rp[static_cast<std::size_t>(i) + 1]; ++k) {
      s += values_[static_cast<std::size_t>(k)] *
           x[static_cast<std::size_t>(cols[static_cast<std::size_t>(k)])];
    }
    y[static_cast<std::size_t>(i)] = s;
  }
}

} // namespace vtank::linalg
