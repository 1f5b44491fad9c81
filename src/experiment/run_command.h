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
  std::string events_csv;   ///< empty = none
  std::string replay_html;  ///< empty = none
  std::int64_t replay_every_ticks = 8;
};

/// Returns the process exit status (0 ok, 2 bad input).
int run_command(const RunOptions& options);

/// Writes `text` to `path` via a temporary file and rename, so a failure leaves no partial file.
/// Throws ConfigError naming the path on failure.
void write_file_atomically(const std::string& path, const std::string& text);

}  // namespace sf
