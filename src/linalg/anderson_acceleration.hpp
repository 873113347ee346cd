#pragma once
/// Anderson acceleration of a fixed-point iteration x ← G(x) (Anderson 1965; Walker & Ni 2011,
/// "Anderson acceleration for fixed-point iterations", SIAM J. Numer. Anal. 49, "type II"):
///
///   f_k = G(x_k) − x_k,
///   γ_k = argmin_γ ‖f_k − ΔF_k γ‖_W,   ΔF_k = [f_{i+1} − f_i],  ΔX_k = [x_{i+1} − x_i]
///                                       (i = k − m_k … k − 1, m_k ≤ depth),
///   x_{k+1} = x_k + β f_k − (ΔX_k + β ΔF_k) γ_k.
///
/// Equivalently x_{k+1} = Σ_i α_i (x_i + β f_i) with Σ_i α_i = 1, so every linear constraint
/// that all G(x_i) and x_i satisfy (e.g. zero divergence of a face flux) holds for x_{k+1}.
/// With depth 0 (or β alone) it is the damped iteration x_{k+1} = x_k + β f_k.
///
/// The norm is ‖v‖²_W = Σ_j w_j v_j² over the entries of this rank, summed over the ranks of the
/// communicator; γ comes from the normal equations (ΔFᵀWΔF) γ = ΔFᵀW f_k, solved by a
/// rank-revealing decomposition that drops directions below a relative threshold (columns that
/// are nearly dependent, as when the iteration stagnates, do not blow γ up). Safeguard: when
/// ‖f_k‖_W > restart_growth · ‖f_{k−1}‖_W the history is dropped and x_{k+1} is the plain damped
/// step (a growing residual means the columns no longer describe the map near x_k; nonlinear
/// iterations with inexact inner solves, such as SIMPLE, otherwise wander).
#include "vtank/par/communicator.hpp"

#include <cstddef>
#include <span>
#include <vector>

namespace vtank::linalg {

class AndersonAcceleration {
public:
  /// depth m ≥ 0 (columns kept), damping β in (0, 1], restart_growth ≥ 0 (0: never restart).
  AndersonAcceleration(int depth, double damping, double restart_growth, par::Communicator comm);

  /// x: x_k on entry (the iterate G was applied to), x_{k+1} on return; g = G(x_k); w: the
  /// weights of the norm, one per entry (≥ 0). All three have the same size on every call
  /// (a RunError otherwise); collective over the communicator.
  void mix(std::span<double> x, std::span<const double> g, std::span<const double> w);

  [[nodiscard]] int depth() const { return depth_; }
  /// Columns used by the last mix (0 on the first call and after a safeguard restart).
  [[nodiscard]] int columns_used() const { return used_; }
  /// Restarts by the safeguard so far.
  [[nodiscard]] int restarts() const { return restarts_; }

private:
  int depth_;
  double damping_;
  double restart_growth_;
  par::Communicator comm_;
  std::size_t n_ = 0;
  bool have_previous_ = false;
  std::vector<double> x_prev_, f_prev_;
  /// Ring of columns ΔX, ΔF (column c at [c n, (c + 1) n)); columns_ of them valid, the newest
  /// at newest_.
  std::vector<double> dx_, df_;
  int columns_ = 0, newest_ = -1, used_ = 0, restarts_ = 0;
  /// Gram matrix ΔFᵀWΔF of the ring (depth × depth, row-major by ring slot).
  std::vector<double> gram_;
  double last_norm_ = 0.0; ///< ‖f‖_W of the last mix
};

} // namespace vtank::linalg
