#include "cluster/mpi_codec.h"

namespace sf {

namespace {

constexpr std::uint8_t kRunMessageVersion = 2;  // 2: with the time series

void write_optional(ByteWriter& out, const std::optional<double>& value) {
  out.u8(value ? 1 : 0);
  if (value) out.f64(*value);
}

std::optional<double> read_optional(ByteReader& in) {
  const std::uint8_t present = in.u8();
  if (present > 1) throw DecodeError("bad optional flag");
  if (present == 0) return std::nullopt;
  return in.f64();
}

void write_events(ByteWriter& out, const std::vector<ResourceEvent>& events) {
  out.varint(events.size());
  for (const auto& e : events) {
    out.f64(e.time_s);
    out.u8(static_cast<std::uint8_t>(e.kind));
    out.zigzag(e.robot);
    out.zigzag(e.resource);
    out.f64(e.position.x);
    out.f64(e.position.y);
  }
}

std::vector<ResourceEvent> read_events(ByteReader& in) {
  std::vector<ResourceEvent> events(in.count());
  for (auto& e : events) {
    e.time_s = in.f64();
    const std::uint8_t kind = in.u8();
    if (kind > static_cast<std::uint8_t>(EventKind::kDelivery)) throw DecodeError("bad event kind");
    e.kind = static_cast<EventKind>(kind);
    e.robot = static_cast<std::int32_t>(in.zigzag());
    e.resource = static_cast<std::int32_t>(in.zigzag());
    e.position.x = in.f64();
    e.position.y = in.f64();
  }
  return events;
}

void write_timeseries(ByteWriter& out, const TimeSeries& series) {
  out.f64(series.every_s);
  out.varint(series.state_names.size());
  for (const auto& name : series.state_names) out.str(name);
  out.varint(series.samples.size());
  for (const auto& s : series.samples) {
    out.f64(s.time_s);
    for (const std::int64_t v : {s.picked_up, s.collected}) out.zigzag(v);
    for (const std::int32_t v :
         {s.carrying, s.pheromones, s.clusters, s.repulsive_points, s.cells_visited})
      out.zigzag(v);
    out.varint(s.robots_in_state.size());
    for (const auto count : s.robots_in_state) out.zigzag(count);
  }
}

TimeSeries read_timeseries(ByteReader& in) {
  TimeSeries series;
  series.every_s = in.f64();
  series.state_names.resize(in.count());
  for (auto& name : series.state_names) name = in.str();
  series.samples.resize(in.count());
  for (auto& s : series.samples) {
    s.time_s = in.f64();
    s.picked_up = in.zigzag();
    s.collected = in.zigzag();
    for (std::int32_t* v :
         {&s.carrying, &s.pheromones, &s.clusters, &s.repulsive_points, &s.cells_visited})
      *v = static_cast<std::int32_t>(in.zigzag());
    s.robots_in_state.resize(in.count());
    for (auto& count : s.robots_in_state) count = static_cast<std::int32_t>(in.zigzag());
  }
  return series;
}

void write_counters(ByteWriter& out, const RunResult& r) {
  out.zigzag(r.seed);
  out.zigzag(r.resources);
  out.f64(r.sim_time_s);
  out.zigzag(r.ticks);
  out.zigzag(r.collected);
  out.zigzag(r.picked_up);
  out.f64(r.wall_s);
}

void read_counters(ByteReader& in, RunResult& r) {
  r.seed = in.zigzag();
  r.resources = in.zigzag();
  r.sim_time_s = in.f64();
  r.ticks = in.zigzag();
  r.collected = in.zigzag();
  r.picked_up = in.zigzag();
  r.wall_s = in.f64();
}

}  // namespace

std::string to_message(const ByteWriter& writer) {
  const auto& bytes = writer.bytes();
  return std::string(reinterpret_cast<const char*>(bytes.data()), bytes.size());
}

void write_strings(ByteWriter& out, const std::vector<std::string>& texts) {
  out.varint(texts.size());
  for (const auto& text : texts) out.str(text);
}

std::vector<std::string> read_strings(ByteReader& in) {
  std::vector<std::string> texts(in.count());
  for (auto& text : texts) text = in.str();
  return texts;
}

std::string encode_run(const RunResult& result, std::string_view error) {
  ByteWriter out;
  out.u8(kRunMessageVersion);
  out.str(error);
  write_counters(out, result);
  write_events(out, result.events);
  for (const auto* milestones : {&result.pickup_milestones_s, &result.delivery_milestones_s})
    for (const auto& time : *milestones) write_optional(out, time);
  write_optional(out, result.last_pickup_s);
  write_optional(out, result.completion_s);
  out.varint(result.extras.size());
  for (const auto& [name, value] : result.extras) {
    out.str(name);
    out.f64(value);
  }
  write_timeseries(out, result.timeseries);
  return to_message(out);
}

EncodedRun decode_run(std::string_view bytes) {
  return read_message(bytes, "run result", [](ByteReader& in) {
    if (in.u8() != kRunMessageVersion) throw DecodeError("unknown version");
    EncodedRun run;
    run.error = in.str();
    RunResult& r = run.result;
    read_counters(in, r);
    r.events = read_events(in);
    for (auto* milestones : {&r.pickup_milestones_s, &r.delivery_milestones_s})
      for (auto& time : *milestones) time = read_optional(in);
    r.last_pickup_s = read_optional(in);
    r.completion_s = read_optional(in);
    r.extras.resize(in.count());
    for (auto& [name, value] : r.extras) {
      name = in.str();
      value = in.f64();
    }
    r.timeseries = read_timeseries(in);
    return run;
  });
}

}  // namespace sf
