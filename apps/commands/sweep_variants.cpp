#include "commands/sweep_variants.hpp"

#include "vtank/core/error.hpp"
#include "vtank/maneuver/sweep.hpp"

#include <cmath>
#include <fstream>
#include <random>
#include <sstream>

namespace vtank::apps {

namespace {

std::vector<std::string> split(const std::string &text, char separator) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(text);
  while (std::getline(in, part, separator)) {
    const auto first = part.find_first_not_of(" \t\r");
    const auto last = part.find_last_not_of(" \t\r");
    parts.push_back(first == std::string::npos ? "" : part.substr(first, last - first + 1));
  }
  return parts;
}

std::pair<std::string, std::string> split_assignment(const std::string &text,
                                                     const std::string &option) {
  const auto equals = text.find('=');
  if (equals == std::string::npos || equals == 0 || equals + 1 == text.size()) {
    throw InputError(SourceLocation{option, 0, ""},
                     "'" + text + "' is not of the form key.path=value");
  }
  return {text.substr(0, equals), text.substr(equals + 1)};
}

Variants csv_list(const std::filesystem::path &list) {
  std::ifstream in(list);
  if (!in) {
    throw InputError(SourceLocation{list.string(), 0, ""}, "cannot read file");
  }
  Variants variants;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty() || line[0] == '#') {
      continue;
    }
    auto fields = split(line, ',');
    if (variants.keys.empty()) {
      variants.keys = std::move(fields);
      continue;
    }
    if (fields.size() != variants.keys.size()) {
      throw InputError(SourceLocation{list.string(), number, ""},
                       "expected " + std::to_string(variants.keys.size()) + " values, got " +
                           std::to_string(fields.size()));
    }
    variants.rows.push_back(std::move(fields));
  }
  return variants;
}

Variants monte_carlo(const config::Document &base, const std::vector<std::string> &perturb,
                     int samples, unsigned long seed) {
  Variants variants;
  std::vector<double> centre, sd;
  for (const auto &item : perturb) {
    auto [key, text] = split_assignment(item, "--perturb");
    const auto *node = base.find(key);
    if (node == nullptr || !node->is_number()) {
      throw InputError(SourceLocation{"--perturb", 0, key},
                       "the case has no number at this key to perturb");
    }
    double relative = 0.0;
    try {
      relative = std::stod(text);
    } catch (const std::exception &) {
      throw InputError(SourceLocation{"--perturb", 0, key},
                       "relative standard deviation '" + text + "' is not a number");
    }
    variants.keys.push_back(key);
    centre.push_back(*node->value<double>());
    sd.push_back(relative);
  }
  std::mt19937_64 generator(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (int s = 0; s < samples; ++s) {
    std::vector<std::string> row;
    for (std::size_t k = 0; k < centre.size(); ++k) {
      std::ostringstream value;
      value.precision(17);
      value << centre[k] * (1.0 + sd[k] * normal(generator));
      row.push_back(value.str());
    }
    variants.rows.push_back(std::move(row));
  }
  return variants;
}

} // namespace

Variants build_variants(const config::Document &base, const std::vector<std::string> &vary,
                        const std::filesystem::path &list, const std::vector<std::string> &perturb,
                        int samples, unsigned long seed) {
  const int given = (vary.empty() ? 0 : 1) + (list.empty() ? 0 : 1) + (perturb.empty() ? 0 : 1);
  if (given > 1) {
    throw InputError("sweep: give only one of --vary, --list and --perturb");
  }
  if (!vary.empty()) {
    Variants variants;
    std::vector<maneuver::SweepAxis> axes;
    for (const auto &item : vary) {
      auto [key, values] = split_assignment(item, "--vary");
      variants.keys.push_back(key);
      axes.push_back({key, split(values, ',')});
    }
    for (const auto &set : maneuver::sweep_grid(axes)) {
      std::vector<std::string> row;
      for (const auto &assignment : set) {
        row.push_back(assignment.substr(assignment.find('=') + 1));
      }
      variants.rows.push_back(std::move(row));
    }
    return variants;
  }
  if (!list.empty()) {
    return csv_list(list);
  }
  if (!perturb.empty()) {
    return monte_carlo(base, perturb, samples, seed);
  }
  return {};
}

} // namespace vtank::apps
