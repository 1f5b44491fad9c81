#pragma once
// Per-run time series: every N simulated seconds, the resources picked up and delivered so
// far, the robots carrying one, the robots in each controller state, and the algorithm's
// shared memory (CPFA/GPFA/ARPC pheromone waypoints, ARPC clusters and recorded repulsive
// points, GPFA visited cells). Sampled through RunHooks, the viewer's snapshot mechanism: the
// sampler only reads snapshots, so a sampled run gives bit-identical results.
//   TimeSeriesSampler sampler(10.0, config.run.ticks_per_second);
//   RunResult r = simulate(config, &sampler.hooks());  r.timeseries = sampler.finish(r);
#include <cstdint>
#include <string>
#include <vector>

#include "sim/run_result.h"
#include "sim/simulation.h"
#include "sim/snapshot.h"

namespace sf {

/// Default sampling interval of `run --timeseries` and of sweeps ([sweep] timeseries_every_s).
inline constexpr double kDefaultTimeSeriesEvery_s = 10.0;

/// Ticks between samples for `every_s` (at least 1; 0 = off when every_s <= 0).
std::int64_t timeseries_every_ticks(double every_s, std::int64_t ticks_per_second);

/// The most samples a run of `max_time_s` stores (one per interval, the start and the end).
std::int64_t timeseries_max_samples(double every_s, double max_time_s,
                                    std::int64_t ticks_per_second);

/// Every controller state name of every algorithm, '-' written '_', without repeats, in a
/// fixed order (CPFA's, then GPFA's, ARPC's and DDSA's new ones): the store's robots_<state>
/// columns.
std::vector<std::string> all_state_columns();

/// Samples a run through its hooks; optionally passes the snapshots on to other hooks (e.g.
/// a replay Recorder) at their own rate, final sample included, as if they were alone.
class TimeSeriesSampler {
 public:
  TimeSeriesSampler(double every_s, std::int64_t ticks_per_second, const RunHooks* also = nullptr);
  TimeSeriesSampler(const TimeSeriesSampler&) = delete;  // the hooks point at this object
  TimeSeriesSampler& operator=(const TimeSeriesSampler&) = delete;

  const RunHooks& hooks() const { return hooks_; }
  /// The series of the finished run: picked_up and collected filled in from its events, the
  /// final state added when the run did not end on a sample. Call once, after simulate().
  TimeSeries finish(const RunResult& result);

 private:
  void on_sample(const Snapshot& snapshot);
  TimeSeriesSample counts(const Snapshot& snapshot) const;

  RunHooks hooks_;
  const RunHooks* also_;
  std::int64_t every_ticks_;
  double every_s_;
  TimeSeries series_;
  TimeSeriesSample last_;        ///< the latest snapshot's counts
  std::int64_t last_tick_ = -1;  ///< its tick (-1: none yet)
  Snapshot pending_;             ///< latest snapshot not passed on to `also_` (final sample)
  bool pending_unsent_ = false;
  // The scene's layers the series counts, by index (SIZE_MAX: the algorithm has none).
  static constexpr std::string_view kPheromonesKey = "pheromones", kClustersKey = "clusters",
                                    kRepulsiveKey = "repulsive";
  std::size_t pheromones_layer_ = SIZE_MAX, clusters_layer_ = SIZE_MAX, repulsive_layer_ = SIZE_MAX,
              visits_layer_ = SIZE_MAX;
};

/// Runs `config` sampling a time series every `every_s` (none when every_s <= 0).
RunResult simulate_with_timeseries(const SimConfig& config, double every_s);

}  // namespace sf
