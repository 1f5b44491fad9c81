#pragma once
// The measured ARGoS runs that the fidelity bench compares CPFA with (data/argos/): a manifest
// of configurations, each with per-run fingerprints (last pickup, robot-ticks per CPFA state,
// trips), every pickup time, and optionally further runs with only their last-pickup time.
// Everything read is checked; errors are ConfigError naming the file and line.
#include <array>
#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace sf {

/// CPFA's states in the order of the fingerprint columns and of CpfaState.
inline constexpr std::array<const char*, 4> kFingerprintStates = {"departing", "searching",
                                                                  "returning", "surveying"};

/// Per-run counters of the instrumented ARGoS runs that swarmforage also reports, with the
/// name of our extra and the factor that converts ours to the reference's unit.
struct FingerprintCounter {
  const char* column;     ///< column of the runs file
  const char* our_extra;  ///< RunResult extra
  bool per_tick;          ///< ours is in seconds, the reference's in robot-ticks
};
inline constexpr std::array<FingerprintCounter, 5> kFingerprintCounters = {{
    {"site_fidelity_trips", "site_fidelity_trips", false},
    {"pheromone_trips", "pheromone_trips", false},
    {"pheromones_laid", "pheromones_laid", false},
    {"avoidance_manoeuvres", "avoidance_manoeuvres", false},
    {"contact_robot_ticks", "contact_robot_s", true},
}};

struct ReferenceRun {
  std::int64_t seed = 0;
  double last_pickup_s = 0.0;
  std::array<double, 4> state_ticks{};  ///< by kFingerprintStates
  /// By kFingerprintCounters; empty where the file has no such column.
  std::array<std::optional<double>, kFingerprintCounters.size()> counters{};
  std::vector<double> pickups_s;  ///< ascending, one per resource
};

struct ReferenceConfiguration {
  std::string name;
  std::vector<std::string> sets;  ///< swarmforage overrides ("key=value") reproducing it
  std::vector<ReferenceRun> runs;
  /// Last-pickup times of every run, fingerprinted ones and the further ones, pooled.
  std::vector<double> last_pickups_s;
};

/// Reads `manifest.toml` in `directory` and every file it names. Throws ConfigError.
std::vector<ReferenceConfiguration> load_reference_suite(const std::string& directory);

/// Last-pickup times from "seed, time_s, ..." rows ('#' comments; time_s a finite number
/// >= 0); `name` starts the messages. Throws ConfigError.
std::vector<double> parse_reference_times(std::istream& in, const std::string& name);

}  // namespace sf
