#pragma once
// `swarmforage run ... --replay FILE [--replay-every-ticks K]`: run once with a recorder
// attached and write the self-contained replay page.
#include <cstdint>
#include <string>

#include "sim/run_result.h"
#include "sim/sim_config.h"
#include "viewer/recorder.h"

namespace sf {

struct ReplayOptions {
  std::string path;                                     ///< output .html
  std::int64_t every_ticks = kDefaultReplayEveryTicks;  ///< sampling interval, >= 1
  std::string title;                                    ///< empty = replay_title(config)
};

/// "ARPC · seed 1 · 16 robots · 48 random resources · 14 m arena"
std::string replay_title(const SimConfig& config);

/// Runs `config` with a recorder and writes the page. Throws std::invalid_argument for a
/// bad interval and std::runtime_error if the file cannot be written. `recording_bytes`
/// (optional) receives the size of the recording before base64.
RunResult simulate_with_replay(const SimConfig& config, const ReplayOptions& options,
                               std::size_t* recording_bytes = nullptr);

}  // namespace sf
