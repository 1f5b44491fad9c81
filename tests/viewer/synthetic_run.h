#pragma once
// A synthetic run for viewer tests: robots wander, ARPC-like layers grow and are reported,
// clusters absorb points, CPFA pheromones decay, a GPFA grid counts visits and resources
// get picked up and delivered. Shaped like a real run's data, without the simulator.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <string_view>
#include <vector>

#include "core/rng.h"
#include "sim/run_result.h"
#include "sim/snapshot.h"

namespace sf::test {

/// The synthetic run's layers: one of each kind, ARPC's and GPFA's among them.
enum SyntheticLayer { kHeat, kPheromones, kClusters, kMembers, kSingletons, kRepulsive };
inline constexpr LayerSpec kSyntheticLayers[] = {
    {"heatmap", "Visit heat map", LayerKind::kHeatmap, "#ff7f0e", ""},
    {"pheromones", "Pheromones", LayerKind::kWaypoints, "#1f6fd1", ""},
    {"clusters", "Clusters", LayerKind::kCircles, "#d61ad6", ""},
    {"members", "Cluster points", LayerKind::kPoints, "#1d9a36", ""},
    {"singletons", "Unclustered points", LayerKind::kPoints, "#f2c200", "#8c7000"},
    {"repulsive", "Recorded points", LayerKind::kPoints, "#f2c200", ""}};

struct SyntheticRunParams {
  double arena_size_m = 14.0;
  int robots = 16;
  int resources = 48;
  double duration_s = 600.0;
  double ticks_per_second = 16.0;
  std::int64_t every_ticks = 8;
  std::size_t repulsive_capacity = 50;  ///< ARPC lambda
  double record_every_s = 2.0;          ///< ARPC rho
  bool grid = true;
  std::uint64_t seed = 7;
};

class SyntheticRun {
 public:
  explicit SyntheticRun(const SyntheticRunParams& p) : p_(p), rng_(p.seed) {
    static constexpr std::string_view kStates[] = {"departing", "searching", "surveying",
                                                   "returning"};
    const double h = p.arena_size_m / 2 - 0.1;
    info_ = {p.arena_size_m,
             0.25,
             0.085,
             p.ticks_per_second,
             "arpc",
             {std::begin(kStates), std::end(kStates)},
             {std::begin(kSyntheticLayers), std::end(kSyntheticLayers)},
             {}};
    for (int i = 0; i < p.resources; ++i)
      info_.resources.push_back({rng_.uniform(-h, h), rng_.uniform(-h, h)});
    robots_.resize(p.robots);
    memory_.resize(p.robots);
    for (auto& r : robots_) r.heading_rad = rng_.uniform(0, 6.28);
  }

  const SceneInfo& scene() const { return info_; }
  const std::vector<ResourceEvent>& events() const { return events_; }
  std::int64_t last_tick() const { return std::llround(p_.duration_s * p_.ticks_per_second); }

  /// Advances to `tick` (multiple of every_ticks) and returns the snapshot there.
  Snapshot sample(std::int64_t tick) {
    const double t = tick / p_.ticks_per_second, dt = p_.every_ticks / p_.ticks_per_second;
    if (tick > 0) step(t, dt, tick);
    Snapshot s;
    s.tick = tick;
    s.time_s = t;
    s.robots = robots_;
    s.layers.resize(std::size(kSyntheticLayers));
    for (std::size_t k = 0; k < memory_.size(); ++k) {
      for (Vec2 m : memory_[k])
        s.layers[kRepulsive].points.push_back({m, 1.0, static_cast<std::int32_t>(k)});
    }
    for (Vec2 p : singletons_) s.layers[kSingletons].points.push_back({p});
    for (const Cluster& c : clusters_) {
      s.layers[kClusters].circles.push_back({c.id, c.center, c.radius_m, c.visits});
      for (Vec2 m : c.members) s.layers[kMembers].points.push_back({m});
    }
    s.layers[kPheromones].points = pheromones_;
    if (p_.grid) s.layers[kHeat].grid = grid_;
    return s;
  }

