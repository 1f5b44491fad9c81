#pragma once
// Cross-field checks of a resolved configuration, done before any work starts, so that an
// impossible or absurd setup fails in a second rather than after an hour.
#include <optional>
#include <string>

#include "sim/sim_config.h"

namespace sf {

/// Upper bound on robot-ticks of one run (robots x ticks) accepted without complaint.
inline constexpr double kMaxRobotTicksPerRun = 2.0e11;

/// std::nullopt when the configuration can run; otherwise "key 'x.y': reason".
std::optional<std::string> config_problem(const SimConfig& config);

}  // namespace sf
