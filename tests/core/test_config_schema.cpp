// The case-file grammar: parsing into structs, defaults, unit conversion at the boundary, and the
// exact error messages for every kind of bad input.
#include "vtank/core/config/schema.hpp"
#include "vtank/core/registry.hpp"
#include "vtank/core/units.hpp"

#include <gtest/gtest.h>

#include <sstream>

namespace vtank::config {
namespace {

struct Propeller {
  double diameter = 0;
  int blades = 0;
};

struct Ship {
  std::string name;
  double length = 0;
  double speed = 0;
  double rudder_angle = 0;
  std::optional<double> f_alpha;
  bool twin = false;
  std::vector<double> k;
  Propeller propeller;
};

Schema<Propeller> propeller_schema() {
  Schema<Propeller> s("propeller", "Propeller particulars");
  s.number("D_m", &Propeller::diameter).unit("m").positive().doc("Propeller diameter");
  s.integer("blades", &Propeller::blades).range(2, 7).defaults(4).doc("Number of blades");
  return s;
}

Schema<Ship> ship_schema() {
  Schema<Ship> s("ship", "Ship particulars");
  s.text("name", &Ship::name).doc("Ship name");
  s.number("L_m", &Ship::length).unit("m").positive().doc("Length between perpendiculars");
  s.number("speed_kn", &Ship::speed).unit("kn").non_negative().defaults(15.5).doc("Speed");
  s.number("rudder_angle_deg", &Ship::rudder_angle).unit("deg").range(-45, 45).defaults(35.0);
  s.number("f_alpha", &Ship::f_alpha).positive().doc("Rudder normal-force slope");
  s.boolean("twin_screw", &Ship::twin).defaults(false);
  s.numbers("k", &Ship::k).size(3).defaults(std::vector<double>{0.2931, -0.2753, -0.1385});
  s.table("propeller", &Ship::propeller, propeller_schema());
  return s;
}

struct Root {
  int format_version = 0;
  Ship ship;
};

Schema<Root> root_schema() {
  Schema<Root> s("case", "A test case");
  s.integer("format_version", &Root::format_version).range(1, 1).doc("Case-file format");
  s.table("ship", &Root::ship, ship_schema());
  return s;
}

std::string error_of(const std::string &text) {
  try {
    root_schema().parse(Document::parse_string(text, "case.toml").root());
  } catch (const InputError &error) {
    return error.what();
  }
  return "no error";
}

const char *const valid = R"(format_version = 1
[ship]
name = "KVLCC2"
L_m = 7.0
speed_kn = 2.29
f_alpha = 2.747
[ship.propeller]
D_m = 0.216
)";

TEST(ConfigSchema, ParsesValuesConvertsUnitsAndFillsDefaults) {
  const Root root = root_schema().parse(Document::parse_string(valid, "case.toml").root());
  EXPECT_EQ(root.ship.name, "KVLCC2");
  EXPECT_DOUBLE_EQ(root.ship.length, 7.0);
  EXPECT_DOUBLE_EQ(root.ship.speed, 2.29 * units::knot);
  EXPECT_DOUBLE_EQ(root.ship.rudder_angle, 35.0 * units::deg);
  ASSERT_TRUE(root.ship.f_alpha.has_value());
  EXPECT_DOUBLE_EQ(*root.ship.f_alpha, 2.747);
  EXPECT_FALSE(root.ship.twin);
  ASSERT_EQ(root.ship.k.size(), 3U);
  EXPECT_DOUBLE_EQ(root.ship.k[2], -0.1385);
  EXPECT_EQ(root.ship.propeller.blades, 4);
  EXPECT_DOUBLE_EQ(root.ship.propeller.diameter, 0.216);
}

TEST(ConfigSchema, ResolvedTableHasDefaultsInUserUnits) {
  const auto doc = Document::parse_string(valid, "case.toml");
  const toml::table resolved = root_schema().resolve(doc.root());
  EXPECT_EQ(resolved["ship"]["rudder_angle_deg"].value<double>(), 35.0);
  EXPECT_EQ(resolved["ship"]["propeller"]["blades"].value<long>(), 4);
  EXPECT_EQ(resolved["ship"]["speed_kn"].value<double>(), 2.29);
  // Round trip: the resolved table parses to the same struct.
  std::ostringstream text;
  text << resolved;
  const Root again = root_schema().parse(Document::parse_string(text.str(), "resolved").root());
  EXPECT_DOUBLE_EQ(again.ship.rudder_angle, 35.0 * units::deg);
}

TEST(ConfigSchema, UnknownKeyNamesFileLineKeyAndSuggestion) {
  EXPECT_EQ(error_of("format_version = 1\n[ship]\nname = \"x\"\nL_m = 7\nrudder_angel_deg = 10\n"
                     "[ship.propeller]\nD_m = 0.2\n"),
            "case.toml:5: ship.rudder_angel_deg: unknown key 'rudder_angel_deg', did you mean "
            "'rudder_angle_deg'?");
}

TEST(ConfigSchema, UnknownKeyWithoutPlausibleMatchHasNoSuggestion) {
  EXPECT_EQ(error_of("format_version = 1\nwibble = 3\n"),
            "case.toml:2: wibble: unknown key 'wibble'");
}

TEST(ConfigSchema, WrongTypeNamesExpectedAndActualType) {
  EXPECT_EQ(error_of("format_version = 1\n[ship]\nname = \"x\"\nL_m = \"seven\"\n"
                     "[ship.propeller]\nD_m = 0.2\n"),
            "case.toml:4: ship.L_m: expected a number, got a string");
}

TEST(ConfigSchema, OutOfRangeStatesTheAllowedRangeInUserUnits) {
  EXPECT_EQ(error_of("format_version = 1\n[ship]\nname = \"x\"\nL_m = 7\nrudder_angle_deg = 50\n"
                     "[ship.propeller]\nD_m = 0.2\n"),
            "case.toml:5: ship.rudder_angle_deg: value 50 deg is out of range, must be in [-45, "
            "45] deg");
  EXPECT_EQ(error_of("format_version = 1\n[ship]\nname = \"x\"\nL_m = -1\n"
                     "[ship.propeller]\nD_m = 0.2\n"),
            "case.toml:4: ship.L_m: value -1 m is out of range, must be > 0 m");
}

TEST(ConfigSchema, MissingRequiredKeyNamesTableAndKey) {
  EXPECT_EQ(error_of("format_version = 1\n[ship]\nname = \"x\"\n[ship.propeller]\nD_m = 0.2\n"),
            "case.toml:2: ship: missing required key 'L_m' (Length between perpendiculars)");
}

TEST(ConfigSchema, MissingRequiredTable) {
  EXPECT_EQ(error_of("format_version = 1\n"),
            "case.toml:1: missing required table 'ship' (Ship particulars)");
}

TEST(ConfigSchema, MalformedTomlGivesLine) {
  EXPECT_EQ(error_of("format_version = 1\n[ship]\nname = \"x\nL_m = 7\n"),
            "case.toml:3: malformed TOML: Error while parsing string: unescaped control "
            "characters other than TAB (U+0009) are explicitly prohibited (column 10)");
}

TEST(ConfigSchema, ArrayLengthAndElementType) {
  EXPECT_EQ(error_of("format_version = 1\n[ship]\nname = \"x\"\nL_m = 7\nk = [1, 2]\n"
                     "[ship.propeller]\nD_m = 0.2\n"),
            "case.toml:5: ship.k: expected 3 numbers, got 2");
  EXPECT_EQ(error_of("format_version = 1\n[ship]\nname = \"x\"\nL_m = 7\nk = [1, \"a\", 3]\n"
                     "[ship.propeller]\nD_m = 0.2\n"),
            "case.toml:5: ship.k[1]: expected a number, got a string");
}

TEST(ConfigSchema, OverridesReplaceValuesAndAreReportedAsCommandLine) {
  auto doc = Document::parse_string(valid, "case.toml");
  doc.apply_override("ship.L_m=320");
  doc.apply_override("ship.propeller.blades = 5");
  doc.apply_override("ship.name=bare_word");
  const Root root = root_schema().parse(doc.root());
  EXPECT_DOUBLE_EQ(root.ship.length, 320.0);
  EXPECT_EQ(root.ship.propeller.blades, 5);
  EXPECT_EQ(root.ship.name, "bare_word");
  doc.apply_override("ship.L_m=-3");
  try {
    root_schema().parse(doc.root());
    FAIL() << "expected an error";
  } catch (const InputError &error) {
    EXPECT_EQ(std::string(error.what()),
              "--set: ship.L_m: value -3 m is out of range, must be > 0 m");
  }
}

TEST(ConfigSchema, MarkdownReferenceListsEveryKey) {
  std::ostringstream out;
  root_schema().write_markdown(out);
  const std::string text = out.str();
  for (const char *key : {"format_version", "L_m", "speed_kn", "rudder_angle_deg", "f_alpha",
                          "twin_screw", "`[ship.propeller]`", "blades"}) {
    EXPECT_NE(text.find(key), std::string::npos) << key;
  }
  EXPECT_NE(text.find("| `rudder_angle_deg` | number | 35 | deg | must be in [-45, 45] deg |"),
            std::string::npos)
      << text;
}

// --- registry -----------------------------------------------------------------------------

struct Hull {
  virtual ~Hull() = default;
  virtual double resistance() const = 0;
};
struct MmgHullParams {
  double R0 = 0;
};
struct MmgHull : Hull {
  explicit MmgHull(MmgHullParams p) : params(p) {}
  double resistance() const override { return params.R0; }
  MmgHullParams params;
};
struct PolyHullParams {
  std::vector<double> terms;
};
struct PolyHull : Hull {
  double resistance() const override { return 1.0; }
};

Registry<Hull> &hulls() {
  static Registry<Hull> registry = [] {
    Registry<Hull> r("hull model");
    Schema<MmgHullParams> mmg("MMG hull", "Yasukawa & Yoshimura 2015");
    mmg.number("R0_prime", &MmgHullParams::R0).non_negative().doc("Resistance coefficient");
    r.add<MmgHull>("mmg", "MMG 3-DOF hull", mmg,
                   [](const MmgHullParams &p) { return std::make_shared<MmgHull>(p); });
    Schema<PolyHullParams> poly("polynomial hull", "Derivative form");
    poly.numbers("terms", &PolyHullParams::terms).defaults(std::vector<double>{});
    r.add<PolyHull>("polynomial", "Polynomial hull", poly,
                    [](const PolyHullParams &) { return std::make_shared<PolyHull>(); });
    return r;
  }();
  return registry;
}

struct Vessel {
  std::shared_ptr<Hull> hull;
};

std::string registry_error(const std::string &text) {
  Schema<Vessel> s("vessel", "");
  s.model("hull", &Vessel::hull, hulls()).doc("Hull force model");
  try {
    s.parse(Document::parse_string(text, "ship.toml").root());
  } catch (const InputError &error) {
    return error.what();
  }
  return "no error";
}

TEST(Registry, CreatesModelByType) {
  Schema<Vessel> s("vessel", "");
  s.model("hull", &Vessel::hull, hulls());
  const Vessel v =
      s.parse(Document::parse_string("[hull]\ntype = \"mmg\"\nR0_prime = 0.022\n", "x").root());
  ASSERT_NE(v.hull, nullptr);
  EXPECT_DOUBLE_EQ(v.hull->resistance(), 0.022);
}

TEST(Registry, UnknownTypeListsValidTypesAndNearest) {
  EXPECT_EQ(registry_error("[hull]\ntype = \"mgm\"\nR0_prime = 0.022\n"),
            "ship.toml:2: hull.type: unknown hull model 'mgm'; valid types: mmg, polynomial, did "
            "you mean 'mmg'?");
}

TEST(Registry, MissingTypeIsAnError) {
  EXPECT_EQ(registry_error("[hull]\nR0_prime = 0.022\n"),
            "ship.toml:1: hull: missing required key 'type' (the hull model; valid types: mmg, "
            "polynomial)");
}

TEST(Registry, ModelKeysAreValidatedAgainstTheModelSchema) {
  EXPECT_EQ(registry_error("[hull]\ntype = \"mmg\"\nR0_prim = 0.022\n"),
            "ship.toml:3: hull.R0_prim: unknown key 'R0_prim', did you mean 'R0_prime'?");
}

} // namespace
} // namespace vtank::config

