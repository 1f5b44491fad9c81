#include "experiment/config_limits.h"

#include <fmt/format.h>

#include <cmath>

#include "controllers/arpc/arpc_settings.h"
#include "controllers/gpfa/gpfa_geometry.h"
#include "world/resource_layout.h"
#include "world/start_placement.h"

namespace sf {

namespace {

constexpr double kBytesPerRobot = 1024.0;      // measured: ~0.4 KB (CPFA) to ~1.5 KB (ARPC)
constexpr double kBytesPerResource = 64.0;     // measured: ~65 B
constexpr double kBytesPerMemoryPoint = 16.0;  // one Vec2
constexpr double kBytesPerGpfaCell = 8.0;      // visit count + stamp

std::optional<std::string> memory_problem(const SimConfig& c) {
  const double bytes = estimated_run_memory_bytes(c);
  if (bytes <= kMaxRunMemoryBytes) return std::nullopt;
  std::string culprit = "swarm.robots' x 'resources.count";
  if (c.swarm.algorithm == Algorithm::kArpc) culprit = "swarm.robots' x 'arpc.lambda";
  if (c.swarm.algorithm == Algorithm::kGpfa) culprit = "arena.size_m' / 'gpfa.cell_size_m";
  return fmt::format(
      "keys '{}': one run would need about {:.3g} GB of memory, more than the {:.3g} GB limit; "
      "lower them",
      culprit, bytes / 1e9, kMaxRunMemoryBytes / 1e9);
}

}  // namespace

double robot_ticks(const SimConfig& c) {
  return static_cast<double>(c.swarm.robots) * c.run.max_time_s *
         static_cast<double>(c.run.ticks_per_second);
}

double estimated_run_memory_bytes(const SimConfig& c) {
  const auto robots = static_cast<double>(c.swarm.robots);
  double bytes =
      robots * kBytesPerRobot + static_cast<double>(c.resources.count) * kBytesPerResource;
  if (c.swarm.algorithm == Algorithm::kArpc && !arpc_params_problem(c.arpc)) {
    const ArpcSettings settings = resolve_arpc_settings(c);
    if (settings.bounded_memory)
      bytes += robots * static_cast<double>(settings.lambda) * kBytesPerMemoryPoint;
  }
  if (c.swarm.algorithm == Algorithm::kGpfa) {
    const double cols = std::ceil(c.arena.size_m / gpfa_cell_size_m(c) - 1e-9);
    bytes += cols * cols * kBytesPerGpfaCell;
  }
  return bytes;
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
  if (auto problem = arpc_params_problem(c.arpc)) return problem;
  if (auto problem = memory_problem(c)) return problem;
  if (c.swarm.algorithm == Algorithm::kGpfa)
    if (auto problem = gpfa_spiral_problem(c)) return problem;
  if (auto problem = resource_layout_problem(c.arena, c.resources))
    return fmt::format("key 'resources.count': {}", *problem);
  if (auto problem =
          start_placement_problem(c.swarm.robots, c.swarm.placement, c.swarm.spacing_m, c.arena))
    return fmt::format("key 'swarm.robots': {}", *problem);
  return std::nullopt;
}

}  // namespace sf
