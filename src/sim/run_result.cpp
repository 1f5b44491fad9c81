#include "sim/run_result.h"

namespace sf {

namespace {
std::vector<double> times_of(const std::vector<ResourceEvent>& events, EventKind kind) {
  std::vector<double> times;
  for (const auto& e : events)
    if (e.kind == kind) times.push_back(e.time_s);
  return times;
}
}  // namespace

std::vector<double> RunResult::pickup_times_s() const {
  return times_of(events, EventKind::kPickup);
}
std::vector<double> RunResult::delivery_times_s() const {
  return times_of(events, EventKind::kDelivery);
}

Milestones compute_milestones(const std::vector<double>& sorted_times_s, std::int64_t total) {
  Milestones milestones{};
  if (total <= 0) return milestones;
  for (int k = 1; k <= kMilestoneCount; ++k) {
    // smallest count with 10 * count >= k * total
    const std::int64_t needed = (k * total + 9) / 10;
    if (needed >= 1 && needed <= static_cast<std::int64_t>(sorted_times_s.size()))
      milestones[k - 1] = sorted_times_s[needed - 1];
  }
  return milestones;
}

}  // namespace sf
