#include "world/resource_layout.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

namespace sf {
namespace {

/// The nest is fixed at the origin (CPFA-ARGoS never reads NestPosition from the XML).
constexpr Vec2 kNestCentre{0.0, 0.0};
/// SeparationGrid never uses more cells than this per side (memory cap for huge arenas).
constexpr int kMaxCellsPerSide = 1024;

/// Derived placement geometry: r = FoodRadius, grid 3r, separation 2r, nest clearance
/// nest radius + r, forage range +-F with F = arena/2 - 0.085 m.
struct LayoutGeometry {
  double r_m = 0.05;
  double pitch_m = 0.15;
  double separation_sq = 0.01;
  double nest_clearance_m = 0.3;
  double nest_clearance_sq = 0.09;
  double forage_half_m = 4.915;

  /// IsOutOfBounds, bounding-box part: [p - r, p + r + 3r side] inside the range shrunk by r.
  bool block_in_bounds(Vec2 anchor, std::int64_t side) const {
    const double extent = r_m + pitch_m * static_cast<double>(side);
    const double lo = -forage_half_m + r_m;
    const double hi = forage_half_m - r_m;
    return !(anchor.x - r_m < lo || anchor.x + extent > hi || anchor.y - r_m < lo ||
             anchor.y + extent > hi);
  }
  /// Lowest / highest anchor coordinate for which a block of `side` is in bounds.
  double anchor_min() const { return -forage_half_m + 2.0 * r_m; }
  double anchor_max(std::int64_t side) const {
    return forage_half_m - 2.0 * r_m - pitch_m * static_cast<double>(side);
  }
  /// Cell k of a block (row by row: x inner, y outer).
  Vec2 cell(Vec2 anchor, std::int64_t k, std::int64_t side) const {
    return {anchor.x + pitch_m * static_cast<double>(k % side),
            anchor.y + pitch_m * static_cast<double>(k / side)};
  }
};

LayoutGeometry geometry_of(const ArenaParams& arena, const ResourceParams& params) {
  LayoutGeometry g;
  g.r_m = params.item_radius_m;
  g.pitch_m = 3.0 * g.r_m;
  g.separation_sq = (2.0 * g.r_m) * (2.0 * g.r_m);
  g.nest_clearance_m = kNestRadius_m + g.r_m;
  g.nest_clearance_sq = g.nest_clearance_m * g.nest_clearance_m;
  g.forage_half_m = arena.forage_half_m();
  return g;
}

std::string num(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3g", value);
  return buffer;
}
std::string num(std::int64_t value) { return std::to_string(value); }
std::string block_name(std::int64_t side) { return num(side) + "x" + num(side); }

/// Cells of `side` whose anchor range is non-empty: 3r side <= 2F - 4r.
std::int64_t max_cells_per_side(const LayoutGeometry& g) {
  const double room = 2.0 * g.forage_half_m - 4.0 * g.r_m;
  return room < 0.0 ? 0 : static_cast<std::int64_t>(std::floor(room / g.pitch_m));
}

/// Squared distance from the nest centre to the nearest cell of a block anchored at a.
double nearest_cell_sq(const LayoutGeometry& g, Vec2 anchor, std::int64_t side) {
  auto axis = [&](double a, double nest) {
    const double steps = std::round((nest - a) / g.pitch_m);
    const double i = std::clamp(steps, 0.0, static_cast<double>(side - 1));
    const double d = a + g.pitch_m * i - nest;
    return d * d;
  };
  return axis(anchor.x, kNestCentre.x) + axis(anchor.y, kNestCentre.y);
}

bool block_clear(const LayoutGeometry& g, const SeparationGrid& items, Vec2 anchor,
                 std::int64_t side, bool check_items) {
  for (std::int64_t k = 0; k < side * side; ++k) {
    const Vec2 c = g.cell(anchor, k, side);
    if (distance_sq(c, kNestCentre) < g.nest_clearance_sq) return false;
    if (check_items && items.any_closer(c, g.separation_sq)) return false;
  }
  return true;
}

/// Draws anchors uniformly in the forage range until a block of `side` is valid (in bounds,
/// clear of the nest and, if check_items, of every placed item); nullopt after max_draws.
std::optional<Vec2> find_anchor(const LayoutGeometry& g, const SeparationGrid& items, Rng& rng,
                                std::int64_t side, std::int64_t max_draws, bool check_items) {
  for (std::int64_t draw = 0; draw < max_draws; ++draw) {
    const double x = rng.uniform(-g.forage_half_m, g.forage_half_m);
    const double y = rng.uniform(-g.forage_half_m, g.forage_half_m);
    const Vec2 anchor{x, y};
    if (g.block_in_bounds(anchor, side) && block_clear(g, items, anchor, side, check_items))
      return anchor;
  }
  return std::nullopt;
}

class LayoutBuilder {
 public:
  LayoutBuilder(const ArenaParams& arena, const ResourceParams& params, Rng& rng)
      : g_(geometry_of(arena, params)),
        items_(arena.half_m(), 2.0 * params.item_radius_m),
        rng_(rng),
        what_(num(params.count) + " " +
              std::string(kDistributionNames[static_cast<int>(params.distribution)]) +
              " resources") {
    layout_.positions.reserve(static_cast<std::size_t>(params.count));
  }

