#pragma once
// What one run produces: counters, event lists and derived milestones. Plain data; the
// experiment layer serialises it (JSON, SQLite), the viewer reads the events.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/vec2.h"

namespace sf {

enum class EventKind : std::uint8_t { kPickup, kDelivery };

struct ResourceEvent {
  double time_s;
  EventKind kind;
  std::int32_t robot;
  std::int32_t resource;  ///< index into the initial resource layout
  Vec2 position;          ///< robot position at the event
};

/// What became of the resource a robot carried when it failed (failures.carried).
enum class FailedCarry : std::uint8_t { kNone, kDropped, kLost };

/// A robot that stopped for good (docs/failures.md).
struct FailureEvent {
  double time_s;
  std::int32_t robot;
  Vec2 position;           ///< where it stopped
  std::int32_t resource;   ///< the resource it carried, or -1
  FailedCarry carry;       ///< dropped or lost (kNone if it carried nothing)
  Vec2 resource_position;  ///< where a dropped resource lies now
};

inline constexpr int kMilestoneCount = 10;

/// One sample of a run's time series (sim/timeseries.h).
struct TimeSeriesSample {
  double time_s = 0.0;
  std::int64_t picked_up = 0;         ///< resources picked up by time_s
  std::int64_t collected = 0;         ///< delivered to the nest by time_s
  std::int32_t carrying = 0;          ///< robots holding a resource
  std::int32_t pheromones = 0;        ///< pheromone waypoints at the nest (CPFA, GPFA, ARPC)
  std::int32_t clusters = 0;          ///< ARPC repulsive clusters in the nest's map
  std::int32_t repulsive_points = 0;  ///< ARPC points recorded by robots, not yet reported
  std::int32_t cells_visited = 0;     ///< GPFA grid cells visited at least once
  std::vector<std::int32_t> robots_in_state;  ///< index = controller state (state_names)
  bool operator==(const TimeSeriesSample&) const = default;
};

/// A run's time series: a sample every `every_s` simulated seconds from t = 0, and one at
/// the end of the run. Empty unless the run was sampled.
struct TimeSeries {
  double every_s = 0.0;
  std::vector<std::string> state_names;  ///< the controller's states, '-' written '_'
  std::vector<TimeSeriesSample> samples;
  bool operator==(const TimeSeries&) const = default;
};
using Milestones = std::array<std::optional<double>, kMilestoneCount>;

struct RunResult {
  std::int64_t seed = 0;
  std::int64_t resources = 0;
  double sim_time_s = 0.0;
  std::int64_t ticks = 0;
  std::int64_t collected = 0;  ///< delivered to the nest
  std::int64_t picked_up = 0;
  std::vector<ResourceEvent> events;   ///< pickups and deliveries in time order
  std::vector<FailureEvent> failures;  ///< robot failures in time order (docs/failures.md)
  Milestones pickup_milestones_s{};    ///< time at which 10%, 20%, ... had been picked up
  Milestones delivery_milestones_s{};
  std::optional<double> last_pickup_s;
  /// Last delivery, if every resource that still exists (not lost by a failure) was delivered.
  std::optional<double> completion_s;
  double wall_s = 0.0;  ///< measured by the caller; the only non-deterministic field
  /// Algorithm telemetry (e.g. ARPC cluster counts), in insertion order, for --json and the store.
  std::vector<std::pair<std::string, double>> extras;
  TimeSeries timeseries;  ///< filled by sim/timeseries.h when asked for; empty otherwise

  std::vector<double> pickup_times_s() const;
  std::vector<double> delivery_times_s() const;
};

/// Milestone k (1..10) is the first time at which 10 * count >= k * total.
Milestones compute_milestones(const std::vector<double>& sorted_times_s, std::int64_t total);

}  // namespace sf
