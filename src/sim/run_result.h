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

inline constexpr int kMilestoneCount = 10;
using Milestones = std::array<std::optional<double>, kMilestoneCount>;

struct RunResult {
  std::int64_t seed = 0;
  std::int64_t resources = 0;
  double sim_time_s = 0.0;
  std::int64_t ticks = 0;
  std::int64_t collected = 0;  ///< delivered to the nest
  std::int64_t picked_up = 0;
  std::vector<ResourceEvent> events;  ///< pickups and deliveries in time order
  Milestones pickup_milestones_s{};   ///< time at which 10%, 20%, ... had been picked up
  Milestones delivery_milestones_s{};
  std::optional<double> last_pickup_s;
  std::optional<double> completion_s;  ///< last delivery, if every resource was delivered
  double wall_s = 0.0;                 ///< measured by the caller; the only non-deterministic field
  /// Algorithm telemetry (e.g. ARPC cluster counts), in insertion order, for --json and the store.
  std::vector<std::pair<std::string, double>> extras;

  std::vector<double> pickup_times_s() const;
  std::vector<double> delivery_times_s() const;
};

/// Milestone k (1..10) is the first time at which 10 * count >= k * total.
Milestones compute_milestones(const std::vector<double>& sorted_times_s, std::int64_t total);

}  // namespace sf
