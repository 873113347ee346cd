#pragma once
/// Hull force models: the interface and the motion state they see (MMG axes, midship origin).
#include "vtank/maneuver/particulars.hpp"

namespace vtank::maneuver {

/// Body-fixed motion at the midship point: u, v_m (m/s), r (rad/s), roll angle φ (rad) and rate p.
struct Motion {
  double u = 0.0, v = 0.0, r = 0.0, phi = 0.0, p = 0.0;
};

/// Forces (N) and moments (N m) about midship, body axes; K is the roll moment (4-DOF only).
struct Loads {
  double X = 0.0, Y = 0.0, N = 0.0, K = 0.0;
  Loads &operator+=(const Loads &o) {
    X += o.X, Y += o.Y, N += o.N, K += o.K;
    return *this;
  }
};

/// Hydrodynamic hull forces without rudder and propeller (MMG "H" term).
class HullModel {
public:
  virtual ~HullModel() = default;
  /// Loads at `motion` for `ship`; U0 (m/s) is the approach speed, used by models whose
  /// non-dimensional speeds refer to it.
  [[nodiscard]] virtual Loads loads(const Motion &motion, const Particulars &ship,
                                    double U0) const = 0;
  /// True when X is even and Y, N, K are odd in (v, r, φ, p): mirror-image port/starboard turns.
  [[nodiscard]] virtual bool is_port_starboard_symmetric() const = 0;
};

} // namespace vtank::maneuver
