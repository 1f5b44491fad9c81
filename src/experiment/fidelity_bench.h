#pragma once
// `swarmforage bench-fidelity`: CPFA on the reference setup over many seeds, compared with
// the measured ARGoS runs in shared/data (median, quartiles, Mann–Whitney U).
#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

namespace sf {

struct FidelityBenchOptions {
  std::string
      reference_csv;  ///< ARGoS measurements: "seed, time_s, score, wall_s" rows, '#' comments
  std::int64_t runs = 60;
  std::int64_t first_seed = 1001;  ///< seeds differ from the reference's 1..60 on purpose
  unsigned jobs = 0;               ///< 0 = all cores
};

/// Parses reference measurements ("seed, time_s, ..." rows, '#' comments; time_s a finite
/// number >= 0); `name` starts the messages. Throws ConfigError.
std::vector<double> parse_reference_times(std::istream& in, const std::string& name);

/// Prints the comparison; returns 0, or 2 on bad input (unreadable reference file).
int run_fidelity_bench(const FidelityBenchOptions& options);

}  // namespace sf
