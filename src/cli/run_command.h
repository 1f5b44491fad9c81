#pragma once
// `swarmforage run`: one simulation from an experiment file and overrides.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sim/run_result.h"
#include "sim/sim_config.h"
#include "sim/simulation.h"

namespace sf {

struct ConfigSource {
  std::string file;                    ///< experiment TOML; empty = built-in defaults
  std::vector<std::string> overrides;  ///< --set K=V in order
  std::optional<std::int64_t> seed;    ///< --seed N (applied last)
};

/// Defaults, then the file, then --set, then --seed; validated. Throws ConfigError.
SimConfig resolve_config(const ConfigSource& source);

struct RunOptions {
  ConfigSource source;
  bool json = false;
  bool print_config = false;
  bool quiet = false;
  bool verbose = false;
  std::optional<std::string> events_csv;   ///< "-" = standard output
  std::optional<std::string> replay_html;  ///< "-" = standard output
  std::int64_t replay_every_ticks = 8;
  std::optional<std::string> timeseries_csv;  ///< "-" = standard output
  double timeseries_every_s = 10.0;           ///< sim/timeseries.h kDefaultTimeSeriesEvery_s
};

/// One run as `run` performs it: simulate(config, hooks) with wall_s measured around it (the
/// Python module's run() calls this too, so both give the same result).
RunResult timed_run(const SimConfig& config, const RunHooks* hooks = nullptr);

/// Throws ConfigError "<what>: recording ..." unless a recording of config's longest run, one
/// sample every `every_ticks` ticks, fits the per-run memory limit with the run;
/// `every_option` names the sampling option in the advice.
void check_recording_fits(const SimConfig& config, std::int64_t every_ticks, std::string_view what,
                          std::string_view every_option);

/// Returns the process exit status (0 ok, 2 bad input). Every output is checked before the
/// run starts (file_io.h): writable, not an input, not the other output; the replay's
/// recording must fit the per-run memory limit with the run.
int run_command(const RunOptions& options);

}  // namespace sf
