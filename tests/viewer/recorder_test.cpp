// Recording round trip, quantisation error bounds and size bounds (recorder.h, recording_codec.h).
#include "viewer/recorder.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <numbers>

#include "synthetic_run.h"
#include "viewer/recording_codec.h"

namespace sf {
namespace {

using test::SyntheticRun;
using test::SyntheticRunParams;

template <class T>
std::vector<T> sorted(std::vector<T> v) {
  std::sort(v.begin(), v.end());
  return v;
}

/// Records a synthetic run; keeps the quantised form of every snapshot.
struct Recorded {
  std::vector<std::uint8_t> bytes;
  std::vector<RecSample> expected;
  std::vector<Snapshot> originals;
  SceneInfo scene;
  std::vector<ResourceEvent> events;
};

Recorded record(const SyntheticRunParams& p, bool keep_originals = true) {
  SyntheticRun run(p);
  Recorder recorder(p.every_ticks);
  Recorded out;
  RecScene scene;
  test::play(
      run, p.every_ticks,
      [&](const SceneInfo& s) {
        recorder.on_start(s), out.scene = s;
        scene = quantise_scene(s, p.every_ticks);
      },
      [&](const Snapshot& s) {
        recorder.on_sample(s);
        if (!keep_originals) return;
        out.expected.push_back(quantise_snapshot(s, scene));
        out.originals.push_back(s);
      });
  out.events = run.events();
  recorder.finish(out.events);
  out.bytes = recorder.bytes();
  return out;
}

void expect_same_state(const RecSample& want, const RecSample& got) {
  EXPECT_EQ(want.tick, got.tick);
  EXPECT_EQ(want.robots, got.robots);
  ASSERT_EQ(want.layers.size(), got.layers.size());
  for (std::size_t k = 0; k < want.layers.size(); ++k) {
    const RecLayer &a = want.layers[k], &b = got.layers[k];
    if (test::kSyntheticLayers[k].kind == LayerKind::kWaypoints) {
      EXPECT_EQ(a.points, b.points) << k;  // a list, in order
    } else {
      EXPECT_EQ(sorted(a.points), sorted(b.points)) << k;  // a multiset
    }
    EXPECT_EQ(a.circles, b.circles) << k;
    EXPECT_TRUE(a.grid.same_geometry(b.grid)) << k;
    EXPECT_EQ(a.grid.counts, b.grid.counts) << k;
  }
}

TEST(Recorder, RoundTripReproducesEverySampleAndEvent) {
  SyntheticRunParams p;
  p.duration_s = 300;
  const Recorded r = record(p);
  RecordingReader reader(r.bytes);
  EXPECT_EQ(reader.scene().arena_size_m, r.scene.arena_size_m);
  EXPECT_EQ(reader.scene().ticks_per_second, r.scene.ticks_per_second);
  EXPECT_EQ(reader.scene().sample_every_ticks, p.every_ticks);
  EXPECT_EQ(reader.scene().algorithm, "arpc");
  EXPECT_EQ(reader.scene().state_names.size(), r.scene.state_names.size());
  ASSERT_EQ(reader.scene().layers.size(), std::size(test::kSyntheticLayers));
  for (std::size_t k = 0; k < reader.scene().layers.size(); ++k) {
    const RecLayerSpec& got = reader.scene().layers[k];
    const LayerSpec& want = test::kSyntheticLayers[k];
    EXPECT_EQ(got.key, want.key);
    EXPECT_EQ(got.label, want.label);
    EXPECT_EQ(got.kind, want.kind);
    EXPECT_EQ(got.color, want.color);
    EXPECT_EQ(got.edge_color, want.edge_color);
  }
  EXPECT_EQ(reader.scene().robot_count, p.robots);
  ASSERT_EQ(reader.scene().resources.size(), r.scene.resources.size());
  ASSERT_EQ(reader.sample_count(), r.expected.size());
  ASSERT_EQ(reader.events().size(), r.events.size());
  for (std::size_t i = 0; i < r.events.size(); ++i) {
    EXPECT_EQ(reader.events()[i],
              quantise_event(r.events[i], p.ticks_per_second, kPositionQuantum_m));
  }
  RecSample state;
  std::size_t n = 0, with_clusters = 0;
  while (reader.next(state)) {
    expect_same_state(r.expected[n], state);
    with_clusters += !state.layers[test::kClusters].circles.empty();
    ++n;
  }
  EXPECT_EQ(n, r.expected.size());
  EXPECT_GT(with_clusters, n / 2);  // the synthetic run does exercise the cluster deltas
  EXPECT_FALSE(reader.next(state));
}

TEST(Recorder, QuantisationErrorIsBounded) {
  SyntheticRunParams p;
  p.duration_s = 120;
  const Recorded r = record(p);
  RecordingReader reader(r.bytes);
  const double q = reader.scene().quantum_m, tol = q / 2 + 1e-12;
  RecSample state;
  for (std::size_t i = 0; reader.next(state); ++i) {
    const Snapshot& o = r.originals[i];
    for (std::size_t k = 0; k < o.robots.size(); ++k) {
      const Vec2 got = to_metres(state.robots[k].position, q);
      EXPECT_LE(std::abs(got.x - o.robots[k].position.x), tol);
      EXPECT_LE(std::abs(got.y - o.robots[k].position.y), tol);
      const double dh = std::remainder(
          heading_rad(state.robots[k].heading) - o.robots[k].heading_rad, 2 * std::numbers::pi);
      EXPECT_LE(std::abs(dh), std::numbers::pi / kHeadingSteps + 1e-9);
      if (o.robots[k].has_target) {
        EXPECT_LE(distance(to_metres(state.robots[k].target, q), o.robots[k].target),
                  tol * std::sqrt(2.0));
      }
    }
    const auto& pheromones = o.layers[test::kPheromones].points;
    for (std::size_t k = 0; k < pheromones.size(); ++k) {
      EXPECT_LE(
          std::abs(state.layers[test::kPheromones].points[k].weight / 255.0 - pheromones[k].weight),
          0.5 / 255 + 1e-12);
    }
    const auto& circles = o.layers[test::kClusters].circles;
    for (std::size_t k = 0; k < circles.size(); ++k) {
      EXPECT_LE(std::abs(state.layers[test::kClusters].circles[k].radius * q - circles[k].radius_m),
                tol);
    }
  }
}

TEST(Recorder, FullPaperLengthRunStaysWellUnderTenMegabytes) {
  SyntheticRunParams p;  // 14 x 14 m, 16 robots, 48 resources, every 8 ticks = 0.5 s
  p.duration_s = 3500;
  const Recorded r = record(p, false);
  RecordingReader reader(r.bytes);
  EXPECT_EQ(reader.sample_count(), 7001u);
  const double mb = r.bytes.size() / 1.0e6;
  RecordProperty("recording_MB", std::to_string(mb));
  std::printf("synthetic 3500 s ARPC-like run: %.2f MB (%.0f bytes per sample)\n", mb,
              r.bytes.size() / 7001.0);
  EXPECT_LT(mb, 3.0);  // base64 in the page adds a third: still well under 10 MB
}

TEST(Recorder, UnchangedLayersCostNothingPerSample) {
  SyntheticRunParams p;
  p.duration_s = 100;
  SyntheticRun run(p);
  Recorder with_layers(p.every_ticks), bare(p.every_ticks);
  const std::vector<LayerPoint> members(500, LayerPoint{{1, 2}});
  test::play(
      run, p.every_ticks, [&](const SceneInfo& s) { with_layers.on_start(s), bare.on_start(s); },
      [&](const Snapshot& s) {
        Snapshot plain = s;
        plain.layers.assign(s.layers.size(), Layer{});
        bare.on_sample(plain);
        plain.layers[test::kClusters].circles = {{1, {1, 1}, 2.0, 3}};
        plain.layers[test::kMembers].points = members;
        with_layers.on_sample(plain);
      });
  with_layers.finish({});
  bare.finish({});
  // One full copy of the cluster and its points (500 at <= 5 bytes) and nothing after.
  EXPECT_LT(with_layers.bytes().size() - bare.bytes().size(), 3000u);
  EXPECT_GT(with_layers.bytes().size() - bare.bytes().size(), 500u);
}

TEST(Recorder, RepeatedTickIsIgnored) {
  SyntheticRunParams p;
  p.duration_s = 10;
  SyntheticRun run(p);
  Recorder recorder(p.every_ticks);
  recorder.on_start(run.scene());
  const Snapshot s0 = run.sample(0), s1 = run.sample(8);
  recorder.on_sample(s0);
  recorder.on_sample(s1);
  recorder.on_sample(s1);  // the final sample coinciding with a regular one
  recorder.finish({});
  EXPECT_EQ(RecordingReader(recorder.bytes()).sample_count(), 2u);
}

TEST(Recorder, RejectsCorruptRecordings) {
  SyntheticRunParams p;
  p.duration_s = 20;
  Recorded r = record(p, false);
  std::vector<std::uint8_t> bad = r.bytes;
  bad[0] = 'X';
  EXPECT_THROW(RecordingReader{bad}, DecodeError);
  bad = r.bytes;
  bad[4] = kRecordingVersion + 1;
  EXPECT_THROW(RecordingReader{bad}, DecodeError);
  bad.assign(r.bytes.begin(), r.bytes.begin() + r.bytes.size() / 2);
  EXPECT_THROW(
      {
        RecordingReader reader(bad);
        RecSample state;
        while (reader.next(state)) {
        }
      },
      DecodeError);
  EXPECT_THROW(Recorder{0}, std::invalid_argument);
}

}  // namespace
}  // namespace sf
