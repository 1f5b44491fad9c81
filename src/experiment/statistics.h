#pragma once
// Small statistics used by the bench commands (the full analysis lives in analysis/, Python).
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

/// Two-sided Mann–Whitney U test, normal approximation (as scipy's method="asymptotic").
MannWhitney mann_whitney_u(const std::vector<double>& a, const std::vector<double>& b);

}  // namespace sf
