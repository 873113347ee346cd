#include "vtank/maneuver/sweep.hpp"

#include "vtank/core/error.hpp"
#include "vtank/maneuver/case.hpp"

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <thread>

namespace vtank::maneuver {

SweepTable run_sweep(const std::vector<SweepVariant> &variants, const SimulationOptions &options,
                     unsigned threads) {
  const auto start = std::chrono::steady_clock::now();
  SimulationOptions opt = options;
  opt.timeseries = false;
  std::vector<ManeuverResult> results(variants.size());
  std::vector<std::string> errors(variants.size());
  std::atomic<std::size_t> next{0};
  const auto worker = [&] {
    for (std::size_t i = next++; i < variants.size(); i = next++) {
      try {
        SimulationOptions o = variants[i].options ? *variants[i].options : opt;
        o.timeseries = false;
        results[i] = variants[i].maneuver->run(*variants[i].ship, o);
      } catch (const std::exception &e) {
        errors[i] = e.what();
      }
    }
  };
  if (threads == 0) {
    threads = std::max(1u, std::thread::hardware_concurrency());
  }
  threads =
      std::min<unsigned>(threads, static_cast<unsigned>(std::max<std::size_t>(1, variants.size())));
  std::vector<std::thread> pool;
  for (unsigned k = 1; k < threads; ++k) {
    pool.emplace_back(worker);
  }
  worker();
  for (auto &t : pool) {
    t.join();
  }
  SweepTable table;
  std::map<std::string, std::size_t> index;
  for (const auto &r : results) {
    for (const auto &m : r.metrics) {
      if (index.emplace(m.name, table.columns.size()).second) {
        table.columns.push_back(m.name);
      }
    }
  }
  for (std::size_t i = 0; i < variants.size(); ++i) {
    std::vector<double> row(table.columns.size(), std::numeric_limits<double>::quiet_NaN());
    for (const auto &m : results[i].metrics) {
      row[index[m.name]] = m.value;
    }
    table.labels.push_back(variants[i].label);
    table.errors.push_back(errors[i]);
    table.rows.push_back(std::move(row));
  }
  table.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return table;
}

std::vector<SweepVariant> case_variants(const std::shared_ptr<const Ship> &ship,
                                        const std::vector<std::shared_ptr<Maneuver>> &maneuvers,
                                        const std::string &prefix) {
  std::vector<SweepVariant> out;
  for (const auto &m : maneuvers) {
    out.push_back({prefix + m->common().name, ship, m, std::nullopt});
  }
  return out;
}

std::vector<std::vector<std::string>> sweep_grid(const std::vector<SweepAxis> &axes) {
  std::vector<std::vector<std::string>> sets{{}};
  for (const auto &axis : axes) {
    if (axis.values.empty()) {
      throw InputError("sweep axis '" + axis.key + "' has no values");
    }
    std::vector<std::vector<std::string>> next;
    for (const auto &set : sets) {
      for (const auto &value : axis.values) {
        auto s = set;
        s.push_back(axis.key + "=" + value);
        next.push_back(std::move(s));
      }
    }
    sets = std::move(next);
  }
  return sets;
}

SweepTable run_case_sweep(const config::Document &document,
                          const std::vector<std::vector<std::string>> &override_sets,
                          unsigned threads) {
  std::vector<SweepVariant> variants;
  for (const auto &set : override_sets) {
    config::Document doc = document.clone();
    std::string label;
    for (const auto &assignment : set) {
      doc.apply_override(assignment);
      label += (label.empty() ? "" : ";") + assignment;
    }
    const Case c = parse_case(doc.root());
    const auto ship = std::make_shared<const Ship>(c.ship);
    for (auto v : case_variants(ship, c.maneuvers, label + ":")) {
      v.options = c.simulation;
      variants.push_back(std::move(v));
    }
  }
  return run_sweep(variants, {}, threads);
}

std::string SweepTable::csv() const {
  std::string out = "label";
  for (const auto &c : columns) {
    out += "," + c;
  }
  out += ",error\n";
  char buf[32];
  for (std::size_t i = 0; i < rows.size(); ++i) {
    out += labels[i];
    for (double x : rows[i]) {
      std::snprintf(buf, sizeof buf, ",%.9g", x);
      out += std::isnan(x) ? std::string(",") : std::string(buf);
    }
    std::string e = errors[i];
    for (char &ch : e) {
      ch = (ch == ',' || ch == '\n') ? ';' : ch;
    }
    out += "," + e + "\n";
  }
  return out;
}

} // namespace vtank::maneuver
