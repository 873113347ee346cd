// Propeller, polynomial hull, actuator, IMO limits, scaling and spiral consistency.
#include "kvlcc2_fixture.hpp"
#include "vtank/maneuver/actuator.hpp"
#include "vtank/maneuver/imo.hpp"
#include "vtank/maneuver/polynomial_hull.hpp"
#include "vtank/maneuver/ship_schema.hpp"
#include "vtank/maneuver/spiral.hpp"
#include "vtank/maneuver/turning_circle.hpp"
#include "vtank/maneuver/wageningen_b.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>

namespace vtank::maneuver {
namespace {

const std::string source_dir = VTANK_SOURCE_DIR;

std::vector<std::vector<std::string>> read_csv(const std::string &path) {
  std::ifstream in(path);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') {
      continue;
    }
    if (header) {
      header = false;
      continue;
    }
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) {
      cells.push_back(c);
    }
    rows.push_back(cells);
  }
  return rows;
}

TEST(WageningenB, ReproducesTheCheckValues) {
  const auto rows =
      read_csv(source_dir + "/data/propeller/wageningen_bseries_check_values_computed.csv");
  ASSERT_EQ(rows.size(), 21u);
  for (const auto &r : rows) {
    WageningenBParams p;
    p.Z = std::stoi(r[0]), p.AE_A0 = std::stod(r[1]), p.P_D = std::stod(r[2]);
    p.reynolds_correction = false;
    const WageningenB b(p);
    const double J = std::stod(r[3]);
    EXPECT_NEAR(b.kt(J, 2e6), std::stod(r[4]), 1e-6)
        << r[0] << " " << r[1] << " " << r[2] << " " << J;
    EXPECT_NEAR(b.kq(J, 2e6), std::stod(r[5]), 1e-6);
  }
}

TEST(WageningenB, EmbeddedTablesEqualTheDataFiles) {
  const auto kt = read_csv(source_dir + "/data/propeller/wageningen_bseries_kt_coefficients.csv");
  ASSERT_EQ(kt.size(), bseries::kt_terms.size());
  for (std::size_t i = 0; i < kt.size(); ++i) {
    EXPECT_EQ(bseries::kt_terms[i].C, std::stod(kt[i][1]));
    EXPECT_EQ(bseries::kt_terms[i].s_J, std::stoi(kt[i][2]));
  }
  const auto re =
      read_csv(source_dir + "/data/propeller/wageningen_bseries_reynolds_correction.csv");
  ASSERT_EQ(re.size(), bseries::dkt_terms.size() + bseries::dkq_terms.size());
  EXPECT_EQ(bseries::dkt_terms[6].C, std::stod(re[6][1]));
  EXPECT_EQ(bseries::dkt_terms[6].p_L, 2);
}

TEST(WageningenB, ReynoldsCorrectionOnlyAboveTwoMillion) {
  WageningenBParams p;
  const WageningenB b(p);
  p.reynolds_correction = false;
  const WageningenB plain(p);
  EXPECT_EQ(b.kt(0.5, 1e6), plain.kt(0.5, 1e6));
  // At ship Reynolds numbers the correction is small but not zero (|dKT| ~ 1e-3).
  const double d = b.kt(0.5, 5e8) - plain.kt(0.5, 5e8);
  EXPECT_GT(std::abs(d), 1e-5);
  EXPECT_LT(std::abs(d), 2e-2);
  EXPECT_THROW(WageningenB(WageningenBParams{8, 1.0, 0.55, true}), InputError);
}

