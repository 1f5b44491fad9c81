// Decoder of swarmforage recordings (format: docs/viewer.md; encoder: recording_codec.cpp).
// sfDecodeRecording(bytes) reads every sample once: robots go into typed arrays (for
// trails and scrubbing), layer state is kept at checkpoints and replayed forward on demand.
"use strict";

class SfReader {
  constructor(bytes, offset) {
    this.b = bytes;
    this.dv = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
    this.o = offset || 0;
  }
  u8() {
    if (this.o >= this.b.length) throw new Error("recording truncated at byte " + this.o);
    return this.b[this.o++];
  }
  varint() {
    let value = 0, mul = 1, byte;
    do {
      byte = this.u8();
      value += (byte & 0x7f) * mul;
      mul *= 128;
    } while (byte & 0x80);
    return value;
  }
  zigzag() {
    const v = this.varint();
    return v % 2 === 0 ? v / 2 : -(v + 1) / 2;
  }
  f64() {
    if (this.o + 8 > this.b.length) throw new Error("recording truncated at byte " + this.o);
    const v = this.dv.getFloat64(this.o, true);
    this.o += 8;
    return v;
  }
  str() {
    const n = this.varint();
    const s = new TextDecoder("utf-8").decode(this.b.subarray(this.o, this.o + n));
    this.o += n;
    return s;
  }
}

const SF_ROBOT_FIELDS = 7;  // x, y, heading_rad, state, flags (1 carrying, 2 target, 4 same target, 8 failed), tx, ty
const SF_CHECKPOINT_EVERY = 32;
// Layer kinds (core/layers.h), by their byte in the header.
const SF_LAYER_KINDS = ["points", "waypoints", "circles", "heatmap"];
const SF_MAX_LAYERS = 32;

function sfReadPoint(r, q) { return [r.zigzag() * q, r.zigzag() * q]; }

function sfReadHeader(r) {
  const magic = String.fromCharCode(r.u8(), r.u8(), r.u8(), r.u8());
  if (magic !== "SFRC") throw new Error("not a swarmforage recording");
  const version = r.u8();
  if (version !== 2) throw new Error("unsupported recording version " + version);
  const scene = { arena_size_m: r.f64(), nest_radius_m: r.f64(), robot_radius_m: r.f64(),
                  ticks_per_second: r.f64(), quantum_m: r.f64() };
  const q = scene.quantum_m;
  scene.sample_every_ticks = r.varint();
  scene.algorithm = r.str();
  scene.state_names = [];
  for (let n = r.varint(); n > 0; n--) scene.state_names.push(r.str());
  scene.layers = [];
  const layerCount = r.varint();
  if (layerCount > SF_MAX_LAYERS) throw new Error("implausible layer count " + layerCount);
  for (let n = layerCount; n > 0; n--) {
    const key = r.str(), label = r.str(), kind = SF_LAYER_KINDS[r.u8()];
    if (!kind) throw new Error("bad layer kind");
    scene.layers.push({ key, label, kind, color: r.str(), edge_color: r.str() });
  }
  scene.resources = [];
  for (let n = r.varint(); n > 0; n--) scene.resources.push(sfReadPoint(r, q));
  scene.robot_count = r.varint();
  const events = [];
  let tick = 0;
  for (let n = r.varint(); n > 0; n--) {
    tick += r.varint();
    const kind = r.u8() === 0 ? "pickup" : "delivery";
    const robot = r.zigzag(), resource = r.zigzag();
    const [x, y] = sfReadPoint(r, q);
    events.push({ tick, kind, robot, resource, x, y });
  }
  return { scene, events, sampleCount: r.varint() };
}

// Point-set delta: removal indices (ascending gaps) into `held`, then added items.
function sfApplyPointDelta(r, held, q) {
  const removed = new Set();
  let index = 0;
  for (let n = r.varint(), k = 0; k < n; k++) {
    index += r.varint();
    if (index >= held.length) throw new Error("bad point-set removal index");
    removed.add(index);
  }
  const out = removed.size ? held.filter((_, i) => !removed.has(i)) : held.slice();
  for (let n = r.varint(); n > 0; n--) {
    const p = sfReadPoint(r, q);
    p.push(r.zigzag());
    out.push(p);
  }
  return out;
}

function sfApplyCircleDelta(r, circles, q) {
  const removed = new Set();
  let id = 0;
  for (let n = r.varint(), k = 0; k < n; k++) {
    id = k === 0 ? r.zigzag() : id + r.varint();
    removed.add(id);
  }
  const byId = new Map();
  for (const c of circles) if (!removed.has(c.id)) byId.set(c.id, c);
  for (let n = r.varint(); n > 0; n--) {
    const cid = r.zigzag();
    const [cx, cy] = sfReadPoint(r, q);
    const radius = r.zigzag() * q, count = r.zigzag();
    byId.set(cid, { id: cid, cx, cy, radius, count });
  }
  return Array.from(byId.values()).sort((a, b) => a.id - b.id);
}

