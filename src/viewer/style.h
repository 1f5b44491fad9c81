#pragma once
// The picture's look, shared by the HTML player (passed to it as JSON) and the cairo frame
// renderer, so both draw the same layers with the same colours and sizes. The viewer's own
// layers are listed here; an algorithm's layers (core/layers.h) bring their own colours and
// are drawn by kind: heat maps over the floor, the others over the resources, in the order
// the algorithm lists them.
#include <array>
#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace sf {

struct NamedColor {
  std::string_view key;
  std::string_view hex;  ///< "#rrggbb"
};

inline constexpr std::array<NamedColor, 10> kViewerColors = {{
    {"backdrop", "#ffffff"},  // outside the arena
    {"floor", "#f4f4ee"},     // arena floor
    {"arena_edge", "#3a3a3a"},
    {"nest_fill", "#c9c9c9"},
    {"nest_edge", "#777777"},
    {"resource", "#1e1e1e"},   // still on the floor
    {"collected", "#a8a8a8"},  // delivered: hollow ring at its original place
    {"target", "#d62728"},     // selected robot's target
    {"carry", "#000000"},      // mark on a robot that carries a resource
    {"text", "#1e1e1e"},
}};

/// Robot colours by controller state index (cycled).
inline constexpr std::array<std::string_view, 10> kStateColors = {
    "#1f77b4", "#d62728", "#9467bd", "#8c564b", "#17becf",
    "#7f7f7f", "#bcbd22", "#ff7f0e", "#e377c2", "#2ca02c"};

/// Sizes: world sizes in metres, drawn no smaller than the pixel minimum.
inline constexpr double kResourceDrawRadius_m = 0.05;  ///< CPFA FoodRadius
inline constexpr double kPointDrawRadius_m = 0.035;    ///< layer points (waypoints 1.5 x)
inline constexpr double kMinPointRadius_px = 1.6;
inline constexpr double kMinRobotRadius_px = 3.0;
inline constexpr double kTrailLength_s = 10.0;
inline constexpr double kCircleFillAlpha = 0.12;  ///< kCircles layers
inline constexpr double kHeatMaxAlpha = 0.55;     ///< kHeatmap layers, at the largest count
inline constexpr double kTrailAlpha = 0.55;
inline constexpr double kMinWaypointAlpha = 0.15;  ///< kWaypoints layers, at weight 0

/// The viewer's own layers, with the colour key of their swatch (empty: the first state
/// colour). Drawn: arena, [heat maps], trails, resources, [the other layers], robots, target.
struct BuiltinLayer {
  std::string_view key;
  std::string_view label;
  std::string_view swatch;
};
inline constexpr std::array<BuiltinLayer, 5> kBuiltinLayers = {{
    {"arena", "Arena and nest", "nest_fill"},
    {"trails", "Trails", ""},
    {"resources", "Resources", "resource"},
    {"robots", "Robots", ""},
    {"target", "Selected robot's target", "target"},
}};

/// Layers left out of a picture, by key (built-in or an algorithm's); all shown by default.
class HiddenLayers {
 public:
  bool shown(std::string_view key) const;
  /// Hides each layer of a comma list ("trails,heatmap"). `known` are the keys an
  /// algorithm may add to the built-in ones; throws std::invalid_argument naming an unknown
  /// key and the valid ones.
  void hide(std::string_view comma_list, std::span<const std::string_view> known);

 private:
  std::vector<std::string> keys_;
};

/// Colour by key (throws std::out_of_range for an unknown key).
std::string_view color_hex(std::string_view key);
struct Rgb {
  double r, g, b;
};
Rgb parse_hex(std::string_view hex);

/// The style as JSON for the HTML player.
std::string style_json();

}  // namespace sf
