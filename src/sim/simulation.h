#pragma once
// Entry point of the simulator: one run = simulate(config). Pure function of the
// config (which includes run.seed); the optional hooks only observe.
#include <cstdint>
#include <functional>

#include "sim/run_result.h"
#include "sim/sim_config.h"
#include "sim/snapshot.h"

namespace sf {

struct RunHooks {
  /// Called once before the first tick.
  std::function<void(const SceneInfo&)> on_start;
  /// Called with a snapshot every `sample_every_ticks` ticks (and at tick 0 and the last tick).
  std::function<void(const Snapshot&)> on_sample;
  std::int64_t sample_every_ticks = 0;  ///< 0 = never sample
};

RunResult simulate(const SimConfig& config, const RunHooks* hooks = nullptr);

}  // namespace sf
