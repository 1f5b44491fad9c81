#include "cli/replay_command.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>

#include "sim/algorithms.h"
#include "sim/simulation.h"
#include "viewer/replay_html.h"

namespace sf {

std::string replay_title(const SimConfig& config) {
  std::string algorithm(algorithm_name(config));
  std::transform(algorithm.begin(), algorithm.end(), algorithm.begin(),
                 [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  return fmt::format("{} \u00b7 seed {} \u00b7 {} robots \u00b7 {} {} resources \u00b7 {} m arena",
                     algorithm, config.run.seed, config.swarm.robots, config.resources.count,
                     kDistributionNames[static_cast<std::size_t>(config.resources.distribution)],
                     config.arena.size_m);
}

RunResult simulate_with_replay(const SimConfig& config, const ReplayOptions& options,
                               std::size_t* recording_bytes) {
  Recorder recorder(options.every_ticks);
  RunResult result = simulate(config, &recorder.hooks());
  recorder.finish(result.events);
  write_replay_html(options.path, recorder.bytes(),
                    options.title.empty() ? replay_title(config) : options.title);
  if (recording_bytes) *recording_bytes = recorder.bytes().size();
  return result;
}

}  // namespace sf
