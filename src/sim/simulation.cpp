#include "sim/simulation.h"

#include <array>
#include <stdexcept>
#include <string>

#include "sim/registry.h"
#include "sim/world_runner.h"

namespace sf {

namespace {

using RunFunction = RunResult (*)(const SimConfig&, const RunHooks*);

/// One WorldRunner instantiation per row of the registry, indexed by swarm.algorithm.
template <class... Rows>
constexpr std::array<RunFunction, sizeof...(Rows)> run_functions(AlgorithmTable<Rows...>) {
  return {&run_algorithm<typename Rows::Ctrl>...};
}
constexpr auto kRunFunctions = run_functions(Registry{});

}  // namespace

RunResult simulate(const SimConfig& config, const RunHooks* hooks) {
  const auto index = static_cast<std::size_t>(config.swarm.algorithm);
  if (config.swarm.algorithm < 0 || index >= kRunFunctions.size())
    throw std::invalid_argument("swarm.algorithm " + std::to_string(config.swarm.algorithm) +
                                " is not built into this swarmforage");
  return kRunFunctions[index](config, hooks);
}

}  // namespace sf
