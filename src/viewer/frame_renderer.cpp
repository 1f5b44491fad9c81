// Mirrors replay_draw.js function by function; keep the two in step.
#include "viewer/frame_renderer.h"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace sf {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kMarkArm_px = 4.0;
constexpr double kTargetArm_px = 5.0;

/// World (metres, y up) to pixels (y down), with a 2 % margin as in sfMakeView.
struct View {
  double size, margin, scale, half;
  View(const RecScene& scene, int size_px)
      : size(size_px),
        margin(std::round(size_px * 0.02)),
        scale((size_px - 2 * margin) / scene.arena_size_m),
        half(scene.arena_size_m / 2) {}
  double sx(double x) const { return margin + (x + half) * scale; }
  double sy(double y) const { return margin + (half - y) * scale; }
};

struct Ctx {
  cairo_t* cr;
  const View& v;
  const FrameInput& f;
  double q;  ///< quantum_m
  double mx(std::int32_t x) const { return v.sx(x * q); }
  double my(std::int32_t y) const { return v.sy(y * q); }
  bool shown(std::string_view key) const { return f.hidden.shown(key); }
};

void set_color(cairo_t* cr, std::string_view hex, double alpha = 1.0) {
  const Rgb c = parse_hex(hex);
  cairo_set_source_rgba(cr, c.r, c.g, c.b, alpha);
}
void set_named(cairo_t* cr, std::string_view key, double alpha = 1.0) {
  set_color(cr, color_hex(key), alpha);
}
void dot(cairo_t* cr, double px, double py, double r) {
  cairo_new_sub_path(cr);
  cairo_arc(cr, px, py, r, 0.0, kTwoPi);
}
std::string_view state_color(std::uint8_t state) {
  return kStateColors[state % kStateColors.size()];
}

void draw_floor(const Ctx& c) {
  set_named(c.cr, "backdrop");
  cairo_paint(c.cr);
  if (!c.shown("arena")) return;
  set_named(c.cr, "floor");
  cairo_rectangle(c.cr, c.v.sx(-c.v.half), c.v.sy(c.v.half), 2 * c.v.half * c.v.scale,
                  2 * c.v.half * c.v.scale);
  cairo_fill(c.cr);
}

void draw_heatmap(const Ctx& c, const RecLayerSpec& spec, const RecLayer& layer) {
  const RecGrid& g = layer.grid;
  if (g.cols == 0) return;
  const std::int32_t max = *std::max_element(g.counts.begin(), g.counts.end());
  if (max <= 0) return;
  for (int r = 0; r < g.rows; ++r) {
    for (int col = 0; col < g.cols; ++col) {
      const std::int32_t n = g.counts[static_cast<std::size_t>(r) * g.cols + col];
      if (n <= 0) continue;
      set_color(c.cr, spec.color, kHeatMaxAlpha * n / max);
      const double x = g.origin.x + col * g.cell_size_m, y = g.origin.y + (r + 1) * g.cell_size_m;
      cairo_rectangle(c.cr, c.v.sx(x), c.v.sy(y), g.cell_size_m * c.v.scale,
                      g.cell_size_m * c.v.scale);
      cairo_fill(c.cr);
    }
  }
}

void draw_arena(const Ctx& c) {
  if (!c.shown("arena")) return;
  cairo_t* cr = c.cr;
  set_named(cr, "arena_edge");
  cairo_set_line_width(cr, 1.5);
  cairo_rectangle(cr, c.v.sx(-c.v.half), c.v.sy(c.v.half), 2 * c.v.half * c.v.scale,
                  2 * c.v.half * c.v.scale);
  cairo_stroke(cr);
  dot(cr, c.v.sx(0), c.v.sy(0), c.f.scene.nest_radius_m * c.v.scale);
  set_named(cr, "nest_fill");
  cairo_fill_preserve(cr);
  set_named(cr, "nest_edge");
  cairo_set_line_width(cr, 1.0);
  cairo_stroke(cr);
}

void draw_trails(const Ctx& c) {
  if (!c.shown("trails")) return;
  cairo_set_line_width(c.cr, 1.2);
  cairo_set_line_join(c.cr, CAIRO_LINE_JOIN_ROUND);
  for (std::size_t k = 0; k < c.f.sample.robots.size(); ++k) {
    const std::vector<QPoint> trail = c.f.trails.trail(k);
    if (trail.size() < 2) continue;
    set_color(c.cr, state_color(c.f.sample.robots[k].state), kTrailAlpha);
    cairo_move_to(c.cr, c.mx(trail[0].x), c.my(trail[0].y));
    for (std::size_t i = 1; i < trail.size(); ++i)
      cairo_line_to(c.cr, c.mx(trail[i].x), c.my(trail[i].y));
    cairo_stroke(c.cr);
  }
}