  /// Places `take` cells of one block, re-drawing its anchor until valid (bounded).
  void place_block(std::int64_t side, std::int64_t take) {
    const auto anchor = find_anchor(g_, items_, rng_, side, kMaxLayoutDraws, true);
    if (!anchor) fail(side);
    fill(*anchor, side, take);
  }

  /// Power-law block: kPowerlawCheckedDraws full checks, then the overlap fallback.
  void place_powerlaw_block(std::int64_t side, std::int64_t take) {
    auto anchor = find_anchor(g_, items_, rng_, side, kPowerlawCheckedDraws, true);
    if (!anchor) {
      anchor = find_anchor(g_, items_, rng_, side, kMaxLayoutDraws, false);
      if (!anchor) fail(side);
      ++layout_.overlap_fallbacks;
    }
    fill(*anchor, side, take);
  }

  std::int64_t placed() const { return static_cast<std::int64_t>(layout_.positions.size()); }
  ResourceLayout take_layout() { return std::move(layout_); }

 private:
  void fill(Vec2 anchor, std::int64_t side, std::int64_t take) {
    layout_.clusters.push_back({placed(), take, side});
    for (std::int64_t k = 0; k < take; ++k) {
      const Vec2 c = g_.cell(anchor, k, side);
      layout_.positions.push_back(c);
      items_.insert(c);
    }
  }
  [[noreturn]] void fail(std::int64_t side) const {
    throw std::invalid_argument(
        "cannot place " + what_ + ": no valid position for a " + block_name(side) +
        " block after " + num(kMaxLayoutDraws) + " random draws (" + num(placed()) +
        " items placed); the arena is too crowded, use fewer resources or a larger arena");
  }

  LayoutGeometry g_;
  SeparationGrid items_;
  Rng& rng_;
  std::string what_;
  ResourceLayout layout_;
};

/// What a layout must be able to place: the largest block side and a name for messages.
struct LayoutDemand {
  std::int64_t side = 1;
  std::string what;
};

LayoutDemand demand_of(const ResourceParams& params) {
  const std::string count = num(params.count);
  switch (params.distribution) {
    case Distribution::kClustered: {
      const ClusterPlan plan = cluster_plan(params);
      return {plan.side, count + " clustered resources in " + block_name(plan.side) + " blocks"};
    }
    case Distribution::kPowerlaw:
      for (const PowerlawGroup& group : powerlaw_groups(params.count)) {
        if (group.quota > 0)
          return {group.cluster_side, count + " power-law resources (largest block " +
                                          block_name(group.cluster_side) + ")"};
      }
      return {1, count + " power-law resources"};
    case Distribution::kFile:
      return {1, count + " resources drawn from the density mask"};
    case Distribution::kRandom:
      break;
  }
  return {1, count + " random resources"};
}

std::optional<std::string> cluster_count_problem(const ResourceParams& params) {
  if (params.distribution != Distribution::kClustered) return std::nullopt;
  const ClusterPlan plan = cluster_plan(params);
  const std::int64_t per_block = plan.side * plan.side;
  const std::int64_t needed = (params.count + per_block - 1) / per_block;
  if (plan.clusters == needed) return std::nullopt;
  return num(params.count) + " clustered resources fill " + num(needed) + " " +
         block_name(plan.side) + " blocks, but cluster_count is " + num(plan.clusters) +
         "; set cluster_count to " + num(needed) + " or 0";
}

/// Some anchor keeps the block >= nest + r from the nest? The anchors that violate it form
/// (for a solid block) a convex set, so testing the four corner anchors decides it.
bool block_avoids_nest(const LayoutGeometry& g, std::int64_t side) {
  const double lo = g.anchor_min();
  const double hi = g.anchor_max(side);
  for (const Vec2 anchor : {Vec2{lo, lo}, Vec2{lo, hi}, Vec2{hi, lo}, Vec2{hi, hi}}) {
    if (nearest_cell_sq(g, anchor, side) >= g.nest_clearance_sq) return true;
  }
  return false;
}

/// Area that disks of radius r around valid items can cover: item centres lie in
/// [-F + 2r, F - 5r]^2, so the disks lie in [-F + r, F - 4r]^2, outside the nest disk.
double coverable_area_m2(const LayoutGeometry& g) {
  const double side = std::max(0.0, 2.0 * g.forage_half_m - 5.0 * g.r_m);
  const bool nest_inside = kNestRadius_m <= g.forage_half_m - 4.0 * g.r_m;
  return side * side - (nest_inside ? std::numbers::pi * kNestRadius_m * kNestRadius_m : 0.0);
}

std::string coord(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", value);
  return buffer;
}
std::string point_text(Vec2 p) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "(%.6g, %.6g)", p.x, p.y);
  return buffer;
}

