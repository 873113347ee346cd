#include "vtank/core/config/schema_support.hpp"

#include "vtank/core/units.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace vtank::config {

std::size_t edit_distance(std::string_view a, std::string_view b) {
  // Optimal string alignment distance: insertions, deletions, substitutions and transpositions
  // of adjacent characters each cost one edit ("mgm" -> "mmg" is one typo).
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) {
    d[i][0] = i;
  }
  for (std::size_t j = 0; j <= b.size(); ++j) {
    d[0][j] = j;
  }
  for (std::size_t i = 1; i <= a.size(); ++i) {
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
      }
    }
  }
  return d[a.size()][b.size()];
}

std::optional<std::string> nearest_match(std::string_view word,
                                         const std::vector<std::string> &candidates) {
  std::optional<std::string> best;
  std::size_t best_distance = 0;
  for (const auto &candidate : candidates) {
    const std::size_t distance = edit_distance(word, candidate);
    if (!best || distance < best_distance) {
      best = candidate;
      best_distance = distance;
    }
  }
  // Plausible typo: at most a third of the longer word changed (and at least one edit allowed).
  if (best && best_distance * 3 <= std::max<std::size_t>(std::max(word.size(), best->size()), 3)) {
    return best;
  }
  return std::nullopt;
}

std::string did_you_mean(std::string_view word, const std::vector<std::string> &candidates) {
  const auto match = nearest_match(word, candidates);
  return match ? ", did you mean '" + *match + "'?" : std::string();
}

std::string describe_type(const toml::node &node) {
  switch (node.type()) {
  case toml::node_type::string:
    return "a string";
  case toml::node_type::integer:
    return "an integer";
  case toml::node_type::floating_point:
    return "a floating-point number";
  case toml::node_type::boolean:
    return "a boolean";
  case toml::node_type::table:
    return "a table";
  case toml::node_type::array:
    return "an array";
  case toml::node_type::date:
  case toml::node_type::time:
  case toml::node_type::date_time:
    return "a date/time";
  default:
    return "an unknown value";
  }
}

std::string format_number(double value) {
  if (std::isinf(value)) {
    return value > 0 ? "inf" : "-inf";
  }
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

double unit_to_si(std::string_view unit) {
  if (unit == "deg") {
    return units::deg;
  }
  if (unit == "deg/s") {
    return units::deg;
  }
  if (unit == "kn") {
    return units::knot;
  }
  if (unit == "rpm") {
    return 1.0 / 60.0;
  }
  return 1.0;
}

std::string join(const std::vector<std::string> &items, std::string_view separator) {
  std::string text;
  for (std::size_t i = 0; i < items.size(); ++i) {
    text += (i == 0 ? "" : std::string(separator)) + items[i];
  }
  return text;
}

} // namespace vtank::config
