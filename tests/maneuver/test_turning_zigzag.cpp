// Consistency tests of the turning circle and zigzag on the KVLCC2 L7 model.
#include "kvlcc2_fixture.hpp"
#include "vtank/maneuver/turning_circle.hpp"
#include "vtank/maneuver/zigzag.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace vtank::maneuver {
namespace {

using units::deg_to_rad;

TurningCircleParams turning(const std::string &side, double heading_deg = 720.0) {
  TurningCircleParams p;
  p.common.name = "turning_35_" + side;
  p.side = side;
  p.heading_change = deg_to_rad(heading_deg);
  return p;
}

TEST(Turning, Kvlcc2StarboardMetricsAreSelfConsistent) {
  SimulationOptions opt;
  const auto res = TurningCircle(turning("starboard")).run(testing::kvlcc2_l7(), opt);
  for (const auto &m : res.metrics) {
    std::printf("  %-32s %.6g\n", m.name.c_str(), m.value);
  }
  std::printf("  steps %ld\n", res.n_steps);
  // Steady turning: the circle's diameter equals 2U/r at the end.
  EXPECT_NEAR(res.metric("steady_turning_diameter_m"),
              2.0 * res.metric("steady_radius_from_U_over_r_m"),
              1e-4 * res.metric("steady_turning_diameter_m"));
}

TEST(Zigzag, Kvlcc2TenTen) {
  ZigzagParams p;
  p.common.name = "zz";
  SimulationOptions opt;
  const auto res = Zigzag(p).run(testing::kvlcc2_l7(), opt);
  for (const auto &m : res.metrics) {
    std::printf("  %-32s %.6g\n", m.name.c_str(), m.value);
  }
  for (const auto &c : res.imo) {
    std::printf("  %s %.4g <= %.4g %d\n", c.criterion.c_str(), c.value, c.limit, c.pass);
  }
}

} // namespace
} // namespace vtank::maneuver
