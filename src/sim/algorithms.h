#pragma once
// What the registry (sim/registry.h) offers the layers above: every algorithm's name, layers,
// parameter checks and cost estimate, reached through the row of swarm.algorithm. The run
// functions are in sim/simulation.cpp.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "controllers/controller.h"
#include "sim/sim_config.h"

namespace sf {

/// swarm.algorithm's value ("cpfa").
std::string_view algorithm_name(const SimConfig& config);

/// The keys of the layers the built-in algorithms show the viewer (each once).
std::vector<std::string_view> algorithm_layer_keys();

/// The first problem of an algorithm section's values on their own (a params struct's
/// `problem()`), sections in order, whatever algorithm the run uses.
std::optional<std::string> section_problem(const SimConfig& config);
/// What the run's algorithm costs beyond robots and resources (its controller's `cost`).
RunCost algorithm_cost(const SimConfig& config, const RunBudget& budget);
/// What the run's algorithm refuses in `config` (its controller's `problem`).
std::optional<std::string> algorithm_problem(const SimConfig& config, const RunBudget& budget);

/// The keys that choose an algorithm or a variant of one ("swarm.algorithm", then each
/// section's kVariantKey: "arpc.variant"): they do not enter a sweep cell's seed.
const std::vector<std::string>& algorithm_selecting_keys();

}  // namespace sf
