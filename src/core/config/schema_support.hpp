#pragma once
/// Helpers behind config::Schema: suggestions, type names, units, value formatting.
#include <toml++/toml.h>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace vtank::config {

/// Levenshtein edit distance (for "did you mean").
std::size_t edit_distance(std::string_view a, std::string_view b);

/// The candidate closest to `word`, if it is close enough to be a plausible typo.
std::optional<std::string> nearest_match(std::string_view word,
                                         const std::vector<std::string> &candidates);

/// ", did you mean 'x'?" or "" when nothing is close.
std::string did_you_mean(std::string_view word, const std::vector<std::string> &candidates);

/// "a string", "an integer", "a table", ... for messages.
std::string describe_type(const toml::node &node);

/// Shortest round-trip text of a number ("0.25", "1e-06", "35").
std::string format_number(double value);

/// Factor from a user unit to SI ("deg" -> pi/180, "kn" -> 1852/3600, "rpm" -> 1/60, ...);
/// units without a conversion give 1.
double unit_to_si(std::string_view unit);

/// "a, b, c" joined.
std::string join(const std::vector<std::string> &items, std::string_view separator = ", ");

} // namespace vtank::config
