#pragma once
// JSON text for results: a RunResult (for `run --json`), and the small pieces the result
// store needs (axes, extras). Numbers use the shortest round-trip form; NaN/inf become null.
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "sim/run_result.h"
#include "sim/sim_config.h"

namespace sf {

/// `text` as a JSON string literal, quotes included (control characters escaped).
std::string json_string(std::string_view text);
/// A finite real in shortest round-trip form ("15.0", "0.1"); null when not finite.
std::string json_number(double value);
/// json_number, or null when absent.
std::string json_optional(const std::optional<double>& value);

/// {"name": number, ...} in the given order (RunResult::extras).
std::string extras_json(const std::vector<std::pair<std::string, double>>& extras);

/// Every key of the configuration as one JSON object, typed (reals, integers, booleans,
/// choices as strings), in section order: the "config" of run_result_json.
std::string config_json(const SimConfig& config);

/// One run as a JSON object: "config" (every key, typed), "config_hash", counters,
/// milestones (10%..100%, null if not reached), pickup and delivery times, events, extras.
std::string run_result_json(const SimConfig& config, const RunResult& result);

}  // namespace sf
