#include "viewer/recording.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace sf {

std::int32_t quantise_length(double metres, double quantum_m) {
  constexpr double kMax = std::numeric_limits<std::int32_t>::max();
  const double q = std::clamp(std::round(metres / quantum_m), -kMax, kMax);
  return static_cast<std::int32_t>(std::isfinite(q) ? q : 0.0);
}

QPoint quantise(Vec2 p, double quantum_m) {
  return {quantise_length(p.x, quantum_m), quantise_length(p.y, quantum_m)};
}

Vec2 to_metres(QPoint p, double quantum_m) { return {p.x * quantum_m, p.y * quantum_m}; }

std::uint8_t quantise_heading(double heading) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  if (!std::isfinite(heading)) return 0;
  const double turns = heading / kTwoPi - std::floor(heading / kTwoPi);
  const auto step = static_cast<int>(std::lround(turns * kHeadingSteps)) % kHeadingSteps;
  return static_cast<std::uint8_t>(step);
}

double heading_rad(std::uint8_t heading) {
  return heading * (2.0 * std::numbers::pi / kHeadingSteps);
}

std::uint8_t quantise_weight(double weight) {
  if (!(weight > 0.0)) return 0;
  return static_cast<std::uint8_t>(std::lround(std::min(weight, 1.0) * kWeightSteps));
}

std::vector<ResourceStatus> resource_status_at(const RecScene& scene,
                                               const std::vector<RecEvent>& events,
                                               std::int64_t tick) {
  std::vector<ResourceStatus> status(scene.resources.size(), ResourceStatus::kRemaining);
  for (const RecEvent& e : events) {
    if (e.tick > tick) break;
    if (e.resource < 0 || static_cast<std::size_t>(e.resource) >= status.size()) continue;
    status[e.resource] =
        e.kind == EventKind::kPickup ? ResourceStatus::kCarried : ResourceStatus::kDelivered;
  }
  return status;
}

}  // namespace sf
