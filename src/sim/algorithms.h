#pragma once
// Compile-time registry of algorithms: one run function per controller type.
#include "sim/simulation.h"

namespace sf {

using RunFunction = RunResult (*)(const SimConfig&, const RunHooks*);

// Each is defined in sim/run_<algo>.cpp as run_algorithm<Controller>.
RunResult run_cpfa(const SimConfig& config, const RunHooks* hooks);
RunResult run_arpc(const SimConfig& config, const RunHooks* hooks);
RunResult run_gpfa(const SimConfig& config, const RunHooks* hooks);
RunResult run_ddsa(const SimConfig& config, const RunHooks* hooks);

}  // namespace sf
