#include "vtank/linalg/ilu_preconditioner.hpp"

#include "vtank/core/error.hpp"

#include <cmath>
#include <string>

namespace vtank::linalg {
namespace {

[[noreturn]] void zero_pivot(const std::string &field, const char *kind, std::size_t row) {
  throw RunError("bicgstab+" + std::string(kind) + " solve for '" + field +
                 "': zero or non-finite pivot in row " + std::to_string(row) +
                 " (the matrix has no usable incomplete factorisation)");
}

} // namespace

void IluPreconditioner::build_transpose(const CsrPattern &p) {
  transpose_.assign(static_cast<std::size_t>(p.nnz()), -1);
  for (Index f = 0; f < p.n_faces(); ++f) {
    const auto u = p.upper_pos(f), l = p.lower_pos(f);
    if (u >= 0 && l >= 0) {
      transpose_[static_cast<std::size_t>(u)] = static_cast<Position>(l);
      transpose_[static_cast<std::size_t>(l)] = static_cast<Position>(u);
    }
  }
}

template <int NC> void IluPreconditioner::factor_dilu(const CsrMatrix &a, const double *diag) {
  const CsrPattern &p = *pattern_;
  const Position *rp = p.row_ptr().data();
  const Index *cols = p.local_cols().data();
  const double *v = a.values().data();
  const Position *tr = transpose_.data();
  double *rd = inv_diag_.data();
  const auto n = static_cast<std::size_t>(p.n_rows());
  for (std::size_t i = 0; i < n; ++i) {
    double d[NC];
    for (int k = 0; k < NC; ++k)
      d[k] = diag[NC * i + static_cast<std::size_t>(k)];
    const auto dp = p.diag_pos(static_cast<Index>(i));
    for (auto m = rp[i]; m < dp; ++m) {
      const auto j = static_cast<std::size_t>(cols[m]);
      if (j >= i || tr[m] < 0) // a halo column (block Jacobi) or no transposed entry
        continue;
      const double prod = v[m] * v[tr[m]];
      for (int k = 0; k < NC; ++k)
        d[k] -= prod * rd[NC * j + static_cast<std::size_t>(k)];
    }
    for (int k = 0; k < NC; ++k) {
      if (d[k] == 0.0 || !std::isfinite(d[k]))
        zero_pivot(field_, "dilu", i);
      rd[NC * i + static_cast<std::size_t>(k)] = 1.0 / d[k];
    }
  }
}

void IluPreconditioner::factor_ilu0(const CsrMatrix &a, const double *diag) {
  const CsrPattern &p = *pattern_;
  const Position *rp = p.row_ptr().data();
  const Index *cols = p.local_cols().data();
  const auto n = static_cast<std::size_t>(p.n_rows());
  const auto vals = a.values();
  factor_.assign(vals.begin(), vals.end());
  double *f = factor_.data();
  marker_.assign(n, -1);
  for (std::size_t i = 0; i < n; ++i) {
    const auto dp = static_cast<Position>(p.diag_pos(static_cast<Index>(i)));
    f[dp] = diag[i];
    for (auto m = rp[i]; m < rp[i + 1]; ++m)
      if (static_cast<std::size_t>(cols[m]) < n)
        marker_[static_cast<std::size_t>(cols[m])] = m;
    // Owned columns are sorted, so the lower entries come in elimination order.
    for (auto m = rp[i]; m < dp; ++m) {
      const auto j = static_cast<std::size_t>(cols[m]);
      if (j >= i)
        continue;
      const double l = f[m] * inv_diag_[j];
      f[m] = l;
      for (auto q = static_cast<Position>(p.diag_pos(static_cast<Index>(j))) + 1; q < rp[j + 1];
           ++q) {
        const auto c = static_cast<std::size_t>(cols[q]);
        if (c < n && marker_[c] >= 0)
          f[marker_[c]] -= l * f[q];
      }
    }
    for (auto m = rp[i]; m < rp[i + 1]; ++m)
      if (static_cast<std::size_t>(cols[m]) < n)
        marker_[static_cast<std::size_t>(cols[m])] = -1;
    if (f[dp] == 0.0 || !std::isfinite(f[dp]))
      zero_pivot(field_, "ilu", i);
    inv_diag_[i] = 1.0 / f[dp];
  }
  pack_triangles();
}

void IluPreconditioner::pack_triangles() {
  const CsrPattern &p = *pattern_;
  const auto n = static_cast<std::size_t>(p.n_rows());
  if (lower_.row_ptr.size() != n + 1) {
    const Position *rp = p.row_ptr().data();
    const Index *cols = p.local_cols().data();
    for (auto *t : {&lower_, &upper_}) {
      t->row_ptr.assign(1, 0);
      t->source.clear();
      t->cols.clear();
    }
    for (std::size_t i = 0; i < n; ++i) {
      const auto dp = static_cast<Position>(p.diag_pos(static_cast<Index>(i)));
      for (auto m = rp[i]; m < rp[i + 1]; ++m) {
        const auto j = static_cast<std::size_t>(cols[m]);
        // Forward: the entries left of the diagonal with j < i (halo columns, j ≥ n, and
        // any others dropped); backward: those right of it with j < n. Each in row order.
        PackedTriangle *t =
            m < dp ? (j < i ? &lower_ : nullptr) : (m > dp && j < n ? &upper_ : nullptr);
        if (t == nullptr)
          continue;
        t->source.push_back(m);
        t->cols.push_back(cols[m]);
      }
      lower_.row_ptr.push_back(static_cast<Position>(lower_.cols.size()));
      upper_.row_ptr.push_back(static_cast<Position>(upper_.cols.size()));
    }
  }
  for (auto *t : {&lower_, &upper_}) {
    t->values.resize(t->source.size());
    for (std::size_t q = 0; q < t->source.size(); ++q)
      t->values[q] = factor_[static_cast<std::size_t>(t->source[q])];
  }
}

void IluPreconditioner::factor(const CsrMatrix &a, std::span<const double> diag, int nc, Kind kind,
                               std::span<const bool> active, const std::string &field) {
  if (nc < 1 || nc > 3)
    throw RunError("IluPreconditioner: 1 to 3 components");
  const auto n = static_cast<std::size_t>(a.n_rows());
  if (diag.size() < static_cast<std::size_t>(nc) * n)
    throw RunError("IluPreconditioner: diagonal too short");
  if (pattern_ != a.shared_pattern()) {
    pattern_ = a.shared_pattern();
    transpose_.clear();
    lower_ = PackedTriangle{};
    upper_ = PackedTriangle{};
  }
  field_ = field;
  kind_ = kind;
  nc_ = 0; // not usable until the factorisation has succeeded
  if (kind == Kind::dilu) {
    if (transpose_.empty())
      build_transpose(*pattern_);
    inv_diag_.resize(static_cast<std::size_t>(nc) * n);
    if (nc == 1)
      factor_dilu<1>(a, diag.data());
    else if (nc == 2)
      factor_dilu<2>(a, diag.data());
    else
      factor_dilu<3>(a, diag.data());
    nc_ = nc;
    return;
  }
  inv_diag_.resize(n);
  if (nc == 1) {
    factor_ilu0(a, diag.data());
  } else {
    // One factor for all components, on their common (or mean active) diagonal.
    const auto ncu = static_cast<std::size_t>(nc);
    std::vector<double> common(n);
    for (std::size_t i = 0; i < n; ++i) {
      const double *d = diag.data() + ncu * i;
      bool equal = true;
      for (std::size_t k = 1; k < ncu; ++k)
        equal = equal && d[k] == d[0];
      if (equal) {
        common[i] = d[0];
        continue;
      }
      double s = 0.0;
      int m = 0;
      for (std::size_t k = 0; k < ncu; ++k)
        if (active.empty() || active[k])
          s += d[k], ++m;
      common[i] = m > 0 ? s / m : d[0];
    }
    factor_ilu0(a, common.data());
  }
  nc_ = nc;
}

template <int NC>
void IluPreconditioner::apply_dilu(const CsrMatrix &a, const double *r, double *z) const {
  const CsrPattern &p = *pattern_;
  const Position *rp = p.row_ptr().data();
  const Index *cols = p.local_cols().data();
  const double *v = a.values().data();
  const double *rd = inv_diag_.data();
  const auto n = static_cast<std::ptrdiff_t>(p.n_rows());
  // (D* + L) y = r, then z = y − D*⁻¹ U z (backward), z holding y in between.
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    double s[NC];
    for (int k = 0; k < NC; ++k)
      s[k] = r[NC * i + k];
    const auto dp = p.diag_pos(static_cast<Index>(i));
    for (auto m = rp[i]; m < dp; ++m) {
      const std::ptrdiff_t j = cols[m];
      if (j >= i)
        continue;
      for (int k = 0; k < NC; ++k)
        s[k] -= v[m] * z[NC * j + k];
    }
    for (int k = 0; k < NC; ++k)
      z[NC * i + k] = s[k] * rd[NC * i + k];
  }
  for (std::ptrdiff_t i = n - 1; i >= 0; --i) {
    double s[NC] = {};
    const auto dp = p.diag_pos(static_cast<Index>(i));
    for (auto m = static_cast<Position>(dp + 1); m < rp[i + 1]; ++m) {
      const std::ptrdiff_t j = cols[m];
      if (j >= n)
        continue;
      for (int k = 0; k < NC; ++k)
        s[k] += v[m] * z[NC * j + k];
    }
    for (int k = 0; k < NC; ++k)
      z[NC * i + k] -= s[k] * rd[NC * i + k];
  }
}

