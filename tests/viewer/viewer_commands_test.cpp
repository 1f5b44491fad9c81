// The viewer on real simulator runs: recording a run, `frames` and the replay page
// (replay_command.h, frames_command.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "cli/frames_command.h"
#include "cli/replay_command.h"
#include "sim/simulation.h"
#include "viewer/recorder.h"

namespace sf {
namespace {

SimConfig small_config() {
  SimConfig config;
  config.arena.size_m = 5.0;
  config.resources.count = 8;
  config.run.seed = 4;
  return config;
}

std::filesystem::path fresh_dir(const std::string& name) {
  auto dir = std::filesystem::path(testing::TempDir()) / name;
  std::filesystem::remove_all(dir);
  return dir;
}

TEST(ViewerCommands, RecordingOfARealRunMatchesItsResult) {
  const SimConfig config = small_config();
  Recorder recorder(8);
  const RunResult result = simulate(config, &recorder.hooks());
  recorder.finish(result.events);
  RecordingReader reader(recorder.bytes());
  EXPECT_EQ(reader.scene().robot_count, config.swarm.robots);
  EXPECT_EQ(reader.scene().resources.size(), static_cast<std::size_t>(result.resources));
  EXPECT_EQ(reader.sample_count(), static_cast<std::uint64_t>((result.ticks + 7) / 8 + 1));
  RecSample state;
  std::int64_t previous = -1;
  const double half_q = config.arena.half_m() / reader.scene().quantum_m + 1;
  while (reader.next(state)) {
    EXPECT_GT(state.tick, previous);
    previous = state.tick;
    for (const RecRobot& r : state.robots) {
      EXPECT_LE(std::abs(r.position.x), half_q);
      EXPECT_LE(std::abs(r.position.y), half_q);
    }
  }
  EXPECT_EQ(previous, result.ticks);  // the last tick is always recorded
  const auto status = resource_status_at(reader.scene(), reader.events(), previous);
  EXPECT_EQ(std::count(status.begin(), status.end(), ResourceStatus::kDelivered), result.collected);
}

TEST(ViewerCommands, FramesWritesOnePngAndSvgPerTime) {
  const auto dir = fresh_dir("sf_frames_cmd");
  FramesOptions options;
  options.at = "0.25m,30s,1m";
  options.out_dir = dir.string();
  options.width_px = 128;
  std::ostringstream out, err;
  ASSERT_EQ(frames_command(small_config(), options, out, err), 0) << err.str();
  for (const char* stem : {"frame_000015.00s", "frame_000030.00s", "frame_000060.00s"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / (std::string(stem) + ".png"))) << stem;
    EXPECT_TRUE(std::filesystem::exists(dir / (std::string(stem) + ".svg"))) << stem;
    EXPECT_NE(out.str().find(stem), std::string::npos);
  }
}

TEST(ViewerCommands, FramesRejectsBadOptionsBeforeRunning) {
  const auto dir = fresh_dir("sf_frames_bad");
  FramesOptions options;
  options.out_dir = dir.string();
  for (const char* at : {"2x", "1m,,2m", "", "15"}) {
    options.at = at;
    std::ostringstream out, err;
    EXPECT_EQ(frames_command(small_config(), options, out, err), 2) << at;
    const std::string message = err.str();
    EXPECT_EQ(std::count(message.begin(), message.end(), '\n'), 1) << message;
  }
  options.at = "1m";
  options.width_px = 10;
  std::ostringstream out, err;
  EXPECT_EQ(frames_command(small_config(), options, out, err), 2);
  options.width_px = 100;
  options.hide = "trails,bogus";
  EXPECT_EQ(frames_command(small_config(), options, out, err), 2);
  EXPECT_FALSE(std::filesystem::exists(dir));
}

TEST(ViewerCommands, FramesAfterTheEndShowTheEndWithAWarning) {
  SimConfig config = small_config();
  config.run.max_time_s = 20.0;
  const auto dir = fresh_dir("sf_frames_late");
  FramesOptions options;
  options.at = "10s,40s";
  options.out_dir = dir.string();
  options.width_px = 96;
  options.svg = false;
  std::ostringstream out, err;
  ASSERT_EQ(frames_command(config, options, out, err), 0) << err.str();
  EXPECT_TRUE(std::filesystem::exists(dir / "frame_000040.00s.png"));
  EXPECT_NE(err.str().find("ended at 20 s"), std::string::npos) << err.str();
}

TEST(ViewerCommands, SimulateWithReplayWritesThePage) {
  const auto dir = fresh_dir("sf_replay_cmd");
  std::filesystem::create_directories(dir);
  ReplayOptions options;
  options.path = (dir / "run.html").string();
  std::size_t bytes = 0;
  const RunResult result = simulate_with_replay(small_config(), options, &bytes);
  EXPECT_GT(result.ticks, 0);
  EXPECT_GT(bytes, 0u);
  EXPECT_GT(std::filesystem::file_size(options.path), bytes);  // base64 + player
  EXPECT_NE(replay_title(small_config()).find("CPFA"), std::string::npos);
  options.path = (dir / "missing" / "run.html").string();
  EXPECT_THROW(simulate_with_replay(small_config(), options), std::runtime_error);
}

}  // namespace
}  // namespace sf
