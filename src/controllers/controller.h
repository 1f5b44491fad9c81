#pragma once
// The controller interface. Each tick a robot's controller sees a Perception (its own pose,
// whether it is in the nest, its mover's target, and what its sensors report) and returns a
// Command; it never reaches into the world. Nest-side state (pheromone list, cluster map,
// visit grid) lives in the algorithm's Nest component, which a controller can talk to only
// while the robot is inside the nest (the pointer is null elsewhere).
//
// A controller type C used by sim/world_runner.h provides:
//   using Nest = ...;                                   // nest component type
//   C(const SimConfig&, std::int64_t robots);           // per-robot streams from run.seed
//   void step(std::uint32_t robot, const Perception&, Nest* nest_or_null, Command&);
//   std::uint8_t state_index(std::uint32_t robot) const;
//   static std::span<const std::string_view> state_names();
//   void fill_snapshot(Snapshot&) const;                // optional layers (cold path)
// and Nest provides:
//   Nest(const SimConfig&);
//   void pre_step(const TickClock&);   // before the robots act (e.g. pheromone decay)
//   void post_step(const TickClock&);  // after the robots acted (e.g. cluster map update)
//   void fill_snapshot(Snapshot&) const;
//   void append_extras(std::vector<std::pair<std::string, double>>&) const;
#include <cstdint>

#include "core/vec2.h"
#include "spatial/uniform_grid.h"

namespace sf {

/// Simulated time of the current tick.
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

/// Ground-truth resource sensing, as CPFA-ARGoS scans its global food list.
class ResourceSensor {
 public:
  ResourceSensor(const UniformGrid& grid) : grid_(grid) {}
  /// Lowest resource index within radius of p that is still on the floor, or -1.
  std::int32_t first_within(Vec2 p, double radius_m) const {
    std::int32_t best = -1;
    grid_.for_each_within(p, radius_m, [&](std::uint32_t index) {
      if (best < 0 || static_cast<std::int32_t>(index) < best)
        best = static_cast<std::int32_t>(index);
    });
    return best;
  }
  /// Resources on the floor within radius of p, not counting `excluded`.
  std::int64_t count_within(Vec2 p, double radius_m, std::int32_t excluded = -1) const {
    std::int64_t count = 0;
    grid_.for_each_within(p, radius_m, [&](std::uint32_t index) {
      if (static_cast<std::int32_t>(index) != excluded) ++count;
    });
    return count;
  }

 private:
  const UniformGrid& grid_;
};

struct Perception {
  TickClock clock;
  Vec2 position;
  double heading_rad = 0.0;
  bool in_nest = false;  ///< within the nest radius of the nest centre
  Vec2 target;           ///< the mover's current target (after any out-of-range replacement)
  const ResourceSensor* resources = nullptr;
};

struct Command {
  bool stop = false;  ///< cancel the running motion primitive (applied before set_target)
  bool set_target = false;
  Vec2 target;
  bool heading_to_nest = false;  ///< nest tolerances, no destination noise
  std::int32_t pickup = -1;      ///< resource to pick up now (must be within reach)
  bool deliver = false;          ///< drop the carried resource in the nest

  void go_to(Vec2 t, bool to_nest) {
    set_target = true;
    target = t;
    heading_to_nest = to_nest;
  }
};

}  // namespace sf