void draw_resources(const Ctx& c) {
  if (!c.shown("resources")) return;
  const auto status = resource_status_at(c.f.scene, c.f.events, c.f.sample.tick);
  const double r = std::max(kResourceDrawRadius_m * c.v.scale, kMinPointRadius_px);
  cairo_set_line_width(c.cr, 1.0);
  for (std::size_t i = 0; i < c.f.scene.resources.size(); ++i) {
    if (status[i] == ResourceStatus::kCarried) continue;  // shown as the robot's mark
    dot(c.cr, c.mx(c.f.scene.resources[i].x), c.my(c.f.scene.resources[i].y), r);
    if (status[i] == ResourceStatus::kDelivered) {
      set_named(c.cr, "collected");
      cairo_stroke(c.cr);
    } else {
      set_named(c.cr, "resource");
      cairo_fill(c.cr);
    }
  }
}

void draw_waypoints(const Ctx& c, const RecLayerSpec& spec, const RecLayer& layer) {
  const double r = std::max(1.5 * kPointDrawRadius_m * c.v.scale, kMinPointRadius_px + 1);
  cairo_set_line_width(c.cr, 1.0);
  for (const RecPoint& p : layer.points) {
    const double alpha = std::max(kMinWaypointAlpha, p.weight / double(kWeightSteps));
    set_color(c.cr, spec.color, 0.5 * alpha);
    cairo_move_to(c.cr, c.v.sx(0), c.v.sy(0));
    cairo_line_to(c.cr, c.mx(p.p.x), c.my(p.p.y));
    cairo_stroke(c.cr);
    dot(c.cr, c.mx(p.p.x), c.my(p.p.y), r);
    set_color(c.cr, spec.color, alpha);
    cairo_fill(c.cr);
  }
}

void draw_circles(const Ctx& c, const RecLayerSpec& spec, const RecLayer& layer) {
  cairo_t* cr = c.cr;
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, std::max(10.0, std::round(c.v.size * 0.018)));
  for (const RecCircle& k : layer.circles) {
    const double px = c.mx(k.center.x), py = c.my(k.center.y);
    dot(cr, px, py, std::max(k.radius * c.q * c.v.scale, 1.0));
    set_color(cr, spec.color, kCircleFillAlpha);
    cairo_fill_preserve(cr);
    set_color(cr, spec.color);
    cairo_set_line_width(cr, 1.5);
    cairo_stroke(cr);
    cairo_move_to(cr, px - kMarkArm_px, py);
    cairo_line_to(cr, px + kMarkArm_px, py);
    cairo_move_to(cr, px, py - kMarkArm_px);
    cairo_line_to(cr, px, py + kMarkArm_px);
    cairo_stroke(cr);
    cairo_move_to(cr, px + kMarkArm_px + 2, py - kMarkArm_px - 2);
    cairo_show_text(cr, std::to_string(k.count).c_str());
  }
}

void draw_points(const Ctx& c, const RecLayerSpec& spec, const RecLayer& layer) {
  const double r = std::max(kPointDrawRadius_m * c.v.scale, kMinPointRadius_px);
  cairo_set_line_width(c.cr, 0.8);
  for (const RecPoint& p : layer.points) {
    dot(c.cr, c.mx(p.p.x), c.my(p.p.y), r);
    set_color(c.cr, spec.color);
    if (spec.edge_color.empty()) {
      cairo_fill(c.cr);
      continue;
    }
    cairo_fill_preserve(c.cr);
    set_color(c.cr, spec.edge_color);
    cairo_stroke(c.cr);
  }
}

/// The algorithm's layers: heat maps (`under` = true, drawn over the floor) or the others
/// (drawn over the resources), each in the order the algorithm lists them.
void draw_layers(const Ctx& c, bool under) {
  const auto& specs = c.f.scene.layers;
  for (std::size_t k = 0; k < specs.size() && k < c.f.sample.layers.size(); ++k) {
    const RecLayerSpec& spec = specs[k];
    if ((spec.kind == LayerKind::kHeatmap) != under || !c.shown(spec.key)) continue;
    const RecLayer& layer = c.f.sample.layers[k];
    switch (spec.kind) {
      case LayerKind::kHeatmap:
        draw_heatmap(c, spec, layer);
        break;
      case LayerKind::kWaypoints:
        draw_waypoints(c, spec, layer);
        break;
      case LayerKind::kCircles:
        draw_circles(c, spec, layer);
        break;
      case LayerKind::kPoints:
        draw_points(c, spec, layer);
        break;
    }
  }
}

