#include "config/config_limits.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "motion/physics.h"
#include "sim/algorithms.h"
#include "world/failures.h"
#include "world/resource_layout.h"
#include "world/start_placement.h"

namespace sf {

namespace {

constexpr double kBytesPerRobot = 1024.0;   // measured: ~0.4 KB (CPFA) to ~1.5 KB (ARPC)
constexpr double kBytesPerResource = 64.0;  // measured: ~65 B

RunBudget run_budget(const SimConfig& c) {
  return {controller_context(c), c.run.max_time_s, robot_ticks(c), kMaxRobotTicksPerRun};
}

std::optional<std::string> memory_problem(const SimConfig& c) {
  const double bytes = estimated_run_memory_bytes(c);
  if (bytes <= kMaxRunMemoryBytes) return std::nullopt;
  const std::string keys = algorithm_cost(c, run_budget(c)).memory_keys;
  const std::string culprit = keys.empty() ? "swarm.robots' x 'resources.count" : keys;
  return fmt::format(
      "keys '{}': one run would need about {:.3g} GB of memory, more than the {:.3g} GB limit; "
      "lower them",
      culprit, bytes / 1e9, kMaxRunMemoryBytes / 1e9);
}

/// The key a layout problem is blamed on: the file a `file` layout reads, else the count.
std::string_view layout_key(const ResourceParams& r) {
  if (r.distribution != Distribution::kFile) return "resources.count";
  if (!r.file.empty() && r.density_mask.empty()) return "resources.file";
  if (!r.density_mask.empty() && r.file.empty()) return "resources.density_mask";
  return "resources.distribution";
}

}  // namespace

double robot_ticks(const SimConfig& c) {
  return static_cast<double>(c.swarm.robots) * c.run.max_time_s *
         static_cast<double>(c.run.ticks_per_second);
}

double estimated_run_work(const SimConfig& c) {
  return robot_ticks(c) + algorithm_cost(c, run_budget(c)).work;
}

double estimated_run_memory_bytes(const SimConfig& c) {
  const auto robots = static_cast<double>(c.swarm.robots);
  return robots * kBytesPerRobot + static_cast<double>(c.resources.count) * kBytesPerResource +
         algorithm_cost(c, run_budget(c)).memory_bytes;
}

std::optional<std::string> config_problem(const SimConfig& c) {
  if (c.run.ticks_per_second % 2 != 0)
    return fmt::format(
        "key 'run.ticks_per_second': expected an even integer (decisions run every tps/2 ticks), "
        "got {}",
        c.run.ticks_per_second);
  if (robot_ticks(c) > kMaxRobotTicksPerRun)
    return fmt::format(
        "keys 'swarm.robots' x 'run.max_time_s' x 'run.ticks_per_second': {:.3g} robot-ticks is "
        "more than the {:.3g} one run may take; lower one of them",
        robot_ticks(c), kMaxRobotTicksPerRun);
  if (auto problem = section_problem(c)) return problem;
  if (auto problem = drive_model_problem(c.motion, c.run.ticks_per_second)) return problem;
  if (auto problem = memory_problem(c)) return problem;
  if (auto problem = algorithm_problem(c, run_budget(c))) return problem;
  if (auto problem = resource_layout_problem(c.arena, c.resources))
    return fmt::format("key '{}': {}", layout_key(c.resources), *problem);
  if (auto problem =
          start_placement_problem(c.swarm.robots, c.swarm.placement, c.swarm.spacing_m, c.arena))
    return fmt::format("key 'swarm.robots': {}", *problem);
  if (auto problem = failure_problem(c.failures, c.swarm.robots)) return problem;
  // Two neighbours jittered toward each other must not overlap: 2 sqrt(2) jitter of the gap.
  if (c.swarm.placement != Placement::kRandom &&
      2.0 * std::sqrt(2.0) * c.swarm.jitter_m >= c.swarm.spacing_m - 2.0 * kRobotRadius_m)
    return fmt::format(
        "key 'swarm.jitter_m': {} m would let robots {} m apart overlap; expected less than {} m",
        c.swarm.jitter_m, c.swarm.spacing_m,
        (c.swarm.spacing_m - 2.0 * kRobotRadius_m) / (2.0 * std::sqrt(2.0)));
  return std::nullopt;
}

}  // namespace sf
