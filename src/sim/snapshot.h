#pragma once
// A sampled, read-only picture of the simulation for the viewer and recorders. Filled on
// request every k ticks (cold path: allocation is fine here, never in the tick itself).
#include <cstdint>
#include <string_view>
#include <vector>

#include "core/vec2.h"

namespace sf {

struct RobotSnapshot {
  Vec2 position;
  double heading_rad = 0.0;
  std::uint8_t state = 0;  ///< controller state index; name via Snapshot::state_names
  bool carrying = false;
  bool has_target = false;
  Vec2 target;
};

struct PheromoneSnapshot {
  Vec2 position;
  double weight = 0.0;  ///< 0..1
};

struct ClusterSnapshot {
  std::int64_t id = 0;
  Vec2 center;
  double radius_m = 0.0;
  std::int64_t visits = 0;
  std::vector<Vec2> members;  ///< points that formed the cluster (green in the paper's Fig. 2)
};

struct VisitGridSnapshot {
  int cols = 0;
  int rows = 0;
  double cell_size_m = 0.0;
  Vec2 origin;                       ///< lower-left corner of cell (0,0)
  std::vector<std::int32_t> visits;  ///< row-major, rows * cols
};

struct RecordedPoint {
  std::int32_t robot;
  Vec2 position;
};

struct Snapshot {
  std::int64_t tick = 0;
  double time_s = 0.0;
  std::vector<RobotSnapshot> robots;
  std::vector<PheromoneSnapshot> pheromones;  ///< CPFA waypoints at the nest
  std::vector<RecordedPoint>
      repulsive_points;                   ///< ARPC points recorded but not yet reported (yellow)
  std::vector<ClusterSnapshot> clusters;  ///< ARPC cluster map (magenta)
  std::vector<Vec2> singletons;           ///< ARPC memoised unclustered points
  VisitGridSnapshot visit_grid;           ///< GPFA visit counts (cols == 0 when absent)
};

/// Static description of a run for the viewer (written once at the start).
struct SceneInfo {
  double arena_size_m = 0.0;
  double nest_radius_m = 0.0;
  double robot_radius_m = 0.0;
  double ticks_per_second = 0.0;
  std::string_view algorithm;
  std::vector<std::string_view> state_names;  ///< index = RobotSnapshot::state
  std::vector<Vec2> resources;                ///< initial layout; index = resource id
};

}  // namespace sf