/// The first file position that breaks a rule (outside the square of half side F - r, inside
/// the nest clearance, closer than 2r to an earlier row), as "file:line: ...".
std::optional<std::string> file_points_problem(const ArenaParams& arena,
                                               const ResourceParams& params) {
  const LayoutPoints& points = *params.file_points;
  const auto count = static_cast<std::int64_t>(points.positions.size());
  if (params.count != count)
    return "resources.count is " + num(params.count) + " but " + params.file + " has " +
           num(count) +
           " positions; resources.count must equal the file's rows (set "
           "resources.count = " +
           num(count) + ")";
  const LayoutGeometry g = geometry_of(arena, params);
  const double half = file_layout_half_m(arena, params);
  SeparationGrid placed(arena.half_m(), 2.0 * g.r_m);
  for (std::int64_t i = 0; i < count; ++i) {
    const Vec2 p = points.positions[i];
    const std::string where =
        params.file + ":" + num(points.lines[i]) + ": position " + point_text(p);
    if (!(std::abs(p.x) <= half && std::abs(p.y) <= half))
      return where + " is outside the forage area: expected x and y within +-" + coord(half) +
             " m (a " + coord(arena.size_m) + " m arena, 0.085 m margin, item radius " +
             coord(g.r_m) + " m)";
    if (distance_sq(p, kNestCentre) < g.nest_clearance_sq)
      return where + " is " + coord(std::sqrt(distance_sq(p, kNestCentre))) +
             " m from the nest centre: expected at least nest radius + item radius = " +
             coord(g.nest_clearance_m) + " m";
    const std::int32_t other = placed.closer_index(p, g.separation_sq);
    if (other >= 0)
      return where + " is " + coord(std::sqrt(distance_sq(p, points.positions[other]))) +
             " m from line " + num(points.lines[other]) + "'s " +
             point_text(points.positions[other]) +
             ": expected items at least 2 x item radius = " + coord(2.0 * g.r_m) + " m apart";
    placed.insert(p);
  }
  return std::nullopt;
}

/// Which input a `file` layout uses: exactly one of resources.file and resources.density_mask.
std::optional<std::string> file_inputs_problem(const ResourceParams& params) {
  const bool csv = !params.file.empty();
  const bool png = !params.density_mask.empty();
  if (csv == png)
    return std::string(
               "resources.distribution = \"file\" needs exactly one of resources.file "
               "(a CSV of positions) and resources.density_mask (a PNG), got ") +
           (csv ? "both" : "neither");
  if ((csv && !params.file_points) || (png && !params.mask))
    return "resources." + std::string(csv ? "file" : "density_mask") + " " +
           (csv ? params.file : params.density_mask) + " was not loaded";
  if (png) {
    std::uint64_t total = 0;
    for (const std::uint32_t w : params.mask->weights) total += w;
    if (total == 0)
      return params.density_mask +
             ": every pixel is white or transparent: expected some "
             "dark, opaque pixels (weight = alpha x darkness)";
  }
  return std::nullopt;
}

