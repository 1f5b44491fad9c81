#include "cli/frames_command.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numeric>
#include <ostream>
#include <stdexcept>
#include <vector>

#include "sim/algorithms.h"
#include "sim/simulation.h"
#include "viewer/frame_renderer.h"
#include "viewer/time_spec.h"

namespace sf {
namespace {

struct FramePlan {
  std::vector<std::int64_t> ticks;  ///< requested ticks, ascending, unique
  std::int64_t every_ticks = 1;     ///< divides every requested tick
  HiddenLayers hidden;
};

/// Validates the options; throws std::invalid_argument with a one-line message.
FramePlan plan_frames(const SimConfig& config, const FramesOptions& options) {
  if (options.out_dir.empty()) throw std::invalid_argument("--out DIR is required");
  if (options.width_px < kMinFrameWidth_px || options.width_px > kMaxFrameWidth_px) {
    throw std::invalid_argument("--width must be between " + std::to_string(kMinFrameWidth_px) +
                                " and " + std::to_string(kMaxFrameWidth_px) + " px");
  }
  if (options.every_ticks < 1) throw std::invalid_argument("sampling interval must be >= 1 tick");
  if (!options.png && !options.svg)
    throw std::invalid_argument("nothing to write (no PNG, no SVG)");
  FramePlan plan;
  const std::vector<std::string_view> known = algorithm_layer_keys();
  plan.hidden.hide(options.hide, known);
  const auto tps = static_cast<double>(config.run.ticks_per_second);
  for (double t : parse_time_list_s(options.at)) plan.ticks.push_back(std::llround(t * tps));
  std::sort(plan.ticks.begin(), plan.ticks.end());
  plan.ticks.erase(std::unique(plan.ticks.begin(), plan.ticks.end()), plan.ticks.end());
  plan.every_ticks = options.every_ticks;
  for (std::int64_t tick : plan.ticks) plan.every_ticks = std::gcd(plan.every_ticks, tick);
  // The whole recording (up to the last frame) is held in memory: refuse one that cannot fit.
  const auto max_ticks = static_cast<std::int64_t>(config.run.max_time_s * tps);
  const std::int64_t samples = recording_samples(
      std::min(plan.ticks.empty() ? 0 : plan.ticks.back() + 1, max_ticks), plan.every_ticks);
  const double bytes = estimated_recording_memory_bytes(config.swarm.robots, samples);
  if (bytes > kMaxRecordingMemoryBytes)
    throw std::invalid_argument(
        "--at: recording " + std::to_string(samples) + " samples (one every " +
        std::to_string(plan.every_ticks) + " ticks, the common divisor of the frame ticks) of " +
        std::to_string(config.swarm.robots) + " robots would need about " +
        std::to_string(static_cast<long long>(bytes / 1e6)) +
        " MB of memory, more than the limit of " +
        std::to_string(static_cast<long long>(kMaxRecordingMemoryBytes / 1e6)) +
        " MB; choose frame times on a coarser grid or fewer robots");
  return plan;
}

struct RenderedFrame {
  std::int64_t requested_tick;
  std::string stem;
};

void write_frame(const FrameInput& input, const FramesOptions& options, const std::string& stem,
                 std::ostream& out) {
  const std::filesystem::path base = std::filesystem::path(options.out_dir) / stem;
  if (options.png) {
    write_frame_png(base.string() + ".png", input, options.width_px);
    out << base.string() << ".png\n";
  }
  if (options.svg) {
    write_frame_svg(base.string() + ".svg", input, options.width_px);
    out << base.string() << ".svg\n";
  }
}

/// Streams the recording and renders the last sample at or before each requested tick.
void render_frames(const std::vector<std::uint8_t>& bytes, const FramePlan& plan,
                   const FramesOptions& options, std::ostream& out, std::ostream& err) {
  RecordingReader reader(bytes);
  const RecScene& scene = reader.scene();
  TrailHistory trails(trail_samples(scene));
  RecSample state;
  bool have_sample = false, more = true;
  for (std::int64_t tick : plan.ticks) {
    while (more && (!have_sample || state.tick < tick)) {
      more = reader.next(state);
      if (more) trails.push(state), have_sample = true;
    }
    if (!have_sample) throw std::runtime_error("the run recorded no samples");
    if (state.tick < tick) {
      err << "swarmforage frames: the run ended at " << state.tick / scene.ticks_per_second
          << " s, before " << tick / scene.ticks_per_second << " s; that frame shows the end\n";
    }
    const FrameInput input{scene, state, trails, reader.events(), plan.hidden, -1};
    write_frame(input, options, frame_file_stem(tick / scene.ticks_per_second), out);
  }
}

}  // namespace

int frames_command(SimConfig config, const FramesOptions& options, std::ostream& out,
                   std::ostream& err) {
  FramePlan plan;
  try {
    plan = plan_frames(config, options);
  } catch (const std::invalid_argument& e) {
    err << "swarmforage frames: " << e.what() << "\n";
    return 2;
  }
  try {
    // Nothing after the last frame is needed; stop the run there (earlier ticks are unchanged).
    const double last_s = static_cast<double>(plan.ticks.back() + 1) * config.run.dt_s();
    config.run.max_time_s = std::min(config.run.max_time_s, last_s);
    Recorder recorder(plan.every_ticks);
    const RunResult result = simulate(config, &recorder.hooks());
    recorder.finish(result.events);
    std::filesystem::create_directories(options.out_dir);
    render_frames(recorder.bytes(), plan, options, out, err);
  } catch (const std::exception& e) {
    err << "swarmforage frames: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

}  // namespace sf
