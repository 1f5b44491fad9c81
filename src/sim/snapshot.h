#pragma once
// A sampled, read-only picture of the simulation for the viewer and recorders: robots and
// the algorithm's layers (core/layers.h). Filled on request every k ticks (cold path:
// allocation is fine here, never in the tick itself).
#include <cstdint>
#include <string_view>
#include <vector>

#include "core/layers.h"
#include "core/vec2.h"

namespace sf {

struct RobotSnapshot {
  Vec2 position;
  double heading_rad = 0.0;
  std::uint8_t state = 0;  ///< controller state index; name via Snapshot::state_names
  bool carrying = false;
  bool has_target = false;
  Vec2 target;
  bool failed = false;  ///< stopped for good (docs/failures.md)
};

struct Snapshot {
  std::int64_t tick = 0;
  double time_s = 0.0;
  std::vector<RobotSnapshot> robots;
  Layers layers;  ///< the algorithm's layers, index = SceneInfo::layers
};

/// Static description of a run for the viewer (written once at the start).
struct SceneInfo {
  double arena_size_m = 0.0;
  double nest_radius_m = 0.0;
  double robot_radius_m = 0.0;
  double ticks_per_second = 0.0;
  std::string_view algorithm;
  std::vector<std::string_view> state_names;  ///< index = RobotSnapshot::state
  std::vector<LayerSpec> layers;              ///< what Snapshot::layers hold
  std::vector<Vec2> resources;                ///< initial layout; index = resource id
};

}  // namespace sf
