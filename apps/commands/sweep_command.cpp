// `vtank sweep`: runs a grid (--vary), a list (--list CSV) or a Monte Carlo sample (--perturb) of
// variants of one case on all cores and writes one table, sweep.csv.
#include "commands/case_input.hpp"
#include "commands/case_kind.hpp"
#include "commands/commands.hpp"
#include "commands/sweep_variants.hpp"

#include "vtank/core/atomic_file.hpp"
#include "vtank/core/error.hpp"
#include "vtank/core/log.hpp"
#include "vtank/maneuver/sweep.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>
#include <thread>

namespace vtank::apps {

namespace {

struct SweepSettings {
  CaseInput input;
  std::vector<std::string> vary;
  std::vector<std::string> perturb;
  std::filesystem::path list;
  int samples = 100;
  unsigned long seed = 1;
  unsigned jobs = 0;
  std::filesystem::path output;
};

struct VariantResult {
  bool ok = false;
  std::string error;
  std::vector<std::pair<std::string, double>> metrics;
};

std::string csv_field(const std::string &text) {
  if (text.find_first_of(",\"\n") == std::string::npos) {
    return text;
  }
  std::string out = "\"";
  for (char c : text) {
    out += c == '"' ? std::string("\"\"") : std::string(1, c);
  }
  return out + "\"";
}

/// sweep.csv: one row per variant and maneuver — the variant number, the varied values, the
/// maneuver, its metrics (empty where a maneuver has no such metric) and a status.
std::string sweep_table(const Variants &variants, const maneuver::SweepTable &table) {
  std::ostringstream out;
  out << "variant";
  for (const auto &key : variants.keys) {
    out << "," << csv_field(key);
  }
  out << ",maneuver";
  for (const auto &column : table.columns) {
    out << "," << csv_field(column);
  }
  out << ",status\n";
  out.precision(10);
  // Each variant contributes one row per maneuver of the case, consecutively.
  const std::size_t per_variant =
      variants.rows.empty() ? 1 : table.rows.size() / variants.rows.size();
  if (per_variant * variants.rows.size() != table.rows.size()) {
    throw RunError("sweep: variants differ in their number of maneuvers");
  }
  for (std::size_t i = 0; i < table.rows.size(); ++i) {
    const std::size_t variant = i / per_variant;
    const auto &label = table.labels[i];
    const auto colon = label.rfind(':');
    out << variant;
    for (const auto &value : variants.rows.at(variant)) {
      out << "," << csv_field(value);
    }
    out << "," << csv_field(label.substr(colon + 1));
    for (double value : table.rows[i]) {
      out << ",";
      if (!std::isnan(value)) {
        out << value;
      }
    }
    out << "," << csv_field(table.errors[i].empty() ? "ok" : "failed: " + table.errors[i]) << "\n";
  }
  return out.str();
}

int sweep(const SweepSettings &settings) {
  const auto base = load_case(settings.input);
  maneuver_case_kind().resolve(base.root()); // the base case itself must be valid
  const auto variants = build_variants(base, settings.vary, settings.list, settings.perturb,
                                       settings.samples, settings.seed);
  if (variants.rows.empty()) {
    throw InputError("sweep: no variants (give --vary key=a,b,..., --list FILE.csv or "
                     "--perturb key=relative_sd)");
  }
  std::vector<std::vector<std::string>> override_sets;
  for (const auto &row : variants.rows) {
    std::vector<std::string> set;
    for (std::size_t k = 0; k < variants.keys.size(); ++k) {
      set.push_back(variants.keys[k] + "=" + row[k]);
    }
    override_sets.push_back(std::move(set));
  }
  const unsigned jobs =
      settings.jobs > 0 ? settings.jobs : std::max(1U, std::thread::hardware_concurrency());
  log::info("sweep: {} variants of {} on {} threads", variants.rows.size(),
            settings.input.file.string(), jobs);
  const auto table = maneuver::run_case_sweep(base, override_sets, jobs);
  const auto failed = static_cast<std::size_t>(std::count_if(
      table.errors.begin(), table.errors.end(), [](const auto &e) { return !e.empty(); }));
  const auto output =
      settings.output.empty() ? default_output_directory(settings.input.file) : settings.output;
  write_file_atomically(output / "sweep.csv", sweep_table(variants, table));
  log::info("sweep: {} maneuvers in {:.3f} s ({:.0f} maneuvers/s), {} failed -> {}",
            table.rows.size(), table.wall_time_s,
            static_cast<double>(table.rows.size()) / table.wall_time_s, failed,
            (output / "sweep.csv").string());
  return failed == 0 ? 0 : 1;
}

} // namespace

void add_sweep_command(CLI::App &app, Action &action) {
  auto *command = app.add_subcommand(
      "sweep", "Run many variants of a case on all cores (grid, list or Monte Carlo) and write "
               "one table (sweep.csv)");
  auto settings = std::make_shared<SweepSettings>();
  add_case_options(*command, settings->input);
  command->add_option("--vary", settings->vary,
                      "key.path=v1,v2,... (repeatable; the grid of all combinations is run)");
  command->add_option("--list", settings->list,
                      "CSV file: header = key paths, one variant per row");
  command->add_option("--perturb", settings->perturb,
                      "key.path=relative_sd: Monte Carlo, value * (1 + N(0, sd)) (repeatable)");
  command->add_option("--samples", settings->samples, "Monte Carlo sample count")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  command->add_option("--seed", settings->seed, "Monte Carlo random seed")->capture_default_str();
  command->add_option("-j,--jobs", settings->jobs, "Threads (default: all cores)");
  command->add_option("-o,--output", settings->output,
                      "Output folder (default: <case folder>/output)");
  command->callback([settings, &action] { action = [settings] { return sweep(*settings); }; });
}

} // namespace vtank::apps
