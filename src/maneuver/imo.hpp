#pragma once
/// IMO MSC.137(76) "Standards for ship manoeuvrability" (2002), Annex 5.3, and the explanatory
/// notes MSC/Circ.1053. Limits are also stored in data/maneuvering/imo_msc137_76_criteria.json
/// (a test checks that both agree).
#include "vtank/maneuver/maneuver.hpp"

namespace vtank::maneuver::imo {

inline constexpr double advance_max_L = 4.5;                 ///< 5.3.1, turning ability
inline constexpr double tactical_diameter_max_L = 5.0;       ///< 5.3.1
inline constexpr double initial_turning_max_L = 2.5;         ///< 5.3.2, with 10° rudder
inline constexpr double stopping_track_reach_max_L = 15.0;   ///< 5.3.4
inline constexpr double zz20_first_overshoot_max_deg = 25.0; ///< 5.3.3.3

/// 10°/10° first overshoot limit (deg) for L/V in s: 10 (< 10 s), 5 + L/(2V), 20 (≥ 30 s).
double zz10_first_overshoot_limit_deg(double L_over_V);
/// 10°/10° second overshoot limit (deg): 25 (< 10 s), 17.5 + 0.75 L/V, 40 (≥ 30 s).
double zz10_second_overshoot_limit_deg(double L_over_V);

/// Full-scale L/V (s) of a ship definition at scale λ: (L/V)·√λ (Froude similarity).
double full_scale_L_over_V(double L, double V, double scale);

/// A check "value ≤ limit".
ImoCheck at_most(std::string criterion, double value, double limit, std::string unit);

} // namespace vtank::maneuver::imo
