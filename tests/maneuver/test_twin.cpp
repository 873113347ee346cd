// Twin rudders and twin screws.
#include "kvlcc2_fixture.hpp"
#include "vtank/maneuver/turning_circle.hpp"

#include <gtest/gtest.h>

namespace vtank::maneuver {
namespace {

TEST(Twin, TwoHalfRuddersBehindOnePropellerEqualOneRudder) {
  const Ship single = testing::kvlcc2_l7();
  Ship twin = single;
  MmgRudderParams half = single.rudders[0].params();
  half.A_R *= 0.5;
  half.H_R *= 1.0; // same span: f_alpha given, eta = D/H_R unchanged
  twin.rudders.clear();
  for (double y : {-0.2, 0.2}) {
    half.y = y;
    twin.rudders.emplace_back(half);
  }
  TurningCircleParams p;
  p.common.name = "t";
  const auto a = TurningCircle(p).run(single, {});
  const auto b = TurningCircle(p).run(twin, {});
  EXPECT_NEAR(a.metric("tactical_diameter_m"), b.metric("tactical_diameter_m"), 1e-8);
  EXPECT_NEAR(a.metric("steady_speed_ratio"), b.metric("steady_speed_ratio"), 1e-10);
}

TEST(Twin, SymmetricTwinScrewsGiveNoYawMomentAndShareTheThrust) {
  Ship twin = testing::kvlcc2_l7();
  PropellerParams pp = twin.propellers[0].params();
  twin.propellers.clear();
  for (double y : {-0.25, 0.25}) {
    pp.y = y;
    twin.propellers.emplace_back(pp);
  }
  twin.rudders.clear();
  const ShipModel model(twin);
  const double n = model.self_propulsion_rpm(1.179);
  State y = State::Zero();
  y[iu] = 1.179;
  State dydt;
  LoadBreakdown loads;
  model.derivative(y, 0.0, n, 1.179, dydt, &loads);
  EXPECT_EQ(loads.propeller.N, 0.0);
  EXPECT_NEAR(loads.propeller.X, -loads.hull.X, 1e-9);
  // Each screw gives half the single screw's thrust at the single screw's self-propulsion rpm.
  Ship single = testing::kvlcc2_l7();
  single.rudders.clear();
  const ShipModel one(single);
  EXPECT_LT(n, one.self_propulsion_rpm(1.179));
}

} // namespace
} // namespace vtank::maneuver
