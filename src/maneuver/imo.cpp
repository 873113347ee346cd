#include "vtank/maneuver/imo.hpp"

#include <cmath>

namespace vtank::maneuver::imo {

double zz10_first_overshoot_limit_deg(double L_over_V) {
  if (L_over_V < 10.0) {
    return 10.0;
  }
  if (L_over_V >= 30.0) {
    return 20.0;
  }
  return 5.0 + 0.5 * L_over_V;
}

double zz10_second_overshoot_limit_deg(double L_over_V) {
  if (L_over_V < 10.0) {
    return 25.0;
  }
  if (L_over_V >= 30.0) {
    return 40.0;
  }
  return 17.5 + 0.75 * L_over_V;
}

double full_scale_L_over_V(double L, double V, double scale) { return L / V * std::sqrt(scale); }

ImoCheck at_most(std::string criterion, double value, double limit, std::string unit) {
  return {std::move(criterion), value, limit, std::move(unit), value <= limit};
}

} // namespace vtank::maneuver::imo
