#include "clustering/dbscan.h"

namespace sf {
namespace {

/// Core flags per slot. Rows of cells are contiguous slot ranges (the grid has no removals).
void mark_core_slots(const DbscanParams& params, DbscanWorkspace& ws) {
  const UniformGrid& grid = ws.grid;
  const std::span<const Vec2> pos = grid.slot_points();
  const double eps_sq = params.eps_m * params.eps_m;
  for (std::uint32_t s = 0; s < pos.size(); ++s) {
    const Vec2 p = pos[s];
    const CellRange r = grid.cell_range(p, params.eps_m);
    std::uint32_t count = 0;
    // Branch-free count over each row's slot range; the early exit is checked per row.
    for (int cy = r.y0; cy <= r.y1 && count < params.min_pts; ++cy) {
      const int row = cy * grid.cells_x();
      const std::uint32_t end = grid.cell_begin(row + r.x1 + 1);
      for (std::uint32_t t = grid.cell_begin(row + r.x0); t < end; ++t) {
        count += distance_sq(pos[t], p) <= eps_sq ? 1u : 0u;
      }
    }
    ws.slot_core[s] = count >= params.min_pts ? 1 : 0;
  }
}

/// Labels every slot density-reachable from core slot `seed` with `label`. Cells whose
/// points are all labelled already are skipped, which keeps dense clusters near-linear.
void expand_cluster(double eps_m, std::uint32_t seed, std::int32_t label, DbscanWorkspace& ws) {
  const UniformGrid& grid = ws.grid;
  const Vec2* const pos = grid.slot_points().data();
  std::int32_t* const labels = ws.slot_label.data();
  const std::uint8_t* const core = ws.slot_core.data();
  std::uint32_t* const unlabeled = ws.unlabeled_in_cell.data();
  // Each slot is pushed at most once (when it is labelled), so the stack never exceeds n.
  std::uint32_t* const stack = ws.stack.data();
  const double eps_sq = eps_m * eps_m;
  const int cells_x = grid.cells_x();
  labels[seed] = label;
  --unlabeled[grid.cell_of(pos[seed])];
  std::size_t top = 0;
  stack[top++] = seed;
  while (top > 0) {
    const Vec2 q = pos[stack[--top]];
    const CellRange r = grid.cell_range(q, eps_m);
    for (int cy = r.y0; cy <= r.y1; ++cy) {
      for (int c = cy * cells_x + r.x0; c <= cy * cells_x + r.x1; ++c) {
        if (unlabeled[c] == 0) continue;
        // Branch-free: the take/skip outcome is unpredictable, so select instead of branch.
        std::uint32_t taken = 0;
        for (std::uint32_t t = grid.cell_begin(c), end = grid.cell_end(c); t < end; ++t) {
          const bool take = (labels[t] == kDbscanNoise) & (distance_sq(pos[t], q) <= eps_sq);
          labels[t] = take ? label : labels[t];
          taken += take;
          stack[top] = t;
          top += take & (core[t] != 0);
        }
        unlabeled[c] -= taken;
      }
    }
  }
}

}  // namespace

void dbscan(std::span<const Vec2> points, const DbscanParams& params, DbscanResult& out,
            DbscanWorkspace& ws) {
  const auto n = static_cast<std::uint32_t>(points.size());
  out.labels.assign(n, kDbscanNoise);
  out.is_core.assign(n, 0);
  out.cluster_count = 0;
  if (n == 0) return;
  UniformGrid& grid = ws.grid;
  grid.rebuild(points, params.eps_m, bounds_of(points));
  ws.slot_label.assign(n, kDbscanNoise);
  ws.slot_core.assign(n, 0);
  ws.stack.resize(n);
  mark_core_slots(params, ws);
  ws.unlabeled_in_cell.assign(static_cast<std::size_t>(grid.cell_count()), 0);
  for (int c = 0; c < grid.cell_count(); ++c) {
    ws.unlabeled_in_cell[c] = grid.cell_end(c) - grid.cell_begin(c);
  }
  // Seeds in ascending point index: cluster ids follow the lowest-index core point.
  for (std::uint32_t i = 0; i < n; ++i) {
    const std::uint32_t s = grid.slot_of(i);
    if (!ws.slot_core[s] || ws.slot_label[s] != kDbscanNoise) continue;
    expand_cluster(params.eps_m, s, out.cluster_count++, ws);
  }
  const std::span<const std::uint32_t> index_of_slot = grid.slot_indices();
  for (std::uint32_t s = 0; s < n; ++s) {
    out.labels[index_of_slot[s]] = ws.slot_label[s];
    out.is_core[index_of_slot[s]] = ws.slot_core[s];
  }
}

DbscanResult dbscan(std::span<const Vec2> points, const DbscanParams& params) {
  DbscanResult out;
  DbscanWorkspace ws;
  dbscan(points, params, out, ws);
  return out;
}

}  // namespace sf
