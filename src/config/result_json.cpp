#include "config/result_json.h"

#include <fmt/format.h>

#include <cmath>

#include "config/config.h"
#include "core/hash.h"
#include "sim/algorithms.h"

namespace sf {

std::string json_string(std::string_view text) {
  std::string out = "\"";
  for (const char c : text) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\r':
        out += "\\r";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20)
          out += fmt::format("\\u{:04x}", c);
        else
          out += c;
    }
  }
  return out + "\"";
}

std::string json_number(double value) {
  return std::isfinite(value) ? format_real(value) : std::string("null");
}

std::string json_optional(const std::optional<double>& value) {
  return value ? json_number(*value) : std::string("null");
}

std::string extras_json(const std::vector<std::pair<std::string, double>>& extras) {
  std::string out = "{";
  for (const auto& [name, value] : extras) {
    if (out.size() > 1) out += ", ";
    out += json_string(name) + ": " + json_number(value);
  }
  return out + "}";
}

namespace {

std::string entry_json(const ConfigEntry& entry) {
  const bool quoted = entry.kind == FieldKind::kChoice || entry.kind == FieldKind::kText;
  return quoted ? json_string(entry.text) : entry.text;
}

std::string milestones_json(const Milestones& milestones) {
  std::string out = "[";
  for (size_t k = 0; k < milestones.size(); ++k)
    out += (k ? ", " : "") + json_optional(milestones[k]);
  return out + "]";
}

std::string times_json(const std::vector<double>& times_s) {
  std::string out = "[";
  for (size_t i = 0; i < times_s.size(); ++i) out += (i ? ", " : "") + json_number(times_s[i]);
  return out + "]";
}

std::string events_json(const std::vector<ResourceEvent>& events) {
  std::string out = "[";
  for (size_t i = 0; i < events.size(); ++i) {
    const auto& e = events[i];
    out += fmt::format(
        "{}{{\"time_s\": {}, \"kind\": \"{}\", \"robot\": {}, \"resource\": {}, "
        "\"x_m\": {}, \"y_m\": {}}}",
        i ? ", " : "", json_number(e.time_s), e.kind == EventKind::kPickup ? "pickup" : "delivery",
        e.robot, e.resource, json_number(e.position.x), json_number(e.position.y));
  }
  return out + "]";
}

std::string failures_json(const std::vector<FailureEvent>& failures) {
  static constexpr std::string_view kCarry[] = {"none", "dropped", "lost"};
  std::string out = "[";
  for (size_t i = 0; i < failures.size(); ++i) {
    const auto& f = failures[i];
    out += fmt::format(
        "{}{{\"time_s\": {}, \"robot\": {}, \"x_m\": {}, \"y_m\": {}, \"resource\": {}, "
        "\"carried\": \"{}\"",
        i ? ", " : "", json_number(f.time_s), f.robot, json_number(f.position.x),
        json_number(f.position.y), f.resource, kCarry[static_cast<size_t>(f.carry)]);
    if (f.carry == FailedCarry::kDropped)
      out += fmt::format(", \"resource_x_m\": {}, \"resource_y_m\": {}",
                         json_number(f.resource_position.x), json_number(f.resource_position.y));
    out += "}";
  }
  return out + "]";
}

}  // namespace

std::string config_json(const SimConfig& config) {
  std::string out = "{";
  for (const auto& entry : config_entries(config)) {
    if (out.size() > 1) out += ", ";
    out += json_string(entry.key) + ": " + entry_json(entry);
  }
  return out + "}";
}

std::string run_result_json(const SimConfig& config, const RunResult& result) {
  std::string out = "{\n";
  out += fmt::format("  \"config\": {},\n", config_json(config));
  out += fmt::format("  \"config_hash\": \"{}\",\n", hex64(config_hash(config)));
  out += fmt::format("  \"algorithm\": {},\n", json_string(algorithm_name(config)));
  out += fmt::format(
      "  \"distribution\": {},\n",
      json_string(kDistributionNames[static_cast<size_t>(config.resources.distribution)]));
  out += fmt::format("  \"arena_m\": {},\n  \"robots\": {},\n  \"ticks_per_second\": {},\n",
                     json_number(config.arena.size_m), config.swarm.robots,
                     config.run.ticks_per_second);
  out += fmt::format("  \"seed\": {},\n  \"resources\": {},\n", result.seed, result.resources);
  out += fmt::format("  \"sim_time_s\": {},\n  \"ticks\": {},\n", json_number(result.sim_time_s),
                     result.ticks);
  out += fmt::format("  \"collected\": {},\n  \"picked_up\": {},\n", result.collected,
                     result.picked_up);
  out += fmt::format("  \"last_pickup_s\": {},\n", json_optional(result.last_pickup_s));
  out += fmt::format("  \"completion_s\": {},\n", json_optional(result.completion_s));
  out += fmt::format("  \"wall_s\": {},\n", json_number(result.wall_s));
  out += fmt::format("  \"milestones_s\": {},\n", milestones_json(result.pickup_milestones_s));
  out += fmt::format("  \"delivery_milestones_s\": {},\n",
                     milestones_json(result.delivery_milestones_s));
  out += fmt::format("  \"pickups_s\": {},\n", times_json(result.pickup_times_s()));
  out += fmt::format("  \"deliveries_s\": {},\n", times_json(result.delivery_times_s()));
  out += fmt::format("  \"events\": {},\n", events_json(result.events));
  // Only with failures on, so that a run without them prints what it always printed.
  if (config.failures.enabled())
    out += fmt::format("  \"failures\": {},\n", failures_json(result.failures));
  out += fmt::format("  \"extras\": {}\n}}\n", extras_json(result.extras));
  return out;
}

}  // namespace sf
