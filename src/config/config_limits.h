#pragma once
// Cross-field checks of a resolved configuration, done before any work starts, so that an
// impossible or absurd setup fails in a second rather than after an hour.
#include <optional>
#include <string>

#include "sim/sim_config.h"

namespace sf {

/// Upper bound on robot-ticks of one run (robots x ticks) accepted without complaint.
inline constexpr double kMaxRobotTicksPerRun = 2.0e11;

/// Upper bound on the memory one run may take (estimated_run_memory_bytes); sweeps run
/// several at once.
inline constexpr double kMaxRunMemoryBytes = 2.0 * 1024 * 1024 * 1024;
/// Upper bound on the robot-ticks of a whole sweep (every cell x replicates): 10^14 is
/// about a CPU-month; the paper's Experiment I needs 5e9.
inline constexpr double kMaxRobotTicksPerSweep = 1.0e14;

/// Robots x ticks of one run at its time limit.
double robot_ticks(const SimConfig& config);
/// The work of one run in robot-tick equivalents: robot_ticks plus the work the algorithm
/// estimates on top (its controller's `cost`; for ARPC, the work that grows faster than the
/// run: each recorded point checked against a robot's memory, the nest's map touching every
/// point reported so far).
double estimated_run_work(const SimConfig& config);
/// The memory of a run's largest tables, estimated before anything is allocated: robots
/// (~1 KB each), resources (~64 B), and what the algorithm estimates (ARPC ring-buffer
/// memories and the points its map can collect, the GPFA visit grid).
double estimated_run_memory_bytes(const SimConfig& config);

/// std::nullopt when the configuration can run; otherwise "key 'x.y': reason".
std::optional<std::string> config_problem(const SimConfig& config);

}  // namespace sf
