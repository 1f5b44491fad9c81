#pragma once
// Delta coding of the ARPC cluster map (by cluster id) and the GPFA visit grid (by cell).
#include <cstdint>
#include <vector>

#include "viewer/byte_io.h"
#include "viewer/point_set_delta.h"
#include "viewer/recording.h"

namespace sf {

struct ClusterUpsert {
  std::int64_t id = 0;
  QPoint center;
  std::int32_t radius = 0;
  std::int64_t visits = 0;
  PointSetDelta<QPoint> members;  ///< against the held members of `id` (none if new)
};

struct ClusterDelta {
  std::vector<std::int64_t> removed;   ///< ids, ascending
  std::vector<ClusterUpsert> upserts;  ///< ids ascending
  bool empty() const { return removed.empty() && upserts.empty(); }
};

/// All lists sorted by id. A cluster equal to its entry in `previous` (the last input,
/// member order included) is unchanged without diffing its members.
ClusterDelta diff_clusters(const std::vector<RecCluster>& held, const std::vector<RecCluster>& next,
                           const std::vector<RecCluster>* previous = nullptr);
void apply_cluster_delta(std::vector<RecCluster>& held, const ClusterDelta& delta);
void write_cluster_delta(ByteWriter& out, const ClusterDelta& delta);
ClusterDelta read_cluster_delta(ByteReader& in, const std::vector<RecCluster>& held);

/// Writes the grid change (geometry if it changed, then changed cells) and updates `held`.
void encode_grid(const RecGrid& next, RecGrid& held, ByteWriter& out);
void decode_grid(ByteReader& in, RecGrid& grid);

}  // namespace sf
