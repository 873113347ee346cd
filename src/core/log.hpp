#pragma once
/// Logging with levels and timestamps to standard error.
///     log::info("turning circle: advance {:.2f} L", advance / L);
#include <fmt/format.h>

#include <string_view>

namespace vtank::log {

enum class Level { debug = 0, info = 1, warning = 2, error = 3, quiet = 4 };

/// Messages below this level are dropped (default: info).
void set_level(Level level);
[[nodiscard]] Level level();
/// Parses "debug", "info", "warning", "error", "quiet"; InputError otherwise.
Level parse_level(std::string_view name);

/// Writes "2026-12-14T17:43:16Z [info] message" to stderr (thread-safe, one line at a time).
void write(Level level, std::string_view message);

template <class... Args> void debug(fmt::format_string<Args...> format, Args &&...args) {
  if (level() <= Level::debug) {
    write(Level::debug, fmt::format(format, std::forward<Args>(args)...));
  }
}
template <class... Args> void info(fmt::format_string<Args...> format, Args &&...args) {
  if (level() <= Level::info) {
    write(Level::info, fmt::format(format, std::forward<Args>(args)...));
  }
}
template <class... Args> void warning(fmt::format_string<Args...> format, Args &&...args) {
  if (level() <= Level::warning) {
    write(Level::warning, fmt::format(format, std::forward<Args>(args)...));
  }
}
template <class... Args> void error(fmt::format_string<Args...> format, Args &&...args) {
  if (level() <= Level::error) {
    write(Level::error, fmt::format(format, std::forward<Args>(args)...));
  }
}

} // namespace vtank::log
