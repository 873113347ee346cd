// Consistency tests of the turning circle and zigzag on the KVLCC2 L7 model (the bar of issue 4).
#include "kvlcc2_fixture.hpp"
#include "vtank/maneuver/schedule.hpp"
#include "vtank/maneuver/turning_circle.hpp"
#include "vtank/maneuver/zigzag.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace vtank::maneuver {
namespace {

using units::deg_to_rad;

TurningCircleParams turning(const std::string &side, double heading_deg) {
  TurningCircleParams p;
  p.common.name = "turning_35_" + side;
  p.side = side;
  p.heading_change = deg_to_rad(heading_deg);
  return p;
}

TEST(Straight, ZeroRudderStaysStraightAndSteadyAtTheSelfPropulsionPoint) {
  const Ship ship = testing::kvlcc2_l7();
  const ShipModel model(ship);
  const double n = model.self_propulsion_rpm(1.179);
  EXPECT_NEAR(model.straight_surge_force(1.179, n), 0.0, 1e-9);
  ScheduleParams p;
  p.common.name = "straight";
  p.duration = 600.0; // 100 ship lengths
  const auto res = Schedule(p).run(ship, SimulationOptions{});
  const State &y = res.samples.back().y;
  EXPECT_NEAR(y[iu], 1.179, 1e-9);
  EXPECT_EQ(y[iv], 0.0);
  EXPECT_EQ(y[ir], 0.0);
  EXPECT_EQ(y[iy], 0.0);
  EXPECT_NEAR(y[ix], 1.179 * 600.0, 1e-6);
}

TEST(Turning, SteadyTurnSatisfiesRadiusEqualsSpeedOverYawRate) {
  // Long enough for the turn to be steady: the midship point runs on a circle of radius U/r.
  const auto res = TurningCircle(turning("starboard", 1440.0)).run(testing::kvlcc2_l7(), {});
  EXPECT_NEAR(res.metric("steady_turning_diameter_m"),
              2.0 * res.metric("steady_radius_from_U_over_r_m"),
              1e-6 * res.metric("steady_turning_diameter_m"));
}

TEST(Turning, PortAndStarboardAreMirrorImagesForASymmetricModel) {
  const Ship ship = testing::kvlcc2_l7();
  ASSERT_TRUE(ship.hull->is_port_starboard_symmetric());
  // The MMG rudder's gamma_R depends on the sign of beta_R (the propeller's rotation makes KVLCC2
  // asymmetric): make the rudder and wake symmetric first.
  Ship sym = ship;
  MmgRudderParams r = sym.rudders[0].params();
  r.gamma_R_pos = r.gamma_R_neg = 0.5;
  sym.rudders = {MmgRudder(r)};
  PropellerParams pp = sym.propellers[0].params();
  pp.C2_pos = pp.C2_neg = 1.3;
  sym.propellers = {Propeller(pp)};
  const auto stbd = TurningCircle(turning("starboard", 720.0)).run(sym, {});
  const auto port = TurningCircle(turning("port", 720.0)).run(sym, {});
  ASSERT_EQ(stbd.events.size(), port.events.size());
  for (std::size_t i = 0; i < stbd.events.size(); ++i) {
    const State &a = stbd.events[i].y, &b = port.events[i].y;
    EXPECT_NEAR(stbd.events[i].t, port.events[i].t, 1e-9);
    EXPECT_NEAR(a[ix], b[ix], 1e-9);
    EXPECT_NEAR(a[iy], -b[iy], 1e-9);
    EXPECT_NEAR(a[ipsi], -b[ipsi], 1e-12);
    EXPECT_NEAR(a[iv], -b[iv], 1e-12);
    EXPECT_NEAR(a[ir], -b[ir], 1e-12);
  }
  // The real KVLCC2 set is asymmetric: port and starboard differ.
  const auto real_s = TurningCircle(turning("starboard", 540.0)).run(ship, {});
  const auto real_p = TurningCircle(turning("port", 540.0)).run(ship, {});
  EXPECT_GT(std::abs(real_s.metric("tactical_diameter_L") - real_p.metric("tactical_diameter_L")),
            0.01);
}

TEST(Turning, MetricsConvergeWithTolerance) {
  // Refining rtol/atol: the two finest results differ by < 1e-4 L and 0.01 deg.
  const Ship ship = testing::kvlcc2_l7();
  std::vector<ManeuverResult> results;
  for (double tol : {1e-7, 1e-9, 1e-11}) {
    SimulationOptions opt;
    opt.rtol = opt.atol = tol;
    results.push_back(TurningCircle(turning("starboard", 720.0)).run(ship, opt));
  }
  for (const char *m :
       {"advance_L", "transfer_L", "tactical_diameter_L", "steady_turning_diameter_L"}) {
    const double fine = results[2].metric(m), mid = results[1].metric(m);
    EXPECT_LT(std::abs(fine - mid), 1e-4) << m;
    // and the error decreases under refinement
    EXPECT_LE(std::abs(fine - mid), std::abs(fine - results[0].metric(m)) + 1e-12) << m;
  }
  EXPECT_LT(std::abs(results[2].metric("steady_drift_angle_deg") -
                     results[1].metric("steady_drift_angle_deg")),
            0.01);
}

ZigzagParams zigzag(double a_deg, const std::string &side) {
  ZigzagParams p;
  p.common.name = "zz";
  p.rudder_angle = deg_to_rad(a_deg);
  p.side = side;
  return p;
}

TEST(Zigzag, RudderIsReversedExactlyAtTheHeadingCrossing) {
  SimulationOptions opt;
  const auto res = Zigzag(zigzag(10.0, "starboard")).run(testing::kvlcc2_l7(), opt);
  int sign = 1, n_exec = 0;
  for (const auto &e : res.events) {
    if (e.name.rfind("execute_", 0) != 0 || e.name == "execute_1") {
      continue;
    }
    ++n_exec;
    EXPECT_NEAR(e.y[ipsi], sign * deg_to_rad(10.0), 1e-9) << e.name;
    sign = -sign;
  }
  EXPECT_EQ(n_exec, 4);
  // The commanded rudder in the time series switches at the execute time and not before.
  const EventRecord *second = nullptr;
  for (const auto &e : res.events) {
    if (e.name == "execute_2") {
      second = &e;
    }
  }
  ASSERT_NE(second, nullptr);
  for (const auto &s : res.samples) {
    if (s.t < second->t - 1e-12) {
      EXPECT_DOUBLE_EQ(s.delta_cmd, deg_to_rad(10.0));
    } else if (s.t > second->t + 1e-12 && s.t < second->t + 5.0) {
      EXPECT_DOUBLE_EQ(s.delta_cmd, -deg_to_rad(10.0));
    }
  }
}

TEST(Zigzag, OvershootsConvergeWithTolerance) {
  std::vector<ManeuverResult> r;
  for (double tol : {1e-7, 1e-9, 1e-11}) {
    SimulationOptions opt;
    opt.rtol = opt.atol = tol;
    opt.timeseries = false;
    r.push_back(Zigzag(zigzag(10.0, "port")).run(testing::kvlcc2_l7(), opt));
  }
  for (const char *m : {"first_overshoot_deg", "second_overshoot_deg"}) {
    EXPECT_LT(std::abs(r[2].metric(m) - r[1].metric(m)), 0.01) << m;
  }
  EXPECT_LT(
      std::abs(r[2].metric("max_lateral_deviation_L") - r[1].metric("max_lateral_deviation_L")),
      1e-4);
}

TEST(Zigzag, ImoLimitsUseFullScaleLengthOverSpeed) {
  const auto res = Zigzag(zigzag(10.0, "starboard")).run(testing::kvlcc2_l7(), {});
  // L/V = 7/1.179 s at model scale = 40.1 s at full scale: limits 20 and 40 deg.
  EXPECT_NEAR(res.metric("full_scale_L_over_V_s"), 7.0 / 1.179 * std::sqrt(320.0 / 7.0), 1e-9);
  ASSERT_EQ(res.imo.size(), 2u);
  EXPECT_EQ(res.imo[0].limit, 20.0);
  EXPECT_EQ(res.imo[1].limit, 40.0);
}

} // namespace
} // namespace vtank::maneuver

namespace vtank::maneuver {
namespace {

TEST(SteeringGear, DeadTimeShiftsTheWholeManeuverInTimeAndAlongTheCourse) {
  // From a steady straight approach a dead time d only delays the maneuver: every event is d
  // later and U0·d further along the original course.
  Ship ship = testing::kvlcc2_l7();
  const auto base = TurningCircle(turning("port", 360.0)).run(ship, {});
  ship.steering.delay = 1.5;
  const auto late = TurningCircle(turning("port", 360.0)).run(ship, {});
  ASSERT_EQ(base.events.size(), late.events.size());
  for (std::size_t i = 1; i < base.events.size(); ++i) {
    EXPECT_NEAR(late.events[i].t, base.events[i].t + 1.5, 1e-7) << base.events[i].name;
    EXPECT_NEAR(late.events[i].y[ix], base.events[i].y[ix] + 1.179 * 1.5, 1e-6);
    EXPECT_NEAR(late.events[i].y[iy], base.events[i].y[iy], 1e-6);
  }
}

} // namespace
} // namespace vtank::maneuver
