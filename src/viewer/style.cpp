#include "viewer/style.h"

#include <fmt/format.h>

#include <algorithm>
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

bool HiddenLayers::shown(std::string_view key) const {
  for (const std::string& hidden : keys_)
    if (hidden == key) return false;
  return true;
}

void HiddenLayers::hide(std::string_view list, std::span<const std::string_view> known) {
  std::vector<std::string_view> valid;
  for (const BuiltinLayer& l : kBuiltinLayers) valid.push_back(l.key);
  for (const std::string_view key : known)
    if (std::find(valid.begin(), valid.end(), key) == valid.end()) valid.push_back(key);
  while (!list.empty()) {
    const std::size_t comma = list.find(',');
    const std::string_view key = list.substr(0, comma);
    if (std::find(valid.begin(), valid.end(), key) == valid.end()) {
      std::string names;
      for (const std::string_view v : valid) names += (names.empty() ? "" : ", ") + std::string(v);
      throw std::invalid_argument(
          fmt::format("unknown layer '{}' (layers: {})", printable_input(key), names));
    }
    keys_.emplace_back(key);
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
  for (const BuiltinLayer& l : kBuiltinLayers) {
    layers += fmt::format("{}{{\"key\":\"{}\",\"label\":\"{}\",\"swatch\":\"{}\"}}",
                          layers.empty() ? "" : ",", l.key, l.label, l.swatch);
  }
  return fmt::format(
      "{{\"colors\":{{{}}},\"states\":[{}],\"layers\":[{}],\"sizes\":{{\"resource_radius_m\":{},"
      "\"point_radius_m\":{},\"min_point_px\":{},\"min_robot_px\":{},\"trail_s\":{},"
      "\"circle_fill_alpha\":{},\"heat_max_alpha\":{},\"trail_alpha\":{},\"min_waypoint_alpha\":{"
      "}}}}}",
      colors, states, layers, kResourceDrawRadius_m, kPointDrawRadius_m, kMinPointRadius_px,
      kMinRobotRadius_px, kTrailLength_s, kCircleFillAlpha, kHeatMaxAlpha, kTrailAlpha,
      kMinWaypointAlpha);
}

}  // namespace sf
