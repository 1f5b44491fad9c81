#pragma once
// `swarmforage frames [FILE] [--set K=V]... [--seed N] --at 0.25m,2m,30s --out DIR
// [--width PX]`: run once, render the recorded picture at the given times to
// DIR/frame_<time>.png and .svg (cairo), e.g. the eight panels of the ARPC paper's Fig. 2.
#include <cstdint>
#include <iosfwd>
#include <string>

#include "sim/sim_config.h"
#include "viewer/recorder.h"

namespace sf {

inline constexpr int kDefaultFrameWidth_px = 800;
inline constexpr int kMinFrameWidth_px = 64;
inline constexpr int kMaxFrameWidth_px = 8192;

struct FramesOptions {
  std::string at;       ///< comma list of times: "0.25m,1.25m,30s"
  std::string out_dir;  ///< created if missing
  int width_px = kDefaultFrameWidth_px;
  std::int64_t every_ticks =
      kDefaultReplayEveryTicks;  ///< sampling (trails); refined to hit each time
  std::string hide;              ///< comma list of layer keys to leave out (style.h kLayers)
  bool png = true;
  bool svg = true;
};

/// Exit status: 0 done, 2 bad option (one line on `err`), 1 run or write failure.
/// Prints each written file on `out`.
int frames_command(SimConfig config, const FramesOptions& options, std::ostream& out,
                   std::ostream& err);

}  // namespace sf
