#pragma once
// The nest's repulsive-pheromone cluster map (ARPC paper, Algorithm 1 and Equation 1).
// Knows points and circles only: robots report points through add_points(); the nest calls
// update() on its own schedule (every 5 s in the paper); controllers ask inside_any().
//
// Choices where Algorithm 1 is silent (all deterministic; ties go to the lowest index):
// - Step 1 tests every point against the cluster circles as they stood when the update began
//   ("snapshot"), joins the first (oldest) cluster that contains it, and recomputes each
//   touched cluster once at the end of the step: centre = member centroid, radius = max
//   member distance, never below the radius it had at the start of the update.
// - Step 3a pairs a noise point with the oldest memoised singleton within eps.
// - Step 3b tries the overlapping clusters oldest first and merges into the first one the
//   merge rule accepts; a merge takes the visit-weighted mean of the centres and the smallest
//   radius about that centre that encloses both circles (never below the older radius).
// - Step 3b sees every cluster present at that moment, including 3a pairs and new clusters
//   added earlier in the same update. A new cluster that no merge accepts absorbs the
//   singletons within its radius + growth slack, is refitted, and is added.
// - Visit counts are the paper's v_i: one per point that joined, summed on merges.
// - update() with no pending points does nothing, as in the authors' code.
// Cost of one update: about O(n log n) in n = new points + stored singletons + clusters
// (grids over points, singletons and circles), plus O(hull) per touched cluster; it does
// not grow with the number of member points the clusters hold (see Cluster::hull).
// Not implemented from the authors' code (arpc-reference.md §1.6): the merge test during
// step-1 absorption, double-counted visits, step 3a/3b re-absorption and step 3b
// pairwise consolidation, the 172bc8e "max size" and nested-cluster rules.
#include <cstdint>
#include <span>
#include <vector>

#include "clustering/circle.h"
#include "clustering/circle_index.h"
#include "clustering/convex_hull.h"
#include "clustering/dbscan.h"
#include "core/vec2.h"
#include "spatial/uniform_grid.h"

namespace sf {

/// When two overlapping clusters may merge (step 3b).
enum class MergeRule {
  /// ARPC Equation 1 for the pair: A1 + A2 - A(1 and 2) < tau * alpha * (v1 + v2), exact areas.
  kPaperEquation1,
  /// Authors' code (a62101ff): U * pi R^2 / (pi R^2 + (n1 + n2) * pi * rp^2) <= tau, with U the
  /// union area, R the merged radius, n the visit counts, rp = authors_point_radius_m.
  kAuthorsCode,
};

/// When a new cluster counts as overlapping an existing one (step 3b).
enum class OverlapRule {
  /// The discs intersect: centre distance < r1 + r2 (paper).
  kCirclesIntersect,
  /// Either centre lies within the other's radius + growth_slack / 4 (authors' code).
  kCentreInsideSlack,
};

struct ClusterMapParams {
  /// Distance tolerance between recorded locations, alpha (m), > 0.
  double alpha_m = 0.75;
  /// Offset c added to alpha so eps = alpha + c (m), >= 0.
  double eps_offset_m = 0.001;
  /// Growth slack (m) for absorbing singletons into a new cluster; negative means eps
  /// (Algorithm 1: growthSlack <- eps).
  double growth_slack_m = -1.0;
  /// DBSCAN minimum neighbourhood size (the point itself included), >= 1.
  std::uint32_t min_pts = 2;
  /// Merge threshold tau, > 0. Equation 1 compares an area (m^2) with tau * alpha * visits,
  /// so there tau is in m; the paper sets it from the arena area (1% in §4, 0.005 x area in
  /// §5). The authors' rule compares with their MaxClusterRadius (0.98 for a 14 m arena).
  double tau = 0.98;
  MergeRule merge_rule = MergeRule::kPaperEquation1;
  OverlapRule overlap_rule = OverlapRule::kCirclesIntersect;
  /// Per-visit disc radius rp (m) in the authors' merge rule (their pi * 0.16 term).
  double authors_point_radius_m = 0.4;
  /// Step 1 absorbs points within radius + growth slack instead of radius (authors' code).
  bool absorb_within_slack = false;

