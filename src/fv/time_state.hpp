#pragma once
/// Time level bookkeeping for the ddt schemes: time, step sizes, scheme, and the old cell
/// volumes of moving meshes (space conservation law, Demirdžić & Perić 1988).
#include "vtank/core/types.hpp"

#include <span>
#include <string>
#include <vector>

namespace vtank::fv {

/// Time-derivative scheme: "euler" (implicit Euler), "bdf2" (three time levels, variable step;
/// Euler on the first step), "crank_nicolson" (ψ = 1, via the stored old derivative; static
/// meshes only), "steady" (no time term).
class TimeState {
public:
  TimeState(double start_time, double dt, std::string scheme = "euler");

  [[nodiscard]] double time() const { return time_; }
  [[nodiscard]] double dt() const { return dt_; }
  [[nodiscard]] double dt_old() const { return dt_old_; }
  /// Δt of the last finished step (0 before the first) [s]: the next step's dt_old.
  [[nodiscard]] double last_dt() const { return last_dt_; }
  [[nodiscard]] int step() const { return step_; }
  [[nodiscard]] const std::string &scheme() const { return scheme_; }
  [[nodiscard]] static const std::vector<std::string> &scheme_names();

  void set_dt(double dt);
  /// Checkpoint/restart: the state after `step` finished steps ending at `time` [s], the last
  /// of length `last_dt` after one of `dt_old`, the next one of `dt` [s] (bit-for-bit the
  /// values time(), step(), last_dt(), dt_old(), dt() returned when it was saved).
  void restore(double time, int step, double dt, double last_dt, double dt_old);
  /// Starts the next step: dt_old ← dt of the finished step, time += dt, step += 1. Fields must
  /// store_old_time() at the same moment.
  void advance();

  /// BDF-type coefficients of d/dt: (c0 X^n + c1 X^{n−1} + c2 X^{n−2}) [1/s] for this step.
  struct Coefficients {
    double c0, c1, c2;
  };
  [[nodiscard]] Coefficients coefficients() const;

  /// Moving meshes: cell volumes at the two previous levels (V^{n−1}, V^{n−2}) [m³]; empty on a
  /// static mesh. store_volumes(V) is called with the current volumes before the mesh moves.
  void store_volumes(std::span<const double> volumes_before_motion);
  [[nodiscard]] const std::vector<double> &volumes_old() const { return v_old_; }
  [[nodiscard]] const std::vector<double> &volumes_old_old() const { return v_old_old_; }
  [[nodiscard]] bool is_moving() const { return !v_old_.empty(); }

  /// Face volume flux of the moving mesh V̇_j [m³/s] consistent with the scheme, from the volumes
  /// swept by each face over this step (δV^n) and the previous one (δV^{n−1}):
  /// Euler δV^n/Δt; BDF2 c0 δV^n − c2 δV^{n−1} (= (3δV^n − δV^{n−1})/(2Δt) for a constant step).
  /// With V^n = V^{n−1} + Σ_j δV_j^n per cell, ddt(V) = Σ_j V̇_j holds exactly (discrete SCL).
  [[nodiscard]] std::vector<double> mesh_flux(std::span<const double> swept_now,
                                              std::span<const double> swept_old) const;

private:
  double time_, dt_, dt_old_, last_dt_ = 0.0;
  int step_ = 0;
  std::string scheme_;
  std::vector<double> v_old_, v_old_old_;
};

} // namespace vtank::fv