function sfApplyGrid(r, grid) {
  let g = grid;
  if (r.u8() !== 0) {
    const cols = r.varint(), rows = r.varint();
    g = { cols, rows, cell: r.f64(), ox: r.f64(), oy: r.f64(), counts: new Int32Array(cols * rows) };
  } else {
    g = Object.assign({}, grid, { counts: grid.counts.slice() });
  }
  let index = 0;
  for (let n = r.varint(), k = 0; k < n; k++) {
    index += r.varint();
    if (index >= g.counts.length) throw new Error("bad grid cell index");
    g.counts[index] = r.zigzag();
  }
  return g;
}

function sfEmptyLayer(kind) {
  if (kind === "heatmap") return { cols: 0, rows: 0, cell: 0, ox: 0, oy: 0, counts: new Int32Array(0) };
  return [];
}

// Layer contents, index = scene.layers: points [[x, y, tag]], waypoints [[x, y, weight]],
// circles [{id, cx, cy, radius, count}], heatmap {cols, rows, cell, ox, oy, counts}.
function sfEmptyLayers(scene) { return scene.layers.map((l) => sfEmptyLayer(l.kind)); }

function sfReadLayer(r, q, kind, held) {
  if (kind === "points") return sfApplyPointDelta(r, held, q);
  if (kind === "circles") return sfApplyCircleDelta(r, held, q);
  if (kind === "heatmap") return sfApplyGrid(r, held);
  const out = [];
  for (let n = r.varint(); n > 0; n--) {
    const p = sfReadPoint(r, q);
    p.push(r.u8() / 255);
    out.push(p);
  }
  return out;
}

// Reads one sample's tick delta and robots (into `robots` at `base` when given; flag 4 =
// target as at `prevBase`), then returns the layer state after applying its layer deltas.
function sfReadSample(r, q, scene, layers, robots, base, prevBase) {
  const dtick = r.varint();
  const count = r.varint();
  for (let k = 0; k < count; k++) {
    const x = r.zigzag() * q, y = r.zigzag() * q;
    const heading = r.u8() * (2 * Math.PI / 256), state = r.u8(), flags = r.u8();
    let tx = 0, ty = 0;
    if (flags & 4) {
      if (robots && prevBase >= 0) {
        tx = robots[prevBase + k * SF_ROBOT_FIELDS + 5];
        ty = robots[prevBase + k * SF_ROBOT_FIELDS + 6];
      }
    } else if (flags & 2) {
      tx = r.zigzag() * q;
      ty = r.zigzag() * q;
    }
    if (robots) robots.set([x, y, heading, state, flags, tx, ty], base + k * SF_ROBOT_FIELDS);
  }
  const mask = r.varint();
  if (mask >= 2 ** scene.layers.length) throw new Error("sample changes a layer the scene does not have");
  const next = layers.slice();
  scene.layers.forEach((l, k) => {
    if (Math.floor(mask / 2 ** k) % 2 === 1) next[k] = sfReadLayer(r, q, l.kind, layers[k]);
  });
  return { dtick, count, layers: next };
}

function sfDecodeRecording(bytes) {
  const r = new SfReader(bytes, 0);
  const { scene, events, sampleCount } = sfReadHeader(r);
  const q = scene.quantum_m, stride = scene.robot_count * SF_ROBOT_FIELDS;
  const ticks = new Float64Array(sampleCount);
  const counts = new Uint32Array(sampleCount);
  const robots = new Float32Array(sampleCount * stride);
  const checkpoints = [];
  let layers = sfEmptyLayers(scene), tick = 0;
  for (let i = 0; i < sampleCount; i++) {
    const s = sfReadSample(r, q, scene, layers, robots, i * stride, (i - 1) * stride);
    tick += s.dtick;
    ticks[i] = tick;
    counts[i] = s.count;
    layers = s.layers;
    if (i % SF_CHECKPOINT_EVERY === 0) checkpoints.push({ index: i, offset: r.o, layers });
  }
  if (r.o !== bytes.length) throw new Error(`recording has ${bytes.length - r.o} unexpected trailing bytes`);
  let cache = null;  // last layersAt() result: forward playback decodes one sample per step
  function layersAt(i) {
    if (sampleCount === 0) return sfEmptyLayers(scene);
    i = Math.max(0, Math.min(sampleCount - 1, i));
    if (!cache || cache.index > i || Math.floor(i / SF_CHECKPOINT_EVERY) > Math.floor(cache.index / SF_CHECKPOINT_EVERY)) {
      const c = checkpoints[Math.floor(i / SF_CHECKPOINT_EVERY)];
      cache = { index: c.index, offset: c.offset, layers: c.layers };
    }
    const rr = new SfReader(bytes, cache.offset);
    while (cache.index < i) {
      cache.layers = sfReadSample(rr, q, scene, cache.layers, null, 0, -1).layers;
      cache.index++;
    }
    cache.offset = rr.o;
    return cache.layers;
  }
  return { scene, events, sampleCount, ticks, counts, robots, stride, layersAt };
}

function sfBase64ToBytes(text) {
  const bin = atob(text.replace(/\s+/g, ""));
  const bytes = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; i++) bytes[i] = bin.charCodeAt(i);
  return bytes;
}
