#pragma once
// Cairo rendering of one recorded sample: the same picture as the HTML player
// (replay_draw.js), layer for layer, for PNG and SVG figures.
#include <cstdint>
#include <deque>
#include <string>
#include <vector>

#include "viewer/recording.h"
#include "viewer/style.h"

typedef struct _cairo cairo_t;

namespace sf {

/// Recent robot positions (oldest first) for the trails layer.
class TrailHistory {
 public:
  explicit TrailHistory(std::size_t samples_kept) : kept_(samples_kept + 1) {}
  void push(const RecSample& sample);
  /// Trail of robot `k`, oldest first, ending at the latest pushed position.
  std::vector<QPoint> trail(std::size_t k) const;

 private:
  std::size_t kept_;
  std::deque<std::vector<QPoint>> positions_;
};

/// Samples per trail: kTrailLength_s worth of samples (same rule as the player).
std::size_t trail_samples(const RecScene& scene);

struct FrameInput {
  const RecScene& scene;
  const RecSample& sample;
  const TrailHistory& trails;
  const std::vector<RecEvent>& events;
  HiddenLayers hidden = {};
  int selected_robot = -1;  ///< draws this robot's target when >= 0
};

/// Draws the frame on a size_px x size_px surface.
void draw_frame(cairo_t* cr, const FrameInput& frame, int size_px);
/// Write files; throw std::runtime_error on failure.
void write_frame_png(const std::string& path, const FrameInput& frame, int size_px);
void write_frame_svg(const std::string& path, const FrameInput& frame, int size_px);

/// "2.75 min" (minutes, up to two decimals), the label used in the paper's Fig. 2.
std::string minutes_label(double time_s);
/// Longest 1/2/5 x 10^k length not above a fifth of the arena side.
double scale_bar_length_m(double arena_size_m);

}  // namespace sf
