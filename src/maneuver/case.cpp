#include "vtank/maneuver/case.hpp"

#include "vtank/core/atomic_file.hpp"
#include "vtank/core/error.hpp"
#include "vtank/maneuver/models.hpp"
#include "vtank/maneuver/output.hpp"

#include <chrono>
#include <set>

namespace vtank::maneuver {
namespace {

config::Schema<SimulationOptions> simulation_schema() {
  using O = SimulationOptions;
  config::Schema<O> s("simulation",
                      "Time integration (Dormand-Prince 5(4), events on dense output)");
  s.number("rtol", &O::rtol).positive().defaults(1e-9).doc("relative tolerance");
  s.number("atol", &O::atol).positive().defaults(1e-9).doc("absolute tolerance (SI state units)");
  s.number("max_step", &O::max_step)
      .unit("s")
      .non_negative()
      .defaults(0.0)
      .doc("largest step; 0 = L/U0");
  s.number("output_interval", &O::output_interval)
      .unit("s")
      .non_negative()
      .defaults(0.0)
      .doc("timeseries interval; 0 = 0.5 s if L < 50 m (model) else 5 s");
  s.number("event_tolerance", &O::event_tolerance)
      .unit("s")
      .positive()
      .defaults(1e-10)
      .doc("accuracy of event times");
  s.number("max_time", &O::max_time)
      .unit("s")
      .non_negative()
      .defaults(0.0)
      .doc("abort a maneuver after this time; 0 = 400 L/U0");
  return s;
}

config::Schema<OutputOptions> output_schema() {
  config::Schema<OutputOptions> s("output", "What to write");
  s.boolean("timeseries", &OutputOptions::timeseries).defaults(true).doc("write timeseries.csv");
  return s;
}

config::Schema<ScalingOptions> scaling_schema() {
  config::Schema<ScalingOptions> s("scaling",
                                   "Froude scaling of the ship with the ITTC-1957 friction "
                                   "correction of R'_0");
  s.number("scale", &ScalingOptions::scale)
      .non_negative()
      .defaults(0.0)
      .doc("target scale ratio (1 = full scale); 0 = no scaling");
  s.number("rho", &ScalingOptions::rho).unit("kg/m^3").positive().defaults(1025.0).doc("density");
  s.number("nu", &ScalingOptions::nu).unit("m^2/s").positive().defaults(1.188e-6).doc("viscosity");
  return s;
}

config::Schema<Case> make_case_schema() {
  config::Schema<Case> s("case", "System-based maneuvering case (vtank run)");
  s.integer("format_version", &Case::format_version).range(1, 1).doc("case file format version");
  s.text("title", &Case::title).defaults("").doc("title of the case");
  s.text("ship_file", &Case::ship_file)
      .defaults("")
      .doc("TOML file with a [ship] table, relative to this file; else an inline [ship] table");
  s.models("maneuvers", &Case::maneuvers, maneuver_types()).required().doc("maneuvers to run");
  s.table("simulation", &Case::simulation, simulation_schema());
  s.table("output", &Case::output, output_schema());
  s.table("scaling", &Case::scaling, scaling_schema());
  s.check([](const Case &c, const config::Table &t) {
    std::set<std::string> names;
    for (const auto &m : c.maneuvers) {
      if (!names.insert(m->common().name).second) {
        t.fail("maneuvers", "maneuver name '" + m->common().name + "' is used twice");
      }
    }
  });
  return s;
}

/// The [ship] table: from ship_file (kept alive in `holder`) or inline.
config::Table ship_table(const config::Table &root, const std::string &ship_file,
                         std::optional<config::Document> &holder) {
  if (!ship_file.empty()) {
    if (root.contains("ship")) {
      root.fail("ship", "give either ship_file or a [ship] table, not both");
    }
    holder.emplace(config::Document::parse_file(root.base_directory() / ship_file));
    const config::Table file_root = holder->root();
    if (!file_root.contains("ship")) {
      file_root.fail("", "ship file has no [ship] table");
    }
    return file_root.table("ship");
  }
  if (!root.contains("ship")) {
    root.fail("", "missing ship: give ship_file or a [ship] table");
  }
  return root.table("ship");
}

} // namespace

const config::Schema<Case> &case_schema() {
  static const config::Schema<Case> schema = make_case_schema();
  return schema;
}

Case parse_case(const config::Table &root) {
  Case c = case_schema().parse(root, nullptr, {"ship"});
  std::optional<config::Document> holder;
  const config::Table table = ship_table(root, c.ship_file, holder);
  const ShipDefinition def = ship_schema().parse(table);
  try {
    c.ship = build_ship(def);
  } catch (const InputError &e) {
    table.fail("", e.message());
  }
  if (c.scaling.scale > 0.0) {
    c.ship = froude_scale(c.ship, c.scaling.scale, c.scaling.rho, c.scaling.nu);
  }
  c.simulation.timeseries = c.output.timeseries;
  return c;
}

toml::table resolve_case(const config::Table &root) {
  toml::table resolved;
  const Case c = case_schema().parse(root, &resolved, {"ship"});
  std::optional<config::Document> holder;
  const config::Table table = ship_table(root, c.ship_file, holder);
  toml::table ship;
  ship_schema().parse(table, &ship);
  // Self-contained: the ship is written inline (ship_file dropped), so the resolved case runs
  // as it stands. (Copied rather than erased: toml::table::erase misbehaved in Debug builds.)
  toml::table out;
  for (auto &&[key, value] : resolved) {
    if (key.str() != "ship_file") {
      out.insert(key, value);
    }
  }
  out.insert_or_assign("ship", std::move(ship));
  return out;
}

CaseResult run_case(const Case &c, const std::filesystem::path &output_dir) {
  const auto start = std::chrono::steady_clock::now();
  CaseResult out;
  for (const auto &m : c.maneuvers) {
    out.maneuvers.push_back(m->run(c.ship, c.simulation));
  }
  out.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!output_dir.empty()) {
    for (const auto &r : out.maneuvers) {
      write_maneuver_outputs(r, c.ship.particulars, output_dir);
    }
    write_file_atomically(output_dir / "summary.json",
                          summary_json(c.title, out.maneuvers, c.ship.particulars).dump(2) + "\n");
  }
  return out;
}

void write_case_reference(std::ostream &out) {
  case_schema().write_markdown(out);
  out << "\n";
  ship_schema().write_markdown(out, "ship");
}

} // namespace vtank::maneuver
