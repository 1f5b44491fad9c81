#pragma once
// What an algorithm shows the viewer besides robots and resources: named layers of points,
// circles or a grid of counts. An algorithm declares its layers once (LayerSpec: key, label,
// kind, colours) and fills their contents (Layer) when a sample is taken; the viewer records,
// replays and draws them by kind, without knowing the algorithm (docs/viewer.md, "Layers").
// Plain data on the cold path: filled every k ticks on request, never inside the tick.
#include <cstdint>
#include <string_view>
#include <vector>

#include "core/vec2.h"

namespace sf {

enum class LayerKind : std::uint8_t {
  kPoints,     ///< dots in `color`, outlined in `edge_color` if given (e.g. ARPC points)
  kWaypoints,  ///< weighted dots with a line to the nest, alpha = weight (CPFA pheromones)
  kCircles,    ///< filled circles with a centre mark and their count as a label (ARPC clusters)
  kHeatmap,    ///< a grid of counts under everything else, alpha by count (GPFA visit grid)
};
inline constexpr int kLayerKindCount = 4;

/// A layer as its algorithm declares it. Static: recorded once, in the replay's header.
struct LayerSpec {
  std::string_view key;    ///< toggle and `frames --hide` name, e.g. "pheromones"
  std::string_view label;  ///< shown beside the toggle, e.g. "CPFA pheromones"
  LayerKind kind = LayerKind::kPoints;
  std::string_view color;       ///< "#rrggbb"
  std::string_view edge_color;  ///< kPoints: outline "#rrggbb"; empty = none
};

struct LayerPoint {
  Vec2 position;
  double weight = 1.0;   ///< kWaypoints: 0..1
  std::int32_t tag = 0;  ///< kPoints: who made the point (e.g. the recording robot), or 0
};

struct LayerCircle {
  std::int64_t id = 0;  ///< stable while the circle lives (replay deltas follow it)
  Vec2 centre;
  double radius_m = 0.0;
  std::int64_t count = 0;  ///< drawn as its label (e.g. visits)
};

struct LayerGrid {
  int cols = 0;  ///< 0 = no grid
  int rows = 0;
  double cell_size_m = 0.0;
  Vec2 origin;                       ///< lower-left corner of cell (0, 0)
  std::vector<std::int32_t> counts;  ///< row-major, rows * cols
};

/// The contents of one layer at a sample: the member its kind uses.
struct Layer {
  std::vector<LayerPoint> points;    ///< kPoints, kWaypoints
  std::vector<LayerCircle> circles;  ///< kCircles
  LayerGrid grid;                    ///< kHeatmap
};

/// An algorithm's layers at a sample, index = position in its LayerSpec list.
using Layers = std::vector<Layer>;

}  // namespace sf
