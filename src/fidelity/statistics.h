#pragma once
// Small statistics used by the bench commands (the full analysis lives in analysis/, Python).
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

namespace sf {

struct Quartiles {
  double q1 = 0.0;
  double median = 0.0;
  double q3 = 0.0;
};

/// Quartiles by linear interpolation between order statistics (numpy's default method).
Quartiles quartiles(std::vector<double> values);

struct MannWhitney {
  double u = 0.0;  ///< U statistic of the first sample
  double z = 0.0;  ///< normal approximation with tie and continuity correction
  double p_two_sided = 1.0;
};

/// Median (mean of the middle two for an even count); 0 for none.
double median(std::vector<double> values);
double mean(std::span<const double> values);

struct Interval {
  double low = 0.0;
  double high = 0.0;
  bool contains(double x) const { return low <= x && x <= high; }
};

/// Percentile bootstrap interval (95 % by default) of a statistic of two samples: each
/// resample draws |a| values from a and |b| from b with replacement. Deterministic: the
/// resamples come from a stream seeded with `seed`.
using TwoSampleStatistic = std::function<double(const std::vector<std::size_t>& from_a,
                                                const std::vector<std::size_t>& from_b)>;
Interval bootstrap_interval(std::size_t size_a, std::size_t size_b,
                            const TwoSampleStatistic& statistic, int resamples, std::uint64_t seed,
                            double level = 0.95);
/// The same for one sample's median.
Interval bootstrap_median_interval(const std::vector<double>& values, int resamples,
                                   std::uint64_t seed, double level = 0.95);

/// Two-sided Mann–Whitney U test, normal approximation (as scipy's method="asymptotic").
MannWhitney mann_whitney_u(const std::vector<double>& a, const std::vector<double>& b);

}  // namespace sf
