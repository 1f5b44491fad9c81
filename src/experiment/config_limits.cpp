#include "experiment/config_limits.h"

#include <fmt/format.h>

#include "controllers/arpc/arpc_settings.h"
#include "world/resource_layout.h"
#include "world/start_placement.h"

namespace sf {

std::optional<std::string> config_problem(const SimConfig& c) {
  if (c.run.ticks_per_second % 2 != 0)
    return fmt::format(
        "key 'run.ticks_per_second': expected an even integer (decisions run every tps/2 ticks), "
        "got {}",
        c.run.ticks_per_second);
  const double robot_ticks = static_cast<double>(c.swarm.robots) * c.run.max_time_s *
                             static_cast<double>(c.run.ticks_per_second);
  if (robot_ticks > kMaxRobotTicksPerRun)
    return fmt::format(
        "keys 'swarm.robots' x 'run.max_time_s' x 'run.ticks_per_second': {:.3g} robot-ticks is "
        "more than the {:.3g} one run may take; lower one of them",
        robot_ticks, kMaxRobotTicksPerRun);
  if (auto problem = arpc_params_problem(c.arpc)) return problem;
  if (auto problem = resource_layout_problem(c.arena, c.resources))
    return fmt::format("key 'resources.count': {}", *problem);
  if (auto problem = start_placement_problem(c.swarm.robots, c.swarm.placement, c.swarm.spacing_m,
                                             c.arena))
    return fmt::format("key 'swarm.robots': {}", *problem);
  return std::nullopt;
}

}  // namespace sf
