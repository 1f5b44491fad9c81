#include "controllers/ddsa/ddsa_controller.h"
#include "sim/algorithms.h"
#include "sim/world_runner.h"

namespace sf {

RunResult run_ddsa(const SimConfig& config, const RunHooks* hooks) {
  return run_algorithm<DdsaController>(config, hooks);
}

}  // namespace sf
