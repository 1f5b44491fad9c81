#include "controllers/arpc/arpc_nest.h"

#include <algorithm>

namespace sf {

ArpcNest::ArpcNest(const ControllerContext& context, const ArpcSettings& settings,
                   const CpfaParams& cpfa)
    : settings_(settings),
      map_(settings_.map),
      cpfa_(cpfa),
      rng_(context.seed, StreamPurpose::kNest),
      missions_(static_cast<std::size_t>(context.robots)) {}

void ArpcNest::pre_step(const TickClock& clock) { cpfa_.pre_step(clock); }

void ArpcNest::post_step(const TickClock& clock) {
  if (settings_.mission_timeout_s > 0.0) time_out_missions(clock.time_s);
  if (clock.tick % settings_.update_period_ticks != 0) return;
  const UpdateStats update = map_.update();
  if (update.new_points > 0) ++stats_.map_updates;
  stats_.max_clusters = std::max<std::int64_t>(stats_.max_clusters, update.cluster_count);
}

void ArpcNest::time_out_missions(double now_s) {
  for (Mission& m : missions_) {
    if (!m.active || m.timed_out || now_s < m.deadline_s) continue;
    add_forced_cluster(m.target);
    ++stats_.missions_timed_out;
    if (settings_.stale_mission_cluster) {
      m.timed_out = true;  // the authors' robot still holds the mission: resolved at (0, 0)
    } else {
      m = Mission{};
    }
  }
}

void ArpcNest::report_trip(std::uint32_t robot, std::span<const Vec2> first,
                           std::span<const Vec2> second, const TripReport& report) {
  map_.add_points(first);
  map_.add_points(second);
  ++stats_.reports;
  stats_.points_reported += static_cast<std::int64_t>(first.size() + second.size());
  if (report.lost_spiral) ++stats_.lost_spirals;
  if (report.repulsion_trip) {
    ++stats_.repulsion_resolved;
    stats_.repulsion_found += report.found_food;
    stats_.repulsion_found_on_leg += report.found_on_leg;
    stats_.repulsion_found_in_spiral += report.found_in_spiral;
    stats_.spirals_exhausted += report.spiral_exhausted;
  }
  Mission& m = missions_[robot];
  if (!m.active) return;
  if (m.timed_out) {
    if (settings_.stale_mission_cluster) add_forced_cluster(Vec2{});
  } else if (!report.found_food && settings_.forced_clusters) {
    add_forced_cluster(m.target);
  }
  m = Mission{};
}

void ArpcNest::report_spiral_exhausted(std::uint32_t robot) {
  Mission& m = missions_[robot];
  if (!m.active || m.timed_out) return;
  if (settings_.forced_clusters) add_forced_cluster(m.target);
  m = Mission{};
}

std::optional<Vec2> ArpcNest::choose_repulsion_target(std::uint32_t robot, double now_s) {
  if (map_.clusters().empty() && !settings_.empty_map_repulsion) {
    ++stats_.empty_map_fallbacks;
    return std::nullopt;
  }
  for (;;) {
    if (const auto target = first_free_candidate()) {
      missions_[robot] = Mission{true, false, *target, now_s + settings_.mission_timeout_s};
      ++stats_.repulsion_trips;
      return target;
    }
    if (!settings_.delete_worst_cluster || map_.clusters().empty()) {
      ++stats_.no_free_fallbacks;
      return std::nullopt;
    }
    delete_worst_cluster();
  }
}

std::optional<Vec2> ArpcNest::first_free_candidate() {
  const double h = settings_.forage_half_m;
  for (std::int64_t i = 0; i < settings_.candidates; ++i) {
    const double x = rng_.uniform(-h, h);
    const double y = rng_.uniform(-h, h);
    if (!map_.inside_any({x, y})) return Vec2{x, y};
  }
  return std::nullopt;
}

// The authors' fallback: remove the cluster with the largest radius / visit count.
void ArpcNest::delete_worst_cluster() {
  const auto& clusters = map_.clusters();
  std::size_t worst = 0;
  double worst_ratio = -1.0;
  for (std::size_t k = 0; k < clusters.size(); ++k) {
    const double ratio =
        clusters[k].radius_m / static_cast<double>(std::max<std::uint32_t>(1, clusters[k].visits));
    if (ratio > worst_ratio) {
      worst_ratio = ratio;
      worst = k;
    }
  }
  map_.erase_cluster(worst);
  ++stats_.clusters_deleted;
}

void ArpcNest::add_forced_cluster(Vec2 centre) {
  map_.add_cluster({centre, settings_.tau_m}, 1);
  ++stats_.forced_clusters;
  stats_.max_clusters = std::max<std::int64_t>(stats_.max_clusters,
                                               static_cast<std::int64_t>(map_.clusters().size()));
}

void ArpcNest::fill_layers(Layers& layers) const {
  cpfa_.fill_pheromones(layers[kArpcPheromones]);
  for (const Cluster& c : map_.clusters()) {
    layers[kArpcClusters].circles.push_back({static_cast<std::int64_t>(c.id), c.center, c.radius_m,
                                             static_cast<std::int64_t>(c.visits)});
    for (const Vec2 p : c.members) layers[kArpcMembers].points.push_back({p});
  }
  for (const Vec2 p : map_.singletons()) layers[kArpcSingletons].points.push_back({p});
}

void ArpcNest::append_extras(Extras& extras) const {
  auto add = [&](const char* key, double value) { extras.emplace_back(key, value); };
  const ArpcNestStats& s = stats_;
  cpfa_.append_extras(extras);
  add("arpc_clusters", static_cast<double>(map_.clusters().size()));
  add("arpc_singletons", static_cast<double>(map_.singletons().size()));
  add("arpc_max_clusters", static_cast<double>(s.max_clusters));
  add("arpc_reports", static_cast<double>(s.reports));
  add("arpc_points_reported", static_cast<double>(s.points_reported));
  add("arpc_points_per_report",
      s.reports > 0 ? static_cast<double>(s.points_reported) / static_cast<double>(s.reports)
                    : 0.0);
  add("arpc_map_updates", static_cast<double>(s.map_updates));
  add("arpc_repulsion_trips", static_cast<double>(s.repulsion_trips));
  add("arpc_repulsion_resolved", static_cast<double>(s.repulsion_resolved));
  add("arpc_repulsion_found", static_cast<double>(s.repulsion_found));
  add("arpc_repulsion_found_on_leg", static_cast<double>(s.repulsion_found_on_leg));
  add("arpc_repulsion_found_in_spiral", static_cast<double>(s.repulsion_found_in_spiral));
  add("arpc_spirals_exhausted", static_cast<double>(s.spirals_exhausted));
  add("arpc_lost_spirals", static_cast<double>(s.lost_spirals));
  add("arpc_empty_map_fallbacks", static_cast<double>(s.empty_map_fallbacks));
  add("arpc_no_free_fallbacks", static_cast<double>(s.no_free_fallbacks));
  add("arpc_clusters_deleted", static_cast<double>(s.clusters_deleted));
  add("arpc_forced_clusters", static_cast<double>(s.forced_clusters));
  add("arpc_missions_timed_out", static_cast<double>(s.missions_timed_out));
}

}  // namespace sf