/// Density mask: `count` items, each from a pixel drawn with probability proportional to its
/// weight, uniform inside that pixel (the image stretched over +-(F - r)), re-drawn while it
/// breaks the nest or separation rule.
void draw_from_mask(const ArenaParams& arena, const ResourceParams& params, Rng& rng,
                    ResourceLayout& layout) {
  const DensityMask& mask = *params.mask;
  std::vector<std::uint64_t> cumulative(mask.weights.size());
  std::uint64_t total = 0;
  for (std::size_t i = 0; i < mask.weights.size(); ++i) cumulative[i] = total += mask.weights[i];
  const LayoutGeometry g = geometry_of(arena, params);
  const double half = file_layout_half_m(arena, params);
  const double pixel_w = 2.0 * half / static_cast<double>(mask.width);
  const double pixel_h = 2.0 * half / static_cast<double>(mask.height);
  SeparationGrid placed(arena.half_m(), 2.0 * g.r_m);
  layout.positions.reserve(static_cast<std::size_t>(params.count));
  for (std::int64_t item = 0; item < params.count; ++item) {
    std::int64_t draw = 0;
    for (; draw < kMaxLayoutDraws; ++draw) {
      const std::uint64_t ticket = rng.below(total);
      const auto pixel = static_cast<std::int64_t>(
          std::upper_bound(cumulative.begin(), cumulative.end(), ticket) - cumulative.begin());
      const double column = static_cast<double>(pixel % mask.width) + rng.uniform01();
      const double row = static_cast<double>(pixel / mask.width) + rng.uniform01();
      const Vec2 p{-half + pixel_w * column, half - pixel_h * row};
      if (distance_sq(p, kNestCentre) < g.nest_clearance_sq) continue;
      if (placed.any_closer(p, g.separation_sq)) continue;
      placed.insert(p);
      layout.clusters.push_back({item, 1, 1});
      layout.positions.push_back(p);
      break;
    }
    if (draw == kMaxLayoutDraws)
      throw std::invalid_argument(
          "cannot place " + num(params.count) + " resources from the density mask " +
          params.density_mask + ": no valid position after " + num(kMaxLayoutDraws) + " draws (" +
          num(item) +
          " items placed); the mask's dark area is too small or "
          "too close to the nest, use fewer resources or a larger dark area");
  }
}

ResourceLayout file_layout(const ArenaParams& arena, const ResourceParams& params, Rng& rng) {
  ResourceLayout layout;
  if (params.file_points) {
    layout.positions = params.file_points->positions;
    for (std::int64_t i = 0; i < params.count; ++i) layout.clusters.push_back({i, 1, 1});
  } else {
    draw_from_mask(arena, params, rng, layout);
  }
  return layout;
}

}  // namespace

double file_layout_half_m(const ArenaParams& arena, const ResourceParams& params) {
  return arena.forage_half_m() - params.item_radius_m;
}

std::vector<PowerlawGroup> powerlaw_groups(std::int64_t count) {
  std::int64_t p = 1;
  std::int64_t power4 = 4;
  while (power4 * (1 + p) < count) {
    ++p;
    power4 *= 4;
  }
  const std::int64_t ranks = p + 1;
  std::int64_t other_quota = count / ranks;
  std::int64_t first_quota = other_quota;
  if (count % ranks != 0) {
    other_quota += 1;
    first_quota = other_quota - (power4 * (1 + p) - count) % ranks;
  }
  std::vector<PowerlawGroup> groups;
  std::int64_t clusters = 1;
  std::int64_t side = std::int64_t{1} << p;
  for (std::int64_t h = 0; h < ranks; ++h) {
    groups.push_back({side, clusters, h == 0 ? first_quota : other_quota});
    clusters *= 4;
    side /= 2;
  }
  return groups;
}

ClusterPlan cluster_plan(const ResourceParams& params) {
  ClusterPlan plan;
  plan.side = params.cluster_side > 0 ? params.cluster_side : kDefaultClusterSide;
  const std::int64_t per_block = plan.side * plan.side;
  plan.clusters =
      params.cluster_count > 0 ? params.cluster_count : (params.count + per_block - 1) / per_block;
  return plan;
}

ResourceLayout generate_resource_layout(const ArenaParams& arena, const ResourceParams& params,
                                        Rng& rng) {
  if (auto problem = resource_layout_problem(arena, params)) throw std::invalid_argument(*problem);
  if (params.distribution == Distribution::kFile) return file_layout(arena, params, rng);
  LayoutBuilder builder(arena, params, rng);
  switch (params.distribution) {
    case Distribution::kRandom:
      for (std::int64_t i = 0; i < params.count; ++i) builder.place_block(1, 1);
      break;
    case Distribution::kClustered: {
      const ClusterPlan plan = cluster_plan(params);
      const std::int64_t per_block = plan.side * plan.side;
      for (std::int64_t c = 0; c < plan.clusters; ++c)
        builder.place_block(plan.side, std::min(per_block, params.count - builder.placed()));
      break;
    }
    case Distribution::kPowerlaw: {
      std::int64_t target = 0;  // cumulative quota: a group stops when the total reaches it
      for (const PowerlawGroup& group : powerlaw_groups(params.count)) {
        target += group.quota;
        const std::int64_t per_block = group.cluster_side * group.cluster_side;
        for (std::int64_t c = 0; c < group.cluster_count && builder.placed() < target; ++c)
          builder.place_powerlaw_block(group.cluster_side,
                                       std::min(per_block, target - builder.placed()));
      }
      break;
    }
    case Distribution::kFile:
      break;  // returned above
  }
  return builder.take_layout();
}

