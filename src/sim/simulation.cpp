#include "sim/simulation.h"

#include <stdexcept>
#include <string>

#include "sim/algorithms.h"

namespace sf {

namespace {

struct AlgorithmEntry {
  Algorithm algorithm;
  RunFunction run;
};

constexpr AlgorithmEntry kRegistry[] = {
    {Algorithm::kCpfa, run_cpfa},
    {Algorithm::kGpfa, run_gpfa},
    {Algorithm::kDdsa, run_ddsa},
    {Algorithm::kArpc, run_arpc},
};

}  // namespace

RunResult simulate(const SimConfig& config, const RunHooks* hooks) {
  for (const auto& entry : kRegistry)
    if (entry.algorithm == config.swarm.algorithm) return entry.run(config, hooks);
  throw std::invalid_argument(
      "swarm.algorithm '" +
      std::string(kAlgorithmNames[static_cast<size_t>(config.swarm.algorithm)]) +
      "' is not built into this swarmforage");
}

}  // namespace sf