template <int NC> void IluPreconditioner::apply_ilu0(const double *r, double *z) const {
  const auto n = static_cast<std::ptrdiff_t>(lower_.row_ptr.size()) - 1;
  const Position *lp = lower_.row_ptr.data();
  const Index *lc = lower_.cols.data();
  const double *lv = lower_.values.data();
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    double s[NC];
    for (int k = 0; k < NC; ++k)
      s[k] = r[NC * i + k];
    for (auto q = lp[i]; q < lp[i + 1]; ++q) {
      const std::ptrdiff_t j = lc[q];
      for (int k = 0; k < NC; ++k)
        s[k] -= lv[q] * z[NC * j + k];
    }
    for (int k = 0; k < NC; ++k)
      z[NC * i + k] = s[k];
  }
  const Position *up = upper_.row_ptr.data();
  const Index *uc = upper_.cols.data();
  const double *uv = upper_.values.data();
  const double *rd = inv_diag_.data();
  for (std::ptrdiff_t i = n - 1; i >= 0; --i) {
    double s[NC];
    for (int k = 0; k < NC; ++k)
      s[k] = z[NC * i + k];
    for (auto q = up[i]; q < up[i + 1]; ++q) {
      const std::ptrdiff_t j = uc[q];
      for (int k = 0; k < NC; ++k)
        s[k] -= uv[q] * z[NC * j + k];
    }
    for (int k = 0; k < NC; ++k)
      z[NC * i + k] = s[k] * rd[i];
  }
}

void IluPreconditioner::apply(const CsrMatrix &a, const double *r, double *z) const {
  if (nc_ == 0)
    throw RunError("IluPreconditioner::apply before a successful factor()");
  if (kind_ == Kind::dilu) {
    if (nc_ == 1)
      apply_dilu<1>(a, r, z);
    else if (nc_ == 2)
      apply_dilu<2>(a, r, z);
    else
      apply_dilu<3>(a, r, z);
  } else if (nc_ == 1) {
    apply_ilu0<1>(r, z);
  } else if (nc_ == 2) {
    apply_ilu0<2>(r, z);
  } else {
    apply_ilu0<3>(r, z);
  }
}

} // namespace vtank::linalg
