#pragma once
// Time specifications for `swarmforage frames --at`: "90s", "0.25m", "2.75min", "1.5h".
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace sf {

/// A malformed time specification; what() is a complete one-line message.
class TimeSpecError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// Parses one time: a non-negative number followed by s/sec, m/min or h. Returns seconds.
double parse_time_spec_s(std::string_view spec);
/// Parses a comma-separated list of times ("0.25m,1.25m,30s"); at least one entry.
std::vector<double> parse_time_list_s(std::string_view list);
/// File stem of a frame at `time_s`: "frame_000975.00s" (sorts by time).
std::string frame_file_stem(double time_s);

/// User input as an error quotes it: control characters as \xHH (one line), at most 200
/// bytes (the last three "...").
std::string printable_input(std::string_view text);

}  // namespace sf
