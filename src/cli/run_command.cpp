#include "cli/run_command.h"

#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>

#include "cli/replay_command.h"
#include "config/config.h"
#include "config/config_limits.h"
#include "config/file_io.h"
#include "config/result_json.h"
#include "sim/algorithms.h"
#include "sim/simulation.h"
#include "sim/timeseries.h"
#include "viewer/recorder.h"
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

void check_recording_fits(const SimConfig& config, std::int64_t every_ticks, std::string_view what,
                          std::string_view every_option) {
  const auto ticks = static_cast<std::int64_t>(config.run.max_time_s *
                                               static_cast<double>(config.run.ticks_per_second));
  const std::int64_t samples = recording_samples(ticks, every_ticks);
  const double recording = estimated_recording_memory_bytes(config.swarm.robots, samples);
  const double total = recording + estimated_run_memory_bytes(config);
  if (total > kMaxRunMemoryBytes)
    throw ConfigError(fmt::format(
        "{}: recording {} samples (one every {} ticks) of {} robots needs about {:.3g} GB "
        "of memory with the run, more than the {:.3g} GB limit; raise {} or "
        "lower run.max_time_s or swarm.robots",
        what, samples, every_ticks, config.swarm.robots, total / 1e9, kMaxRunMemoryBytes / 1e9,
        every_option));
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
  if (o.timeseries_csv) {
    check_output_file("--timeseries", *o.timeseries_csv, true);
    outputs.push_back({"--timeseries", *o.timeseries_csv});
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
  check_recording_fits(config, o.replay_every_ticks, "--replay " + quote_input(*o.replay_html),
                       "--replay-every-ticks");
}

std::string events_csv(const RunResult& result) {
  std::string out = "time_s,kind,robot,resource,x_m,y_m\n";
  for (const auto& e : result.events)
    out += fmt::format("{},{},{},{},{},{}\n", format_real(e.time_s),
                       e.kind == EventKind::kPickup ? "pickup" : "delivery", e.robot, e.resource,
                       format_real(e.position.x), format_real(e.position.y));
  return out;
}

/// time_s, picked_up, collected, carrying, pheromones, clusters, repulsive_points,
/// cells_visited, then robots_<state> for each of the algorithm's states.
std::string timeseries_csv(const TimeSeries& series) {
  std::string out =
      "time_s,picked_up,collected,carrying,pheromones,clusters,repulsive_points,cells_visited";
  for (const auto& name : series.state_names) out += ",robots_" + name;
  out += '\n';
  for (const auto& s : series.samples) {
    out += fmt::format("{},{},{},{},{},{},{},{}", format_real(s.time_s), s.picked_up, s.collected,
                       s.carrying, s.pheromones, s.clusters, s.repulsive_points, s.cells_visited);
    for (const auto count : s.robots_in_state) out += fmt::format(",{}", count);
    out += '\n';
  }
  return out;
}

std::string seconds_or_dash(const std::optional<double>& value) {
  return value ? fmt::format("{:.1f} s", *value) : std::string("-");
}

void print_summary(const SimConfig& c, const RunResult& r, bool verbose) {
  fmt::print("swarmforage run: {}, {} robots, {} {} resources, {} x {} m arena, seed {}\n",
             algorithm_name(c), c.swarm.robots, r.resources,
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

RunResult timed_run(const SimConfig& config, const RunHooks* hooks) {
  const auto start = std::chrono::steady_clock::now();
  RunResult result = simulate(config, hooks);
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

int run_command(const RunOptions& options) {
  const SimConfig config = resolve_config(options.source);
  if (options.print_config) {
    fmt::print("{}", config_to_toml(config));
    return 0;
  }
  check_outputs(options, config);
  std::optional<Recorder> recorder;
  if (options.replay_html) recorder.emplace(options.replay_every_ticks);
  const RunHooks* recorder_hooks = recorder ? &recorder->hooks() : nullptr;
  std::optional<TimeSeriesSampler> sampler;  // passes the recorder its own samples
  if (options.timeseries_csv)
    sampler.emplace(options.timeseries_every_s, config.run.ticks_per_second, recorder_hooks);
  RunResult result = timed_run(config, sampler ? &sampler->hooks() : recorder_hooks);
  if (sampler) result.timeseries = sampler->finish(result);
  std::fflush(stdout);
  if (options.events_csv) write_output_file(*options.events_csv, events_csv(result));
  if (options.timeseries_csv)
    write_output_file(*options.timeseries_csv, timeseries_csv(result.timeseries));
  if (recorder) {
    recorder->finish(result.events);
    write_output_file(*options.replay_html,
                      build_replay_html(recorder->bytes(), replay_title(config)));
  }
  // Standard output carries an output file ("-") instead of the summary.
  const bool stdout_taken = (options.events_csv && is_standard_output(*options.events_csv)) ||
                            (options.replay_html && is_standard_output(*options.replay_html)) ||
                            (options.timeseries_csv && is_standard_output(*options.timeseries_csv));
  if (options.json) {
    fmt::print("{}", run_result_json(config, result));
  } else if (!options.quiet && !stdout_taken) {
    print_summary(config, result, options.verbose);
  }
  return 0;
}

}  // namespace sf
