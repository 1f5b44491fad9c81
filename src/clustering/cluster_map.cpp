#include "clustering/cluster_map.h"

#include <algorithm>
#include <cmath>

#include "core/angle.h"

namespace sf {
namespace {

/// Overflow entries tolerated in the circle index before it is rebuilt mid-update.
constexpr std::size_t kIndexSlackBase = 16;
constexpr std::size_t kIndexSlackDivisor = 32;

constexpr std::uint32_t kUntouched = 0xFFFFFFFFu;

/// Merged geometry: visit-weighted centre, smallest radius about it enclosing both circles.
Circle merged_circle(const Cluster& a, const Cluster& b) {
  const double total = static_cast<double>(a.visits) + static_cast<double>(b.visits);
  const double wa = total > 0.0 ? a.visits / total : 0.5;
  const Vec2 center = a.center * wa + b.center * (1.0 - wa);
  return {center, std::max(a.radius_m, enclosing_radius(center, a.circle(), b.circle()))};
}

}  // namespace

/// Centre = member centroid; radius = max member distance (never below min_radius_m).
/// members[first_new..] are the members added since the last fit. A brand-new cluster is fitted
/// by one pass over its members and gets its hull only when it is first refitted or merged;
/// later refits fold the new members into the running sum and hull, costing
/// O(hull + new members) instead of O(members).
void ClusterMap::fit_to_members(Cluster& c, std::size_t first_new, double min_radius_m) {
  if (c.members.empty()) return;
  if (c.hull.empty() && first_new == 0) {
    c.member_sum = Vec2{};
    for (const Vec2 m : c.members) c.member_sum += m;
    c.center = c.member_sum / static_cast<double>(c.members.size());
    c.radius_m = std::max(min_radius_m, max_distance(c.members, c.center));
    return;
  }
  ensure_hull(c, first_new);
  hull_scratch_.assign(c.hull.begin(), c.hull.end());
  bool hull_grows = false;
  for (std::size_t i = first_new; i < c.members.size(); ++i) {
    c.member_sum += c.members[i];
    if (hull_contains(c.hull, c.members[i])) continue;  // cannot change the hull
    hull_scratch_.push_back(c.members[i]);
    hull_grows = true;
  }
  if (hull_grows) convex_hull(hull_scratch_, c.hull);
  c.center = c.member_sum / static_cast<double>(c.members.size());
  c.radius_m = std::max(min_radius_m, max_distance(c.hull, c.center));
}

/// Builds the hull of members[0..known) if it was deferred.
void ClusterMap::ensure_hull(Cluster& c, std::size_t known) {
  if (!c.hull.empty() || known == 0) return;
  hull_scratch_.assign(c.members.begin(), c.members.begin() + static_cast<std::ptrdiff_t>(known));
  convex_hull(hull_scratch_, c.hull);
}

void ClusterMap::merge_into(Cluster& a, Cluster&& b) {
  const Circle m = merged_circle(a, b);
  a.center = m.center;
  a.radius_m = m.radius_m;
  a.visits += b.visits;
  ensure_hull(a, a.members.size());
  ensure_hull(b, b.members.size());
  a.members.insert(a.members.end(), b.members.begin(), b.members.end());
  a.member_sum += b.member_sum;
  hull_scratch_.assign(a.hull.begin(), a.hull.end());
  hull_scratch_.insert(hull_scratch_.end(), b.hull.begin(), b.hull.end());
  convex_hull(hull_scratch_, a.hull);
}

ClusterMap::ClusterMap(const ClusterMapParams& params) : params_(params) { rebuild_index(); }

void ClusterMap::add_points(std::span<const Vec2> points) {
  pending_.insert(pending_.end(), points.begin(), points.end());
}

UpdateStats ClusterMap::update() {
  UpdateStats stats;
  if (!pending_.empty()) {
    stats.new_points = static_cast<std::uint32_t>(pending_.size());
    absorb_into_clusters(stats);
    DbscanParams dp{params_.eps_m(), params_.min_pts};
    dbscan(remaining_new_, dp, dbscan_out_, dbscan_ws_);
    build_new_clusters();
    stats.dbscan_clusters = static_cast<std::uint32_t>(new_clusters_.size());
    for (const Cluster& c : new_clusters_) stats.dbscan_points += c.visits;
    pair_or_memoise_noise(stats);
    merge_or_add_new_clusters(stats);
    singletons_.clear();
    for (std::size_t j = 0; j < candidates_.size(); ++j) {
      if (candidate_state_[j] == SingletonState::kAlive) singletons_.push_back(candidates_[j]);
    }
    pending_.clear();
    rebuild_index();
  }
  stats.cluster_count = static_cast<std::uint32_t>(clusters_.size());
  stats.singleton_count = static_cast<std::uint32_t>(singletons_.size());
  return stats;
}

// Step 1: greedy absorption of new points, then memoised singletons, into existing clusters.
void ClusterMap::absorb_into_clusters(UpdateStats& stats) {
  const double slack_m = params_.absorb_within_slack ? params_.growth_slack() : 0.0;
  touched_from_.assign(clusters_.size(), kUntouched);
  auto absorb = [&](Vec2 p) {
    const std::int64_t k = first_cluster_containing(p, slack_m);
    if (k < 0) return false;
    Cluster& c = clusters_[k];
    if (touched_from_[k] == kUntouched)
      touched_from_[k] = static_cast<std::uint32_t>(c.members.size());
    c.members.push_back(p);
    ++c.visits;
    return true;
  };
  remaining_new_.clear();
  for (const Vec2 p : pending_) {
    if (absorb(p)) {
      ++stats.points_absorbed;
    } else {
      remaining_new_.push_back(p);
    }
  }
  std::size_t kept = 0;  // in-place filter, in list order
  for (const Vec2 s : singletons_) {
    if (!absorb(s)) singletons_[kept++] = s;
  }
  stats.singletons_absorbed += static_cast<std::uint32_t>(singletons_.size() - kept);
  singletons_.resize(kept);
  for (std::size_t k = 0; k < clusters_.size(); ++k) {
    if (touched_from_[k] == kUntouched) continue;
    fit_to_members(clusters_[k], touched_from_[k], clusters_[k].radius_m);
    index_.note_changed(static_cast<std::uint32_t>(k), clusters_[k].circle());
  }
  maybe_rebuild_index();
}

std::int64_t ClusterMap::first_cluster_containing(Vec2 p, double slack_m) const {
  std::int64_t best = -1;
  index_.for_each_candidate(p - Vec2{slack_m, slack_m}, p + Vec2{slack_m, slack_m},
                            [&](std::uint32_t k) {
                              if (best >= 0 && k >= best) return;
                              const double reach = clusters_[k].radius_m + slack_m;
                              if (distance_sq(p, clusters_[k].center) <= reach * reach) best = k;
                            });
  return best;
}

// Step 2 output: one cluster per DBSCAN label, members in ascending point order.
void ClusterMap::build_new_clusters() {
  new_clusters_.clear();
  new_clusters_.resize(static_cast<std::size_t>(dbscan_out_.cluster_count));
  for (std::size_t i = 0; i < remaining_new_.size(); ++i) {
    const std::int32_t label = dbscan_out_.labels[i];
    if (label != kDbscanNoise) new_clusters_[label].members.push_back(remaining_new_[i]);
  }
  for (Cluster& c : new_clusters_) {
    fit_to_members(c, 0, 0.0);
    c.visits = static_cast<std::uint32_t>(c.members.size());
  }
}

// Step 3a: each noise point pairs with the oldest memoised singleton within eps, or is stored.
void ClusterMap::pair_or_memoise_noise(UpdateStats& stats) {
  candidates_.assign(singletons_.begin(), singletons_.end());
  candidate_state_.assign(candidates_.size(), SingletonState::kAlive);
  for (std::size_t i = 0; i < remaining_new_.size(); ++i) {
    if (dbscan_out_.labels[i] != kDbscanNoise) continue;
    candidates_.push_back(remaining_new_[i]);
    candidate_state_.push_back(SingletonState::kPending);
  }
  candidate_grid_.rebuild(candidates_, params_.eps_m(), bounds_of(candidates_));
  for (std::size_t m = singletons_.size(); m < candidates_.size(); ++m) {
    const std::int64_t j = oldest_alive_singleton_within(candidates_[m], params_.eps_m());
    if (j < 0) {
      candidate_state_[m] = SingletonState::kAlive;
      ++stats.singletons_memoised;
      continue;
    }
    Cluster pair;
    pair.members = {candidates_[m], candidates_[j]};
    pair.visits = 2;
    fit_to_members(pair, 0, 0.0);
    append_cluster(std::move(pair));
    ++stats.pair_clusters;
    ++stats.clusters_added;
    for (const std::size_t used : {static_cast<std::size_t>(j), m}) {
      candidate_state_[used] = SingletonState::kConsumed;
      candidate_grid_.remove(static_cast<std::uint32_t>(used));
    }
  }
}

std::int64_t ClusterMap::oldest_alive_singleton_within(Vec2 p, double radius_m) const {
  std::int64_t best = -1;
  candidate_grid_.for_each_within(p, radius_m, [&](std::uint32_t j) {
    if (candidate_state_[j] == SingletonState::kAlive && (best < 0 || j < best)) best = j;
  });
  return best;
}

// Step 3b: merge each new cluster into an overlapping one, or grow it and add it.
void ClusterMap::merge_or_add_new_clusters(UpdateStats& stats) {
  for (Cluster& nc : new_clusters_) {
    if (try_merge(nc, stats)) continue;
    absorb_singletons(nc, stats);
    append_cluster(std::move(nc));
    ++stats.clusters_added;
  }
}

bool ClusterMap::try_merge(Cluster& nc, UpdateStats& stats) {
  const bool centre_rule = params_.overlap_rule == OverlapRule::kCentreInsideSlack;
  const double reach = nc.radius_m + (centre_rule ? 0.25 * params_.growth_slack() : 0.0);
  hits_.clear();
  index_.for_each_candidate(nc.center - Vec2{reach, reach}, nc.center + Vec2{reach, reach},
                            [&](std::uint32_t k) { hits_.push_back(k); });
  std::sort(hits_.begin(), hits_.end());
  hits_.erase(std::unique(hits_.begin(), hits_.end()), hits_.end());
  for (const std::uint32_t k : hits_) {
    Cluster& old = clusters_[k];
    if (!overlaps(old.circle(), nc.circle())) continue;
    if (!merge_accepted(old, nc)) {
      ++stats.merges_refused;
      continue;
    }
    merge_into(old, std::move(nc));
    index_.note_changed(k, old.circle());
    ++stats.merges_accepted;
    maybe_rebuild_index();
    return true;
  }
  return false;
}

bool ClusterMap::overlaps(const Circle& a, const Circle& b) const {
  if (params_.overlap_rule == OverlapRule::kCirclesIntersect) return circles_overlap(a, b);
  const double quarter_slack = 0.25 * params_.growth_slack();
  const double d = distance(a.center, b.center);
  return d <= a.radius_m + quarter_slack || d <= b.radius_m + quarter_slack;
}

bool ClusterMap::merge_accepted(const Cluster& a, const Cluster& b) const {
  const double united_m2 = union_area(a.circle(), b.circle());
  const double visits = static_cast<double>(a.visits) + static_cast<double>(b.visits);
  if (params_.merge_rule == MergeRule::kPaperEquation1) {
    return united_m2 < params_.tau * params_.alpha_m * visits;
  }
  const double merged_m2 = circle_area(merged_circle(a, b).radius_m);
  const double visit_m2 = visits * circle_area(params_.authors_point_radius_m);
  return united_m2 * merged_m2 / (merged_m2 + visit_m2) <= params_.tau;
}

// Step 3b, no merge: absorb memoised singletons within radius + growth slack, then refit.
void ClusterMap::absorb_singletons(Cluster& nc, UpdateStats& stats) {
  hits_.clear();
  candidate_grid_.for_each_within(nc.center, nc.radius_m + params_.growth_slack(),
                                  [&](std::uint32_t j) {
                                    if (candidate_state_[j] == SingletonState::kAlive) {
                                      hits_.push_back(j);
                                    }
                                  });
  if (hits_.empty()) return;
  std::sort(hits_.begin(), hits_.end());
  const std::size_t first_new = nc.members.size();
  for (const std::uint32_t j : hits_) {
    nc.members.push_back(candidates_[j]);
    ++nc.visits;
    candidate_state_[j] = SingletonState::kConsumed;
    candidate_grid_.remove(j);
  }
  stats.singletons_absorbed += static_cast<std::uint32_t>(hits_.size());
  fit_to_members(nc, first_new, 0.0);
}

void ClusterMap::append_cluster(Cluster&& cluster) {
  cluster.id = next_id_++;
  clusters_.push_back(std::move(cluster));
  const auto k = static_cast<std::uint32_t>(clusters_.size() - 1);
  index_.note_changed(k, clusters_.back().circle());
  maybe_rebuild_index();
}

/// Keeps the index's linear overflow list short relative to the number of clusters.
void ClusterMap::maybe_rebuild_index() {
  if (index_.changes_since_rebuild() > kIndexSlackBase + clusters_.size() / kIndexSlackDivisor) {
    rebuild_index();
  }
}

void ClusterMap::rebuild_index() {
  circles_.clear();
  for (const Cluster& c : clusters_) circles_.push_back(c.circle());
  index_.rebuild(circles_, params_.eps_m());
}

bool ClusterMap::inside_any(Vec2 p) const {
  bool inside = false;
  index_.for_each_candidate(p, p, [&](std::uint32_t k) {
    inside = disc_contains(clusters_[k].circle(), p);
    return !inside;
  });
  return inside;
}

std::uint64_t ClusterMap::add_cluster(const Circle& circle, std::uint32_t visits) {
  Cluster c;
  c.center = circle.center;
  c.radius_m = circle.radius_m;
  c.visits = visits;
  c.members = {circle.center};
  c.member_sum = circle.center;
  c.hull = {circle.center};
  const std::uint64_t id = next_id_;
  append_cluster(std::move(c));
  return id;
}

void ClusterMap::erase_cluster(std::size_t index) {
  if (index >= clusters_.size()) return;
  clusters_.erase(clusters_.begin() + static_cast<std::ptrdiff_t>(index));
  rebuild_index();
}

}  // namespace sf
