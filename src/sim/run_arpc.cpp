#include "controllers/arpc/arpc_controller.h"
#include "sim/algorithms.h"
#include "sim/world_runner.h"

namespace sf {

RunResult run_arpc(const SimConfig& config, const RunHooks* hooks) {
  return run_algorithm<ArpcController>(config, hooks);
}

}  // namespace sf
