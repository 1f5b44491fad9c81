#pragma once
// Simulated time of the current tick, advanced once per tick by the world and read by every
// controller and nest.
#include <cstdint>

namespace sf {

struct TickClock {
  std::int64_t tick = 0;
  double time_s = 0.0;
  std::int64_t ticks_per_second = 16;
  bool half_second = true;  ///< tick mod (tps/2) == 0, computed once per tick

  /// The clock at `tick` (time = tick / tps).
  static TickClock at(std::int64_t tick, std::int64_t ticks_per_second) {
    return {tick, static_cast<double>(tick) / static_cast<double>(ticks_per_second),
            ticks_per_second, tick % (ticks_per_second / 2) == 0};
  }
  /// CPFA's half-second gate. Read by every robot every tick, hence precomputed: an integer
  /// division per robot-tick was a few percent of a run.
  bool decision_tick() const { return half_second; }
};

}  // namespace sf
