#include "viewer/style.h"

#include <fmt/format.h>

#include <stdexcept>

#include "viewer/time_spec.h"

namespace sf {
namespace {

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  throw std::invalid_argument("bad hex colour digit");
}

}  // namespace

LayerSet default_layers() {
  LayerSet layers{};
  for (std::size_t i = 0; i < kLayers.size(); ++i) layers[i] = kLayers[i].on_by_default;
  return layers;
}

void hide_layers(LayerSet& layers, std::string_view list) {
  while (!list.empty()) {
    const std::size_t comma = list.find(',');
    const std::string_view key = list.substr(0, comma);
    bool found = false;
    for (std::size_t i = 0; i < kLayers.size(); ++i) {
      if (kLayers[i].key == key) layers[i] = false, found = true;
    }
    if (!found) {
      std::string valid;
      for (const LayerInfo& l : kLayers) valid += (valid.empty() ? "" : ", ") + std::string(l.key);
      throw std::invalid_argument(
          fmt::format("unknown layer '{}' (layers: {})", printable_input(key), valid));
    }
    if (comma == std::string_view::npos) break;
    list.remove_prefix(comma + 1);
  }
}

std::string_view color_hex(std::string_view key) {
  for (const NamedColor& c : kViewerColors) {
    if (c.key == key) return c.hex;
  }
  throw std::out_of_range("no viewer colour " + std::string(key));
}

Rgb parse_hex(std::string_view hex) {
  if (hex.size() != 7 || hex[0] != '#') throw std::invalid_argument("bad hex colour");
  auto channel = [&](int i) { return (hex_digit(hex[i]) * 16 + hex_digit(hex[i + 1])) / 255.0; };
  return {channel(1), channel(3), channel(5)};
}

std::string style_json() {
  std::string colors, states, layers;
  for (const NamedColor& c : kViewerColors) {
    colors += fmt::format("{}\"{}\":\"{}\"", colors.empty() ? "" : ",", c.key, c.hex);
  }
  for (std::string_view s : kStateColors)
    states += fmt::format("{}\"{}\"", states.empty() ? "" : ",", s);
  for (const LayerInfo& l : kLayers) {
    layers += fmt::format("{}{{\"key\":\"{}\",\"label\":\"{}\",\"on\":{}}}",
                          layers.empty() ? "" : ",", l.key, l.label, l.on_by_default);
  }
  return fmt::format(
      "{{\"colors\":{{{}}},\"states\":[{}],\"layers\":[{}],\"sizes\":{{\"resource_radius_m\":{},"
      "\"point_radius_m\":{},\"min_point_px\":{},\"min_robot_px\":{},\"trail_s\":{},"
      "\"cluster_fill_alpha\":{},\"heat_max_alpha\":{},\"trail_alpha\":{},\"min_pheromone_alpha\":{"
      "}}}}}",
      colors, states, layers, kResourceDrawRadius_m, kPointDrawRadius_m, kMinPointRadius_px,
      kMinRobotRadius_px, kTrailLength_s, kClusterFillAlpha, kHeatMaxAlpha, kTrailAlpha,
      kMinPheromoneAlpha);
}

}  // namespace sf
