#pragma once
// The robots' sampled poses and states of one run, for the Python module's run(record=True):
// filled through the simulator's observe-only hooks (sim/simulation.h), as the viewer's
// Recorder is, and kept as plain arrays, sample-major, for numpy.
#include <cstdint>
#include <string>
#include <vector>

#include "sim/simulation.h"
#include "sim/snapshot.h"

namespace sf {

struct Trajectory {
  std::int64_t robots = 0;
  std::vector<std::string> state_names;  ///< index = a value of `states`
  std::vector<std::int64_t> ticks;       ///< per sample
  std::vector<double> times_s;           ///< per sample
  std::vector<double> positions_m;       ///< samples x robots x (x, y)
  std::vector<double> headings_rad;      ///< samples x robots
  std::vector<std::uint8_t> states;      ///< samples x robots: controller state index
  std::vector<std::uint8_t> carrying;    ///< samples x robots: 1 while holding a resource

  std::int64_t sample_count() const { return static_cast<std::int64_t>(ticks.size()); }
  /// Appends a snapshot; one whose tick is not after the last sample is ignored (the final
  /// sample may coincide with a regular one).
  void add(const Snapshot& snapshot);
};

/// Hooks that fill `trajectory` every `every_ticks` ticks (and at the first and last tick);
/// valid while `trajectory` lives.
RunHooks trajectory_hooks(Trajectory& trajectory, std::int64_t every_ticks);

/// Throws ConfigError unless every_ticks is in [1, 10^6] and the samples of `config`'s
/// longest run fit the per-run memory limit with the run (as `run --replay` checks).
void check_trajectory_fits(const SimConfig& config, std::int64_t every_ticks);

}  // namespace sf
