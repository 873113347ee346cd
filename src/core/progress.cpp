#include "vtank/core/progress.hpp"

#include "vtank/core/log.hpp"

#include <algorithm>
#include <cmath>
#include <unistd.h>

namespace vtank {

std::string format_duration(double seconds) {
  const long total = std::lround(std::max(seconds, 0.0));
  const long hours = total / 3600;
  const long minutes = (total / 60) % 60;
  const long secs = total % 60;
  return hours > 0 ? fmt::format("{}:{:02}:{:02}", hours, minutes, secs)
                   : fmt::format("{}:{:02}", minutes, secs);
}

Progress::Progress(std::string label, double total)
    : label_(std::move(label)), total_(total), terminal_(isatty(STDERR_FILENO) == 1),
      start_(Clock::now()), last_draw_(start_) {}

Progress::~Progress() { finish(); }

double Progress::eta_seconds(double done) const {
  const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
  if (done <= 0.0 || total_ <= 0.0) {
    return -1.0;
  }
  return elapsed * (total_ - done) / done;
}

std::string Progress::bar_line(double done) const {
  constexpr int width = 30;
  const double fraction = total_ > 0.0 ? std::clamp(done / total_, 0.0, 1.0) : 1.0;
  const int filled = static_cast<int>(fraction * width);
  const double eta = eta_seconds(done);
  return fmt::format("{} [{}{}] {:5.1f}%  ETA {}", label_, std::string(filled, '#'),
                     std::string(width - filled, '.'), 100.0 * fraction,
                     eta < 0.0 ? std::string("--:--") : format_duration(eta));
}

void Progress::update(double done) {
  if (finished_ || log::level() > log::Level::info) {
    return;
  }
  last_done_ = done;
  const auto now = Clock::now();
  if (terminal_) {
    if (now - last_draw_ < std::chrono::milliseconds(100)) {
      return;
    }
    last_draw_ = now;
    std::fprintf(stderr, "\r%s", bar_line(done).c_str());
    std::fflush(stderr);
  } else if (now - last_draw_ >= plain_interval_) {
    last_draw_ = now;
    const double eta = eta_seconds(done);
    log::info("{}: {:.1f}% done, ETA {}", label_, total_ > 0 ? 100.0 * done / total_ : 100.0,
              eta < 0.0 ? std::string("unknown") : format_duration(eta));
  }
}

void Progress::finish() {
  if (finished_) {
    return;
  }
  finished_ = true;
  if (terminal_ && log::level() <= log::Level::info) {
    std::fprintf(stderr, "\r%s\n", bar_line(total_).c_str());
  }
}

} // namespace vtank
