#include "viewer/time_spec.h"

#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <utility>

namespace sf {
namespace {

constexpr std::array<std::pair<std::string_view, double>, 5> kUnits = {
    {{"s", 1.0}, {"sec", 1.0}, {"m", 60.0}, {"min", 60.0}, {"h", 3600.0}}};
/// Longer than any simulation (run.max_time_s is at most 1e7 s).
constexpr double kMaxTime_s = 1.0e9;

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

[[noreturn]] void fail(std::string_view spec) {
  throw TimeSpecError("bad time '" + printable_input(spec) +
                      "': expected a number with a unit, e.g. 90s, 0.25m, 2.75min or 1h");
}

}  // namespace

std::string printable_input(std::string_view text) {
  constexpr std::size_t kMaxBytes = 200;  // as experiment/config.h kMaxQuotedChars
  std::string out;
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte >= 0x20 && byte != 0x7f) {
      out += c;
    } else {
      std::array<char, 8> hex{};
      std::snprintf(hex.data(), hex.size(), "\\x%02x", byte);
      out += hex.data();
    }
    if (out.size() > kMaxBytes) break;
  }
  if (out.size() <= kMaxBytes) return out;
  std::size_t end = kMaxBytes - 3;
  while (end > 0 && (static_cast<unsigned char>(out[end]) & 0xC0) == 0x80) --end;
  return out.substr(0, end) + "...";
}

double parse_time_spec_s(std::string_view raw) {
  const std::string_view spec = trim(raw);
  std::size_t split = 0;
  while (split < spec.size() &&
         (std::isdigit(static_cast<unsigned char>(spec[split])) || spec[split] == '.')) {
    ++split;
  }
  double value = 0.0;
  const auto [end, ec] = std::from_chars(spec.data(), spec.data() + split, value);
  if (split == 0 || ec != std::errc() || end != spec.data() + split) fail(raw);
  const std::string_view unit = trim(spec.substr(split));
  for (const auto& [name, seconds] : kUnits) {
    if (unit == name) {
      const double t = value * seconds;
      if (!std::isfinite(t) || t < 0.0 || t > kMaxTime_s) fail(raw);
      return t;
    }
  }
  fail(raw);
}

std::vector<double> parse_time_list_s(std::string_view list) {
  std::vector<double> times;
  while (true) {
    const std::size_t comma = list.find(',');
    times.push_back(parse_time_spec_s(list.substr(0, comma)));
    if (comma == std::string_view::npos) break;
    list.remove_prefix(comma + 1);
  }
  return times;
}

std::string frame_file_stem(double time_s) {
  std::array<char, 64> buffer{};
  std::snprintf(buffer.data(), buffer.size(), "frame_%09.2fs", time_s);
  return buffer.data();
}

}  // namespace sf
