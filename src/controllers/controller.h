#pragma once
// The controller contract. Each tick a robot's controller sees a Perception (its own pose,
// whether it is in the nest, its mover's target, and what its sensors report) and returns a
// Command; it never reaches into the world. Nest-side state (pheromone list, cluster map,
// visit grid) lives in the algorithm's Nest component, which a controller can talk to only
// while the robot is inside the nest (the pointer is null elsewhere).
//
// A controller is built from a ControllerContext (what it may know of the run, computed once)
// and the parameter sections it reads (its `Params`, a tuple of section types), never from
// the whole configuration. The concept `Controller` below is the contract; every algorithm
// checks it with a static_assert, and the registry (sim/registry.h) accepts nothing else. See
// docs/adding-an-algorithm.md.
#include <concepts>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

#include "core/layers.h"
#include "core/tick_clock.h"
#include "core/vec2.h"
#include "world/resource_sensor.h"

namespace sf {

struct Perception {
  TickClock clock;
  Vec2 position;             ///< what localisation reports (noise.position_sigma_m; else true)
  double heading_rad = 0.0;  ///< what localisation reports (noise.heading_sigma_rad; else true)
  bool in_nest = false;      ///< within the nest radius of the nest centre
  Vec2 target;               ///< the mover's current target (after any out-of-range replacement)
  /// The resource sensor, answering around the robot's true position.
  ResourceScan resources;
};

struct Command {
  bool stop = false;  ///< cancel the running motion primitive (applied before set_target)
  bool set_target = false;
  Vec2 target;
  bool heading_to_nest = false;  ///< nest tolerances, no destination noise
  std::int32_t pickup = -1;      ///< resource to pick up now (must be within reach)
  bool deliver = false;          ///< drop the carried resource in the nest

  void go_to(Vec2 t, bool to_nest) {
    set_target = true;
    target = t;
    heading_to_nest = to_nest;
  }
};

/// What a controller and its nest may know of the run besides their own parameters. Made once
/// per run from the configuration (sim/sim_config.h, controller_context).
struct ControllerContext {
  double arena_size_m = 14.0;          ///< side of the square arena centred at the origin
  double forage_half_m = 6.915;        ///< targets lie in [-h, h]^2 (arena/2 - body margin)
  double target_tolerance_m = 0.05;    ///< a target counts as reached within this distance
  double angle_tolerance_rad = 0.1;    ///< heading error below which the mover drives
  double forward_speed_mps = 0.16;     ///< drive speed
  std::int64_t ticks_per_second = 16;  ///< control rate
  std::uint64_t seed = 1;              ///< the run's root seed: every stream derives from it
  std::int64_t robots = 16;            ///< swarm size (robot ids 0 .. robots-1)
};

/// Telemetry as (name, value) pairs in insertion order (RunResult::extras).
using Extras = std::vector<std::pair<std::string, double>>;

/// The size of a run, for an algorithm's estimate of what it costs (config/config_limits.h).
struct RunBudget {
  ControllerContext context;
  double max_time_s = 0.0;
  double robot_ticks = 0.0;      ///< robots x ticks of the whole run
  double max_robot_ticks = 0.0;  ///< what one run may take
};

/// What a run of an algorithm costs beyond the robots and resources.
struct RunCost {
  double memory_bytes = 0.0;
  std::string memory_keys;  ///< the keys that drive memory_bytes, quoted as the limit's message
                            ///< names them ("swarm.robots' x 'arpc.lambda"); empty = none
  double work = 0.0;        ///< robot-tick equivalents on top of the run's robot-ticks
};

/// The nest component: nest-side state, stepped before and after the robots act.
template <class N>
concept NestComponent = requires(N n, const N cn, const TickClock& clock, Extras& extras) {
  n.pre_step(clock);   // before the robots act (e.g. pheromone decay)
  n.post_step(clock);  // after the robots acted (e.g. cluster-map update)
  cn.append_extras(extras);
};

namespace detail {
template <class C, class Sections>
struct BuildsFrom : std::false_type {};
template <class C, class... Ps>
struct BuildsFrom<C, std::tuple<Ps...>>
    : std::bool_constant<std::is_constructible_v<C, const ControllerContext&, const Ps&...>> {};
}  // namespace detail

/// A controller type: the memory of every robot of a run (one vector per field of state), and
/// its nest. Optional members, used when present:
///   void fill_layers(Layers&) const;        (and on the Nest) the layers' contents (cold path)
///   void append_extras(Extras&) const;      per-robot telemetry summed over the swarm
///   bool idle(std::uint32_t, const TickClock&) const;  step would do nothing this tick
///   void deliver_field_reports(Nest&);      messages robots send from outside the nest
///   static RunCost cost(const RunBudget&, const Ps&...);        beyond robots and resources
///   static std::optional<std::string> problem(const RunBudget&, const Ps&...);  bad config
template <class C>
concept Controller = requires(C c, const C cc, const ControllerContext& context,
                              std::uint32_t robot, const Perception& in, typename C::Nest* nest,
                              Command& out) {
  typename C::Params;  // std::tuple of the parameter sections it reads, by type
  requires detail::BuildsFrom<C, typename C::Params>::value;
  requires NestComponent<typename C::Nest>;
  { cc.make_nest(context) } -> std::same_as<typename C::Nest>;
  c.step(robot, in, nest, out);
  { cc.state_index(robot) } -> std::same_as<std::uint8_t>;
  { C::state_names() } -> std::convertible_to<std::span<const std::string_view>>;
  { C::layers() } -> std::convertible_to<std::span<const LayerSpec>>;
};

}  // namespace sf
