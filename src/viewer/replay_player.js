// The replay page's controller: playback clock, timeline, counters, chart, layer toggles,
// robot selection. Drawing is in replay_draw.js, decoding in replay_decoder.js.
// Test hooks: window.sfViewer (state(), play(), pause(), seek(s), setLayer(key, on), ...).
"use strict";

function sfShowError(e) {
  const meta = document.getElementById("meta");
  if (meta) meta.textContent = `cannot show this replay: ${e.message || e}`;
  throw e;
}

(function () {
  const style = JSON.parse(document.getElementById("sf-style").textContent);
  let rec;
  try {
    rec = sfDecodeRecording(sfBase64ToBytes(document.getElementById("sf-data").textContent));
  } catch (e) {
    sfShowError(e);
  }
  const scene = rec.scene, tps = scene.ticks_per_second;
  const $ = (id) => document.getElementById(id);
  const canvas = $("view"), ctx = canvas.getContext("2d");
  const endTick = rec.sampleCount ? rec.ticks[rec.sampleCount - 1] : 0;
  const total = scene.resources.length;
  const trailSamples = Math.max(1, Math.round(style.sizes.trail_s * tps / Math.max(1, scene.sample_every_ticks)));
  const view = { tick: 0, playing: false, speed: 8, selected: -1, show: {}, lastNow: null };
  // Toggles in drawing order: the viewer's layers with the recording's between them.
  const builtin = (key) => style.layers.find((l) => l.key === key);
  const swatchOf = (l) => (l.swatch ? style.colors[l.swatch] : style.states[0]);
  const ownLayer = (l) => ({ key: l.key, label: l.label, color: l.edge_color || l.color });
  const toggles = [builtin("arena"),
    ...scene.layers.filter((l) => l.kind === "heatmap").map(ownLayer),
    builtin("trails"), builtin("resources"),
    ...scene.layers.filter((l) => l.kind !== "heatmap").map(ownLayer),
    builtin("robots"), builtin("target")];
  for (const l of toggles) view.show[l.key] = true;

  const deliveries = rec.events.filter((e) => e.kind === "delivery").map((e) => e.tick);
  const pickups = rec.events.filter((e) => e.kind === "pickup").map((e) => e.tick);

  // Number of entries <= x in an ascending array.
  function countUpTo(sorted, x) {
    let lo = 0, hi = sorted.length;
    while (lo < hi) { const mid = (lo + hi) >> 1; if (sorted[mid] <= x) lo = mid + 1; else hi = mid; }
    return lo;
  }

  function sampleIndexAt(tick) { return Math.max(0, countUpTo(rec.ticks, tick) - 1); }

  function robotsAt(i) {
    const out = [], base = i * rec.stride, R = rec.robots;
    for (let k = 0; k < rec.counts[i]; k++) {
      const o = base + k * SF_ROBOT_FIELDS;
      out.push({ x: R[o], y: R[o + 1], heading: R[o + 2], state: R[o + 3], flags: R[o + 4],
                 tx: R[o + 5], ty: R[o + 6] });
    }
    return out;
  }

  function trailsAt(i) {
    const trails = [];
    for (let k = 0; k < rec.counts[i]; k++) {
      const t = [];
      for (let j = Math.max(0, i - trailSamples); j <= i; j++) {
        if (k >= rec.counts[j]) continue;
        const o = j * rec.stride + k * SF_ROBOT_FIELDS;
        t.push([rec.robots[o], rec.robots[o + 1]]);
      }
      trails.push(t);
    }
    return trails;
  }

  function statusAt(tick) {
    const status = new Uint8Array(total);
    for (const e of rec.events) {
      if (e.tick > tick) break;
      if (e.resource >= 0 && e.resource < total) status[e.resource] = e.kind === "pickup" ? 1 : 2;
    }
    return status;
  }

  function currentFrame() {
    const i = sampleIndexAt(view.tick);
    const tick = rec.sampleCount ? rec.ticks[i] : 0;
    return { scene, layers: rec.layersAt(i), robots: rec.sampleCount ? robotsAt(i) : [],
             trails: rec.sampleCount ? trailsAt(i) : [], status: statusAt(tick), tick,
             delivered: countUpTo(deliveries, tick), total, selected: view.selected, show: view.show,
             index: i };
  }

  function clock(tick) {
    const s = tick / tps, m = Math.floor(s / 60);
    return `${m}:${(s - 60 * m).toFixed(1).padStart(4, "0")}`;
  }

  let lastFrame = null;
  function render() {
    const f = currentFrame();
    lastFrame = f;
    sfDrawScene(ctx, canvas.width, f, style);
    $("time").textContent = `${clock(f.tick)}  (${(f.tick / tps).toFixed(1)} s)`;
    $("delivered").textContent = `${f.delivered}/${total}`;
    $("picked").textContent = `${countUpTo(pickups, f.tick)}`;
    $("timeline").value = String(Math.round(view.tick));
    $("play").textContent = view.playing ? "Pause" : "Play";
    drawChart(f.tick);
    describeSelection(f);
  }

  const chart = $("chart"), cctx = chart.getContext("2d");
  function drawChart(tick) {
    const W = chart.width, H = chart.height, pad = 4, span = Math.max(1, endTick);
    const px = (t) => pad + (W - 2 * pad) * t / span, py = (n) => H - pad - (H - 2 * pad) * n / Math.max(1, total);
    cctx.fillStyle = "#ffffff";
    cctx.fillRect(0, 0, W, H);
    cctx.strokeStyle = "#dddddd";
    cctx.strokeRect(pad, pad, W - 2 * pad, H - 2 * pad);
    const line = (ticks, color) => {
      cctx.strokeStyle = color;
      cctx.beginPath();
      cctx.moveTo(px(0), py(0));
      ticks.forEach((t, n) => { cctx.lineTo(px(t), py(n)); cctx.lineTo(px(t), py(n + 1)); });
      cctx.lineTo(px(endTick), py(ticks.length));
      cctx.stroke();
    };
    cctx.lineWidth = 1;
    line(pickups, "#bbbbbb");
    cctx.lineWidth = 1.5;
    line(deliveries, "#1e1e1e");
    cctx.strokeStyle = style.colors.target;
    cctx.beginPath();
    cctx.moveTo(px(tick), pad);
    cctx.lineTo(px(tick), H - pad);
    cctx.stroke();
  }

  function describeSelection(f) {
    const b = f.robots[view.selected];
    if (!b) { $("selection").textContent = "click a robot"; return; }
    const name = scene.state_names[b.state] || `state ${b.state}`;
    const target = b.flags & 2 ? `target (${b.tx.toFixed(2)}, ${b.ty.toFixed(2)}) m` : "no target";
    $("selection").textContent = `robot ${view.selected}: ${name}${b.flags & 1 ? ", carrying" : ""}${b.flags & 8 ? ", failed" : ""}; ` +
      `at (${b.x.toFixed(2)}, ${b.y.toFixed(2)}) m; ${target}`;
  }

  function seekTick(tick) {
    view.tick = Math.max(0, Math.min(endTick, tick));
    render();
  }

  function setPlaying(on) {
    view.playing = on && view.tick < endTick;
    view.lastNow = null;
    render();
  }

  function frameLoop(now) {
    if (view.playing) {
      if (view.lastNow !== null) {
        view.tick = Math.min(endTick, view.tick + (now - view.lastNow) / 1000 * tps * view.speed);
        if (view.tick >= endTick) view.playing = false;
        render();
      }
      view.lastNow = now;
    }
    requestAnimationFrame(frameLoop);
  }

  function buildControls() {
    $("meta").textContent = `${scene.algorithm.toUpperCase()} \u00b7 ${scene.robot_count} robots \u00b7 ` +
      `${total} resources \u00b7 ${scene.arena_size_m} m arena \u00b7 sampled every ` +
      `${scene.sample_every_ticks / tps} s`;
    $("end").textContent = `/ ${clock(endTick)}`;
    const timeline = $("timeline");
    timeline.max = String(endTick);
    timeline.addEventListener("input", () => seekTick(Number(timeline.value)));
    $("play").addEventListener("click", () => setPlaying(!view.playing));
    $("speed").addEventListener("change", (e) => { view.speed = Number(e.target.value); });
    buildLayerToggles();
    buildLegend();
    canvas.addEventListener("click", (e) => selectAt(e));
    document.addEventListener("keydown", (e) => {
      if (e.code === "Space" && e.target.tagName !== "BUTTON") { e.preventDefault(); setPlaying(!view.playing); }
    });
  }

  function buildLayerToggles() {
    for (const l of toggles) {
      const label = document.createElement("label");
      label.className = "layer";
      const box = document.createElement("input");
      box.type = "checkbox";
      box.checked = view.show[l.key];
      box.id = `layer-${l.key}`;
      box.addEventListener("change", () => { view.show[l.key] = box.checked; render(); });
      const dot = document.createElement("span");
      dot.className = "swatch";
      dot.style.background = l.color || swatchOf(l);
      label.append(box, dot, document.createTextNode(l.label));
      $("layers").append(label);
    }
  }

  function buildLegend() {
    scene.state_names.forEach((name, k) => {
      const row = document.createElement("div");
      const dot = document.createElement("span");
      dot.className = "swatch";
      dot.style.background = sfStateColor(style, k);
      row.append(dot, document.createTextNode(name));
      $("legend").append(row);
    });
  }

  function selectAt(e) {
    const rect = canvas.getBoundingClientRect();
    const x = (e.clientX - rect.left) * canvas.width / rect.width;
    const y = (e.clientY - rect.top) * canvas.height / rect.height;
    const v = sfMakeView(scene, canvas.width);
    const reach = Math.max(10, 2 * scene.robot_radius_m * v.scale);
    let best = -1, bestD = reach;
    (lastFrame ? lastFrame.robots : []).forEach((b, k) => {
      const d = Math.hypot(v.sx(b.x) - x, v.sy(b.y) - y);
      if (d <= bestD) { bestD = d; best = k; }
    });
    view.selected = best;
    render();
  }

  function fitCanvas() {
    const size = Math.max(320, Math.min(window.innerHeight - 24, window.innerWidth - 330, 1100));
    canvas.style.width = canvas.style.height = `${size}px`;
    const px = Math.round(size * (window.devicePixelRatio || 1));
    if (canvas.width !== px) { canvas.width = canvas.height = px; render(); }
  }

  buildControls();
  window.addEventListener("resize", fitCanvas);
  fitCanvas();
  render();
  requestAnimationFrame(frameLoop);

  window.sfViewer = {
    ready: true,
    state: () => ({ time_s: (lastFrame ? lastFrame.tick : 0) / tps, end_s: endTick / tps,
                    sample: lastFrame ? lastFrame.index : 0, samples: rec.sampleCount,
                    delivered: lastFrame ? lastFrame.delivered : 0, total, playing: view.playing,
                    speed: view.speed, selected: view.selected, show: Object.assign({}, view.show),
                    // entries per algorithm layer (points, circles or grid cells), by key
                    layers: Object.fromEntries(scene.layers.map((l, k) => [l.key,
                      lastFrame ? (l.kind === "heatmap" ? lastFrame.layers[k].counts.length : lastFrame.layers[k].length) : 0])) }),
    play: () => setPlaying(true),
    pause: () => setPlaying(false),
    seek: (time_s) => seekTick(time_s * tps),
    setSpeed: (x) => { view.speed = x; },
    setLayer: (key, on) => { view.show[key] = on; $(`layer-${key}`).checked = on; render(); },
    select: (robot) => { view.selected = robot; render(); },
    // Layer state at sample i as JSON (checks that seeking and playing decode alike).
    touch: (i) => { rec.layersAt(i); },
    layerSummary: (i) => JSON.stringify(rec.layersAt(i), (k, v) => (v instanceof Int32Array ? Array.from(v) : v)),
    robotPixel: (robot) => {
      const b = lastFrame && lastFrame.robots[robot], v = sfMakeView(scene, canvas.width);
      return b ? { x: v.sx(b.x) * canvas.clientWidth / canvas.width, y: v.sy(b.y) * canvas.clientHeight / canvas.height } : null;
    },
  };
})();
