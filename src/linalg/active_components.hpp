#pragma once
/// The solved components of a three-component system, gathered into consecutive values per row
/// and scattered back (internal; BicgstabSolver and SmoothSolver::solve_components: a 2-D
/// momentum equation iterates two components, not three).
#include <array>
#include <cstddef>
#include <span>

namespace vtank::linalg::detail {

struct ActiveComponents {
  std::array<std::size_t, 3> comp{}; ///< component k of gathered position j: comp[j]
  std::size_t nc = 0;                ///< how many are active

  explicit ActiveComponents(const std::array<bool, 3> &active) {
    for (std::size_t k = 0; k < 3; ++k)
      if (active[k])
        comp[nc++] = k;
  }

  /// to[nc i + j] = from[3 i + comp[j]] for rows i < rows.
  void gather(std::span<const double> from, std::span<double> to, std::size_t rows) const {
    for (std::size_t i = 0; i < rows; ++i)
      for (std::size_t j = 0; j < nc; ++j)
        to[nc * i + j] = from[3 * i + comp[j]];
  }

  /// to[3 i + comp[j]] = from[nc i + j] for rows i < rows; the other components are left alone.
  void scatter(std::span<const double> from, std::span<double> to, std::size_t rows) const {
    for (std::size_t i = 0; i < rows; ++i)
      for (std::size_t j = 0; j < nc; ++j)
        to[3 * i + comp[j]] = from[nc * i + j];
  }
};

} // namespace vtank::linalg::detail
