#pragma once
// Recorder: turns the simulator's sampled snapshots and the run's events into a compact
// recording (bytes). It only reads what the hooks hand it. Typical use:
//   Recorder rec(8);  RunResult r = simulate(config, &rec.hooks());  rec.finish(r.events);
//   write_replay_html(path, rec.bytes(), title);
#include <cstdint>
#include <span>
#include <vector>

#include "core/byte_io.h"
#include "sim/run_result.h"
#include "sim/simulation.h"
#include "sim/snapshot.h"
#include "viewer/recording.h"

namespace sf {

/// Default sampling interval: 8 ticks = 0.5 s at 16 ticks per second.
inline constexpr std::int64_t kDefaultReplayEveryTicks = 8;

/// Memory a recording takes while a command holds it, per robot and sample, and per sample,
/// including the replay page built from it (base64 and the HTML copies): measured peaks are
/// about 45 B per robot and sample (16 to 1000 robots, every 1 to 8 ticks).
inline constexpr double kRecordingBytesPerRobotSample = 64.0;
inline constexpr double kRecordingBytesPerSample = 64.0;
/// The most memory a recording may take (a run's own memory comes on top for `run --replay`).
inline constexpr double kMaxRecordingMemoryBytes = 2.0 * 1024 * 1024 * 1024;

/// Samples a recorder taking one every `every_ticks` stores for a run of `ticks` ticks.
std::int64_t recording_samples(std::int64_t ticks, std::int64_t every_ticks);
/// Upper estimate of a recording's memory (see kRecordingBytesPerRobotSample).
double estimated_recording_memory_bytes(std::int64_t robots, std::int64_t samples);

class Recorder {
 public:
  explicit Recorder(std::int64_t sample_every_ticks = kDefaultReplayEveryTicks);
  Recorder(const Recorder&) = delete;  // the hooks point at this object
  Recorder& operator=(const Recorder&) = delete;

  /// Hooks that feed this recorder; valid while the recorder lives.
  const RunHooks& hooks() const { return hooks_; }

  void on_start(const SceneInfo& info);
  /// Samples with a tick not after the last recorded one are ignored (the final sample
  /// may coincide with a regular one).
  void on_sample(const Snapshot& snapshot);
  /// Adds the run's events (time-ordered) and closes the recording.
  void finish(std::span<const ResourceEvent> events);

  /// The complete recording; valid after finish().
  const std::vector<std::uint8_t>& bytes() const { return recording_.bytes(); }
  std::int64_t sample_count() const { return samples_; }
  const RecScene& scene() const { return scene_; }

 private:
  RunHooks hooks_;
  RecScene scene_;
  RecSample held_;      ///< the decoder's state after the last encoded sample
  RecSample previous_;  ///< the last input, in snapshot order
  ByteWriter sample_bytes_;
  ByteWriter recording_;
  std::int64_t samples_ = 0;
  bool started_ = false;
};

/// Streams a recording sample by sample.
class RecordingReader {
 public:
  /// Parses the header; throws DecodeError if the bytes are not a valid recording.
  explicit RecordingReader(std::span<const std::uint8_t> bytes);

  const RecScene& scene() const { return scene_; }
  const std::vector<RecEvent>& events() const { return events_; }
  std::uint64_t sample_count() const { return sample_count_; }

  /// Applies the next sample to `state` (start from a default RecSample); false at the end.
  bool next(RecSample& state);

 private:
  ByteReader in_;
  RecScene scene_;
  std::vector<RecEvent> events_;
  std::uint64_t sample_count_ = 0;
  std::uint64_t samples_read_ = 0;
};

}  // namespace sf
