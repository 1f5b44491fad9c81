#include "experiment/run_command.h"

#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>

#include "experiment/config.h"
#include "experiment/config_limits.h"
#include "experiment/file_io.h"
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

namespace {

/// Refuses, before the run, outputs that cannot be written or would overwrite the experiment
/// file or each other, standard output asked for twice, and a recording that cannot fit.
void check_outputs(const RunOptions& o, const SimConfig& config) {
  std::vector<NamedPath> outputs;
  if (o.events_csv) {
    check_output_file("--events", *o.events_csv, true);
    outputs.push_back({"--events", *o.events_csv});
  }
  if (o.replay_html) {
    check_output_file("--replay", *o.replay_html, true);
    outputs.push_back({"--replay", *o.replay_html});
  }
  std::vector<NamedPath> inputs;
  if (!o.source.file.empty()) inputs.push_back({"the experiment file", o.source.file});
  check_distinct_paths(inputs, {}, outputs);
  for (const auto& output : outputs)
    if (o.json && is_standard_output(output.path))
      throw ConfigError(
          fmt::format("{} {}: standard output already carries --json; give {} a file name",
                      output.what, quote_input(output.path), output.what));
  if (!o.replay_html) return;
  const auto ticks = static_cast<std::int64_t>(config.run.max_time_s *
                                               static_cast<double>(config.run.ticks_per_second));
  const std::int64_t samples = recording_samples(ticks, o.replay_every_ticks);
  const double recording = estimated_recording_memory_bytes(config.swarm.robots, samples);
  const double total = recording + estimated_run_memory_bytes(config);
  if (total > kMaxRunMemoryBytes)
    throw ConfigError(fmt::format(
        "--replay {}: recording {} samples (one every {} ticks) of {} robots needs about {:.3g} GB "
        "of memory with the run, more than the {:.3g} GB limit; raise --replay-every-ticks or "
        "lower run.max_time_s or swarm.robots",
        quote_input(*o.replay_html), samples, o.replay_every_ticks, config.swarm.robots,
        total / 1e9, kMaxRunMemoryBytes / 1e9));
}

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
  check_outputs(options, config);
  const auto start = std::chrono::steady_clock::now();
  std::optional<Recorder> recorder;
  if (options.replay_html) recorder.emplace(options.replay_every_ticks);
  RunResult result = simulate(config, recorder ? &recorder->hooks() : nullptr);
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::fflush(stdout);
  if (options.events_csv) write_output_file(*options.events_csv, events_csv(result));
  if (recorder) {
    recorder->finish(result.events);
    write_output_file(*options.replay_html,
                      build_replay_html(recorder->bytes(), replay_title(config)));
  }
  // Standard output carries an output file ("-") instead of the summary.
  const bool stdout_taken = (options.events_csv && is_standard_output(*options.events_csv)) ||
                            (options.replay_html && is_standard_output(*options.replay_html));
  if (options.json) {
    fmt::print("{}", run_result_json(config, result));
  } else if (!options.quiet && !stdout_taken) {
    print_summary(config, result, options.verbose);
  }
  return 0;
}

}  // namespace sf
