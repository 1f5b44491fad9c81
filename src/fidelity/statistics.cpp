#include "fidelity/statistics.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <utility>

#include "core/rng.h"

namespace sf {

namespace {
double interpolated(const std::vector<double>& sorted, double fraction) {
  const double position = fraction * static_cast<double>(sorted.size() - 1);
  const auto below = static_cast<size_t>(std::floor(position));
  const size_t above = std::min(below + 1, sorted.size() - 1);
  const double weight = position - static_cast<double>(below);
  return sorted[below] + weight * (sorted[above] - sorted[below]);
}
}  // namespace

Quartiles quartiles(std::vector<double> values) {
  if (values.empty()) return {};
  std::sort(values.begin(), values.end());
  return {interpolated(values, 0.25), interpolated(values, 0.5), interpolated(values, 0.75)};
}

double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  const std::size_t n = values.size(), mid = n / 2;
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(mid), values.end());
  if (n % 2) return values[mid];
  const double upper = values[mid];
  const double lower =
      *std::max_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(mid));
  return 0.5 * (lower + upper);
}

double mean(std::span<const double> values) {
  if (values.empty()) return 0.0;
  return std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
}

Interval bootstrap_interval(std::size_t size_a, std::size_t size_b,
                            const TwoSampleStatistic& statistic, int resamples, std::uint64_t seed,
                            double level) {
  Rng rng(seed);
  std::vector<double> estimates;
  estimates.reserve(static_cast<std::size_t>(resamples));
  std::vector<std::size_t> from_a(size_a), from_b(size_b);
  for (int r = 0; r < resamples; ++r) {
    for (auto& i : from_a) i = static_cast<std::size_t>(rng.below(size_a));
    for (auto& i : from_b) i = static_cast<std::size_t>(rng.below(size_b));
    estimates.push_back(statistic(from_a, from_b));
  }
  std::sort(estimates.begin(), estimates.end());
  const double tail = 0.5 * (1.0 - level);
  return {interpolated(estimates, tail), interpolated(estimates, 1.0 - tail)};
}

Interval bootstrap_median_interval(const std::vector<double>& values, int resamples,
                                   std::uint64_t seed, double level) {
  std::vector<double> picked(values.size());
  return bootstrap_interval(
      values.size(), 1,
      [&](const std::vector<std::size_t>& from, const std::vector<std::size_t>&) {
        for (std::size_t i = 0; i < from.size(); ++i) picked[i] = values[from[i]];
        return median(picked);
      },
      resamples, seed, level);
}

MannWhitney mann_whitney_u(const std::vector<double>& a, const std::vector<double>& b) {
  MannWhitney result;
  const double n1 = static_cast<double>(a.size()), n2 = static_cast<double>(b.size());
  if (a.empty() || b.empty()) return result;
  std::vector<std::pair<double, int>> pooled;
  for (double v : a) pooled.emplace_back(v, 0);
  for (double v : b) pooled.emplace_back(v, 1);
  std::sort(pooled.begin(), pooled.end());
  double rank_sum_a = 0.0, tie_term = 0.0;
  for (size_t i = 0; i < pooled.size();) {
    size_t j = i;
    while (j < pooled.size() && pooled[j].first == pooled[i].first) ++j;
    const double mid_rank = 0.5 * static_cast<double>(i + 1 + j);  // ranks i+1 .. j
    const double ties = static_cast<double>(j - i);
    tie_term += ties * ties * ties - ties;
    for (size_t k = i; k < j; ++k)
      if (pooled[k].second == 0) rank_sum_a += mid_rank;
    i = j;
  }
  result.u = rank_sum_a - n1 * (n1 + 1.0) / 2.0;
  const double n = n1 + n2;
  const double mean = n1 * n2 / 2.0;
  const double variance = n1 * n2 / 12.0 * ((n + 1.0) - tie_term / (n * (n - 1.0)));
  if (variance <= 0.0) return result;
  const double distance = std::abs(result.u - mean) - 0.5;  // continuity correction
  result.z = std::max(distance, 0.0) / std::sqrt(variance);
  result.p_two_sided = std::min(1.0, std::erfc(result.z / std::sqrt(2.0)));
  return result;
}

}  // namespace sf
