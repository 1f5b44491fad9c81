#pragma once
// Progress reporting for long sweeps on stderr: a one-line bar redrawn at most 10 times a
// second on a terminal, plain lines every 10 s or 10 % otherwise. Reads the wall clock,
// which only ever affects what is printed.
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <string>

namespace sf {

enum class ProgressStyle { kNone, kBar, kLines };

/// kBar if `stream` is a terminal, else kLines; kNone when quiet.
ProgressStyle progress_style_for(std::FILE* stream, bool quiet);

/// "2h05m", "3m07s", "12s".
std::string format_duration(double seconds);

/// done/total in whole percent, rounded down: 100 only once done == total (99 % of 1000
/// runs is 990 to 999 of them), 0 before the first.
int progress_percent(std::int64_t done, std::int64_t total);

class Progress {
 public:
  /// `already_done` runs count towards done/total but not towards the rate.
  Progress(std::string label, std::int64_t total, std::int64_t already_done, ProgressStyle style,
           std::FILE* out = stderr);

  void add_finished(bool failed);
  /// Redraws the bar or prints a line if it is due.
  void refresh();
  /// Removes the bar, so the caller can print a summary line.
  void clear();
  /// Prints a message above the bar (which is redrawn on the next refresh).
  void message(const std::string& line);

  std::int64_t done() const { return done_; }
  std::int64_t finished_now() const { return finished_now_; }
  std::int64_t failed() const { return failed_; }
  double elapsed_s() const;
  /// Runs per second in this session (0 before the first run).
  double rate_per_s() const;

 private:
  using Clock = std::chrono::steady_clock;
  std::string status_text() const;
  void draw_bar();

  std::string label_;
  std::int64_t total_;
  std::int64_t done_;
  std::int64_t finished_now_ = 0;
  std::int64_t failed_ = 0;
  ProgressStyle style_;
  std::FILE* out_;
  Clock::time_point start_ = Clock::now();
  Clock::time_point last_draw_;
  std::int64_t last_line_decile_ = 0;
  bool bar_visible_ = false;
};

}  // namespace sf
