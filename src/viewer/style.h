#pragma once
// The picture's look, shared by the HTML player (passed to it as JSON) and the cairo frame
// renderer, so both draw the same layers with the same colours and sizes. Colours follow
// the ARPC paper's Fig. 2: repulsive pheromones yellow, clusters magenta, their points green.
#include <array>
#include <cstddef>
#include <string>
#include <string_view>

namespace sf {

struct NamedColor {
  std::string_view key;
  std::string_view hex;  ///< "#rrggbb"
};

inline constexpr std::array<NamedColor, 16> kViewerColors = {{
    {"backdrop", "#ffffff"},  // outside the arena
    {"floor", "#f4f4ee"},     // arena floor
    {"arena_edge", "#3a3a3a"},
    {"nest_fill", "#c9c9c9"},
    {"nest_edge", "#777777"},
    {"resource", "#1e1e1e"},   // still on the floor
    {"collected", "#a8a8a8"},  // delivered: hollow ring at its original place
    {"pheromone", "#1f6fd1"},  // CPFA waypoint; alpha = weight
    {"repulsive", "#f2c200"},  // ARPC repulsive pheromone (yellow)
    {"repulsive_edge", "#8c7000"},
    {"cluster", "#d61ad6"},  // ARPC cluster (magenta)
    {"member", "#1d9a36"},   // points that formed a cluster (green)
    {"heat", "#ff7f0e"},     // GPFA visit counts; alpha = visits / max
    {"target", "#d62728"},   // selected robot's target
    {"carry", "#000000"},    // mark on a robot that carries a resource
    {"text", "#1e1e1e"},
}};

/// Robot colours by controller state index (cycled).
inline constexpr std::array<std::string_view, 10> kStateColors = {
    "#1f77b4", "#d62728", "#9467bd", "#8c564b", "#17becf",
    "#7f7f7f", "#bcbd22", "#ff7f0e", "#e377c2", "#2ca02c"};

/// Sizes: world sizes in metres, drawn no smaller than the pixel minimum.
inline constexpr double kResourceDrawRadius_m = 0.05;  ///< CPFA FoodRadius
inline constexpr double kPointDrawRadius_m = 0.035;    ///< pheromone / cluster member dots
inline constexpr double kMinPointRadius_px = 1.6;
inline constexpr double kMinRobotRadius_px = 3.0;
inline constexpr double kTrailLength_s = 10.0;
inline constexpr double kClusterFillAlpha = 0.12;
inline constexpr double kHeatMaxAlpha = 0.55;
inline constexpr double kTrailAlpha = 0.55;
inline constexpr double kMinPheromoneAlpha = 0.15;

/// Toggleable layers in drawing order (bottom first).
enum class Layer {
  kArena,
  kHeatmap,
  kTrails,
  kResources,
  kPheromones,
  kClusters,
  kMembers,
  kSingletons,
  kRepulsive,
  kRobots,
  kTarget
};
struct LayerInfo {
  std::string_view key;
  std::string_view label;
  bool on_by_default;
};
inline constexpr std::array<LayerInfo, 11> kLayers = {{
    {"arena", "Arena and nest", true},
    {"heatmap", "GPFA visit heat map", true},
    {"trails", "Trails", true},
    {"resources", "Resources", true},
    {"pheromones", "CPFA pheromones", true},
    {"clusters", "ARPC clusters", true},
    {"members", "Cluster points", true},
    {"singletons", "Unclustered reported points", true},
    {"repulsive", "Repulsive pheromones", true},
    {"robots", "Robots", true},
    {"target", "Selected robot's target", true},
}};
using LayerSet = std::array<bool, kLayers.size()>;

LayerSet default_layers();
inline bool shown(const LayerSet& layers, Layer layer) {
  return layers[static_cast<std::size_t>(layer)];
}
/// Turns off each layer named in a comma list ("trails,heatmap"); throws
/// std::invalid_argument naming the unknown key and the valid ones.
void hide_layers(LayerSet& layers, std::string_view comma_list);

/// Colour by key (throws std::out_of_range for an unknown key).
std::string_view color_hex(std::string_view key);
struct Rgb {
  double r, g, b;
};
Rgb parse_hex(std::string_view hex);

/// The style as JSON for the HTML player.
std::string style_json();

}  // namespace sf