std::vector<Vec2> generate_resources(const ArenaParams& arena, const ResourceParams& params,
                                     Rng& rng) {
  return generate_resource_layout(arena, params, rng).positions;
}

std::optional<std::string> resource_layout_problem(const ArenaParams& arena,
                                                   const ResourceParams& params) {
  if (params.count < 1) return "need at least one resource, got " + num(params.count);
  if (!(params.item_radius_m > 0.0))
    return "the resource radius must be > 0 m, got " + num(params.item_radius_m);
  if (auto problem = cluster_count_problem(params)) return problem;
  if (params.distribution == Distribution::kFile) {
    if (auto problem = file_inputs_problem(params)) return problem;
    if (params.file_points) return file_points_problem(arena, params);
  }
  const LayoutGeometry g = geometry_of(arena, params);
  const LayoutDemand demand = demand_of(params);
  const std::int64_t max_side = max_cells_per_side(g);
  if (demand.side > max_side)
    return demand.what + " need " + num(demand.side) + " cells " + num(g.pitch_m) +
           " m apart per side, but a " + num(arena.size_m) + " m arena fits at most " +
           num(max_side) + " per side (3r per cell plus 4r of margin inside +-" +
           num(g.forage_half_m) + " m)";
  if (!block_avoids_nest(g, demand.side))
    return demand.what + " cannot be placed in a " + num(arena.size_m) + " m arena: every " +
           block_name(demand.side) + " block position comes within " + num(g.nest_clearance_m) +
           " m of the nest centre";
  const double need_m2 = static_cast<double>(params.count) * std::numbers::pi * g.r_m * g.r_m;
  const double have_m2 = coverable_area_m2(g);
  if (need_m2 > have_m2)
    return demand.what + " need at least " + num(need_m2) + " m^2 (a disk of radius " + num(g.r_m) +
           " m each, items " + num(2.0 * g.r_m) + " m apart) but a " + num(arena.size_m) +
           " m arena offers " + num(have_m2) + " m^2 outside the nest";
  return std::nullopt;
}

SeparationGrid::SeparationGrid(double half_extent_m, double min_distance_m)
    : half_extent_m_(std::max(half_extent_m, 1e-9)) {
  const double extent = 2.0 * half_extent_m_;
  const double cell = std::max(min_distance_m, extent / kMaxCellsPerSide);
  // floor keeps every cell at least min_distance wide, so a 3x3 neighbourhood suffices.
  cells_per_side_ = std::clamp(static_cast<int>(std::floor(extent / cell)), 1, kMaxCellsPerSide);
  inv_cell_ = cells_per_side_ / extent;
  head_.assign(static_cast<std::size_t>(cells_per_side_) * cells_per_side_, -1);
}

int SeparationGrid::cell_index(double coordinate) const {
  const double f = std::floor((coordinate + half_extent_m_) * inv_cell_);
  if (!(f >= 0.0)) return 0;
  return f >= cells_per_side_ - 1 ? cells_per_side_ - 1 : static_cast<int>(f);
}

void SeparationGrid::insert(Vec2 p) {
  const auto cell = static_cast<std::size_t>(cell_index(p.y)) * cells_per_side_ + cell_index(p.x);
  next_.push_back(head_[cell]);
  head_[cell] = static_cast<std::int32_t>(points_.size());
  points_.push_back(p);
}

std::int32_t SeparationGrid::closer_index(Vec2 p, double min_distance_sq) const {
  const int cx = cell_index(p.x);
  const int cy = cell_index(p.y);
  for (int y = std::max(cy - 1, 0); y <= std::min(cy + 1, cells_per_side_ - 1); ++y) {
    for (int x = std::max(cx - 1, 0); x <= std::min(cx + 1, cells_per_side_ - 1); ++x) {
      for (std::int32_t i = head_[static_cast<std::size_t>(y) * cells_per_side_ + x]; i >= 0;
           i = next_[i]) {
        if (distance_sq(points_[i], p) < min_distance_sq) return i;
      }
    }
  }
  return -1;
}

}  // namespace sf
