#include "vtank/core/log.hpp"

#include "vtank/core/error.hpp"

#include <atomic>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <mutex>
#include <string>

namespace vtank::log {

namespace {
std::atomic<Level> current_level{Level::info};
std::mutex output_mutex;

const char *level_name(Level level) {
  switch (level) {
  case Level::debug:
    return "debug";
  case Level::info:
    return "info";
  case Level::warning:
    return "warning";
  case Level::error:
    return "error";
  default:
    return "";
  }
}
} // namespace

void set_level(Level level) { current_level = level; }
Level level() { return current_level; }

Level parse_level(std::string_view name) {
  for (Level candidate : {Level::debug, Level::info, Level::warning, Level::error, Level::quiet}) {
    if (name == level_name(candidate) || (candidate == Level::quiet && name == "quiet")) {
      return candidate;
    }
  }
  throw InputError("unknown log level '" + std::string(name) +
                   "'; valid levels: debug, info, warning, error, quiet");
}

void write(Level level, std::string_view message) {
  const auto now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm utc{};
  gmtime_r(&now, &utc);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%SZ", &utc);
  const std::lock_guard lock(output_mutex);
  std::fprintf(stderr, "%s [%s] %.*s\n", stamp, level_name(level), static_cast<int>(message.size()),
               message.data());
}

} // namespace vtank::log
