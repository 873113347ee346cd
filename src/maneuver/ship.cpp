#include "vtank/maneuver/ship.hpp"

#include "vtank/core/error.hpp"

#include <string>

namespace vtank::maneuver {
namespace {
void require_positive(double value, const char *key) {
  if (!(value > 0.0)) {
    throw InputError(std::string("ship: ") + key + " must be positive");
  }
}
} // namespace

void Particulars::validate() const {
  require_positive(L, "L");
  require_positive(B, "B");
  require_positive(d, "d");
  require_positive(displacement, "displacement");
  require_positive(rho, "rho");
  require_positive(nu, "nu");
  require_positive(k_zz, "k_zz");
  if (citation.empty()) {
    throw InputError("ship: citation is required (where the data come from)");
  }
  if (roll) {
    require_positive(roll->GM, "roll.GM");
    require_positive(roll->k_xx, "roll.k_xx");
  }
}

void Ship::validate() const {
  particulars.validate();
  if (!hull) {
    throw InputError("ship: a hull model is required");
  }
  if (propellers.empty() || propellers.size() > 4) {
    throw InputError("ship: between 1 and 4 propellers are supported");
  }
  for (const auto &rudder : rudders) {
    const int k = rudder.params().propeller;
    if (k < 0 || k >= static_cast<int>(propellers.size())) {
      throw InputError("ship: rudder refers to propeller " + std::to_string(k) + " but only " +
                       std::to_string(propellers.size()) + " exist");
    }
  }
  if (!(steering.rate > 0.0) || !(steering.max_angle > 0.0) || steering.delay < 0.0) {
    throw InputError("ship: steering gear needs rate > 0, max_angle > 0, delay >= 0");
  }
  if (engine.mode == Engine::Mode::constant && !(engine.n > 0.0)) {
    throw InputError("ship: engine in constant mode needs rpm > 0");
  }
}

} // namespace vtank::maneuver