void draw_robot(const Ctx& c, const RecRobot& b, bool selected) {
  cairo_t* cr = c.cr;
  const double r = std::max(c.f.scene.robot_radius_m * c.v.scale, kMinRobotRadius_px);
  const double px = c.mx(b.position.x), py = c.my(b.position.y);
  dot(cr, px, py, r);
  set_color(cr, state_color(b.state));
  cairo_fill_preserve(cr);
  cairo_set_source_rgba(cr, 0, 0, 0, selected ? 1.0 : 0.6);
  cairo_set_line_width(cr, selected ? 2.5 : 0.8);
  cairo_stroke(cr);
  const double h = heading_rad(b.heading);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_set_line_width(cr, std::max(1.0, r * 0.25));
  cairo_move_to(cr, px, py);
  cairo_line_to(cr, px + r * std::cos(h), py - r * std::sin(h));
  cairo_stroke(cr);
  if (b.carrying) {
    dot(cr, px, py, r * 0.42);
    set_named(cr, "carry");
    cairo_fill(cr);
  }
  if (b.failed) {  // a cross over the body: stopped for good
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, std::max(1.0, r * 0.3));
    cairo_move_to(cr, px - r, py - r);
    cairo_line_to(cr, px + r, py + r);
    cairo_move_to(cr, px + r, py - r);
    cairo_line_to(cr, px - r, py + r);
    cairo_stroke(cr);
  }
}

void draw_target(const Ctx& c) {
  const auto& robots = c.f.sample.robots;
  const int k = c.f.selected_robot;
  if (!c.shown("target") || k < 0 || k >= static_cast<int>(robots.size())) return;
  const RecRobot& b = robots[k];
  if (!b.has_target) return;
  cairo_t* cr = c.cr;
  const double tx = c.mx(b.target.x), ty = c.my(b.target.y), arm = kTargetArm_px;
  const double dashes[] = {5.0, 4.0};
  set_named(cr, "target");
  cairo_set_line_width(cr, 1.5);
  cairo_set_dash(cr, dashes, 2, 0.0);
  cairo_move_to(cr, c.mx(b.position.x), c.my(b.position.y));
  cairo_line_to(cr, tx, ty);
  cairo_stroke(cr);
  cairo_set_dash(cr, nullptr, 0, 0.0);
  cairo_move_to(cr, tx - arm, ty - arm);
  cairo_line_to(cr, tx + arm, ty + arm);
  cairo_move_to(cr, tx - arm, ty + arm);
  cairo_line_to(cr, tx + arm, ty - arm);
  cairo_stroke(cr);
}

void draw_labels(const Ctx& c);

}  // namespace

void draw_frame(cairo_t* cr, const FrameInput& f, int size_px) {
  const View v(f.scene, size_px);
  const Ctx c{cr, v, f, f.scene.quantum_m};
  draw_floor(c);
  draw_layers(c, /*under=*/true);
  draw_arena(c);
  draw_trails(c);
  draw_resources(c);
  draw_layers(c, /*under=*/false);
  if (c.shown("robots")) {
    for (std::size_t k = 0; k < f.sample.robots.size(); ++k) {
      draw_robot(c, f.sample.robots[k], static_cast<int>(k) == f.selected_robot);
    }
  }
  draw_target(c);
  draw_labels(c);
}

namespace {

void draw_labels(const Ctx& c) {
  cairo_t* cr = c.cr;
  const double font = std::max(11.0, std::round(c.v.size * 0.022)), pad = std::round(font * 0.4);
  const auto status = resource_status_at(c.f.scene, c.f.events, c.f.sample.tick);
  const auto delivered = std::count(status.begin(), status.end(), ResourceStatus::kDelivered);
  const std::string text = "t = " + minutes_label(c.f.sample.tick / c.f.scene.ticks_per_second) +
                           "  \u00b7  " + std::to_string(delivered) + "/" +
                           std::to_string(c.f.scene.resources.size()) + " delivered";
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, font);
  cairo_text_extents_t ext;
  cairo_text_extents(cr, text.c_str(), &ext);
  const double x = c.v.margin + pad, y = c.v.margin + pad;
  cairo_set_source_rgba(cr, 1, 1, 1, 0.8);
  cairo_rectangle(cr, x, y, ext.x_advance + 2 * pad, font + 2 * pad);
  cairo_fill(cr);
  set_named(cr, "text");
  cairo_move_to(cr, x + pad, y + pad + font * 0.85);
  cairo_show_text(cr, text.c_str());
  const double len = scale_bar_length_m(c.f.scene.arena_size_m), bar_px = len * c.v.scale;
  const double bx = c.v.margin + 2 * pad, by = c.v.size - c.v.margin - 2 * pad;
  cairo_rectangle(cr, bx, by - 3, bar_px, 3);
  cairo_fill(cr);
  char label[32];
  std::snprintf(label, sizeof label, "%g m", len);
  cairo_text_extents(cr, label, &ext);
  cairo_move_to(cr, bx + (bar_px - ext.x_advance) / 2, by - 3 - pad);
  cairo_show_text(cr, label);
}

}  // namespace
}  // namespace sf
