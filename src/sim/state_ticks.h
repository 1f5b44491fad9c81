#pragma once
// Robot time per controller state, summed over the swarm: the telemetry CPFA-ARGoS's
// instrumented runs report (data/argos/README.md: one count per ControlStep call, by the state
// the robot is in when the call starts). Counted on transitions, not per tick: a robot's
// current state and the tick it entered it are kept, and a change adds the whole stay, so the
// cost is one comparison per robot that acts in a tick.
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace sf {

class StateTicks {
 public:
  /// `initial[i]` is robot i's state before the first tick (tick 1 is its first counted tick).
  StateTicks(std::size_t states, std::span<const std::uint8_t> initial)
      : ticks_(states, 0), current_(initial.begin(), initial.end()), entered_(initial.size(), 1) {}

  /// Robot `robot` is in `state` after acting at `tick`; the tick itself counts for the state
  /// it started in.
  void note(std::uint32_t robot, std::uint8_t state, std::int64_t tick) {
    if (state == current_[robot]) [[likely]]
      return;
    ticks_[current_[robot]] += tick - entered_[robot] + 1;
    entered_[robot] = tick + 1;
    current_[robot] = state;
  }

  /// Per state, robot-ticks up to and including `last_tick`.
  std::vector<std::int64_t> totals(std::int64_t last_tick) const {
    std::vector<std::int64_t> totals = ticks_;
    for (std::size_t i = 0; i < current_.size(); ++i)
      if (last_tick >= entered_[i]) totals[current_[i]] += last_tick - entered_[i] + 1;
    return totals;
  }

  /// Appends "robot_ticks_<state>" for every state (names with '-' written with '_').
  void append_extras(std::span<const std::string_view> names, std::int64_t last_tick,
                     std::vector<std::pair<std::string, double>>& extras) const {
    const auto counts = totals(last_tick);
    for (std::size_t s = 0; s < counts.size() && s < names.size(); ++s) {
      std::string key = "robot_ticks_" + std::string(names[s]);
      for (char& c : key)
        if (c == '-') c = '_';
      extras.emplace_back(std::move(key), static_cast<double>(counts[s]));
    }
  }

 private:
  std::vector<std::int64_t> ticks_;
  std::vector<std::uint8_t> current_;
  std::vector<std::int64_t> entered_;
};

}  // namespace sf
