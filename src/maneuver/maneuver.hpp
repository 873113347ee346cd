#pragma once
/// Standard maneuvers (ITTC 7.5-04-02-01, IMO MSC.137(76)): the interface, the common settings
/// and the result every maneuver returns.
#include "vtank/maneuver/ship_model.hpp"
#include "vtank/maneuver/simulation.hpp"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

namespace vtank::maneuver {

/// A named scalar result, SI units or as its name's unit suffix says (e.g. "advance_L").
struct Metric {
  std::string name;
  double value = 0.0;
};

/// One IMO MSC.137(76) criterion applied to a result.
struct ImoCheck {
  std::string criterion; ///< e.g. "turning: advance"
  double value = 0.0;
  double limit = 0.0;
  std::string unit; ///< "L" or "deg"
  bool pass = false;
};

/// Everything one maneuver produces (contract C: timeseries, metrics, IMO, events).
struct ManeuverResult {
  std::string name;          ///< output folder name
  std::string type;          ///< "turning_circle", "zigzag", ...
  nlohmann::json parameters; ///< the maneuver's parameters in user units
  double U0 = 0.0;           ///< approach speed, m/s
  double n0 = 0.0;           ///< approach revolutions, rev/s
  std::vector<Metric> metrics;
  std::vector<ImoCheck> imo;
  std::vector<EventRecord> events;
  std::vector<Sample> samples;
  /// Extra table (spirals: one row per rudder angle), column names with unit suffixes.
  std::vector<std::string> table_columns;
  std::vector<std::vector<double>> table_rows;
  long n_steps = 0;

  /// Value of a metric (RunError if absent).
  [[nodiscard]] double metric(const std::string &name) const;
  [[nodiscard]] bool has_metric(const std::string &name) const;
  void add(std::string metric_name, double value) {
    metrics.push_back({std::move(metric_name), value});
  }
};

/// Settings every maneuver has.
struct ManeuverCommon {
  std::string name;                     ///< output folder name (unique in a case)
  std::optional<double> approach_speed; ///< U0, m/s (default: the ship's)
  std::optional<double> helm_rate;      ///< rudder rate, rad/s (default: the ship's steering gear)
  std::optional<double> rpm;            ///< fixed revolutions, rev/s (default: the ship's engine)
};

/// The approach condition of a maneuver: its ship model (with overrides), U0 and n0.
struct Approach {
  ShipModel model;
  double U0;
  double n0;
};

/// Builds the approach: steering/engine overrides applied, U0 chosen, and n0 either given or
/// the self-propulsion point at U0 (so the straight approach is steady).
Approach make_approach(const Ship &ship, const ManeuverCommon &common);

/// A standard maneuver; concrete types register under their `type` name.
class Maneuver {
public:
  virtual ~Maneuver() = default;
  [[nodiscard]] virtual std::string type() const = 0;
  [[nodiscard]] virtual const ManeuverCommon &common() const = 0;
  /// Simulates the maneuver for `ship` and evaluates its metrics and IMO criteria.
  [[nodiscard]] virtual ManeuverResult run(const Ship &ship,
                                           const SimulationOptions &options) const = 0;
};

/// Starts a result: name, type, approach, and the simulation's records moved in.
ManeuverResult make_result(const Maneuver &maneuver, const Approach &approach, Simulation &sim,
                           nlohmann::json parameters);

} // namespace vtank::maneuver
