#include "viewer/recording_codec.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "viewer/layer_codec.h"
#include "viewer/point_set_delta.h"

namespace sf {
namespace {

constexpr std::uint8_t kCarryingFlag = 1 << 0;
constexpr std::uint8_t kTargetFlag = 1 << 1;
constexpr std::uint8_t kSameTargetFlag = 1 << 2;  ///< target as in the previous sample
constexpr std::uint64_t kMaxRobots = 10'000'000;
constexpr std::size_t kMaxStates = 256;  ///< a robot's state is one byte

/// A target equal to the robot's previous one is a flag bit instead of 4+ bytes.
void encode_robots(const std::vector<RecRobot>& robots, const std::vector<RecRobot>& held,
                   ByteWriter& out) {
  out.varint(robots.size());
  for (std::size_t k = 0; k < robots.size(); ++k) {
    const RecRobot& r = robots[k];
    const bool same_target =
        r.has_target && k < held.size() && held[k].has_target && held[k].target == r.target;
    write_item(out, r.position);
    out.u8(r.heading);
    out.u8(r.state);
    out.u8((r.carrying ? kCarryingFlag : 0) | (r.has_target ? kTargetFlag : 0) |
           (same_target ? kSameTargetFlag : 0));
    if (r.has_target && !same_target) write_item(out, r.target);
  }
}

void decode_robots(ByteReader& in, std::vector<RecRobot>& robots) {
  const std::size_t held = robots.size();
  robots.resize(in.count());
  for (std::size_t k = 0; k < robots.size(); ++k) {
    RecRobot& r = robots[k];
    const bool had_target = k < held && r.has_target;
    read_item(in, r.position);
    r.heading = in.u8();
    r.state = in.u8();
    const std::uint8_t flags = in.u8();
    r.carrying = (flags & kCarryingFlag) != 0;
    r.has_target = (flags & kTargetFlag) != 0;
    if (!r.has_target) {
      r.target = {};
    } else if (flags & kSameTargetFlag) {
      if (!had_target) throw RecordingError("robot keeps a target it never had");
    } else {
      read_item(in, r.target);
    }
  }
}

void encode_pheromones(const std::vector<RecPheromone>& pheromones, ByteWriter& out) {
  out.varint(pheromones.size());
  for (const RecPheromone& p : pheromones) {
    write_item(out, p.position);
    out.u8(p.weight);
  }
}

void decode_pheromones(ByteReader& in, std::vector<RecPheromone>& pheromones) {
  pheromones.resize(in.count());
  for (RecPheromone& p : pheromones) {
    read_item(in, p.position);
    p.weight = in.u8();
  }
}

void encode_event(const RecEvent& e, std::int64_t previous_tick, ByteWriter& out) {
  out.varint(static_cast<std::uint64_t>(e.tick - previous_tick));
  out.u8(static_cast<std::uint8_t>(e.kind));
  out.zigzag(e.robot);
  out.zigzag(e.resource);
  write_item(out, e.position);
}

RecEvent decode_event(ByteReader& in, std::int64_t previous_tick) {
  RecEvent e;
  e.tick = previous_tick + static_cast<std::int64_t>(in.varint());
  const std::uint8_t kind = in.u8();
  if (kind > static_cast<std::uint8_t>(EventKind::kDelivery))
    throw RecordingError("bad event kind");
  e.kind = static_cast<EventKind>(kind);
  e.robot = read_int32(in);
  e.resource = read_int32(in);
  read_item(in, e.position);
  return e;
}

}  // namespace

std::int32_t read_int32(ByteReader& in) {
  const std::int64_t v = in.zigzag();
  if (v < std::numeric_limits<std::int32_t>::min() ||
      v > std::numeric_limits<std::int32_t>::max()) {
    throw RecordingError("value out of 32-bit range");
  }
  return static_cast<std::int32_t>(v);
}

RecScene quantise_scene(const SceneInfo& info, std::int64_t sample_every_ticks) {
  RecScene scene;
  scene.arena_size_m = info.arena_size_m;
  scene.nest_radius_m = info.nest_radius_m;
  scene.robot_radius_m = info.robot_radius_m;
  scene.ticks_per_second = info.ticks_per_second;
  scene.sample_every_ticks = sample_every_ticks;
  scene.algorithm = std::string(info.algorithm);
  for (std::string_view name : info.state_names) scene.state_names.emplace_back(name);
  for (Vec2 p : info.resources) scene.resources.push_back(quantise(p, scene.quantum_m));
  return scene;
}

RecSample quantise_snapshot(const Snapshot& s, double quantum_m) {
  RecSample out;
  out.tick = s.tick;
  for (const RobotSnapshot& r : s.robots) {
    out.robots.push_back({quantise(r.position, quantum_m), quantise_heading(r.heading_rad), r.state,
                          r.carrying, r.has_target,
                          r.has_target ? quantise(r.target, quantum_m) : QPoint{}});
  }
  for (const PheromoneSnapshot& p : s.pheromones) {
    out.pheromones.push_back({quantise(p.position, quantum_m), quantise_weight(p.weight)});
  }
  for (const RecordedPoint& p : s.repulsive_points) {
    out.repulsive.push_back({quantise(p.position, quantum_m), p.robot});
  }
  for (Vec2 p : s.singletons) out.singletons.push_back(quantise(p, quantum_m));
  for (const ClusterSnapshot& c : s.clusters) {
    RecCluster rc{c.id,
                  quantise(c.center, quantum_m),
                  quantise_length(c.radius_m, quantum_m),
                  std::max<std::int64_t>(c.visits, 0),
                  {}};
    for (Vec2 m : c.members) rc.members.push_back(quantise(m, quantum_m));
    out.clusters.push_back(std::move(rc));
  }
  std::sort(out.clusters.begin(), out.clusters.end(),
            [](const RecCluster& a, const RecCluster& b) { return a.id < b.id; });
  const VisitGridSnapshot& g = s.visit_grid;
  if (g.cols > 0 && g.rows > 0) out.grid = {g.cols, g.rows, g.cell_size_m, g.origin, g.visits};
  out.grid.visits.resize(static_cast<std::size_t>(out.grid.cols) * out.grid.rows, 0);
  return out;
}

RecEvent quantise_event(const ResourceEvent& e, double ticks_per_second, double quantum_m) {
  const auto tick = static_cast<std::int64_t>(std::llround(e.time_s * ticks_per_second));
  return {tick, e.kind, e.robot, e.resource, quantise(e.position, quantum_m)};
}

void encode_header(const RecScene& scene, const std::vector<RecEvent>& events,
                   std::uint64_t sample_count, ByteWriter& out) {
  for (char c : kRecordingMagic) out.u8(static_cast<std::uint8_t>(c));
  out.u8(kRecordingVersion);
  out.f64(scene.arena_size_m);
  out.f64(scene.nest_radius_m);
  out.f64(scene.robot_radius_m);
  out.f64(scene.ticks_per_second);
  out.f64(scene.quantum_m);
  out.varint(static_cast<std::uint64_t>(scene.sample_every_ticks));
  out.str(scene.algorithm);
  out.varint(scene.state_names.size());
  for (const std::string& name : scene.state_names) out.str(name);
  out.varint(scene.resources.size());
  for (const QPoint& p : scene.resources) write_item(out, p);
  out.varint(static_cast<std::uint64_t>(scene.robot_count));
  out.varint(events.size());
  std::int64_t previous_tick = 0;
  for (const RecEvent& e : events) {
    encode_event(e, previous_tick, out);
    previous_tick = e.tick;
  }
  out.varint(sample_count);
}

DecodedHeader decode_header(ByteReader& in) {
  for (char c : kRecordingMagic) {
    if (in.u8() != static_cast<std::uint8_t>(c))
      throw RecordingError("not a swarmforage recording");
  }
  if (const std::uint8_t v = in.u8(); v != kRecordingVersion) {
    throw RecordingError("unsupported recording version " + std::to_string(v));
  }
  DecodedHeader h;
  RecScene& s = h.scene;
  s.arena_size_m = in.f64();
  s.nest_radius_m = in.f64();
  s.robot_radius_m = in.f64();
  s.ticks_per_second = in.f64();
  s.quantum_m = in.f64();
  if (!(s.quantum_m > 0.0) || !(s.ticks_per_second > 0.0)) throw RecordingError("bad header");
  s.sample_every_ticks = static_cast<std::int64_t>(in.varint());
  s.algorithm = in.str();
  const std::size_t states = in.count();
  if (states > kMaxStates)
    throw RecordingError("implausible state count " + std::to_string(states));
  s.state_names.resize(states);
  for (std::string& name : s.state_names) name = in.str();
  s.resources.resize(in.count());
  for (QPoint& p : s.resources) read_item(in, p);
  const std::uint64_t robots = in.varint();
  if (robots > kMaxRobots) throw RecordingError("implausible robot count");
  s.robot_count = static_cast<std::int64_t>(robots);
  h.events.resize(in.count());
  std::int64_t previous_tick = 0;
  for (RecEvent& e : h.events) {
    e = decode_event(in, previous_tick);
    previous_tick = e.tick;
  }
  // Every sample takes at least 3 bytes (tick, robot count, layer mask): a count beyond the
  // bytes left is refused here, not after decoding what there is.
  h.sample_count = in.count();
  return h;
}

void encode_sample(const RecSample& next, const RecSample* previous, RecSample& held,
                   ByteWriter& out) {
  out.varint(static_cast<std::uint64_t>(std::max<std::int64_t>(next.tick - held.tick, 0)));
  held.tick = std::max(next.tick, held.tick);
  encode_robots(next.robots, held.robots, out);
  held.robots = next.robots;

  // A layer identical to the previous input (same order) needs no multiset diff.
  const auto repulsive = previous && previous->repulsive == next.repulsive
                             ? PointSetDelta<TaggedPoint>{}
                             : diff_point_sets(held.repulsive, next.repulsive);
  const auto singletons = previous && previous->singletons == next.singletons
                              ? PointSetDelta<QPoint>{}
                              : diff_point_sets(held.singletons, next.singletons);
  const ClusterDelta clusters =
      diff_clusters(held.clusters, next.clusters, previous ? &previous->clusters : nullptr);
  const bool grid_changed =
      !held.grid.same_geometry(next.grid) || held.grid.visits != next.grid.visits;
  std::uint8_t mask = 0;
  if (held.pheromones != next.pheromones) mask |= kPheromonesChanged;
  if (!repulsive.empty()) mask |= kRepulsiveChanged;
  if (!singletons.empty()) mask |= kSingletonsChanged;
  if (!clusters.empty()) mask |= kClustersChanged;
  if (grid_changed) mask |= kGridChanged;
  out.u8(mask);

  if (mask & kPheromonesChanged) encode_pheromones(next.pheromones, out);
  held.pheromones = next.pheromones;
  if (mask & kRepulsiveChanged) write_delta(out, repulsive);
  apply_delta(held.repulsive, repulsive);
  if (mask & kSingletonsChanged) write_delta(out, singletons);
  apply_delta(held.singletons, singletons);
  if (mask & kClustersChanged) write_cluster_delta(out, clusters);
  apply_cluster_delta(held.clusters, clusters);
  if (mask & kGridChanged) encode_grid(next.grid, held.grid, out);
}

void decode_sample(ByteReader& in, RecSample& state) {
  state.tick += static_cast<std::int64_t>(in.varint());
  decode_robots(in, state.robots);
  const std::uint8_t mask = in.u8();
  if (mask & kPheromonesChanged) decode_pheromones(in, state.pheromones);
  if (mask & kRepulsiveChanged) {
    apply_delta(state.repulsive, read_delta<TaggedPoint>(in, state.repulsive.size()));
  }
  if (mask & kSingletonsChanged) {
    apply_delta(state.singletons, read_delta<QPoint>(in, state.singletons.size()));
  }
  if (mask & kClustersChanged)
    apply_cluster_delta(state.clusters, read_cluster_delta(in, state.clusters));
  if (mask & kGridChanged) decode_grid(in, state.grid);
}

}  // namespace sf
