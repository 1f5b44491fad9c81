#pragma once
// Delta coding of unordered point lists (the points of a kPoints layer, e.g. ARPC's):
// a sample stores which held entries disappeared and which values are new, so a layer
// that grows by a few points costs a few bytes. Both sides hold the list in the order
// produced by apply_delta (survivors in held order, then additions).
#include <algorithm>
#include <cstddef>
#include <numeric>
#include <vector>

#include "core/byte_io.h"
#include "viewer/recording.h"

namespace sf {

template <class T>
struct PointSetDelta {
  std::vector<std::size_t> removed;  ///< indices into the held list, ascending
  std::vector<T> added;
  bool empty() const { return removed.empty() && added.empty(); }
};

/// Smallest delta turning the multiset `held` into the multiset `next`.
template <class T>
PointSetDelta<T> diff_point_sets(const std::vector<T>& held, const std::vector<T>& next) {
  std::vector<std::size_t> order(held.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return held[a] < held[b]; });
  std::vector<T> wanted = next;
  std::sort(wanted.begin(), wanted.end());
  PointSetDelta<T> delta;
  std::size_t i = 0, j = 0;
  while (i < order.size() || j < wanted.size()) {
    if (j == wanted.size() || (i < order.size() && held[order[i]] < wanted[j])) {
      delta.removed.push_back(order[i++]);
    } else if (i == order.size() || wanted[j] < held[order[i]]) {
      delta.added.push_back(wanted[j++]);
    } else {
      ++i;
      ++j;
    }
  }
  std::sort(delta.removed.begin(), delta.removed.end());
  return delta;
}

template <class T>
void apply_delta(std::vector<T>& held, const PointSetDelta<T>& delta) {
  std::size_t write = 0, next_removed = 0;
  for (std::size_t read = 0; read < held.size(); ++read) {
    if (next_removed < delta.removed.size() && delta.removed[next_removed] == read) {
      ++next_removed;
      continue;
    }
    held[write++] = held[read];
  }
  held.resize(write);
  held.insert(held.end(), delta.added.begin(), delta.added.end());
}

inline void write_item(ByteWriter& out, const QPoint& p) {
  out.zigzag(p.x);
  out.zigzag(p.y);
}
/// A kPoints layer's point: position and tag (its weight is not recorded).
inline void write_item(ByteWriter& out, const RecPoint& p) {
  write_item(out, p.p);
  out.zigzag(p.tag);
}
std::int32_t read_int32(ByteReader& in);
inline void read_item(ByteReader& in, QPoint& p) {
  p.x = read_int32(in);
  p.y = read_int32(in);
}
inline void read_item(ByteReader& in, RecPoint& p) {
  read_item(in, p.p);
  p.tag = read_int32(in);
  p.weight = 0;
}

template <class T>
void write_delta(ByteWriter& out, const PointSetDelta<T>& delta) {
  out.varint(delta.removed.size());
  std::size_t previous = 0;
  for (std::size_t index : delta.removed) {
    out.varint(index - previous);  // ascending: first absolute, then gaps
    previous = index;
  }
  out.varint(delta.added.size());
  for (const T& item : delta.added) write_item(out, item);
}

/// Reads a delta and checks it against the held list size.
template <class T>
PointSetDelta<T> read_delta(ByteReader& in, std::size_t held_size) {
  PointSetDelta<T> delta;
  delta.removed.resize(in.count());
  std::size_t index = 0;
  for (std::size_t k = 0; k < delta.removed.size(); ++k) {
    const std::uint64_t gap = in.varint();
    if ((k > 0 && gap == 0) || gap >= held_size || index + gap >= held_size) {
      throw DecodeError("bad point-set removal index");
    }
    index += static_cast<std::size_t>(gap);
    delta.removed[k] = index;
  }
  delta.added.resize(in.count());
  for (T& item : delta.added) read_item(in, item);
  return delta;
}

}  // namespace sf
