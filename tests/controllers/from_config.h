#pragma once
// Controllers and nests from a SimConfig, as the simulator builds them (sim/sim_config.h:
// controller_context, make_controller), for tests that set configuration keys.
#include <cstdint>

#include "controllers/controller.h"
#include "sim/sim_config.h"

namespace sf::test {

/// The context of a run of `config` with `robots` robots.
inline ControllerContext context_for(const SimConfig& config, std::int64_t robots) {
  ControllerContext context = controller_context(config);
  context.robots = robots;
  return context;
}

/// The nest of a run of `config`, made by its controller as the simulator makes it.
template <Controller C>
typename C::Nest nest_for(const SimConfig& config) {
  const ControllerContext context = controller_context(config);
  return make_controller<C>(context, config).make_nest(context);
}

}  // namespace sf::test
