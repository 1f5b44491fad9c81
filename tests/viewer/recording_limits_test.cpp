// A recording that declares absurd sizes (robots, samples, states, list lengths, grid cells)
// is refused with a DecodeError before anything of that size is allocated: every count is
// checked against the bytes left, or against a fixed bound (recording_codec.cpp).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/byte_io.h"
#include "viewer/point_set_delta.h"
#include "viewer/recorder.h"
#include "viewer/recording_codec.h"

namespace sf {
namespace {

constexpr std::uint64_t kBillion = 1'000'000'000;

RecScene tiny_scene() {
  RecScene scene;
  scene.arena_size_m = 4.0;
  scene.nest_radius_m = 0.25;
  scene.robot_radius_m = 0.0425;
  scene.ticks_per_second = 16.0;
  scene.sample_every_ticks = 8;
  scene.algorithm = "cpfa";
  scene.state_names = {"search", "return"};
  scene.resources = {{100, 200}};
  scene.robot_count = 1;
  return scene;
}

/// The DecodeError message of reading every sample of `bytes` (empty if none).
std::string error_of(const std::vector<std::uint8_t>& bytes) {
  try {
    RecordingReader reader(bytes);
    RecSample state;
    while (reader.next(state)) {
    }
  } catch (const DecodeError& e) {
    return e.what();
  }
  return "";
}

/// A header for `samples` samples, followed by `body`.
std::vector<std::uint8_t> recording(const RecScene& scene, std::uint64_t samples,
                                    const ByteWriter& body = {}) {
  ByteWriter out;
  encode_header(scene, {}, samples, out);
  out.append(body.bytes());
  return out.bytes();
}

/// One sample: tick step, robots (count, then each), layer mask 0.
ByteWriter sample_with_robots(std::uint64_t declared, std::size_t written) {
  ByteWriter body;
  body.varint(8);
  body.varint(declared);
  for (std::size_t k = 0; k < written; ++k) {
    write_item(body, QPoint{1, 2});
    body.u8(0), body.u8(0), body.u8(0);
  }
  body.u8(0);
  return body;
}

TEST(RecordingLimits, ValidTinyRecordingDecodes) {
  const auto bytes = recording(tiny_scene(), 1, sample_with_robots(1, 1));
  EXPECT_EQ(error_of(bytes), "");
  RecordingReader reader(bytes);
  RecSample state;
  ASSERT_TRUE(reader.next(state));
  EXPECT_EQ(state.robots.size(), 1u);
  EXPECT_FALSE(reader.next(state));
}

TEST(RecordingLimits, BillionSamplesRefusedByTheHeader) {
  // A few dozen bytes declaring 10^9 samples: refused while reading the header.
  const auto bytes = recording(tiny_scene(), kBillion, sample_with_robots(1, 1));
  ASSERT_LT(bytes.size(), 100u);
  EXPECT_THROW(RecordingReader{bytes}, DecodeError);
  EXPECT_NE(error_of(bytes).find("implausible count 1000000000"), std::string::npos)
      << error_of(bytes);
}

TEST(RecordingLimits, BillionRobotsRefused) {
  RecScene scene = tiny_scene();
  scene.robot_count = static_cast<std::int64_t>(kBillion);
  EXPECT_NE(error_of(recording(scene, 0)).find("implausible robot count"), std::string::npos);
  // A sample listing 10^9 robots in a few bytes.
  const std::string message = error_of(recording(tiny_scene(), 1, sample_with_robots(kBillion, 1)));
  EXPECT_NE(message.find("implausible count 1000000000"), std::string::npos) << message;
}

TEST(RecordingLimits, HeaderListsBoundedByTheBytesLeft) {
  ByteWriter out;  // magic, version, scene numbers, then 10^9 resources in no bytes
  for (char c : kRecordingMagic) out.u8(static_cast<std::uint8_t>(c));
  out.u8(kRecordingVersion);
  for (double v : {4.0, 0.25, 0.0425, 16.0, 0.001}) out.f64(v);
  out.varint(8);
  out.str("cpfa");
  out.varint(0);  // no state names
  out.varint(0);  // no layers
  out.varint(kBillion);
  const std::string resources = error_of(out.bytes());
  EXPECT_NE(resources.find("implausible count 1000000000"), std::string::npos) << resources;

  RecScene scene = tiny_scene();
  scene.state_names.assign(1000, "");  // a state is one byte: at most 256 names
  const std::string states = error_of(recording(scene, 0));
  EXPECT_NE(states.find("implausible state count 1000"), std::string::npos) << states;
}

TEST(RecordingLimits, TooManyLayersAndUnknownKindsRefused) {
  RecScene scene = tiny_scene();
  scene.layers.assign(kMaxLayers + 1, RecLayerSpec{"k", "K", LayerKind::kPoints, "#000000", ""});
  const std::string layers = error_of(recording(scene, 0));
  EXPECT_NE(layers.find("implausible layer count 33"), std::string::npos) << layers;
  scene.layers.assign(1, RecLayerSpec{"k", "K", LayerKind::kPoints, "#000000", ""});
  std::vector<std::uint8_t> bytes = recording(scene, 0);
  const std::uint8_t points = static_cast<std::uint8_t>(LayerKind::kPoints);
  // The kind byte follows "\x01k\x01K"; make it unknown.
  for (std::size_t i = 0; i + 4 < bytes.size(); ++i)
    if (bytes[i] == 1 && bytes[i + 1] == 'k' && bytes[i + 2] == 1 && bytes[i + 3] == 'K' &&
        bytes[i + 4] == points)
      bytes[i + 4] = kLayerKindCount;
  EXPECT_EQ(error_of(bytes), "bad layer kind 4");
  // A sample marking a layer the scene does not have.
  ByteWriter body;
  body.varint(8);
  body.varint(0);  // no robots
  body.varint(2);  // layer 1 changed; the scene has one layer
  EXPECT_EQ(error_of(recording(scene, 1, body)), "sample changes a layer the scene does not have");
}

TEST(RecordingLimits, BillionGridCellsRefused) {
  RecScene scene = tiny_scene();
  scene.layers = {RecLayerSpec{"heatmap", "Heat", LayerKind::kHeatmap, "#ff7f0e", ""}};
  ByteWriter body;
  body.varint(8);
  body.varint(0);  // no robots
  body.varint(1);  // layer 0 changed
  body.u8(1);      // new geometry: 31623 x 31623 cells (10^9)
  body.varint(31623);
  body.varint(31623);
  for (double v : {0.1, 0.0, 0.0}) body.f64(v);
  body.varint(0);
  EXPECT_EQ(error_of(recording(scene, 1, body)), "bad grid");
}

}  // namespace
}  // namespace sf
