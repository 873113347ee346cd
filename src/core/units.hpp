#pragma once
/// Unit conversions. Used only at the input/output boundary: everything inside vtank is SI.
#include <numbers>

namespace vtank::units {

inline constexpr double pi = std::numbers::pi;
inline constexpr double deg = pi / 180.0;       ///< one degree in radians
inline constexpr double knot = 1852.0 / 3600.0; ///< one knot in m/s
inline constexpr double g0 = 9.80665;           ///< standard gravity, m/s^2

constexpr double deg_to_rad(double angle_deg) { return angle_deg * deg; }
constexpr double rad_to_deg(double angle_rad) { return angle_rad / deg; }
constexpr double knots_to_mps(double speed_kn) { return speed_kn * knot; }
constexpr double mps_to_knots(double speed_mps) { return speed_mps / knot; }

} // namespace vtank::units
