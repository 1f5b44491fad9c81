#pragma once
// `swarmforage run`: one simulation from an experiment file and overrides.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sim/sim_config.h"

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
};

/// Returns the process exit status (0 ok, 2 bad input). Every output is checked before the
/// run starts (file_io.h): writable, not an input, not the other output; the replay's
/// recording must fit the per-run memory limit with the run.
int run_command(const RunOptions& options);

}  // namespace sf
