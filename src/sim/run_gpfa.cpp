#include "controllers/gpfa/gpfa_controller.h"
#include "sim/algorithms.h"
#include "sim/world_runner.h"

namespace sf {

RunResult run_gpfa(const SimConfig& config, const RunHooks* hooks) {
  return run_algorithm<GpfaController>(config, hooks);
}

}  // namespace sf
