// Failure times (world/failures.h): the exponential draw's mean, the exact schedule, and the
// combination of both (earliest wins).
#include "world/failures.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace sf {
namespace {

TEST(FailureTimes, DisabledDrawsNothing) {
  EXPECT_TRUE(failure_times_s(FailureParams{}, 16, 1).empty());
  FailureParams p;
  p.scheduled_at_s = 50.0;  // a time without robots to fail is still off
  EXPECT_FALSE(p.enabled());
  EXPECT_TRUE(failure_times_s(p, 16, 1).empty());
}

TEST(FailureTimes, ExponentialMeanIsOneOverTheRate) {
  FailureParams p;
  p.rate_per_hour = 2.0;  // mean 1800 s
  const double mean_s = 3600.0 / p.rate_per_hour;
  double sum = 0.0, sum_sq = 0.0;
  int n = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    for (const double t : failure_times_s(p, 1000, seed)) {
      ASSERT_GT(t, 0.0);
      sum += t;
      sum_sq += t * t;
      ++n;
    }
  }
  const double mean = sum / n;
  // Standard error of the mean of an exponential: mean / sqrt(n) (28 s here); 4 of them.
  EXPECT_NEAR(mean, mean_s, 4.0 * mean_s / std::sqrt(static_cast<double>(n)));
  // The variance of an exponential is mean^2: a second check that it is exponential.
  const double variance = sum_sq / n - mean * mean;
  EXPECT_NEAR(std::sqrt(variance), mean_s, 0.05 * mean_s);
}

TEST(FailureTimes, EachRobotDrawsFromItsOwnStream) {
  FailureParams p;
  p.rate_per_hour = 1.0;
  const auto small = failure_times_s(p, 4, 7);
  const auto large = failure_times_s(p, 40, 7);
  for (std::size_t i = 0; i < small.size(); ++i) EXPECT_EQ(small[i], large[i]);
  EXPECT_NE(failure_times_s(p, 4, 8), small);
}

TEST(FailureTimes, ScheduledCountAndTimeAreExact) {
  FailureParams p;
  p.scheduled_robots = 7;
  p.scheduled_at_s = 123.5;
  for (std::uint64_t seed = 1; seed <= 50; ++seed) {
    const auto times = failure_times_s(p, 20, seed);
    ASSERT_EQ(times.size(), 20u);
    EXPECT_EQ(std::count(times.begin(), times.end(), 123.5), 7);
    EXPECT_EQ(std::count(times.begin(), times.end(), kNeverFails_s), 13);
  }
  p.scheduled_robots = 20;  // everyone
  const auto all = failure_times_s(p, 20, 3);
  EXPECT_EQ(std::count(all.begin(), all.end(), 123.5), 20);
}

TEST(FailureTimes, ScheduledRobotsAreChosenUniformly) {
  FailureParams p;
  p.scheduled_robots = 2;
  p.scheduled_at_s = 1.0;
  std::vector<int> chosen(10, 0);
  const int seeds = 5000;
  for (int seed = 1; seed <= seeds; ++seed) {
    const auto times = failure_times_s(p, 10, static_cast<std::uint64_t>(seed));
    for (std::size_t i = 0; i < times.size(); ++i) chosen[i] += times[i] == 1.0;
  }
  // Each robot is chosen with probability 0.2: 1000 +- 28 (binomial sd), 5 sd bound.
  for (const int c : chosen) EXPECT_NEAR(c, 1000, 142);
}

TEST(FailureTimes, TheEarlierOfRandomAndScheduledWins) {
  FailureParams p;
  p.rate_per_hour = 3600.0;  // mean 1 s
  p.scheduled_robots = 10;
  p.scheduled_at_s = 2.0;
  FailureParams random_only = p;
  random_only.scheduled_robots = 0;
  const auto both = failure_times_s(p, 10, 5);
  const auto random = failure_times_s(random_only, 10, 5);
  for (std::size_t i = 0; i < both.size(); ++i) EXPECT_EQ(both[i], std::min(random[i], 2.0));
}

TEST(FailureTimes, MoreScheduledThanRobotsIsAProblemNamingTheKeys) {
  FailureParams p;
  p.scheduled_robots = 5;
  EXPECT_FALSE(failure_problem(p, 5).has_value());
  const auto problem = failure_problem(p, 4);
  ASSERT_TRUE(problem.has_value());
  EXPECT_NE(problem->find("'failures.scheduled_robots' / 'swarm.robots'"), std::string::npos);
}

}  // namespace
}  // namespace sf
