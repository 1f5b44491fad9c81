#pragma once
// The simulation loop for one controller type: params + state + controller + nest, and a
// tick made of named phases. Header template, instantiated once per row of the registry
// (sim/registry.h) in sim/simulation.cpp.
//
// Tick phases (docs/architecture.md):
//   1. advance the clock; robots whose failure time has come stop for good (docs/failures.md)
//   2. move: apply last tick's wheel commands, resolve contacts, re-index robots
//   3. nest pre-step (e.g. pheromone decay)
//   4. controllers, each robot in id order: sense -> controller step -> apply command
//      (pickup, delivery, target). A contested pickup goes to the lowest id, which acts first.
//   5. movers: collision avoidance from the proximity ring, then the running primitive or
//      the planner (WorldState::step_movers). A mover reads only its own state and positions,
//      which stay put within a tick, so running them after all controllers gives exactly the
//      results of interleaving them robot by robot, as the reference does.
//   6. nest post-step (e.g. cluster-map update)
//   7. end test: all resources delivered (or picked up), or the time limit
#include <cstdint>
#include <vector>

#include "controllers/controller.h"
#include "core/rng.h"
#include "motion/mover.h"
#include "motion/physics.h"
#include "sim/simulation.h"
#include "sim/state_ticks.h"
#include "sim/world_state.h"

namespace sf {

template <Controller C>
class WorldRunner {
 public:
  using Nest = typename C::Nest;

  explicit WorldRunner(const SimConfig& config)
      : config_(config),
        world_(config),
        context_(controller_context(config)),
        controller_(make_controller<C>(context_, config)),
        nest_(controller_.make_nest(context_)),
        state_ticks_(C::state_names().size(), initial_states()) {}

  RunResult run(const RunHooks* hooks) {
    const bool sampling = hooks && hooks->on_sample && hooks->sample_every_ticks > 0;
    if (hooks && hooks->on_start) hooks->on_start(scene_info());
    if (sampling) hooks->on_sample(snapshot());
    const auto max_ticks = static_cast<std::int64_t>(
        config_.run.max_time_s * static_cast<double>(config_.run.ticks_per_second));
    while (world_.clock.tick < max_ticks && !world_.finished(config_.run)) {
      tick();
      if (sampling && world_.clock.tick % hooks->sample_every_ticks == 0)
        hooks->on_sample(snapshot());
    }
    if (sampling && world_.clock.tick % hooks->sample_every_ticks != 0)
      hooks->on_sample(snapshot());
    RunResult result = world_.result();
    nest_.append_extras(result.extras);
    if constexpr (requires(const C& c) { c.append_extras(result.extras); })
      controller_.append_extras(result.extras);
    world_.append_motion_extras(result.extras);
    state_ticks_.append_extras(C::state_names(), world_.clock.tick, result.extras);
    return result;
  }

  const WorldState& world() const { return world_; }

 private:
  void tick() {
    world_.advance_clock();
    world_.fail_due_robots();
    world_.move_robots();
    nest_.pre_step(world_.clock);
    decide_all();
    world_.step_movers();
    // Optional: messages robots send from the field (ARPC authors'-code variant).
    if constexpr (requires(C & c, Nest & n) { c.deliver_field_reports(n); })
      controller_.deliver_field_reports(nest_);
    nest_.post_step(world_.clock);
  }

  /// Phase 4. A controller may declare robots idle this tick (`idle(robot, clock)`: its step
  /// would do nothing, e.g. CPFA's SEARCHING between half-second ticks); those are skipped,
  /// choosing them without a branch per robot. Failed robots are skipped too, with the check
  /// made once per tick while none has failed.
  void decide_all() {
    if (world_.any_failed())
      decide_all_of<true>();
    else
      decide_all_of<false>();
  }

  template <bool kSkipFailed>
  void decide_all_of() {
    const std::uint32_t n = world_.robot_count();
    const auto live = [&](std::uint32_t i) {
      if constexpr (kSkipFailed) return world_.failed[i] == 0;
      return true;
    };
    if constexpr (requires(const C& c) { c.idle(0u, world_.clock); }) {
      std::uint32_t active = 0;
      for (std::uint32_t i = 0; i < n; ++i) {
        active_robots_[active] = i;
        active += !controller_.idle(i, world_.clock) & live(i);
      }
      for (std::uint32_t k = 0; k < active; ++k) decide(active_robots_[k]);
    } else {
      for (std::uint32_t i = 0; i < n; ++i)
        if (live(i)) decide(i);
    }
  }

  void decide(std::uint32_t i) {
    Perception in;
    in.clock = world_.clock;
    // The pose is what the robot's localisation reports (noisy with noise.position_sigma_m /
    // heading_sigma_rad); being in the nest and what the resource sensor sees are physical
    // facts of where the robot truly is.
    const SensedPose pose = world_.sensed_pose(i);
    in.position = pose.position;
    in.heading_rad = pose.heading_rad;
    in.in_nest = world_.in_nest(i);
    in.target = world_.movers[i].target;
    in.resources = world_.resource_scan(i);
    Command command;
    controller_.step(i, in, in.in_nest ? &nest_ : nullptr, command);
    world_.apply(i, command);
    state_ticks_.note(i, controller_.state_index(i), world_.clock.tick);
  }

  std::vector<std::uint8_t> initial_states() const {
    std::vector<std::uint8_t> states(world_.robot_count());
    for (std::uint32_t i = 0; i < world_.robot_count(); ++i) states[i] = controller_.state_index(i);
    return states;
  }

  SceneInfo scene_info() const {
    SceneInfo scene = world_.scene_info();
    const auto names = C::state_names();
    scene.state_names.assign(names.begin(), names.end());
    const auto layers = C::layers();
    scene.layers.assign(layers.begin(), layers.end());
    return scene;
  }

  Snapshot snapshot() const {
    Snapshot s = world_.snapshot();
    for (std::uint32_t i = 0; i < world_.robot_count(); ++i)
      s.robots[i].state = controller_.state_index(i);
    s.layers.resize(C::layers().size());
    if constexpr (requires(const C& c) { c.fill_layers(s.layers); })
      controller_.fill_layers(s.layers);
    if constexpr (requires(const Nest& n) { n.fill_layers(s.layers); }) nest_.fill_layers(s.layers);
    return s;
  }

  const SimConfig& config_;
  WorldState world_;
  ControllerContext context_;  ///< made once: what the controller and nest know of the run
  C controller_;
  Nest nest_;
  StateTicks state_ticks_;  ///< telemetry: robot-ticks per controller state
  std::vector<std::uint32_t> active_robots_ = std::vector<std::uint32_t>(world_.robot_count());
};

template <Controller C>
RunResult run_algorithm(const SimConfig& config, const RunHooks* hooks) {
  WorldRunner<C> runner(config);
  return runner.run(hooks);
}

}  // namespace sf
