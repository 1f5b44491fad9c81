#include "viewer/layer_codec.h"

#include <algorithm>

namespace sf {
namespace {

constexpr std::uint64_t kMaxGridCells = 100'000'000;

const RecCluster* find_cluster(const std::vector<RecCluster>& clusters, std::int64_t id) {
  auto it = std::lower_bound(clusters.begin(), clusters.end(), id,
                             [](const RecCluster& c, std::int64_t v) { return c.id < v; });
  return it != clusters.end() && it->id == id ? &*it : nullptr;
}

void write_ascending_ids(ByteWriter& out, const std::vector<std::int64_t>& ids) {
  out.varint(ids.size());
  for (std::size_t k = 0; k < ids.size(); ++k) {
    if (k == 0) {
      out.zigzag(ids[0]);
    } else {
      out.varint(static_cast<std::uint64_t>(ids[k] - ids[k - 1]));
    }
  }
}

std::vector<std::int64_t> read_ascending_ids(ByteReader& in) {
  std::vector<std::int64_t> ids(in.count());
  for (std::size_t k = 0; k < ids.size(); ++k) {
    if (k == 0) {
      ids[0] = in.zigzag();
    } else {
      const std::uint64_t gap = in.varint();
      if (gap == 0) throw RecordingError("cluster ids not ascending");
      ids[k] = ids[k - 1] + static_cast<std::int64_t>(gap);
    }
  }
  return ids;
}

}  // namespace

ClusterDelta diff_clusters(const std::vector<RecCluster>& held, const std::vector<RecCluster>& next,
                           const std::vector<RecCluster>* previous) {
  ClusterDelta delta;
  for (const RecCluster& h : held) {
    if (!find_cluster(next, h.id)) delta.removed.push_back(h.id);
  }
  static const std::vector<QPoint> kNone;
  for (const RecCluster& n : next) {
    const RecCluster* h = find_cluster(held, n.id);
    const RecCluster* p = previous ? find_cluster(*previous, n.id) : nullptr;
    if (h && p && p->center == n.center && p->radius == n.radius && p->visits == n.visits &&
        p->members == n.members) {
      continue;
    }
    ClusterUpsert up{n.id, n.center, n.radius, n.visits,
                     diff_point_sets(h ? h->members : kNone, n.members)};
    const bool same = h && h->center == n.center && h->radius == n.radius &&
                      h->visits == n.visits && up.members.empty();
    if (!same) delta.upserts.push_back(std::move(up));
  }
  return delta;
}

void apply_cluster_delta(std::vector<RecCluster>& held, const ClusterDelta& delta) {
  std::erase_if(held, [&](const RecCluster& c) {
    return std::binary_search(delta.removed.begin(), delta.removed.end(), c.id);
  });
  for (const ClusterUpsert& up : delta.upserts) {
    auto it = std::lower_bound(held.begin(), held.end(), up.id,
                               [](const RecCluster& c, std::int64_t v) { return c.id < v; });
    if (it == held.end() || it->id != up.id) it = held.insert(it, RecCluster{up.id, {}, 0, 0, {}});
    it->center = up.center;
    it->radius = up.radius;
    it->visits = up.visits;
    apply_delta(it->members, up.members);
  }
}

void write_cluster_delta(ByteWriter& out, const ClusterDelta& delta) {
  write_ascending_ids(out, delta.removed);
  out.varint(delta.upserts.size());
  for (const ClusterUpsert& up : delta.upserts) {
    out.zigzag(up.id);
    write_item(out, up.center);
    out.zigzag(up.radius);
    out.zigzag(up.visits);
    write_delta(out, up.members);
  }
}

ClusterDelta read_cluster_delta(ByteReader& in, const std::vector<RecCluster>& held) {
  ClusterDelta delta;
  delta.removed = read_ascending_ids(in);
  delta.upserts.resize(in.count());
  for (ClusterUpsert& up : delta.upserts) {
    up.id = in.zigzag();
    read_item(in, up.center);
    up.radius = read_int32(in);
    up.visits = in.zigzag();
    const RecCluster* h = find_cluster(held, up.id);
    const bool removed = std::binary_search(delta.removed.begin(), delta.removed.end(), up.id);
    up.members = read_delta<QPoint>(in, h && !removed ? h->members.size() : 0);
  }
  return delta;
}

void encode_grid(const RecGrid& next, RecGrid& held, ByteWriter& out) {
  const bool geometry = !held.same_geometry(next);
  out.u8(geometry ? 1 : 0);
  if (geometry) {
    out.varint(static_cast<std::uint64_t>(next.cols));
    out.varint(static_cast<std::uint64_t>(next.rows));
    out.f64(next.cell_size_m);
    out.f64(next.origin.x);
    out.f64(next.origin.y);
    held = RecGrid{next.cols, next.rows, next.cell_size_m, next.origin,
                   std::vector<std::int32_t>(next.visits.size(), 0)};
  }
  std::vector<std::size_t> changed;
  for (std::size_t i = 0; i < next.visits.size(); ++i) {
    if (next.visits[i] != held.visits[i]) changed.push_back(i);
  }
  out.varint(changed.size());
  std::size_t previous = 0;
  for (std::size_t i : changed) {
    out.varint(i - previous);
    out.zigzag(next.visits[i]);
    previous = i;
  }
  held.visits = next.visits;
}

void decode_grid(ByteReader& in, RecGrid& grid) {
  if (in.u8() != 0) {
    const std::uint64_t cols = in.varint(), rows = in.varint();
    if (cols > kMaxGridCells || rows > kMaxGridCells || cols * rows > kMaxGridCells ||
        (cols == 0) != (rows == 0))
      throw RecordingError("bad grid");
    grid.cols = static_cast<int>(cols);
    grid.rows = static_cast<int>(rows);
    grid.cell_size_m = in.f64();
    grid.origin.x = in.f64();
    grid.origin.y = in.f64();
    grid.visits.assign(cols * rows, 0);
  }
  const std::size_t n = in.count();
  std::size_t index = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint64_t gap = in.varint();
    if ((k > 0 && gap == 0) || gap >= grid.visits.size() || index + gap >= grid.visits.size()) {
      throw RecordingError("bad grid cell index");
    }
    index += static_cast<std::size_t>(gap);
    grid.visits[index] = read_int32(in);
  }
}

}  // namespace sf
