// What an ARPC run costs beyond the robots and resources (ArpcController::cost, ::problem):
// the points robots record, kept in their memories and in the nest's map, and the work of
// checking and clustering them (config/config_limits.h adds these to every run's estimate).
#include <fmt/format.h>

#include <algorithm>

#include "controllers/arpc/arpc_controller.h"

namespace sf {

namespace {

constexpr double kBytesPerMemoryPoint = 16.0;  // one Vec2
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

ArpcPoints arpc_points(const RunBudget& b, const ArpcParams& arpc) {
  ArpcPoints a;
  if (arpc.problem()) return a;
  const ControllerContext& c = b.context;
  const ArpcSettings settings = resolve_arpc_settings(c, arpc);
  const double tps = static_cast<double>(c.ticks_per_second);
  const double period_s = static_cast<double>(settings.record_period_ticks) / tps;
  const double rate = std::min(1.0 / period_s, c.forward_speed_mps / settings.alpha_m);
  const auto robots = static_cast<double>(c.robots);
  a.per_robot = b.max_time_s * rate;
  a.memory = settings.bounded_memory ? std::min(static_cast<double>(settings.lambda), a.per_robot)
                                     : a.per_robot;  // unbounded: a trip may last the whole run
  a.at_nest = robots * a.per_robot;
  const double updates = b.max_time_s * tps / static_cast<double>(settings.update_period_ticks);
  a.extra_work = robots * a.per_robot * a.memory / kScanStepsPerRobotTick +
                 updates * a.at_nest / 2.0 / kMapStepsPerRobotTick;
  if (settings.bounded_memory)  // the ring buffers are reserved in full
    a.memory_bytes = robots * static_cast<double>(settings.lambda) * kBytesPerMemoryPoint;
  a.map_bytes = a.at_nest * kBytesPerMapPoint;
  return a;
}

}  // namespace

RunCost ArpcController::cost(const RunBudget& budget, const CpfaParams&, const ArpcParams& arpc) {
  const ArpcPoints a = arpc_points(budget, arpc);
  RunCost cost;
  cost.memory_bytes = a.memory_bytes + a.map_bytes;
  cost.memory_keys = a.memory_bytes >= a.map_bytes
                         ? "swarm.robots' x 'arpc.lambda"
                         : "swarm.robots' x 'run.max_time_s' / 'arpc.rho_s' or 'arpc.alpha_m";
  cost.work = a.extra_work;
  return cost;
}

std::optional<std::string> ArpcController::problem(const RunBudget& budget, const CpfaParams&,
                                                   const ArpcParams& arpc) {
  const ArpcPoints a = arpc_points(budget, arpc);
  if (budget.robot_ticks + a.extra_work <= budget.max_robot_ticks) return std::nullopt;
  return fmt::format(
      "keys 'arpc.rho_s' / 'arpc.alpha_m' x 'run.max_time_s' x 'swarm.robots': ARPC may record "
      "up to {:.3g} points per robot ({:.3g} in all); checking and clustering them costs about "
      "{:.3g} robot-tick equivalents on top of the run's {:.3g} robot-ticks, more than the "
      "{:.3g} one run may take; raise arpc.rho_s or arpc.alpha_m, or lower arpc.lambda, "
      "run.max_time_s or swarm.robots",
      a.per_robot, a.at_nest, a.extra_work, budget.robot_ticks, budget.max_robot_ticks);
}

}  // namespace sf
