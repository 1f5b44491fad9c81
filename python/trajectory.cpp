#include "trajectory.h"

#include <fmt/format.h>

#include "cli/run_command.h"
#include "config/config.h"

namespace sf {

namespace {
constexpr std::int64_t kMaxEveryTicks = 1'000'000;  // as `run --replay-every-ticks`
}  // namespace

void Trajectory::add(const Snapshot& snapshot) {
  if (!ticks.empty() && snapshot.tick <= ticks.back()) return;
  ticks.push_back(snapshot.tick);
  times_s.push_back(snapshot.time_s);
  for (const RobotSnapshot& robot : snapshot.robots) {
    positions_m.push_back(robot.position.x);
    positions_m.push_back(robot.position.y);
    headings_rad.push_back(robot.heading_rad);
    states.push_back(robot.state);
    carrying.push_back(robot.carrying ? 1 : 0);
  }
}

RunHooks trajectory_hooks(Trajectory& trajectory, std::int64_t every_ticks) {
  RunHooks hooks;
  hooks.sample_every_ticks = every_ticks;
  hooks.on_start = [&trajectory](const SceneInfo& scene) {
    trajectory.state_names.assign(scene.state_names.begin(), scene.state_names.end());
  };
  hooks.on_sample = [&trajectory](const Snapshot& snapshot) {
    trajectory.robots = static_cast<std::int64_t>(snapshot.robots.size());
    trajectory.add(snapshot);
  };
  return hooks;
}

void check_trajectory_fits(const SimConfig& config, std::int64_t every_ticks) {
  if (every_ticks < 1 || every_ticks > kMaxEveryTicks)
    throw ConfigError(
        fmt::format("every_ticks {}: expected an integer in [1, {}]", every_ticks, kMaxEveryTicks));
  check_recording_fits(config, every_ticks, "record", "every_ticks");
}

}  // namespace sf
