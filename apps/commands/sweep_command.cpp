// `vtank sweep`: runs a grid (--vary), a list (--list CSV) or a Monte Carlo sample (--perturb) of
// variants of one case on all cores and writes one table, sweep.csv.
#include "commands/case_input.hpp"
#include "commands/case_kind.hpp"
#include "commands/commands.hpp"
#include "commands/sweep_variants.hpp"

#include "vtank/core/atomic_file.hpp"
#include "vtank/core/error.hpp"
#include "vtank/core/log.hpp"
#include "vtank/core/progress.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <map>
#include <memory>
#include <mutex>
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

std::string format_value(double value) {
  std::ostringstream text;
  text.precision(10);
  text << value;
  return text.str();
}

int sweep(const SweepSettings &settings) {
  const auto base = load_case(settings.input);
  const auto &kind = maneuver_case_kind();
  kind.resolve(base.root()); // the base case itself must be valid
  const auto variants = build_variants(base, settings.vary, settings.list, settings.perturb,
                                       settings.samples, settings.seed);
  if (variants.rows.empty()) {
    throw InputError("sweep: no variants (give --vary key=a,b,..., --list FILE.csv or "
                     "--perturb key=relative_sd)");
  }
  const unsigned jobs =
      settings.jobs > 0 ? settings.jobs : std::max(1U, std::thread::hardware_concurrency());
  log::info("sweep: {} variants of {} on {} threads", variants.rows.size(),
            settings.input.file.string(), jobs);

  std::vector<VariantResult> results(variants.rows.size());
  std::atomic<std::size_t> next{0};
  std::atomic<std::size_t> done{0};
  Progress progress("sweep", static_cast<double>(variants.rows.size()));
  std::mutex progress_mutex;
  const auto start = std::chrono::steady_clock::now();
  auto worker = [&] {
    for (std::size_t i = next++; i < variants.rows.size(); i = next++) {
      auto &result = results[i];
      try {
        auto document = base.clone();
        for (std::size_t k = 0; k < variants.keys.size(); ++k) {
          document.apply_override(variants.keys[k] + "=" + variants.rows[i][k]);
        }
        result.metrics = kind.evaluate(document.root());
        result.ok = true;
      } catch (const std::exception &error) {
        result.error = error.what();
      }
      const std::size_t finished = ++done;
      if (finished % 64 == 0) {
        const std::lock_guard lock(progress_mutex);
        progress.update(static_cast<double>(finished));
      }
    }
  };
  std::vector<std::thread> threads;
  for (unsigned t = 0; t < jobs; ++t) {
    threads.emplace_back(worker);
  }
  for (auto &thread : threads) {
    thread.join();
  }
  progress.finish();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  // One table: the varied keys, then the union of metric names in first-seen order.
  std::vector<std::string> metric_names;
  for (const auto &result : results) {
    for (const auto &[name, value] : result.metrics) {
      if (std::find(metric_names.begin(), metric_names.end(), name) == metric_names.end()) {
        metric_names.push_back(name);
      }
    }
  }
  std::ostringstream table;
  table << "variant";
  for (const auto &key : variants.keys) {
    table << "," << csv_field(key);
  }
  for (const auto &name : metric_names) {
    table << "," << csv_field(name);
  }
  table << ",status\n";
  std::size_t failed = 0;
  for (std::size_t i = 0; i < results.size(); ++i) {
    table << i;
    for (const auto &value : variants.rows[i]) {
      table << "," << csv_field(value);
    }
    std::map<std::string, double> values(results[i].metrics.begin(), results[i].metrics.end());
    for (const auto &name : metric_names) {
      const auto found = values.find(name);
      table << "," << (found == values.end() ? std::string() : format_value(found->second));
    }
    table << "," << csv_field(results[i].ok ? "ok" : "failed: " + results[i].error) << "\n";
    failed += results[i].ok ? 0 : 1;
  }
  const auto output =
      settings.output.empty() ? default_output_directory(settings.input.file) : settings.output;
  write_file_atomically(output / "sweep.csv", table.str());
  log::info("sweep: {} variants in {:.3f} s ({:.0f} maneuver cases/s), {} failed -> {}",
            results.size(), seconds, static_cast<double>(results.size()) / seconds, failed,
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
