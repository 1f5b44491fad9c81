#pragma once
// DBSCAN (Ester, Kriegel, Sander, Xu 1996) over 2-D points with uniform-grid region queries
// (cell = eps). A point counts itself in its eps-neighbourhood, and neighbours are points at
// distance <= eps. Deterministic: clusters are numbered 0..k-1 in the order of their
// lowest-index core point; a border point reachable from several clusters takes the first
// (lowest-numbered) one that reaches it, which the definition leaves free.
#include <cstdint>
#include <span>
#include <vector>

#include "core/vec2.h"
#include "spatial/uniform_grid.h"

namespace sf {

struct DbscanParams {
  /// Neighbourhood radius (m), > 0.
  double eps_m = 0.751;
  /// Minimum neighbourhood size (the point itself included) for a core point, >= 1.
  std::uint32_t min_pts = 2;
};

inline constexpr std::int32_t kDbscanNoise = -1;

struct DbscanResult {
  /// Cluster id per point, or kDbscanNoise.
  std::vector<std::int32_t> labels;
  /// 1 for core points, 0 otherwise.
  std::vector<std::uint8_t> is_core;
  std::int32_t cluster_count = 0;
};

/// Scratch buffers reused across calls, so repeated runs do not allocate.
/// The algorithm works on the grid's cell-ordered slots, so neighbours sit close in memory.
struct DbscanWorkspace {
  UniformGrid grid;
  std::vector<std::int32_t> slot_label;
  std::vector<std::uint8_t> slot_core;
  std::vector<std::uint32_t> unlabeled_in_cell;
  std::vector<std::uint32_t> stack;
};

/// Runs DBSCAN on `points`, writing into `out` (resized to points.size()).
void dbscan(std::span<const Vec2> points, const DbscanParams& params, DbscanResult& out,
            DbscanWorkspace& workspace);

/// Convenience form with its own workspace.
DbscanResult dbscan(std::span<const Vec2> points, const DbscanParams& params);

}  // namespace sf
