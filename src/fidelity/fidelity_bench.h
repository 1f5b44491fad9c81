#pragma once
// `swarmforage bench-fidelity`: CPFA against measured ARGoS runs. With a reference suite
// (data/argos/manifest.toml) it runs every configuration there and prints, per configuration,
// the last-pickup distribution (median, quartiles, Mann-Whitney U), the pickup decile curve,
// the share of robot time in each CPFA state and the trip counters side by side, each with a
// 95 % bootstrap interval, and the fidelity verdict (docs/fidelity.md). With --reference it
// compares the last-pickup times of one file with the default setup (the first bench).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "fidelity/fidelity_reference.h"
#include "fidelity/statistics.h"
#include "sim/run_result.h"

namespace sf {

struct FidelityBenchOptions {
  std::string data_dir = "data/argos";  ///< the reference suite (manifest.toml)
  std::string reference_csv;            ///< if set: one last-pickup file, default setup
  std::int64_t runs = 100;
  std::int64_t first_seed = 1001;  ///< seeds differ from the reference's on purpose
  unsigned jobs = 0;               ///< 0 = all cores
  std::vector<std::string> sets;   ///< overrides applied to every configuration (options)
  std::vector<std::string> only;   ///< configuration names to run (empty: all)
  int resamples = 2000;            ///< bootstrap resamples per interval
};

/// Time of the 10 %, 20 %, ... 100 % pickup of one run: the ceil(q N / 10)-th pickup; a run
/// that ended before a decile gets `censor_s` for it.
std::array<double, 10> pickup_deciles(const std::vector<double>& sorted_pickups_s,
                                      std::int64_t pickups_per_run, double censor_s);

/// The comparison of one configuration, as printed.
struct FidelityComparison {
  std::string name;
  double mean_log_ratio = 0.0;  ///< over the ten deciles, of median(ours) / median(ARGoS)
  Interval mean_log_ratio_interval;
  std::vector<int> deciles_outside;    ///< deciles (1..10) whose median is outside ARGoS's CI
  double mann_whitney_p = 1.0;         ///< last pickup, all ARGoS runs pooled
  double worst_share_deviation = 0.0;  ///< max over states of |share ours / share ARGoS - 1|
  bool within() const;
};

/// Compares simulated runs with a reference configuration and prints the table.
FidelityComparison compare_with_reference(const ReferenceConfiguration& reference,
                                          const std::vector<RunResult>& ours,
                                          std::int64_t resources, double max_time_s, int resamples);

/// Prints the comparison; returns 0, or throws ConfigError on bad input.
int run_fidelity_bench(const FidelityBenchOptions& options);

}  // namespace sf
