#pragma once
// Encoding and decoding of recording headers and samples (layout: docs/viewer.md).
// Samples are deltas against the state the decoder holds, so the encoder keeps that
// same state (`held`) and updates it exactly as the decoder will.
#include <cstdint>
#include <vector>

#include "core/byte_io.h"
#include "sim/snapshot.h"
#include "viewer/recording.h"

namespace sf {

RecScene quantise_scene(const SceneInfo& info, std::int64_t sample_every_ticks);
/// The drawable state of a snapshot, quantised (layer lists in snapshot order, circles by id);
/// `scene` gives the kind of each layer.
RecSample quantise_snapshot(const Snapshot& snapshot, const RecScene& scene);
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
/// will hold (same content as `next`, point multisets possibly reordered). `previous` is the
/// input of the last call (or null): layers equal to it skip the diff.
void encode_sample(const RecScene& scene, const RecSample& next, const RecSample* previous,
                   RecSample& held, ByteWriter& out);
/// Applies one encoded sample to `state`.
void decode_sample(ByteReader& in, const RecScene& scene, RecSample& state);

}  // namespace sf
