#include "kvlcc2_fixture.hpp"
#include "vtank/core/config/document.hpp"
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
    variants.push_back({"delta_" + std::to_string(int(deg)), ship,
                        std::make_shared<TurningCircle>(p), std::nullopt});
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

namespace vtank::maneuver {
namespace {

TEST(Sweep, GridOfCaseOverrides) {
  const auto grid = sweep_grid({{"maneuvers[0].rudder_angle_deg", {"10", "20", "35"}},
                                {"ship.approach_speed", {"1.0", "1.179"}}});
  ASSERT_EQ(grid.size(), 6u);
  EXPECT_EQ(grid[1][1], "ship.approach_speed=1.179");
  const auto doc = config::Document::parse_file(std::string(VTANK_SOURCE_DIR) +
                                                "/examples/01_kvlcc2_turning/case.toml");
  // ship.* overrides need an inline ship: the example uses ship_file, so sweep the maneuver only.
  const auto table =
      run_case_sweep(doc, sweep_grid({{"maneuvers[0].rudder_angle_deg", {"10", "35"}}}), 2);
  ASSERT_EQ(table.rows.size(), 4u); // 2 variants x 2 maneuvers
  EXPECT_EQ(table.labels[0], "maneuvers[0].rudder_angle_deg=10:turning_35_starboard");
  EXPECT_EQ(table.errors[0], "");
  // The starboard turn with 10 deg has a larger tactical diameter than with 35 deg.
  std::size_t col = 0;
  while (table.columns[col] != "tactical_diameter_L") {
    ++col;
  }
  EXPECT_GT(table.rows[0][col], table.rows[2][col]);
  EXPECT_EQ(table.rows[1][col], table.rows[3][col]); // the port turn is not swept
}

} // namespace
} // namespace vtank::maneuver
