#include "vtank/core/units.hpp"

#include <gtest/gtest.h>

namespace vtank {

TEST(Units, DegreesAndKnotsConvertToSi) {
  EXPECT_DOUBLE_EQ(units::deg_to_rad(180.0), units::pi);
  EXPECT_DOUBLE_EQ(units::knots_to_mps(1.0), 1852.0 / 3600.0);
  EXPECT_DOUBLE_EQ(units::mps_to_knots(units::knots_to_mps(15.5)), 15.5);
}

} // namespace vtank