TEST(PolynomialHull, WithMmgTermsEqualsTheMmgHull) {
  const Ship ship = testing::kvlcc2_l7();
  const MmgHullParams h = testing::kvlcc2_hull();
  PolynomialHullParams p;
  p.X = {{-h.R0}, {h.X_vv, 0, 2, 0}, {h.X_vr, 0, 1, 1}, {h.X_rr, 0, 0, 2}, {h.X_vvvv, 0, 4, 0}};
  p.Y = {{h.Y_v, 0, 1},      {h.Y_r, 0, 0, 1},   {h.Y_vvv, 0, 3},
         {h.Y_vvr, 0, 2, 1}, {h.Y_vrr, 0, 1, 2}, {h.Y_rrr, 0, 0, 3}};
  p.N = {{h.N_v, 0, 1},      {h.N_r, 0, 0, 1},   {h.N_vvv, 0, 3},
         {h.N_vvr, 0, 2, 1}, {h.N_vrr, 0, 1, 2}, {h.N_rrr, 0, 0, 3}};
  const PolynomialHull poly(p);
  EXPECT_TRUE(poly.is_port_starboard_symmetric());
  const Motion m{0.9, -0.11, 0.045, 0.0, 0.0};
  const Loads a = poly.loads(m, ship.particulars, 1.179);
  const Loads b = ship.hull->loads(m, ship.particulars, 1.179);
  EXPECT_NEAR(a.X, b.X, 1e-12 * std::abs(b.X));
  EXPECT_NEAR(a.Y, b.Y, 1e-12 * std::abs(b.Y));
  EXPECT_NEAR(a.N, b.N, 1e-12 * std::abs(b.N));
  // v'|v'| is odd in v (symmetric model); |v'| alone is even and breaks the symmetry in Y.
  PolynomialHullParams q;
  PolynomialTerm t{1.0, 0, 2, 0, 0};
  t.abs_v = true;
  q.Y = {t};
  EXPECT_TRUE(PolynomialHull(q).is_port_starboard_symmetric());
  const double qd = 0.5 * 1000 * 7.0 * 0.46 * 1.25; // U^2 = 1^2 + 0.5^2
  EXPECT_NEAR(PolynomialHull(q).loads({1.0, -0.5, 0, 0, 0}, ship.particulars, 1.0).Y,
              -0.5 * 0.5 / 1.25 * qd, 1e-9);
  q.Y[0].v = 1;
  EXPECT_FALSE(PolynomialHull(q).is_port_starboard_symmetric());
  EXPECT_NEAR(PolynomialHull(q).loads({1.0, -0.5, 0, 0, 0}, ship.particulars, 1.0).Y,
              0.5 / std::sqrt(1.25) * qd, 1e-9);
}

TEST(Actuator, RateLimitDelayAndKinks) {
  Actuator a(0.0, 2.0, 0.5, 35.0);
  a.order(1.0, 10.0); // starts at 1.5, arrives at 6.5
  EXPECT_EQ(a.value(1.2), 0.0);
  EXPECT_NEAR(a.value(2.5), 2.0, 1e-15);
  EXPECT_EQ(a.next_kink(0.0), 1.5);
  EXPECT_EQ(a.next_kink(2.0), 6.5);
  a.order(3.0, -100.0); // clamped to -35; acts at 3.5 from 4.0
  EXPECT_NEAR(a.value(3.5), 4.0, 1e-15);
  EXPECT_NEAR(a.value(4.5), 2.0, 1e-15);
  EXPECT_EQ(a.next_kink(3.6), 3.5 + 39.0 / 2.0);
  EXPECT_EQ(a.commanded(), -35.0);
  EXPECT_EQ(a.value(100.0), -35.0);
}

