#pragma once
// Encoding and decoding of recording headers and samples (layout: docs/viewer.md).
// Samples are deltas against the state the decoder holds, so the encoder keeps that
// same state (`held`) and updates it exactly as the decoder will.
#include <cstdint>
#include <vector>

#include "sim/snapshot.h"
#include "viewer/byte_io.h"
#include "viewer/recording.h"

namespace sf {

/// Bits of the per-sample "changed layers" byte.
enum LayerBit : std::uint8_t {
  kPheromonesChanged = 1 << 0,
  kRepulsiveChanged = 1 << 1,
  kSingletonsChanged = 1 << 2,
  kClustersChanged = 1 << 3,
  kGridChanged = 1 << 4,
};

RecScene quantise_scene(const SceneInfo& info, std::int64_t sample_every_ticks);
/// The drawable state of a snapshot, quantised (layer lists in snapshot order).
RecSample quantise_snapshot(const Snapshot& snapshot, double quantum_m);
RecEvent quantise_event(const ResourceEvent& event, double ticks_per_second, double quantum_m);

void encode_header(const RecScene& scene, const std::vector<RecEvent>& events,
                   std::uint64_t sample_count, ByteWriter& out);
struct DecodedHeader {
  RecScene scene;
  std::vector<RecEvent> events;
  std::uint64_t sample_count = 0;
};
DecodedHeader decode_header(ByteReader& in);

/// Appends `next` as a delta against `held`, then makes `held` equal to what the decoder
/// will hold (same content as `next`, layer lists possibly reordered). `previous` is the
/// input of the last call (or null): layers equal to it skip the diff.
void encode_sample(const RecSample& next, const RecSample* previous, RecSample& held,
                   ByteWriter& out);
/// Applies one encoded sample to `state`.
void decode_sample(ByteReader& in, RecSample& state);

}  // namespace sf
