#include "kvlcc2_fixture.hpp"
#include "vtank/maneuver/sweep.hpp"
#include "vtank/maneuver/turning_circle.hpp"

#include <gtest/gtest.h>

namespace vtank::maneuver {
namespace {

TEST(Sweep, ThreadedTableEqualsSingleRuns) {
  auto ship = std::make_shared<const Ship>(testing::kvlcc2_l7());
  std::vector<SweepVariant> variants;
  for (double deg : {10.0, 20.0, 35.0}) {
    TurningCircleParams p;
    p.common.name = "t";
    p.rudder_angle = units::deg_to_rad(deg);
    p.heading_change = units::deg_to_rad(360.0);
    variants.push_back(
        {"delta_" + std::to_string(int(deg)), ship, std::make_shared<TurningCircle>(p)});
  }
  const SweepTable t2 = run_sweep(variants, {}, 2);
  const SweepTable t1 = run_sweep(variants, {}, 1);
  ASSERT_EQ(t2.rows.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(t2.rows[i], t1.rows[i]);
    EXPECT_EQ(t2.errors[i], "");
    const auto single = variants[i].maneuver->run(*ship, {});
    EXPECT_EQ(t2.rows[i][0], single.metrics[0].value);
  }
  // Smaller rudder angle, larger circle.
  EXPECT_GT(t2.rows[0][2], t2.rows[2][2]);
  EXPECT_NE(t2.csv().find("label,advance_m,advance_L"), std::string::npos);
}

} // namespace
} // namespace vtank::maneuver
