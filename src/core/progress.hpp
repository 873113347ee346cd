#pragma once
/// Progress of a long run: a bar with percentage and ETA on a terminal, plain periodic log lines
/// otherwise (files, CI logs).
#include <chrono>
#include <cstdio>
#include <string>

namespace vtank {

class Progress {
public:
  /// `total` is the amount of work (e.g. simulated seconds or time steps).
  Progress(std::string label, double total);
  Progress(const Progress &) = delete;
  Progress &operator=(const Progress &) = delete;
  ~Progress();

  /// Reports that `done` of `total` is complete; redraws at most ten times a second on a terminal
  /// and writes a line every `plain_interval` of wall time otherwise.
  void update(double done);
  /// Ends the bar (called by the destructor if not called before).
  void finish();

  /// Whether progress goes to an interactive terminal.
  [[nodiscard]] bool is_terminal() const { return terminal_; }
  /// Estimated seconds remaining from the rate so far (negative when unknown).
  [[nodiscard]] double eta_seconds(double done) const;
  /// "[#####.....]  50.0%  ETA 0:12" — the bar line for a given completion.
  [[nodiscard]] std::string bar_line(double done) const;

  /// Wall time between plain lines (default 10 s).
  void set_plain_interval(std::chrono::duration<double> interval) { plain_interval_ = interval; }

private:
  using Clock = std::chrono::steady_clock;
  std::string label_;
  double total_;
  bool terminal_;
  bool finished_ = false;
  Clock::time_point start_;
  Clock::time_point last_draw_;
  std::chrono::duration<double> plain_interval_{10.0};
  double last_done_ = 0.0;
};

/// "1:05:07" / "3:09" for a number of seconds.
std::string format_duration(double seconds);

} // namespace vtank
