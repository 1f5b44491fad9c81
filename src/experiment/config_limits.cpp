#include "experiment/config_limits.h"

#include <fmt/format.h>

#include <algorithm>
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
constexpr double kBytesPerMapPoint = 32.0;     // a cluster member or singleton, with its index
// ARPC's extra work, in robot-tick equivalents: memory scans (a robot checks every point of
// its memory before recording one) and the nest's map updates (each update touches the
// points reported so far). Calibrated on runs at rho = 1 tick and alpha ~ 1 mm (16 to 64
// robots, 1800 to 3600 s), where the bounds below overestimate the points about 8-fold.
constexpr double kScanStepsPerRobotTick = 2048.0;
constexpr double kMapStepsPerRobotTick = 128.0;

/// ARPC's recording bounds: points per robot and points at the nest (all robots).
struct ArpcPoints {
  double per_robot = 0.0;   ///< at most one per record period and one per alpha of travel
  double memory = 0.0;      ///< points a robot's memory holds (lambda, or a whole trip)
  double at_nest = 0.0;     ///< every point recorded ends in the map (members, singletons)
  double extra_work = 0.0;  ///< robot-tick equivalents on top of robot_ticks
  double memory_bytes = 0.0;
  double map_bytes = 0.0;
};

ArpcPoints arpc_points(const SimConfig& c) {
  ArpcPoints a;
  if (c.swarm.algorithm != Algorithm::kArpc || arpc_params_problem(c.arpc)) return a;
  const ArpcSettings settings = resolve_arpc_settings(c);
  const double tps = static_cast<double>(c.run.ticks_per_second);
  const double period_s = static_cast<double>(settings.record_period_ticks) / tps;
  const double rate = std::min(1.0 / period_s, c.motion.forward_speed_mps / settings.alpha_m);
  const auto robots = static_cast<double>(c.swarm.robots);
  a.per_robot = c.run.max_time_s * rate;
  a.memory = settings.bounded_memory ? std::min(static_cast<double>(settings.lambda), a.per_robot)
                                     : a.per_robot;  // unbounded: a trip may last the whole run
  a.at_nest = robots * a.per_robot;
  const double updates = c.run.max_time_s * tps / static_cast<double>(settings.update_period_ticks);
  a.extra_work = robots * a.per_robot * a.memory / kScanStepsPerRobotTick +
                 updates * a.at_nest / 2.0 / kMapStepsPerRobotTick;
  if (settings.bounded_memory)  // the ring buffers are reserved in full
    a.memory_bytes = robots * static_cast<double>(settings.lambda) * kBytesPerMemoryPoint;
  a.map_bytes = a.at_nest * kBytesPerMapPoint;
  return a;
}

std::optional<std::string> arpc_work_problem(const SimConfig& c) {
  const ArpcPoints a = arpc_points(c);
  if (robot_ticks(c) + a.extra_work <= kMaxRobotTicksPerRun) return std::nullopt;
  return fmt::format(
      "keys 'arpc.rho_s' / 'arpc.alpha_m' x 'run.max_time_s' x 'swarm.robots': ARPC may record "
      "up to {:.3g} points per robot ({:.3g} in all); checking and clustering them costs about "
      "{:.3g} robot-tick equivalents on top of the run's {:.3g} robot-ticks, more than the "
      "{:.3g} one run may take; raise arpc.rho_s or arpc.alpha_m, or lower arpc.lambda, "
      "run.max_time_s or swarm.robots",
      a.per_robot, a.at_nest, a.extra_work, robot_ticks(c), kMaxRobotTicksPerRun);
}

std::optional<std::string> memory_problem(const SimConfig& c) {
  const double bytes = estimated_run_memory_bytes(c);
  if (bytes <= kMaxRunMemoryBytes) return std::nullopt;
  std::string culprit = "swarm.robots' x 'resources.count";
  if (c.swarm.algorithm == Algorithm::kArpc) {
    const ArpcPoints a = arpc_points(c);
    culprit = a.memory_bytes >= a.map_bytes
                  ? "swarm.robots' x 'arpc.lambda"
                  : "swarm.robots' x 'run.max_time_s' / 'arpc.rho_s' or 'arpc.alpha_m";
  }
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

double estimated_run_work(const SimConfig& c) { return robot_ticks(c) + arpc_points(c).extra_work; }

double estimated_run_memory_bytes(const SimConfig& c) {
  const auto robots = static_cast<double>(c.swarm.robots);
  double bytes =
      robots * kBytesPerRobot + static_cast<double>(c.resources.count) * kBytesPerResource;
  if (c.swarm.algorithm == Algorithm::kArpc) {
    const ArpcPoints a = arpc_points(c);
    bytes += a.memory_bytes + a.map_bytes;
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
  if (auto problem = arpc_work_problem(c)) return problem;
  if (c.swarm.algorithm == Algorithm::kGpfa)
    if (auto problem = gpfa_spiral_problem(c)) return problem;
  if (auto problem = resource_layout_problem(c.arena, c.resources))
    return fmt::format("key 'resources.count': {}", *problem);
  if (auto problem =
          start_placement_problem(c.swarm.robots, c.swarm.placement, c.swarm.spacing_m, c.arena))
    return fmt::format("key 'swarm.robots': {}", *problem);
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
