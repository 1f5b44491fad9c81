#include "sim/timeseries.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "controllers/arpc/arpc_controller.h"
#include "controllers/cpfa/cpfa_controller.h"
#include "controllers/ddsa/ddsa_controller.h"
#include "controllers/gpfa/gpfa_controller.h"

namespace sf {

namespace {

std::string column_name(std::string_view state) {
  std::string name(state);
  std::replace(name.begin(), name.end(), '-', '_');
  return name;
}

}  // namespace

std::int64_t timeseries_every_ticks(double every_s, std::int64_t ticks_per_second) {
  if (!(every_s > 0.0)) return 0;
  const double ticks = std::round(every_s * static_cast<double>(ticks_per_second));
  return std::max<std::int64_t>(1, static_cast<std::int64_t>(std::min(ticks, 1e15)));
}

std::int64_t timeseries_max_samples(double every_s, double max_time_s,
                                    std::int64_t ticks_per_second) {
  const std::int64_t every = timeseries_every_ticks(every_s, ticks_per_second);
  if (every == 0) return 0;
  const auto ticks = static_cast<std::int64_t>(max_time_s * static_cast<double>(ticks_per_second));
  return ticks / every + 2;  // t = 0, every interval, and the end
}

std::vector<std::string> all_state_columns() {
  std::vector<std::string> names;
  auto add = [&](auto states) {
    for (std::string_view state : states)
      if (std::find(names.begin(), names.end(), column_name(state)) == names.end())
        names.push_back(column_name(state));
  };
  add(CpfaController::state_names());
  add(GpfaController::state_names());
  add(ArpcController::state_names());
  add(DdsaController::state_names());
  return names;
}

TimeSeriesSampler::TimeSeriesSampler(double every_s, std::int64_t ticks_per_second,
                                     const RunHooks* also)
    : also_(also && also->on_sample && also->sample_every_ticks > 0 ? also : nullptr),
      every_ticks_(timeseries_every_ticks(every_s, ticks_per_second)),
      every_s_(static_cast<double>(every_ticks_) / static_cast<double>(ticks_per_second)) {
  series_.every_s = every_ticks_ > 0 ? every_s_ : 0.0;
  hooks_.on_start = [this, also](const SceneInfo& scene) {
    for (std::string_view name : scene.state_names)
      series_.state_names.push_back(column_name(name));
    for (std::size_t i = 0; i < scene.layers.size(); ++i) {  // the layers the series counts
      const std::string_view key = scene.layers[i].key;
      if (key == kPheromonesKey) pheromones_layer_ = i;
      if (key == kClustersKey) clusters_layer_ = i;
      if (key == kRepulsiveKey) repulsive_layer_ = i;
      if (scene.layers[i].kind == LayerKind::kHeatmap) visits_layer_ = i;
    }
    if (also && also->on_start) also->on_start(scene);
  };
  // One snapshot stream at the finer common rate, split between the two consumers.
  std::int64_t every = every_ticks_;
  if (also_)
    every = every > 0 ? std::gcd(every, also_->sample_every_ticks) : also_->sample_every_ticks;
  hooks_.sample_every_ticks = every;
  if (every > 0) hooks_.on_sample = [this](const Snapshot& s) { on_sample(s); };
}

TimeSeriesSample TimeSeriesSampler::counts(const Snapshot& snapshot) const {
  TimeSeriesSample sample;
  sample.time_s = snapshot.time_s;
  sample.robots_in_state.assign(series_.state_names.size(), 0);
  for (const auto& robot : snapshot.robots) {
    sample.carrying += robot.carrying ? 1 : 0;
    if (robot.state < sample.robots_in_state.size()) ++sample.robots_in_state[robot.state];
  }
  const auto layer = [&](std::size_t index) -> const Layer* {
    return index < snapshot.layers.size() ? &snapshot.layers[index] : nullptr;
  };
  if (const Layer* l = layer(pheromones_layer_))
    sample.pheromones = static_cast<std::int32_t>(l->points.size());
  if (const Layer* l = layer(clusters_layer_))
    sample.clusters = static_cast<std::int32_t>(l->circles.size());
  if (const Layer* l = layer(repulsive_layer_))
    sample.repulsive_points = static_cast<std::int32_t>(l->points.size());
  if (const Layer* l = layer(visits_layer_))
    sample.cells_visited =
        static_cast<std::int32_t>(std::count_if(l->grid.counts.begin(), l->grid.counts.end(),
                                                [](std::int32_t visits) { return visits > 0; }));
  return sample;
}

void TimeSeriesSampler::on_sample(const Snapshot& snapshot) {
  const std::int64_t every = hooks_.sample_every_ticks;
  // A call off the common grid is the runner's final sample.
  const bool final_call = snapshot.tick % every != 0;
  if (every_ticks_ > 0) {
    last_ = counts(snapshot);
    last_tick_ = snapshot.tick;
    if (snapshot.tick % every_ticks_ == 0) series_.samples.push_back(last_);
  }
  if (also_) {
    if (final_call || snapshot.tick % also_->sample_every_ticks == 0) {
      also_->on_sample(snapshot);
      pending_unsent_ = false;
    } else {
      pending_ = snapshot;  // passed on in finish() if it turns out to be the last one
      pending_unsent_ = true;
    }
  }
}

TimeSeries TimeSeriesSampler::finish(const RunResult& result) {
  if (also_ && pending_unsent_) also_->on_sample(pending_);
  pending_unsent_ = false;
  if (every_ticks_ > 0 && last_tick_ >= 0 &&
      (series_.samples.empty() || series_.samples.back().time_s != last_.time_s))
    series_.samples.push_back(last_);
  // Events are in time order and carry the clock time of their tick, as snapshots do.
  std::int64_t picked = 0, delivered = 0;
  std::size_t next = 0;
  for (auto& sample : series_.samples) {
    for (; next < result.events.size() && result.events[next].time_s <= sample.time_s; ++next)
      ++(result.events[next].kind == EventKind::kPickup ? picked : delivered);
    sample.picked_up = picked;
    sample.collected = delivered;
  }
  return std::move(series_);
}

RunResult simulate_with_timeseries(const SimConfig& config, double every_s) {
  if (!(every_s > 0.0)) return simulate(config);
  TimeSeriesSampler sampler(every_s, config.run.ticks_per_second);
  RunResult result = simulate(config, &sampler.hooks());
  result.timeseries = sampler.finish(result);
  return result;
}

}  // namespace sf