 private:
  void step(double t, double dt, std::int64_t tick) {
    const double h = p_.arena_size_m / 2 - 0.1;
    for (std::size_t k = 0; k < robots_.size(); ++k) {
      RobotSnapshot& r = robots_[k];
      r.heading_rad += rng_.normal(0, 0.3);
      r.position += Vec2::from_polar(0.16 * dt * 2, r.heading_rad);
      r.position.x = std::clamp(r.position.x, -h, h);
      r.position.y = std::clamp(r.position.y, -h, h);
      r.state = static_cast<std::uint8_t>(rng_.below(4));
      if (rng_.uniform01() < 0.05) r.has_target = !r.has_target;
      if (!r.has_target) r.target = {};
      if (r.has_target && (r.target == Vec2{} || rng_.uniform01() < 0.1)) {
        r.target = {rng_.uniform(-h, h), rng_.uniform(-h, h)};
      }
      if (std::fmod(t, p_.record_every_s) < dt) record(k, r.position);
      if (rng_.uniform01() < 0.004) report(k);
      pick_or_deliver(k, t);
    }
    for (auto& ph : pheromones_) ph.weight *= std::exp(-0.01 * dt);
    std::erase_if(pheromones_, [](const LayerPoint& ph) { return ph.weight < 0.01; });
    if (tick % std::llround(5 * p_.ticks_per_second) == 0) cluster();
    if (p_.grid) visit_grid();
  }

  void record(std::size_t k, Vec2 p) {
    auto& m = memory_[k];
    if (m.size() == p_.repulsive_capacity) m.erase(m.begin());
    m.push_back(p);
  }

  void report(std::size_t k) {
    singletons_.insert(singletons_.end(), memory_[k].begin(), memory_[k].end());
    memory_[k].clear();
  }

  /// Every 5 s: half of the singletons join a (new or nearest) cluster; visits grow.
  void cluster() {
    for (auto& c : clusters_) c.visits += 1;
    std::vector<Vec2> keep;
    for (Vec2 s : singletons_) {
      if (rng_.uniform01() < 0.5) {
        keep.push_back(s);
        continue;
      }
      auto nearest = std::min_element(clusters_.begin(), clusters_.end(), [&](auto& a, auto& b) {
        return distance_sq(a.center, s) < distance_sq(b.center, s);
      });
      if (nearest == clusters_.end() || distance(nearest->center, s) > 1.5) {
        clusters_.push_back({next_cluster_id_++, s, 0.75, 1, {s}});
      } else {
        nearest->members.push_back(s);
        nearest->radius_m = std::max(nearest->radius_m, distance(nearest->center, s) + 0.1);
      }
    }
    singletons_ = keep;
  }

  void pick_or_deliver(std::size_t k, double t) {
    RobotSnapshot& r = robots_[k];
    if (!r.carrying && next_resource_ < p_.resources && rng_.uniform01() < 0.002) {
      r.carrying = true;
      carried_.resize(robots_.size(), -1);
      carried_[k] = next_resource_++;
      events_.push_back(
          {t, EventKind::kPickup, static_cast<std::int32_t>(k), carried_[k], r.position});
    } else if (r.carrying && rng_.uniform01() < 0.02) {
      r.carrying = false;
      events_.push_back(
          {t, EventKind::kDelivery, static_cast<std::int32_t>(k), carried_[k], r.position});
      pheromones_.push_back({info_.resources[carried_[k]], 1.0, 0});
    }
  }

  void visit_grid() {
    if (grid_.cols == 0) {
      grid_.cols = grid_.rows = 28;
      grid_.cell_size_m = p_.arena_size_m / 28;
      grid_.origin = {-p_.arena_size_m / 2, -p_.arena_size_m / 2};
      grid_.counts.assign(28 * 28, 0);
    }
    for (const auto& r : robots_) {
      const int c = std::clamp(int((r.position.x - grid_.origin.x) / grid_.cell_size_m), 0, 27);
      const int row = std::clamp(int((r.position.y - grid_.origin.y) / grid_.cell_size_m), 0, 27);
      grid_.counts[row * 28 + c] += 1;
    }
  }

  SyntheticRunParams p_;
  Rng rng_;
  SceneInfo info_;
  std::vector<RobotSnapshot> robots_;
  std::vector<std::vector<Vec2>> memory_;
  std::vector<Vec2> singletons_;
  struct Cluster {
    std::int64_t id;
    Vec2 center;
    double radius_m;
    std::int64_t visits;
    std::vector<Vec2> members;
  };
  std::vector<Cluster> clusters_;
  std::vector<LayerPoint> pheromones_;
  LayerGrid grid_;
  std::vector<ResourceEvent> events_;
  std::vector<std::int32_t> carried_;
  std::int32_t next_resource_ = 0;
  std::int64_t next_cluster_id_ = 1;
};

/// Feeds a whole synthetic run, sampled every `every_ticks`, to the two callables.
template <class Start, class Sample>
void play(SyntheticRun& run, std::int64_t every_ticks, Start&& on_start, Sample&& on_sample) {
  on_start(run.scene());
  for (std::int64_t tick = 0; tick <= run.last_tick(); tick += every_ticks)
    on_sample(run.sample(tick));
}

}  // namespace sf::test