  double eps_m() const { return alpha_m + eps_offset_m; }
  double growth_slack() const { return growth_slack_m < 0.0 ? eps_m() : growth_slack_m; }
};

struct Cluster {
  /// Stable id, unique within one map, assigned in creation order from 0.
  std::uint64_t id = 0;
  Vec2 center;
  double radius_m = 0.0;
  /// Visit count v (reported points that joined, plus merged clusters' counts).
  std::uint32_t visits = 0;
  /// The points that formed the cluster (for the viewer; geometry uses center/radius_m).
  std::vector<Vec2> members;
  /// Derived from members, kept so refits cost O(hull + new members), not O(members):
  /// their sum, and their convex hull (empty until first needed).
  Vec2 member_sum;
  std::vector<Vec2> hull;

  Circle circle() const { return {center, radius_m}; }
  bool operator==(const Cluster&) const = default;
};

struct UpdateStats {
  std::uint32_t new_points = 0;           ///< points consumed by this update
  std::uint32_t points_absorbed = 0;      ///< step 1: new points joined to clusters
  std::uint32_t singletons_absorbed = 0;  ///< steps 1 and 3b: memoised singletons joined
  std::uint32_t dbscan_clusters = 0;      ///< step 2: clusters found among new points
  std::uint32_t dbscan_points = 0;        ///< step 2: new points in those clusters
  std::uint32_t pair_clusters = 0;        ///< step 3a: noise point + singleton clusters
  std::uint32_t singletons_memoised = 0;  ///< step 3a: noise points stored as singletons
  std::uint32_t merges_accepted = 0;      ///< step 3b
  std::uint32_t merges_refused = 0;       ///< step 3b: overlapping pairs the rule refused
  std::uint32_t clusters_added = 0;       ///< clusters appended (3a pairs + unmerged 3b)
  std::uint32_t cluster_count = 0;        ///< after the update
  std::uint32_t singleton_count = 0;      ///< after the update
};

class ClusterMap {
 public:
  explicit ClusterMap(const ClusterMapParams& params = {});

  /// Buffers points reported since the last update.
  void add_points(std::span<const Vec2> points);
  /// Runs Algorithm 1 on the buffered points, then clears the buffer.
  UpdateStats update();

  /// True when p lies in (or on) some cluster circle.
  bool inside_any(Vec2 p) const;

  /// Adds a cluster directly (e.g. the authors' forced max-radius cluster at a failed target):
  /// one member at the centre. Returns its id.
  std::uint64_t add_cluster(const Circle& circle, std::uint32_t visits);
  /// Removes clusters()[index] (order of the others is kept).
  void erase_cluster(std::size_t index);

  const std::vector<Cluster>& clusters() const { return clusters_; }
  const std::vector<Vec2>& singletons() const { return singletons_; }
  std::span<const Vec2> pending() const { return pending_; }
  const ClusterMapParams& params() const { return params_; }

 private:
  enum class SingletonState : std::uint8_t { kAlive, kPending, kConsumed };

  void absorb_into_clusters(UpdateStats& stats);
  std::int64_t first_cluster_containing(Vec2 p, double slack_m) const;
  void build_new_clusters();
  void pair_or_memoise_noise(UpdateStats& stats);
  void merge_or_add_new_clusters(UpdateStats& stats);
  bool try_merge(Cluster& nc, UpdateStats& stats);
  bool overlaps(const Circle& a, const Circle& b) const;
  bool merge_accepted(const Cluster& a, const Cluster& b) const;
  void absorb_singletons(Cluster& nc, UpdateStats& stats);
  std::int64_t oldest_alive_singleton_within(Vec2 p, double radius_m) const;
  void append_cluster(Cluster&& cluster);
  void rebuild_index();
  void maybe_rebuild_index();
  void fit_to_members(Cluster& c, std::size_t first_new, double min_radius_m);
  void merge_into(Cluster& a, Cluster&& b);
  void ensure_hull(Cluster& c, std::size_t known);

  ClusterMapParams params_;
  std::vector<Cluster> clusters_;
  std::vector<Vec2> singletons_;
  std::vector<Vec2> pending_;
  std::uint64_t next_id_ = 0;
  CircleIndex index_;

  // Update scratch, kept to reuse capacity.
  std::vector<Vec2> remaining_new_;
  std::vector<Cluster> new_clusters_;
  std::vector<Vec2> candidates_;  ///< memoised singletons, then this update's noise points
  std::vector<SingletonState> candidate_state_;
  UniformGrid candidate_grid_;
  std::vector<std::uint32_t> hits_;
  std::vector<std::uint32_t> touched_from_;  ///< per cluster: members before step 1, or none
  std::vector<Vec2> hull_scratch_;
  std::vector<Circle> circles_;
  DbscanWorkspace dbscan_ws_;
  DbscanResult dbscan_out_;
};

}  // namespace sf
