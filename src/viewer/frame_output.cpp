#include <cairo-svg.h>
#include <cairo.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>

#include "viewer/frame_renderer.h"

namespace sf {
namespace {

struct SurfaceDeleter {
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
struct ContextDeleter {
  void operator()(cairo_t* c) const { cairo_destroy(c); }
};
using Surface = std::unique_ptr<cairo_surface_t, SurfaceDeleter>;
using Context = std::unique_ptr<cairo_t, ContextDeleter>;

void check(cairo_status_t status, const std::string& path) {
  if (status != CAIRO_STATUS_SUCCESS) {
    throw std::runtime_error("cannot write frame " + path + ": " + cairo_status_to_string(status));
  }
}

void render_into(cairo_surface_t* surface, const FrameInput& frame, int size_px,
                 const std::string& path) {
  check(cairo_surface_status(surface), path);
  Context cr(cairo_create(surface));
  draw_frame(cr.get(), frame, size_px);
  check(cairo_status(cr.get()), path);
}

}  // namespace

void TrailHistory::push(const RecSample& sample) {
  std::vector<QPoint> now;
  now.reserve(sample.robots.size());
  for (const RecRobot& r : sample.robots) now.push_back(r.position);
  positions_.push_back(std::move(now));
  while (positions_.size() > kept_) positions_.pop_front();
}

std::vector<QPoint> TrailHistory::trail(std::size_t k) const {
  std::vector<QPoint> out;
  for (const auto& sample : positions_) {
    if (k < sample.size()) out.push_back(sample[k]);
  }
  return out;
}

std::size_t trail_samples(const RecScene& scene) {
  const double every = std::max<double>(1.0, static_cast<double>(scene.sample_every_ticks));
  return static_cast<std::size_t>(
      std::max(1.0, std::round(kTrailLength_s * scene.ticks_per_second / every)));
}

void write_frame_png(const std::string& path, const FrameInput& frame, int size_px) {
  Surface surface(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, size_px, size_px));
  render_into(surface.get(), frame, size_px, path);
  check(cairo_surface_write_to_png(surface.get(), path.c_str()), path);
}

void write_frame_svg(const std::string& path, const FrameInput& frame, int size_px) {
  Surface surface(cairo_svg_surface_create(path.c_str(), size_px, size_px));
  cairo_svg_surface_set_document_unit(surface.get(), CAIRO_SVG_UNIT_PX);  // same size as the PNG
  render_into(surface.get(), frame, size_px, path);
  cairo_surface_finish(surface.get());
  check(cairo_surface_status(surface.get()), path);
}

std::string minutes_label(double time_s) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.2f", time_s / 60.0);
  std::string text = buffer;
  while (text.back() == '0') text.pop_back();
  if (text.back() == '.') text.pop_back();
  return text + " min";
}

double scale_bar_length_m(double arena_size_m) {
  double best = 0.0;
  for (int k = -3; k <= 6; ++k) {
    for (double m : {1.0, 2.0, 5.0}) {
      const double len = m * std::pow(10.0, k);
      if (len <= arena_size_m / 5 + 1e-12) best = len;
    }
  }
  return best;
}

}  // namespace sf
