#include "viewer/recorder.h"

#include <algorithm>
#include <stdexcept>

#include "viewer/recording_codec.h"

namespace sf {

std::int64_t recording_samples(std::int64_t ticks, std::int64_t every_ticks) {
  return std::max<std::int64_t>(ticks, 0) / std::max<std::int64_t>(every_ticks, 1) + 2;
}

double estimated_recording_memory_bytes(std::int64_t robots, std::int64_t samples) {
  return static_cast<double>(samples) *
         (static_cast<double>(robots) * kRecordingBytesPerRobotSample + kRecordingBytesPerSample);
}

Recorder::Recorder(std::int64_t sample_every_ticks) {
  if (sample_every_ticks < 1)
    throw std::invalid_argument("replay sampling interval must be >= 1 tick");
  scene_.sample_every_ticks = sample_every_ticks;
  hooks_.on_start = [this](const SceneInfo& info) { on_start(info); };
  hooks_.on_sample = [this](const Snapshot& s) { on_sample(s); };
  hooks_.sample_every_ticks = sample_every_ticks;
}

void Recorder::on_start(const SceneInfo& info) {
  scene_ = quantise_scene(info, scene_.sample_every_ticks);
  held_ = RecSample{};
  previous_ = RecSample{};
  sample_bytes_ = ByteWriter{};
  samples_ = 0;
  started_ = true;
}

void Recorder::on_sample(const Snapshot& snapshot) {
  if (!started_) throw std::logic_error("Recorder::on_sample before on_start");
  if (samples_ > 0 && snapshot.tick <= held_.tick) return;
  RecSample next = quantise_snapshot(snapshot, scene_);
  scene_.robot_count = std::max<std::int64_t>(scene_.robot_count, next.robots.size());
  encode_sample(scene_, next, samples_ > 0 ? &previous_ : nullptr, held_, sample_bytes_);
  previous_ = std::move(next);
  ++samples_;
}

void Recorder::finish(std::span<const ResourceEvent> events) {
  std::vector<RecEvent> recorded;
  recorded.reserve(events.size());
  for (const ResourceEvent& e : events) {
    recorded.push_back(quantise_event(e, scene_.ticks_per_second, scene_.quantum_m));
  }
  std::stable_sort(recorded.begin(), recorded.end(),
                   [](const RecEvent& a, const RecEvent& b) { return a.tick < b.tick; });
  recording_ = ByteWriter{};
  encode_header(scene_, recorded, static_cast<std::uint64_t>(samples_), recording_);
  recording_.append(sample_bytes_.bytes());
}

RecordingReader::RecordingReader(std::span<const std::uint8_t> bytes) : in_(bytes) {
  DecodedHeader header = decode_header(in_);
  scene_ = std::move(header.scene);
  events_ = std::move(header.events);
  sample_count_ = header.sample_count;
}

bool RecordingReader::next(RecSample& state) {
  if (samples_read_ == sample_count_) return false;
  decode_sample(in_, scene_, state);
  ++samples_read_;
  return true;
}

}  // namespace sf
