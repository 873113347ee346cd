#pragma once
/// Run outputs of contract C: per maneuver `timeseries.csv` and `metrics.json` in
/// `<output_dir>/<maneuver_name>/`, and `<output_dir>/summary.json`; all written atomically.
#include "vtank/maneuver/maneuver.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace vtank::maneuver {

/// Header of timeseries.csv (SI; angles in degrees, marked by the suffix).
std::string timeseries_header();
/// The CSV text of a result's samples.
std::string timeseries_csv(const ManeuverResult &result);
/// metrics.json of one maneuver.
nlohmann::json metrics_json(const ManeuverResult &result, const Particulars &ship);
/// Writes `<dir>/<name>/timeseries.csv` and `metrics.json` (folders created).
void write_maneuver_outputs(const ManeuverResult &result, const Particulars &ship,
                            const std::filesystem::path &dir);
/// summary.json: the case title and each maneuver's metrics and IMO checks.
nlohmann::json summary_json(const std::string &title, const std::vector<ManeuverResult> &results,
                            const Particulars &ship);

} // namespace vtank::maneuver
