#pragma once
// Initial resource layouts as CPFA-ARGoS's loop functions generate them (SetFoodDistribution,
// IsOutOfBounds; reference/cpfa-argos.md §4.3): random, clustered and power-law. Items sit on
// a 3r grid inside each block, at least 2r from every other item and nest radius + r from the
// nest centre, with block anchors drawn uniformly in the forage range and re-drawn until the
// whole block is valid. A fourth layout, `file`, takes the positions of a CSV or draws them
// from a density mask (both loaded by the configuration layer, handed over as plain data) under
// the same separation and nest rules. Deviations (bounded retries, partial clusters, N = 1 power
// law, the power-law fallback anchor) are listed in docs/fidelity.md, "Resource layouts".
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/rng.h"
#include "core/vec2.h"
#include "world/world_params.h"

namespace sf {

/// Draws one block or item may take before the layout is declared impossible (the reference
/// re-draws forever, which would hang on an overfull arena).
inline constexpr std::int64_t kMaxLayoutDraws = 1'000'000;
/// Power law: anchor draws checked against every rule before the overlap fallback (the
/// reference's first draw plus 200 re-draws).
inline constexpr std::int64_t kPowerlawCheckedDraws = 201;
/// Clustered: cells per cluster side when ResourceParams::cluster_side is 0 (the ARPC runs).
inline constexpr std::int64_t kDefaultClusterSide = 4;

/// Consecutive items of one block, in placement order: `count` items filled row by row
/// (x inner, y outer) from the anchor of a `side` x `side` block; count < side^2 = partial.
struct ClusterSpan {
  std::int64_t first = 0;  ///< index of the block's first item in ResourceLayout::positions
  std::int64_t count = 0;
  std::int64_t side = 1;
};

struct ResourceLayout {
  std::vector<Vec2> positions;        ///< in placement order
  std::vector<ClusterSpan> clusters;  ///< one per block (random: one per item, side 1)
  /// Power law: blocks placed by the overlap fallback (their items may be closer than 2r).
  std::int64_t overlap_fallbacks = 0;
};

/// One power-law group: `cluster_count` square blocks of `cluster_side`, of which the first
/// `quota` cells (in block order, row by row) are filled.
struct PowerlawGroup {
  std::int64_t cluster_side = 1;
  std::int64_t cluster_count = 1;
  std::int64_t quota = 0;
};

/// The power-law plan for `count` items (reference PowerLawFoodDistribution): the smallest
/// p >= 1 with 4^p (1 + p) >= count gives R = p + 1 groups; group h has 4^h blocks of side
/// 2^(R-1-h); quotas are count/R each, or ceil-ish with the first group taking the remainder.
std::vector<PowerlawGroup> powerlaw_groups(std::int64_t count);

/// Clustered: the block side and number of blocks for `params` (0 fields resolved).
struct ClusterPlan {
  std::int64_t side = kDefaultClusterSide;
  std::int64_t clusters = 1;
};
ClusterPlan cluster_plan(const ResourceParams& params);

/// Generates the layout with its block structure. Deterministic for a given rng state.
/// Throws std::invalid_argument if the layout cannot be placed.
ResourceLayout generate_resource_layout(const ArenaParams& arena, const ResourceParams& params,
                                        Rng& rng);

/// Generates the initial resource positions. Deterministic for a given rng state.
/// Throws std::invalid_argument with a clear message if the layout cannot be placed (see
/// feasibility).
std::vector<Vec2> generate_resources(const ArenaParams& arena, const ResourceParams& params,
                                     Rng& rng);

/// std::nullopt if the layout can be placed as far as cheap necessary conditions tell (block
/// fits the placement range, some anchor keeps it clear of the nest, cluster counts agree,
/// a disk of radius r per item fits the area outside the nest); otherwise a one-line reason.
/// A layout that passes may still fail in generate_resources after kMaxLayoutDraws draws.
std::optional<std::string> resource_layout_problem(const ArenaParams& arena,
                                                   const ResourceParams& params);

/// Distribution file: the half side of the square every item centre must lie in (the item's
/// disk inside the forage range: F - r), and over which a density mask is stretched.
double file_layout_half_m(const ArenaParams& arena, const ResourceParams& params);

/// Incremental set of points answering "is any stored point closer than d?" in O(1), for
/// rejection sampling. Points are expected in [-half_extent_m, half_extent_m]^2 (others land
/// in the border cells and are still found).
class SeparationGrid {
 public:
  SeparationGrid(double half_extent_m, double min_distance_m);
  void insert(Vec2 p);
  /// True if a stored point q has distance_sq(p, q) < min_distance_sq, where min_distance_sq
  /// is at most the square of the construction's min_distance_m.
  bool any_closer(Vec2 p, double min_distance_sq) const {
    return closer_index(p, min_distance_sq) >= 0;
  }
  /// The insertion index of a stored point closer than that (the first one found), or -1.
  std::int32_t closer_index(Vec2 p, double min_distance_sq) const;
  std::size_t size() const { return points_.size(); }

 private:
  int cell_index(double coordinate) const;

  double half_extent_m_ = 1.0;
  double inv_cell_ = 1.0;
  int cells_per_side_ = 1;
  std::vector<std::int32_t> head_;  ///< first point of each cell, -1 if empty
  std::vector<std::int32_t> next_;  ///< next point in the same cell, -1 at the end
  std::vector<Vec2> points_;
};

}  // namespace sf
