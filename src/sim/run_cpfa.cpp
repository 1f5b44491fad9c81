#include "controllers/cpfa/cpfa_controller.h"
#include "sim/algorithms.h"
#include "sim/world_runner.h"

namespace sf {

RunResult run_cpfa(const SimConfig& config, const RunHooks* hooks) {
  return run_algorithm<CpfaController>(config, hooks);
}

}  // namespace sf
