#pragma once
/// Sweeps: many variants (rudder angles, speeds, perturbed coefficients) run on all cores with
/// std::thread, collected in one table. Results are bit-identical to single runs and independent
/// of the number of threads (each variant runs alone on one thread).
#include "vtank/core/config/document.hpp"
#include "vtank/maneuver/maneuver.hpp"

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace vtank::maneuver {

/// One variant: a ship and a maneuver to run with it, labelled for the table.
struct SweepVariant {
  std::string label;
  std::shared_ptr<const Ship> ship;
  std::shared_ptr<const Maneuver> maneuver;
  std::optional<SimulationOptions> options; ///< overrides the sweep's options
};

/// One row per variant: its label, error text ("" if it ran) and its metrics in `columns`
/// (NaN where a variant lacks a metric).
struct SweepTable {
  std::vector<std::string> columns;
  std::vector<std::string> labels;
  std::vector<std::string> errors;
  std::vector<std::vector<double>> rows;
  double wall_time_s = 0.0;
  /// CSV text: label,<columns...>,error.
  [[nodiscard]] std::string csv() const;
};

/// Variants of a case's maneuvers with its ship, labelled "<prefix><maneuver name>".
std::vector<SweepVariant> case_variants(const std::shared_ptr<const Ship> &ship,
                                        const std::vector<std::shared_ptr<Maneuver>> &maneuvers,
                                        const std::string &prefix = "");

/// Runs all variants without time series on `threads` threads (0 = hardware concurrency).
/// A variant that fails (RunError/InputError) gets its message in `errors` and NaN metrics.
SweepTable run_sweep(const std::vector<SweepVariant> &variants, const SimulationOptions &options,
                     unsigned threads = 0);

/// One axis of a grid sweep: a key path of the case file (as for `--set`, e.g.
/// "maneuvers[0].rudder_angle_deg") and its values in TOML syntax.
struct SweepAxis {
  std::string key;
  std::vector<std::string> values;
};

/// Cartesian product of the axes: each element is one list of "key=value" overrides.
std::vector<std::vector<std::string>> sweep_grid(const std::vector<SweepAxis> &axes);

/// Runs the case of `document` once per override set (every maneuver of each variant is one row,
/// labelled "key=value;...:maneuver_name"). Variants are parsed and validated before any runs
/// (InputError names the override set).
SweepTable run_case_sweep(const config::Document &document,
                          const std::vector<std::vector<std::string>> &override_sets,
                          unsigned threads = 0);

} // namespace vtank::maneuver
