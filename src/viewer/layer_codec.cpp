#include "viewer/layer_codec.h"

#include <algorithm>

namespace sf {
namespace {

constexpr std::uint64_t kMaxGridCells = 100'000'000;

const RecCircle* find_circle(const std::vector<RecCircle>& circles, std::int64_t id) {
  auto it = std::lower_bound(circles.begin(), circles.end(), id,
                             [](const RecCircle& c, std::int64_t v) { return c.id < v; });
  return it != circles.end() && it->id == id ? &*it : nullptr;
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
      ids[k] = in.delta_from(ids[k - 1]);
      if (ids[k] == ids[k - 1]) throw DecodeError("circle ids not ascending");
    }
  }
  return ids;
}

void write_waypoints(ByteWriter& out, const std::vector<RecPoint>& points) {
  out.varint(points.size());
  for (const RecPoint& p : points) {
    write_item(out, p.p);
    out.u8(p.weight);
  }
}

void read_waypoints(ByteReader& in, std::vector<RecPoint>& points) {
  points.resize(in.count());
  for (RecPoint& p : points) {
    read_item(in, p.p);
    p.tag = 0;
    p.weight = in.u8();
  }
}

}  // namespace

CircleDelta diff_circles(const std::vector<RecCircle>& held, const std::vector<RecCircle>& next) {
  CircleDelta delta;
  for (const RecCircle& h : held) {
    if (!find_circle(next, h.id)) delta.removed.push_back(h.id);
  }
  for (const RecCircle& n : next) {
    const RecCircle* h = find_circle(held, n.id);
    if (!h || !(*h == n)) delta.upserts.push_back(n);
  }
  return delta;
}

void apply_circle_delta(std::vector<RecCircle>& held, const CircleDelta& delta) {
  std::erase_if(held, [&](const RecCircle& c) {
    return std::binary_search(delta.removed.begin(), delta.removed.end(), c.id);
  });
  for (const RecCircle& up : delta.upserts) {
    auto it = std::lower_bound(held.begin(), held.end(), up.id,
                               [](const RecCircle& c, std::int64_t v) { return c.id < v; });
    if (it == held.end() || it->id != up.id) {
      held.insert(it, up);
    } else {
      *it = up;
    }
  }
}

void write_circle_delta(ByteWriter& out, const CircleDelta& delta) {
  write_ascending_ids(out, delta.removed);
  out.varint(delta.upserts.size());
  for (const RecCircle& up : delta.upserts) {
    out.zigzag(up.id);
    write_item(out, up.center);
    out.zigzag(up.radius);
    out.zigzag(up.count);
  }
}

CircleDelta read_circle_delta(ByteReader& in) {
  CircleDelta delta;
  delta.removed = read_ascending_ids(in);
  delta.upserts.resize(in.count());
  for (RecCircle& up : delta.upserts) {
    up.id = in.zigzag();
    read_item(in, up.center);
    up.radius = read_int32(in);
    up.count = in.zigzag();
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
                   std::vector<std::int32_t>(next.counts.size(), 0)};
  }
  std::vector<std::size_t> changed;
  for (std::size_t i = 0; i < next.counts.size(); ++i) {
    if (next.counts[i] != held.counts[i]) changed.push_back(i);
  }
  out.varint(changed.size());
  std::size_t previous = 0;
  for (std::size_t i : changed) {
    out.varint(i - previous);
    out.zigzag(next.counts[i]);
    previous = i;
  }
  held.counts = next.counts;
}

void decode_grid(ByteReader& in, RecGrid& grid) {
  if (in.u8() != 0) {
    const std::uint64_t cols = in.varint(), rows = in.varint();
    if (cols > kMaxGridCells || rows > kMaxGridCells || cols * rows > kMaxGridCells ||
        (cols == 0) != (rows == 0))
      throw DecodeError("bad grid");
    grid.cols = static_cast<int>(cols);
    grid.rows = static_cast<int>(rows);
    grid.cell_size_m = in.f64();
    grid.origin.x = in.f64();
    grid.origin.y = in.f64();
    grid.counts.assign(cols * rows, 0);
  }
  const std::size_t n = in.count();
  std::size_t index = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint64_t gap = in.varint();
    if ((k > 0 && gap == 0) || gap >= grid.counts.size() || index + gap >= grid.counts.size()) {
      throw DecodeError("bad grid cell index");
    }
    index += static_cast<std::size_t>(gap);
    grid.counts[index] = read_int32(in);
  }
}

bool encode_layer(LayerKind kind, const RecLayer& next, const RecLayer* previous, RecLayer& held,
                  ByteWriter& out) {
  switch (kind) {
    case LayerKind::kPoints: {
      // A layer identical to the previous input (same order) needs no multiset diff.
      if (previous && previous->points == next.points) return false;
      const PointSetDelta<RecPoint> delta = diff_point_sets(held.points, next.points);
      if (delta.empty()) return false;
      write_delta(out, delta);
      apply_delta(held.points, delta);
      return true;
    }
    case LayerKind::kWaypoints:
      if (held.points == next.points) return false;
      write_waypoints(out, next.points);
      held.points = next.points;
      return true;
    case LayerKind::kCircles: {
      const CircleDelta delta = diff_circles(held.circles, next.circles);
      if (delta.empty()) return false;
      write_circle_delta(out, delta);
      apply_circle_delta(held.circles, delta);
      return true;
    }
    case LayerKind::kHeatmap:
      if (held.grid.same_geometry(next.grid) && held.grid.counts == next.grid.counts) return false;
      encode_grid(next.grid, held.grid, out);
      return true;
  }
  return false;
}

void decode_layer(LayerKind kind, ByteReader& in, RecLayer& layer) {
  switch (kind) {
    case LayerKind::kPoints:
      apply_delta(layer.points, read_delta<RecPoint>(in, layer.points.size()));
      return;
    case LayerKind::kWaypoints:
      read_waypoints(in, layer.points);
      return;
    case LayerKind::kCircles:
      apply_circle_delta(layer.circles, read_circle_delta(in));
      return;
    case LayerKind::kHeatmap:
      decode_grid(in, layer.grid);
      return;
  }
}

}  // namespace sf
