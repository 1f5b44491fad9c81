#include "world/failures.h"

#include <algorithm>
#include <numeric>

#include "core/rng.h"

namespace sf {

std::optional<std::string> failure_problem(const FailureParams& params, std::int64_t robots) {
  if (params.scheduled_robots > robots)
    return "keys 'failures.scheduled_robots' / 'swarm.robots': " +
           std::to_string(params.scheduled_robots) + " scheduled failures in a swarm of " +
           std::to_string(robots) + " robots; expected at most swarm.robots";
  return std::nullopt;
}

std::vector<double> failure_times_s(const FailureParams& params, std::int64_t robots,
                                    std::uint64_t seed) {
  if (!params.enabled()) return {};
  const auto n = static_cast<std::size_t>(robots);
  std::vector<double> times(n, kNeverFails_s);
  // Per-hour rate to per-second rate; each robot's stream gives one draw, so a robot's failure
  // time does not depend on the swarm size.
  if (params.rate_per_hour > 0.0) {
    const double rate_per_s = params.rate_per_hour / 3600.0;
    for (std::size_t i = 0; i < n; ++i)
      times[i] = Rng(seed, StreamPurpose::kFailure, i).exponential(rate_per_s);
  }
  if (params.scheduled_robots > 0) {
    // Partial Fisher-Yates: the first k entries are a uniform sample without replacement.
    std::vector<std::uint32_t> ids(n);
    std::iota(ids.begin(), ids.end(), 0u);
    Rng rng(seed, StreamPurpose::kFailure, kFailureScheduleStream);
    const auto k = std::min(n, static_cast<std::size_t>(params.scheduled_robots));
    for (std::size_t j = 0; j < k; ++j) {
      std::swap(ids[j], ids[j + rng.below(n - j)]);
      times[ids[j]] = std::min(times[ids[j]], params.scheduled_at_s);
    }
  }
  return times;
}

}  // namespace sf
