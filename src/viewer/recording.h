#pragma once
// The decoded form of a replay recording: what the viewer draws, already quantised
// (positions in units of `quantum_m`, heading and pheromone weight as bytes). The
// recorder produces exactly these values and the reader reproduces them bit for bit.
// Byte layout: docs/viewer.md ("Recording format").
#include <compare>
#include <cstdint>
#include <string>
#include <vector>

#include "core/vec2.h"
#include "sim/run_result.h"

namespace sf {

inline constexpr std::uint8_t kRecordingVersion = 1;
inline constexpr char kRecordingMagic[4] = {'S', 'F', 'R', 'C'};
/// Position quantum: 1 mm (error <= 0.5 mm); zigzag varints keep any arena size exact.
inline constexpr double kPositionQuantum_m = 0.001;
inline constexpr int kHeadingSteps = 256;  ///< heading stored as a byte: error <= pi/256 rad
inline constexpr int kWeightSteps = 255;   ///< pheromone weight 0..1 stored as 0..255

/// A quantised point (units of RecScene::quantum_m).
struct QPoint {
  std::int32_t x = 0;
  std::int32_t y = 0;
  auto operator<=>(const QPoint&) const = default;
};

/// A quantised point with a tag (the robot that recorded a repulsive point).
struct TaggedPoint {
  QPoint p;
  std::int32_t tag = 0;
  auto operator<=>(const TaggedPoint&) const = default;
};

struct RecRobot {
  QPoint position;
  std::uint8_t heading = 0;  ///< heading_rad * 256 / 2pi, wrapped
  std::uint8_t state = 0;
  bool carrying = false;
  bool has_target = false;
  QPoint target;  ///< (0,0) when !has_target
  bool operator==(const RecRobot&) const = default;
};

struct RecPheromone {
  QPoint position;
  std::uint8_t weight = 0;  ///< weight * 255
  auto operator<=>(const RecPheromone&) const = default;
};

struct RecCluster {
  std::int64_t id = 0;
  QPoint center;
  std::int32_t radius = 0;  ///< quantum units
  std::int64_t visits = 0;
  std::vector<QPoint> members;  ///< order as held by the decoder (a multiset)
};

struct RecGrid {
  int cols = 0;  ///< 0 = no grid
  int rows = 0;
  double cell_size_m = 0.0;
  Vec2 origin;
  std::vector<std::int32_t> visits;  ///< row-major
  bool same_geometry(const RecGrid& o) const {
    return cols == o.cols && rows == o.rows && cell_size_m == o.cell_size_m && origin == o.origin;
  }
};

/// Full drawable state at one sample (the reader applies each sample's delta to it).
struct RecSample {
  std::int64_t tick = 0;
  std::vector<RecRobot> robots;
  std::vector<RecPheromone> pheromones;
  std::vector<TaggedPoint> repulsive;  ///< ARPC points recorded by robots, tag = robot
  std::vector<QPoint> singletons;      ///< ARPC reported points in no cluster
  std::vector<RecCluster> clusters;    ///< sorted by id
  RecGrid grid;
};

struct RecEvent {
  std::int64_t tick = 0;
  EventKind kind = EventKind::kPickup;
  std::int32_t robot = 0;
  std::int32_t resource = 0;
  QPoint position;
  bool operator==(const RecEvent&) const = default;
};

/// Header of a recording: the scene plus the sampling interval.
struct RecScene {
  double arena_size_m = 0.0;
  double nest_radius_m = 0.0;
  double robot_radius_m = 0.0;
  double ticks_per_second = 0.0;
  double quantum_m = kPositionQuantum_m;
  std::int64_t sample_every_ticks = 0;
  std::string algorithm;
  std::vector<std::string> state_names;
  std::vector<QPoint> resources;
  std::int64_t robot_count = 0;
};

std::int32_t quantise_length(double metres, double quantum_m);
QPoint quantise(Vec2 p, double quantum_m);
Vec2 to_metres(QPoint p, double quantum_m);
std::uint8_t quantise_heading(double heading_rad);
double heading_rad(std::uint8_t heading);
std::uint8_t quantise_weight(double weight);

/// What happened to each resource by `tick`: 0 = on the floor, 1 = carried, 2 = delivered.
enum class ResourceStatus : std::uint8_t { kRemaining, kCarried, kDelivered };
std::vector<ResourceStatus> resource_status_at(const RecScene& scene,
                                               const std::vector<RecEvent>& events,
                                               std::int64_t tick);

}  // namespace sf