TEST(Imo, LimitsAgreeWithTheCriteriaFile) {
  const auto j = nlohmann::json::parse(
      std::ifstream(source_dir + "/data/maneuvering/imo_msc137_76_criteria.json"));
  const auto &c = j["criteria"];
  EXPECT_EQ(c["advance_max_L"].get<double>(), imo::advance_max_L);
  EXPECT_EQ(c["tactical_diameter_max_L"].get<double>(), imo::tactical_diameter_max_L);
  EXPECT_EQ(c["zz20_first_overshoot_max_deg"].get<double>(), imo::zz20_first_overshoot_max_deg);
  EXPECT_EQ(c["stopping_track_reach_max_L"].get<double>(), imo::stopping_track_reach_max_L);
  EXPECT_EQ(imo::zz10_first_overshoot_limit_deg(9.99), 10.0);
  EXPECT_EQ(imo::zz10_first_overshoot_limit_deg(20.0), 15.0);
  EXPECT_EQ(imo::zz10_first_overshoot_limit_deg(30.0), 20.0);
  EXPECT_EQ(imo::zz10_second_overshoot_limit_deg(20.0), 32.5);
  EXPECT_EQ(imo::zz10_second_overshoot_limit_deg(40.1), 40.0);
}

TEST(Scaling, FroudeScalingKeepsNonDimensionalManeuversUpToFriction) {
  const Ship model = testing::kvlcc2_l7();
  Ship with_S = model;
  with_S.particulars.wetted_surface = 13.013;
  // Same water and no friction change (scale to itself): identical ship.
  const Ship same = froude_scale(with_S, with_S.particulars.scale, 1000.0, 1.139e-6);
  EXPECT_NEAR(same.particulars.L, 7.0, 1e-12);
  const Ship full = froude_scale(with_S, 1.0, 1025.0, 1.188e-6);
  EXPECT_NEAR(full.particulars.L, 320.0, 1e-9);
  EXPECT_NEAR(full.approach_speed, 1.179 * std::sqrt(320.0 / 7.0), 1e-9);
  const auto &h = dynamic_cast<const MmgHull &>(*full.hull).params();
  const double Re_m = 1.179 * 7.0 / 1.139e-6, Re_s = full.approach_speed * 320.0 / 1.188e-6;
  const double expected =
      0.022 + (ittc57_friction(Re_s) - ittc57_friction(Re_m)) * 13.013 / (7 * 0.46);
  EXPECT_NEAR(h.R0, expected, 1e-12);
  EXPECT_LT(h.R0, 0.022); // thinner boundary layer at full scale
  // With the friction change removed, Froude scaling leaves the non-dimensional turn unchanged.
  Ship full_nofric = full;
  auto hp = h;
  hp.R0 = 0.022;
  full_nofric.hull = std::make_shared<MmgHull>(hp);
  TurningCircleParams p;
  p.common.name = "t";
  const auto a = TurningCircle(p).run(model, {});
  SimulationOptions fine;
  const auto b = TurningCircle(p).run(full_nofric, fine);
  EXPECT_NEAR(a.metric("tactical_diameter_L"), b.metric("tactical_diameter_L"), 1e-6);
  EXPECT_NEAR(a.metric("time_to_90_s") * std::sqrt(320.0 / 7.0), b.metric("time_to_90_s"), 1e-4);
}

TEST(Spiral, DirectSpiralSteadyPointsLieOnTheReverseSpiralCurve) {
  const Ship ship = testing::kvlcc2_l7();
  SpiralParams p;
  p.common.name = "spiral";
  p.rudder_angles = {units::deg_to_rad(20.0), units::deg_to_rad(10.0), units::deg_to_rad(-15.0)};
  p.hold_time = 150.0 * 7.0 / 1.179; // long holds: the slow speed mode has to settle
  SimulationOptions opt;
  opt.timeseries = false;
  const auto direct = Spiral(p).run(ship, opt);
  const Approach ap = make_approach(ship, p.common);
  for (const auto &row : direct.table_rows) {
    ASSERT_EQ(row[5], 1.0) << "not steady at " << row[0];
    const SteadyTurn s =
        solve_steady_turn(ap.model, row[1], ap.n0, ap.U0, {units::deg_to_rad(row[0]), row[3], 0.0});
    EXPECT_NEAR(units::rad_to_deg(s.delta), row[0], 1e-3) << row[0];
    EXPECT_NEAR(std::hypot(s.u, s.v), row[3], 1e-5) << row[0];
  }
}

} // namespace
} // namespace vtank::maneuver
