#pragma once
/// Library entry points for `vtank run/check/doc/sweep` on system-based cases.
///
/// ```toml
/// format_version = 1
/// title = "KVLCC2 L7: 35 deg turning circle"
/// ship_file = "../../data/ships/kvlcc2_l7.toml"   # or an inline [ship] table
/// [simulation]
/// rtol = 1e-9
/// [[maneuvers]]
/// type = "turning_circle"
/// name = "turning_35_starboard"
/// rudder_angle_deg = 35
/// side = "starboard"
/// ```
#include "vtank/core/config/schema.hpp"
#include "vtank/maneuver/maneuver.hpp"
#include "vtank/maneuver/ship_schema.hpp"

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace vtank::maneuver {

/// Output settings of a case.
struct OutputOptions {
  bool timeseries = true; ///< write timeseries.csv (samples are recorded only when true)
};

/// Optional Froude scaling of the ship before the run (ship_schema.hpp: froude_scale).
struct ScalingOptions {
  double scale = 0.0;   ///< target scale ratio λ; 0 = run the ship as defined
  double rho = 1025.0;  ///< kg/m³ at the target scale
  double nu = 1.188e-6; ///< m²/s at the target scale
};

/// One system-based case: a ship and the maneuvers to run with it.
struct Case {
  int format_version = 1;
  std::string title;
  std::string ship_file; ///< relative to the case file; empty = inline [ship] table
  Ship ship;             ///< built by parse_case (not a schema key)
  std::vector<std::shared_ptr<Maneuver>> maneuvers;
  SimulationOptions simulation;
  OutputOptions output;
  ScalingOptions scaling;
};

/// Schema of the case keys except `ship` (declared by ship_schema(), see resolve_case()).
const config::Schema<Case> &case_schema();

/// Parses and validates a case: the ship comes from `ship_file` (a TOML file with a [ship]
/// table, path relative to the case file) or from the case's own [ship] table, then is
/// Froude-scaled if [scaling] asks for it. InputError with file, line and key on bad input.
Case parse_case(const config::Table &root);

/// The resolved case (defaults filled in, user units), self-contained: the ship table is written
/// inline (ship_file dropped), so the resolved case runs unchanged.
toml::table resolve_case(const config::Table &root);

/// Results of a case run.
struct CaseResult {
  std::vector<ManeuverResult> maneuvers;
  double wall_time_s = 0.0;
};

/// Runs every maneuver and writes contract C outputs under output_dir (per maneuver folder,
/// summary.json). An empty output_dir writes nothing.
CaseResult run_case(const Case &c, const std::filesystem::path &output_dir);

/// Writes the Markdown reference of the case, ship and model keys.
void write_case_reference(std::ostream &out);

} // namespace vtank::maneuver
