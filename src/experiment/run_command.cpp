#include "experiment/run_command.h"

#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>

#include "experiment/config.h"
#include "experiment/result_json.h"
#include "sim/simulation.h"
#include "viewer/recorder.h"
#include "viewer/replay_command.h"
#include "viewer/replay_html.h"

namespace sf {

SimConfig resolve_config(const ConfigSource& source) {
  SimConfig config = source.file.empty() ? SimConfig{} : load_config_file(source.file);
  for (const auto& assignment : source.overrides) apply_override(config, assignment);
  if (source.seed) {
    if (*source.seed < 0)
      throw ConfigError(fmt::format("--seed {}: expected an integer >= 0", *source.seed));
    config.run.seed = *source.seed;
  }
  validate_config(config, source.file.empty() ? "configuration" : source.file);
  return config;
}

void write_file_atomically(const std::string& path, const std::string& text) {
  const std::string temporary = path + ".partial";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw ConfigError(fmt::format("{}: cannot write output file", path));
    out << text;
    out.flush();
    if (!out) {
      std::filesystem::remove(temporary);
      throw ConfigError(fmt::format("{}: write failed (disk full?)", path));
    }
  }
  std::error_code ec;
  std::filesystem::rename(temporary, path, ec);
  if (ec) {
    std::filesystem::remove(temporary);
    throw ConfigError(fmt::format("{}: cannot write output file: {}", path, ec.message()));
  }
}

namespace {

std::string events_csv(const RunResult& result) {
  std::string out = "time_s,kind,robot,resource,x_m,y_m\n";
  for (const auto& e : result.events)
    out += fmt::format("{},{},{},{},{},{}\n", format_real(e.time_s),
                       e.kind == EventKind::kPickup ? "pickup" : "delivery", e.robot, e.resource,
                       format_real(e.position.x), format_real(e.position.y));
  return out;
}

std::string seconds_or_dash(const std::optional<double>& value) {
  return value ? fmt::format("{:.1f} s", *value) : std::string("-");
}

void print_summary(const SimConfig& c, const RunResult& r, bool verbose) {
  fmt::print("swarmforage run: {}, {} robots, {} {} resources, {} x {} m arena, seed {}\n",
             kAlgorithmNames[static_cast<size_t>(c.swarm.algorithm)], c.swarm.robots, r.resources,
             kDistributionNames[static_cast<size_t>(c.resources.distribution)],
             format_real(c.arena.size_m), format_real(c.arena.size_m), r.seed);
  fmt::print(
      "  delivered {}/{} (picked up {}) in {:.1f} s simulated; last pickup {}; completion {}\n",
      r.collected, r.resources, r.picked_up, r.sim_time_s, seconds_or_dash(r.last_pickup_s),
      seconds_or_dash(r.completion_s));
  std::string milestones;
  for (int k = 0; k < kMilestoneCount; ++k)
    milestones += fmt::format(
        "{}{}%: {}", k ? " | " : "", 10 * (k + 1),
        r.pickup_milestones_s[k] ? fmt::format("{:.0f}", *r.pickup_milestones_s[k]) : "-");
  fmt::print("  pickup milestones (s): {}\n", milestones);
  const double speedup = r.wall_s > 0 ? r.sim_time_s / r.wall_s : 0.0;
  fmt::print("  wall time {:.3f} s ({:.0f}x real time)\n", r.wall_s, speedup);
  if (verbose)
    for (const auto& [name, value] : r.extras) fmt::print("  {}: {}\n", name, format_real(value));
}

}  // namespace

int run_command(const RunOptions& options) {
  const SimConfig config = resolve_config(options.source);
  if (options.print_config) {
    fmt::print("{}", config_to_toml(config));
    return 0;
  }
  const auto start = std::chrono::steady_clock::now();
  std::optional<Recorder> recorder;
  if (!options.replay_html.empty()) recorder.emplace(options.replay_every_ticks);
  RunResult result = simulate(config, recorder ? &recorder->hooks() : nullptr);
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!options.events_csv.empty()) write_file_atomically(options.events_csv, events_csv(result));
  if (recorder) {
    recorder->finish(result.events);
    write_file_atomically(options.replay_html,
                          build_replay_html(recorder->bytes(), replay_title(config)));
  }
  if (options.json) {
    fmt::print("{}", run_result_json(config, result));
  } else if (!options.quiet) {
    print_summary(config, result, options.verbose);
  }
  return 0;
}

}  // namespace sf
