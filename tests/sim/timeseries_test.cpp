// Per-run time series: a sample every N simulated seconds plus the end, counts that agree with
// the run's result, results bit-identical with and without sampling, and a replay recorder fed
// through the sampler records exactly what it records alone.
#include "sim/timeseries.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "sim/algorithms.h"
#include "viewer/recorder.h"

namespace sf {
namespace {

SimConfig small_config(int algorithm) {
  SimConfig config;
  config.swarm.algorithm = algorithm;
  config.swarm.robots = 6;
  config.arena.size_m = 6.0;
  config.resources.count = 10;
  config.run.max_time_s = 900.0;
  config.run.seed = 11;
  return config;
}

void expect_same_result(const RunResult& a, const RunResult& b) {
  EXPECT_EQ(a.ticks, b.ticks);
  EXPECT_EQ(a.sim_time_s, b.sim_time_s);
  EXPECT_EQ(a.collected, b.collected);
  EXPECT_EQ(a.pickup_milestones_s, b.pickup_milestones_s);
  EXPECT_EQ(a.completion_s, b.completion_s);
  ASSERT_EQ(a.extras.size(), b.extras.size());
  for (std::size_t i = 0; i < a.extras.size(); ++i) {  // NaN = not reached: same in both
    EXPECT_EQ(a.extras[i].first, b.extras[i].first);
    const double x = a.extras[i].second, y = b.extras[i].second;
    EXPECT_TRUE(x == y || (std::isnan(x) && std::isnan(y))) << a.extras[i].first;
  }
  ASSERT_EQ(a.events.size(), b.events.size());
  for (std::size_t i = 0; i < a.events.size(); ++i) {
    EXPECT_EQ(a.events[i].time_s, b.events[i].time_s);
    EXPECT_EQ(a.events[i].position.x, b.events[i].position.x);
  }
}

TEST(TimeSeries, EveryAlgorithmSampledEveryIntervalAndAtTheEnd) {
  for (const int algorithm : {algorithm_index("cpfa"), algorithm_index("gpfa"),
                              algorithm_index("arpc"), algorithm_index("ddsa")}) {
    const SimConfig config = small_config(algorithm);
    SCOPED_TRACE(std::string(algorithm_name(config)));
    const RunResult plain = simulate(config);
    const RunResult sampled = simulate_with_timeseries(config, 10.0);
    expect_same_result(plain, sampled);  // the sampler only observes
    const TimeSeries& series = sampled.timeseries;
    EXPECT_EQ(series.every_s, 10.0);
    ASSERT_FALSE(series.state_names.empty());
    ASSERT_GE(series.samples.size(), 2u);
    EXPECT_EQ(series.samples.front().time_s, 0.0);
    EXPECT_EQ(series.samples.back().time_s, sampled.sim_time_s);
    EXPECT_EQ(series.samples.back().collected, sampled.collected);
    EXPECT_EQ(series.samples.back().picked_up, sampled.picked_up);
    for (std::size_t i = 0; i < series.samples.size(); ++i) {
      const TimeSeriesSample& s = series.samples[i];
      if (i + 1 < series.samples.size()) {
        EXPECT_EQ(s.time_s, 10.0 * static_cast<double>(i));
      }
      ASSERT_EQ(s.robots_in_state.size(), series.state_names.size());
      EXPECT_EQ(std::accumulate(s.robots_in_state.begin(), s.robots_in_state.end(), 0),
                config.swarm.robots);
      EXPECT_LE(s.collected, s.picked_up);
      EXPECT_LE(s.carrying, config.swarm.robots);
      if (i > 0) {
        EXPECT_GE(s.collected, series.samples[i - 1].collected);
      }
    }
    const auto max_samples = timeseries_max_samples(10.0, config.run.max_time_s, 16);
    EXPECT_LE(static_cast<std::int64_t>(series.samples.size()), max_samples);
  }
}

TEST(TimeSeries, CountsMatchTheEventsAtEachSampleTime) {
  const SimConfig config = small_config(algorithm_index("cpfa"));
  const RunResult r = simulate_with_timeseries(config, 7.5);
  for (const auto& s : r.timeseries.samples) {
    std::int64_t picked = 0, delivered = 0;
    for (const auto& e : r.events)
      if (e.time_s <= s.time_s) ++(e.kind == EventKind::kPickup ? picked : delivered);
    EXPECT_EQ(s.picked_up, picked) << s.time_s;
    EXPECT_EQ(s.collected, delivered) << s.time_s;
  }
}

TEST(TimeSeries, IntervalsRoundToWholeTicksAndZeroIsOff) {
  EXPECT_EQ(timeseries_every_ticks(10.0, 16), 160);
  EXPECT_EQ(timeseries_every_ticks(0.01, 16), 1);
  EXPECT_EQ(timeseries_every_ticks(0.0, 16), 0);
  EXPECT_EQ(timeseries_max_samples(10.0, 8000.0, 16), 802);
  EXPECT_TRUE(simulate_with_timeseries(small_config(algorithm_index("gpfa")), 0.0)
                  .timeseries.samples.empty());
}

TEST(TimeSeries, StateColumnsCoverEveryAlgorithmOnce) {
  const auto columns = all_state_columns();
  for (const char* name :
       {"departing", "searching", "repulsion_leg", "to_cell", "fallback_surveying"})
    EXPECT_NE(std::find(columns.begin(), columns.end(), name), columns.end()) << name;
  for (std::size_t i = 0; i < columns.size(); ++i)
    for (std::size_t j = i + 1; j < columns.size(); ++j) EXPECT_NE(columns[i], columns[j]);
}

TEST(TimeSeries, ARecorderBehindTheSamplerRecordsWhatItRecordsAlone) {
  const SimConfig config = small_config(algorithm_index("arpc"));
  Recorder alone(8);
  const RunResult a = simulate(config, &alone.hooks());
  alone.finish(a.events);
  for (const double every_s : {10.0, 0.3125, 3.0}) {  // 160, 5 and 48 ticks vs the recorder's 8
    SCOPED_TRACE(every_s);
    Recorder behind(8);
    TimeSeriesSampler sampler(every_s, config.run.ticks_per_second, &behind.hooks());
    RunResult b = simulate(config, &sampler.hooks());
    b.timeseries = sampler.finish(b);
    behind.finish(b.events);
    expect_same_result(a, b);
    EXPECT_EQ(alone.sample_count(), behind.sample_count());
    EXPECT_EQ(alone.bytes(), behind.bytes());
    EXPECT_EQ(b.timeseries.samples.back().time_s, b.sim_time_s);
  }
}

}  // namespace
}  // namespace sf
