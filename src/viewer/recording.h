#pragma once
// The decoded form of a replay recording: what the viewer draws, already quantised
// (positions in units of `quantum_m`, heading and waypoint weight as bytes): the robots and
// the algorithm's layers, which the viewer knows only by kind (core/layers.h). The
// recorder produces exactly these values and the reader reproduces them bit for bit.
// Byte layout: docs/viewer.md ("Recording format").
#include <compare>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/layers.h"
#include "core/vec2.h"
#include "sim/run_result.h"

namespace sf {

inline constexpr std::uint8_t kRecordingVersion = 2;
inline constexpr char kRecordingMagic[4] = {'S', 'F', 'R', 'C'};
/// Position quantum: 1 mm (error <= 0.5 mm); zigzag varints keep any arena size exact.
inline constexpr double kPositionQuantum_m = 0.001;
inline constexpr int kHeadingSteps = 256;  ///< heading stored as a byte: error <= pi/256 rad
inline constexpr int kWeightSteps = 255;   ///< waypoint weight 0..1 stored as 0..255
/// Layers one recording may hold (a sample marks the changed ones in a bit mask).
inline constexpr std::size_t kMaxLayers = 32;

/// A quantised point (units of RecScene::quantum_m).
struct QPoint {
  std::int32_t x = 0;
  std::int32_t y = 0;
  auto operator<=>(const QPoint&) const = default;
};

/// A point of a layer: a tag (kPoints: e.g. the robot that recorded it) or a weight
/// (kWaypoints); the other stays 0.
struct RecPoint {
  QPoint p;
  std::int32_t tag = 0;
  std::uint8_t weight = 0;  ///< weight * 255
  auto operator<=>(const RecPoint&) const = default;
};

struct RecRobot {
  QPoint position;
  std::uint8_t heading = 0;  ///< heading_rad * 256 / 2pi, wrapped
  std::uint8_t state = 0;
  bool carrying = false;
  bool has_target = false;
  QPoint target;        ///< (0,0) when !has_target
  bool failed = false;  ///< stopped for good (docs/failures.md)
  bool operator==(const RecRobot&) const = default;
};

struct RecCircle {
  std::int64_t id = 0;
  QPoint center;
  std::int32_t radius = 0;  ///< quantum units
  std::int64_t count = 0;
  bool operator==(const RecCircle&) const = default;
};

struct RecGrid {
  int cols = 0;  ///< 0 = no grid
  int rows = 0;
  double cell_size_m = 0.0;
  Vec2 origin;
  std::vector<std::int32_t> counts;  ///< row-major
  bool same_geometry(const RecGrid& o) const {
    return cols == o.cols && rows == o.rows && cell_size_m == o.cell_size_m && origin == o.origin;
  }
};

/// One layer's content at a sample (the member its kind uses, core/layers.h).
struct RecLayer {
  std::vector<RecPoint> points;    ///< kPoints: a multiset in decoder order; kWaypoints: a list
  std::vector<RecCircle> circles;  ///< kCircles: sorted by id
  RecGrid grid;                    ///< kHeatmap
};

/// Full drawable state at one sample (the reader applies each sample's delta to it).
struct RecSample {
  std::int64_t tick = 0;
  std::vector<RecRobot> robots;
  std::vector<RecLayer> layers;  ///< index = RecScene::layers
};

/// A layer as recorded in the header (LayerSpec with its strings owned).
struct RecLayerSpec {
  std::string key;
  std::string label;
  LayerKind kind = LayerKind::kPoints;
  std::string color;
  std::string edge_color;
  bool operator==(const RecLayerSpec&) const = default;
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
  std::vector<RecLayerSpec> layers;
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
