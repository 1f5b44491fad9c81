#pragma once
// Delta coding of the layers a sample holds, by kind (core/layers.h): kPoints as a multiset
// delta (point_set_delta.h), kWaypoints as the whole list, kCircles by circle id, kHeatmap by
// cell. The encoder keeps the decoder's state (`held`) and updates it exactly as the decoder
// will.
#include <cstdint>
#include <vector>

#include "core/byte_io.h"
#include "core/layers.h"
#include "viewer/point_set_delta.h"
#include "viewer/recording.h"

namespace sf {

struct CircleDelta {
  std::vector<std::int64_t> removed;  ///< ids, ascending
  std::vector<RecCircle> upserts;     ///< ids ascending
  bool empty() const { return removed.empty() && upserts.empty(); }
};

/// Both lists sorted by id.
CircleDelta diff_circles(const std::vector<RecCircle>& held, const std::vector<RecCircle>& next);
void apply_circle_delta(std::vector<RecCircle>& held, const CircleDelta& delta);
void write_circle_delta(ByteWriter& out, const CircleDelta& delta);
CircleDelta read_circle_delta(ByteReader& in);

/// Writes the grid change (geometry if it changed, then changed cells) and updates `held`.
void encode_grid(const RecGrid& next, RecGrid& held, ByteWriter& out);
void decode_grid(ByteReader& in, RecGrid& grid);

/// Appends the change from `held` to `next` for a layer of `kind` if there is one, then makes
/// `held` what the decoder will hold. `previous` (the last input of this layer, or null) lets
/// an unchanged layer skip the diff. Returns false, writing nothing, when nothing changed.
bool encode_layer(LayerKind kind, const RecLayer& next, const RecLayer* previous, RecLayer& held,
                  ByteWriter& out);
/// Applies one encoded layer change to `layer`.
void decode_layer(LayerKind kind, ByteReader& in, RecLayer& layer);

}  // namespace sf