namespace vtank::config {
namespace {

struct Leg {
  double duration = 0;
};
struct Plan {
  std::vector<Leg> legs;
};

Schema<Plan> plan_schema() {
  Schema<Leg> leg("leg", "One leg");
  leg.number("duration_s", &Leg::duration).unit("s").positive().doc("Duration");
  Schema<Plan> s("plan", "Legs");
  s.tables("legs", &Plan::legs, leg);
  return s;
}

TEST(ConfigSchema, ArraysOfTablesParseWithIndexedKeyPaths) {
  const auto doc =
      Document::parse_string("[[legs]]\nduration_s = 2\n[[legs]]\nduration_s = 3\n", "plan.toml");
  toml::table resolved;
  const Plan plan = plan_schema().parse(doc.root(), &resolved);
  ASSERT_EQ(plan.legs.size(), 2U);
  EXPECT_DOUBLE_EQ(plan.legs[1].duration, 3.0);
  EXPECT_EQ(resolved["legs"][1]["duration_s"].value<double>(), 3.0);
  try {
    plan_schema().parse(
        Document::parse_string("[[legs]]\nduration_s = 2\n[[legs]]\nduration_s = -1\n", "p.toml")
            .root());
    FAIL();
  } catch (const InputError &error) {
    EXPECT_EQ(std::string(error.what()),
              "p.toml:4: legs[1].duration_s: value -1 s is out of range, must be > 0 s");
  }
  try {
    plan_schema().parse(Document::parse_string("legs = [1, 2]\n", "p.toml").root());
    FAIL();
  } catch (const InputError &error) {
    EXPECT_EQ(std::string(error.what()), "p.toml:1: legs[0]: expected a table, got an integer");
  }
}

} // namespace
} // namespace vtank::config
