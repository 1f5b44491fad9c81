#include "sweep/progress.h"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>

namespace sf {

namespace {
constexpr auto kBarPeriod = std::chrono::milliseconds(100);  // at most 10 redraws per second
constexpr auto kLinePeriod = std::chrono::seconds(10);
constexpr int kBarWidth = 28;
}  // namespace

ProgressStyle progress_style_for(std::FILE* stream, bool quiet) {
  if (quiet) return ProgressStyle::kNone;
  return isatty(fileno(stream)) ? ProgressStyle::kBar : ProgressStyle::kLines;
}

std::string format_duration(double seconds) {
  const auto s = static_cast<std::int64_t>(std::llround(std::max(seconds, 0.0)));
  if (s >= 3600) return fmt::format("{}h{:02}m", s / 3600, (s / 60) % 60);
  if (s >= 60) return fmt::format("{}m{:02}s", s / 60, s % 60);
  return fmt::format("{}s", s);
}

Progress::Progress(std::string label, std::int64_t total, std::int64_t already_done,
                   ProgressStyle style, std::FILE* out)
    : label_(std::move(label)),
      total_(total),
      done_(already_done),
      style_(style),
      out_(out),
      last_draw_(start_),
      last_line_decile_(total > 0 ? already_done * 10 / total : 0) {}

void Progress::add_finished(bool failed) {
  ++done_;
  ++finished_now_;
  if (failed) ++failed_;
}

double Progress::elapsed_s() const {
  return std::chrono::duration<double>(Clock::now() - start_).count();
}

double Progress::rate_per_s() const {
  const double elapsed = elapsed_s();
  return finished_now_ > 0 && elapsed > 0.0 ? static_cast<double>(finished_now_) / elapsed : 0.0;
}

int progress_percent(std::int64_t done, std::int64_t total) {
  if (total <= 0 || done >= total) return 100;
  if (done <= 0) return 0;
  return static_cast<int>(std::min<std::int64_t>(done * 100 / total, 99));  // rounded down
}

std::string Progress::status_text() const {
  const double rate = rate_per_s();
  const std::string eta = done_ >= total_ ? "0s"
                          : rate > 0.0 ? format_duration(static_cast<double>(total_ - done_) / rate)
                                       : "?";
  const std::string failed = failed_ ? fmt::format(", {} failed", failed_) : "";
  return fmt::format("{}/{} runs ({}%){}, {:.1f} runs/s, elapsed {}, ETA {}", done_, total_,
                     progress_percent(done_, total_), failed, rate, format_duration(elapsed_s()),
                     eta);
}

void Progress::draw_bar() {
  // Rounded down, so the bar is full only once the last run is stored.
  const int filled = total_ > 0 && done_ < total_
                         ? static_cast<int>(std::max<std::int64_t>(done_, 0) * kBarWidth / total_)
                         : kBarWidth;
  const std::string bar = std::string(filled, '#') + std::string(kBarWidth - filled, '.');
  fmt::print(out_, "\r{} [{}] {}\033[K", label_, bar, status_text());
  std::fflush(out_);
  bar_visible_ = true;
}

void Progress::refresh() {
  const auto now = Clock::now();
  if (style_ == ProgressStyle::kBar) {
    if (now - last_draw_ < kBarPeriod) return;
    last_draw_ = now;
    draw_bar();
  } else if (style_ == ProgressStyle::kLines) {
    const std::int64_t decile = total_ > 0 ? done_ * 10 / total_ : 10;
    if (decile == last_line_decile_ && now - last_draw_ < kLinePeriod) return;
    if (finished_now_ == 0) return;  // nothing new to say yet
    last_line_decile_ = decile;
    last_draw_ = now;
    fmt::print(out_, "{}: {}\n", label_, status_text());
    std::fflush(out_);
  }
}

void Progress::clear() {
  if (!bar_visible_) return;
  fmt::print(out_, "\r\033[K");
  std::fflush(out_);
  bar_visible_ = false;
}

void Progress::message(const std::string& line) {
  clear();
  fmt::print(out_, "{}\n", line);
  std::fflush(out_);
}

}  // namespace sf
