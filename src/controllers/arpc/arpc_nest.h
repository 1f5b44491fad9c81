#pragma once
// ARPC's nest component: CPFA's pheromone list plus the repulsive-pheromone cluster map
// (Algorithm 1, updated every update_period_s from the points reported since the last update),
// the repulsion-target choice (up to `candidates` uniform points, the first outside every
// cluster), and, for the authors'-code variant, the low-cluster missions with their forced
// max-radius clusters. Robots talk to it only from inside the nest, except the authors' field
// report of an exhausted spiral (their robots call the loop functions from anywhere).
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "clustering/cluster_map.h"
#include "controllers/arpc/arpc_settings.h"
#include "controllers/controller.h"
#include "controllers/cpfa/cpfa_controller.h"
#include "controllers/cpfa/cpfa_params.h"
#include "core/layers.h"
#include "core/rng.h"

namespace sf {

/// What ARPC shows the viewer, in the paper's Fig. 2 colours: CPFA's pheromones, the nest's
/// cluster map (clusters magenta, the points that formed them green, reported points in no
/// cluster yellow, outlined) and the points robots recorded but have not reported (yellow).
enum ArpcLayer { kArpcPheromones, kArpcClusters, kArpcMembers, kArpcSingletons, kArpcRepulsive };
inline constexpr std::array<LayerSpec, 5> kArpcLayers = {
    kPheromoneLayer, LayerSpec{"clusters", "ARPC clusters", LayerKind::kCircles, "#d61ad6", ""},
    LayerSpec{"members", "Cluster points", LayerKind::kPoints, "#1d9a36", ""},
    LayerSpec{"singletons", "Unclustered reported points", LayerKind::kPoints, "#f2c200",
              "#8c7000"},
    LayerSpec{"repulsive", "Repulsive pheromones", LayerKind::kPoints, "#f2c200", ""}};

/// What a returning robot tells the nest about the trip that ends.
struct TripReport {
  bool found_food = false;
  bool repulsion_trip = false;   ///< the trip went to a repulsion target
  bool found_on_leg = false;     ///< picked up on the way to the target
  bool found_in_spiral = false;  ///< picked up during the spiral at the target
  bool spiral_exhausted = false;
  bool lost_spiral = false;  ///< a lost-resource spiral ran on a CPFA-informed trip
};

struct ArpcNestStats {
  std::int64_t reports = 0;  ///< returns that reported (with or without food)
  std::int64_t points_reported = 0;
  std::int64_t map_updates = 0;  ///< updates that processed new points
  std::int64_t max_clusters = 0;
  std::int64_t repulsion_trips = 0;  ///< repulsion targets handed out
  std::int64_t repulsion_resolved = 0;
  std::int64_t repulsion_found = 0;  ///< resolved repulsion trips that brought food
  std::int64_t repulsion_found_on_leg = 0;
  std::int64_t repulsion_found_in_spiral = 0;
  std::int64_t spirals_exhausted = 0;
  std::int64_t lost_spirals = 0;
  std::int64_t empty_map_fallbacks = 0;  ///< uninformed departures: no cluster yet
  std::int64_t no_free_fallbacks = 0;    ///< uninformed departures: no free candidate
  std::int64_t clusters_deleted = 0;     ///< authors: worst cluster deleted, no free candidate
  std::int64_t forced_clusters = 0;
  std::int64_t missions_timed_out = 0;
};

class ArpcNest {
 public:
  /// `settings` as the controller resolved them (resolve_arpc_settings).
  ArpcNest(const ControllerContext& context, const ArpcSettings& settings, const CpfaParams& cpfa);

  /// Pheromone decay on half-second ticks (CPFA PreStep).
  void pre_step(const TickClock& clock);
  /// Mission timeouts, then the cluster-map update on update-period ticks (authors' PostStep).
  void post_step(const TickClock& clock);

  // Messages from a robot in the nest.
  /// Reports a trip's points (oldest first, possibly in two runs) and its outcome; resolves the
  /// robot's repulsion mission.
  void report_trip(std::uint32_t robot, std::span<const Vec2> first, std::span<const Vec2> second,
                   const TripReport& report);
  /// A repulsion target for `robot`, or nullopt (empty map or no free candidate: the robot
  /// departs uninformed). Registers the robot's mission.
  std::optional<Vec2> choose_repulsion_target(std::uint32_t robot, double now_s);
  /// Authors' field report: the mission spiral of `robot` found nothing (forced cluster).
  void report_spiral_exhausted(std::uint32_t robot);

  PheromoneList& pheromones() { return cpfa_.pheromones(); }
  const ClusterMap& map() const { return map_; }
  const ArpcNestStats& stats() const { return stats_; }

  /// Pheromones, clusters, their members and the singletons (kArpcLayers).
  void fill_layers(Layers& layers) const;
  void append_extras(Extras& extras) const;

 private:
  struct Mission {
    bool active = false;
    bool timed_out = false;  ///< the nest already gave up on it (the robot still thinks it pending)
    Vec2 target;
    double deadline_s = 0.0;
  };

  std::optional<Vec2> first_free_candidate();
  void delete_worst_cluster();
  void add_forced_cluster(Vec2 centre);
  void time_out_missions(double now_s);

  ArpcSettings settings_;
  ClusterMap map_;
  CpfaNest cpfa_;  ///< the pheromone list and its decay, as CPFA
  Rng rng_;
  std::vector<Mission> missions_;
  ArpcNestStats stats_;
};

}  // namespace sf
