#include "viewer/recording_codec.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>

#include "viewer/layer_codec.h"
#include "viewer/point_set_delta.h"

namespace sf {
namespace {

constexpr std::uint8_t kCarryingFlag = 1 << 0;
constexpr std::uint8_t kTargetFlag = 1 << 1;
constexpr std::uint8_t kSameTargetFlag = 1 << 2;  ///< target as in the previous sample
constexpr std::uint8_t kFailedFlag = 1 << 3;      ///< the robot has failed (docs/failures.md)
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
           (same_target ? kSameTargetFlag : 0) | (r.failed ? kFailedFlag : 0));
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
    r.failed = (flags & kFailedFlag) != 0;
    if (!r.has_target) {
      r.target = {};
    } else if (flags & kSameTargetFlag) {
      if (!had_target) throw DecodeError("robot keeps a target it never had");
    } else {
      read_item(in, r.target);
    }
  }
}

void encode_layer_spec(const RecLayerSpec& spec, ByteWriter& out) {
  out.str(spec.key);
  out.str(spec.label);
  out.u8(static_cast<std::uint8_t>(spec.kind));
  out.str(spec.color);
  out.str(spec.edge_color);
}

RecLayerSpec decode_layer_spec(ByteReader& in) {
  RecLayerSpec spec;
  spec.key = in.str();
  spec.label = in.str();
  const std::uint8_t kind = in.u8();
  if (kind >= kLayerKindCount) throw DecodeError("bad layer kind " + std::to_string(kind));
  spec.kind = static_cast<LayerKind>(kind);
  spec.color = in.str();
  spec.edge_color = in.str();
  return spec;
}

RecLayer quantise_layer(const Layer& layer, LayerKind kind, double quantum_m) {
  RecLayer out;
  for (const LayerPoint& p : layer.points) {
    const bool weighted = kind == LayerKind::kWaypoints;
    out.points.push_back({quantise(p.position, quantum_m), weighted ? 0 : p.tag,
                          weighted ? quantise_weight(p.weight) : std::uint8_t{0}});
  }
  for (const LayerCircle& c : layer.circles) {
    out.circles.push_back({c.id, quantise(c.centre, quantum_m),
                           quantise_length(c.radius_m, quantum_m),
                           std::max<std::int64_t>(c.count, 0)});
  }
  std::sort(out.circles.begin(), out.circles.end(),
            [](const RecCircle& a, const RecCircle& b) { return a.id < b.id; });
  const LayerGrid& g = layer.grid;
  if (g.cols > 0 && g.rows > 0) out.grid = {g.cols, g.rows, g.cell_size_m, g.origin, g.counts};
  out.grid.counts.resize(static_cast<std::size_t>(out.grid.cols) * out.grid.rows, 0);
  return out;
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
  e.tick = in.delta_from(previous_tick);
  const std::uint8_t kind = in.u8();
  if (kind > static_cast<std::uint8_t>(EventKind::kDelivery)) throw DecodeError("bad event kind");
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
    throw DecodeError("value out of 32-bit range");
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
  for (const LayerSpec& l : info.layers) {
    scene.layers.push_back({std::string(l.key), std::string(l.label), l.kind, std::string(l.color),
                            std::string(l.edge_color)});
  }
  for (Vec2 p : info.resources) scene.resources.push_back(quantise(p, scene.quantum_m));
  return scene;
}

RecSample quantise_snapshot(const Snapshot& s, const RecScene& scene) {
  const double quantum_m = scene.quantum_m;
  RecSample out;
  out.tick = s.tick;
  for (const RobotSnapshot& r : s.robots) {
    out.robots.push_back({quantise(r.position, quantum_m), quantise_heading(r.heading_rad), r.state,
                          r.carrying, r.has_target,
                          r.has_target ? quantise(r.target, quantum_m) : QPoint{}, r.failed});
  }
  if (s.layers.size() != scene.layers.size())
    throw std::logic_error("a snapshot with " + std::to_string(s.layers.size()) +
                           " layers for a scene with " + std::to_string(scene.layers.size()));
  for (std::size_t k = 0; k < s.layers.size(); ++k)
    out.layers.push_back(quantise_layer(s.layers[k], scene.layers[k].kind, quantum_m));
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
  out.varint(scene.layers.size());
  for (const RecLayerSpec& layer : scene.layers) encode_layer_spec(layer, out);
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
    if (in.u8() != static_cast<std::uint8_t>(c)) throw DecodeError("not a swarmforage recording");
  }
  if (const std::uint8_t v = in.u8(); v != kRecordingVersion) {
    throw DecodeError("unsupported recording version " + std::to_string(v));
  }
  DecodedHeader h;
  RecScene& s = h.scene;
  s.arena_size_m = in.f64();
  s.nest_radius_m = in.f64();
  s.robot_radius_m = in.f64();
  s.ticks_per_second = in.f64();
  s.quantum_m = in.f64();
  if (!(s.quantum_m > 0.0) || !(s.ticks_per_second > 0.0)) throw DecodeError("bad header");
  s.sample_every_ticks = static_cast<std::int64_t>(in.varint());
  s.algorithm = in.str();
  const std::size_t states = in.count();
  if (states > kMaxStates) throw DecodeError("implausible state count " + std::to_string(states));
  s.state_names.resize(states);
  for (std::string& name : s.state_names) name = in.str();
  const std::size_t layers = in.count();
  if (layers > kMaxLayers) throw DecodeError("implausible layer count " + std::to_string(layers));
  for (std::size_t k = 0; k < layers; ++k) s.layers.push_back(decode_layer_spec(in));
  s.resources.resize(in.count());
  for (QPoint& p : s.resources) read_item(in, p);
  const std::uint64_t robots = in.varint();
  if (robots > kMaxRobots) throw DecodeError("implausible robot count");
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

void encode_sample(const RecScene& scene, const RecSample& next, const RecSample* previous,
                   RecSample& held, ByteWriter& out) {
  out.varint(static_cast<std::uint64_t>(std::max<std::int64_t>(next.tick - held.tick, 0)));
  held.tick = std::max(next.tick, held.tick);
  encode_robots(next.robots, held.robots, out);
  held.robots = next.robots;

  held.layers.resize(scene.layers.size());
  const bool comparable = previous && previous->layers.size() == next.layers.size();
  std::uint64_t mask = 0;
  ByteWriter changes;
  for (std::size_t k = 0; k < next.layers.size(); ++k) {
    const RecLayer* last = comparable ? &previous->layers[k] : nullptr;
    if (encode_layer(scene.layers[k].kind, next.layers[k], last, held.layers[k], changes))
      mask |= std::uint64_t{1} << k;
  }
  out.varint(mask);
  out.append(changes.bytes());
}

void decode_sample(ByteReader& in, const RecScene& scene, RecSample& state) {
  state.tick = in.delta_from(state.tick);
  decode_robots(in, state.robots);
  state.layers.resize(scene.layers.size());
  const std::uint64_t mask = in.varint();
  if (scene.layers.size() < kMaxLayers && (mask >> scene.layers.size()) != 0)
    throw DecodeError("sample changes a layer the scene does not have");
  for (std::size_t k = 0; k < scene.layers.size(); ++k)
    if (mask & (std::uint64_t{1} << k)) decode_layer(scene.layers[k].kind, in, state.layers[k]);
}

}  // namespace sf
