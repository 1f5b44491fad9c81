// The arena picture on a 2-D canvas. Mirrors frame_renderer.cpp (cairo) step by step:
// same layer order, colours and sizes (both read viewer/style.h, this file via JSON; an
// algorithm's layers bring their colours in the recording's header).
"use strict";

function sfMakeView(scene, sizePx) {
  const L = scene.arena_size_m, margin = Math.round(sizePx * 0.02);
  const scale = (sizePx - 2 * margin) / L;
  return { size: sizePx, margin, scale,
           sx: (x) => margin + (x + L / 2) * scale, sy: (y) => margin + (L / 2 - y) * scale };
}

function sfRgba(hex, alpha) {
  const v = parseInt(hex.slice(1), 16);
  return `rgba(${(v >> 16) & 255},${(v >> 8) & 255},${v & 255},${alpha})`;
}

function sfDot(ctx, v, x, y, r) {
  ctx.beginPath();
  ctx.arc(v.sx(x), v.sy(y), r, 0, 2 * Math.PI);
}

// "2.75 min": minutes with up to two decimals, as in the paper's Fig. 2 captions.
function sfMinutesLabel(time_s) {
  return (time_s / 60).toFixed(2).replace(/\.?0+$/, "") + " min";
}

// Longest 1/2/5 x 10^k length not above a fifth of the arena.
function sfScaleBarLength(arena_m) {
  let best = 0;
  for (let k = -3; k <= 6; k++) {
    for (const m of [1, 2, 5]) {
      const len = m * Math.pow(10, k);
      if (len <= arena_m / 5 + 1e-12) best = len;
    }
  }
  return best;
}

function sfDrawFloor(ctx, v, f, st) {
  const C = st.colors, half = f.scene.arena_size_m / 2;
  ctx.fillStyle = C.backdrop;
  ctx.fillRect(0, 0, v.size, v.size);
  if (!f.show.arena) return;
  ctx.fillStyle = C.floor;
  ctx.fillRect(v.sx(-half), v.sy(half), 2 * half * v.scale, 2 * half * v.scale);
}

function sfDrawHeatmap(ctx, v, spec, g, st) {
  if (g.cols === 0) return;
  let max = 0;
  for (const n of g.counts) max = Math.max(max, n);
  if (max <= 0) return;
  for (let r = 0; r < g.rows; r++) {
    for (let c = 0; c < g.cols; c++) {
      const n = g.counts[r * g.cols + c];
      if (n <= 0) continue;
      ctx.fillStyle = sfRgba(spec.color, st.sizes.heat_max_alpha * n / max);
      const x = g.ox + c * g.cell, y = g.oy + (r + 1) * g.cell;
      ctx.fillRect(v.sx(x), v.sy(y), g.cell * v.scale, g.cell * v.scale);
    }
  }
}

function sfDrawArena(ctx, v, f, st) {
  if (!f.show.arena) return;
  const C = st.colors, half = f.scene.arena_size_m / 2;
  ctx.strokeStyle = C.arena_edge;
  ctx.lineWidth = 1.5;
  ctx.strokeRect(v.sx(-half), v.sy(half), 2 * half * v.scale, 2 * half * v.scale);
  sfDot(ctx, v, 0, 0, f.scene.nest_radius_m * v.scale);
  ctx.fillStyle = C.nest_fill;
  ctx.fill();
  ctx.strokeStyle = C.nest_edge;
  ctx.lineWidth = 1;
  ctx.stroke();
}

function sfStateColor(st, state) { return st.states[state % st.states.length]; }

function sfDrawTrails(ctx, v, f, st) {
  if (!f.show.trails) return;
  ctx.lineWidth = 1.2;
  ctx.lineJoin = "round";
  f.trails.forEach((trail, k) => {
    if (trail.length < 2 || !f.robots[k]) return;
    ctx.strokeStyle = sfRgba(sfStateColor(st, f.robots[k].state), st.sizes.trail_alpha);
    ctx.beginPath();
    trail.forEach(([x, y], i) => (i === 0 ? ctx.moveTo(v.sx(x), v.sy(y)) : ctx.lineTo(v.sx(x), v.sy(y))));
    ctx.stroke();
  });
}

function sfDrawResources(ctx, v, f, st) {
  if (!f.show.resources) return;
  const r = Math.max(st.sizes.resource_radius_m * v.scale, st.sizes.min_point_px);
  f.scene.resources.forEach(([x, y], i) => {
    if (f.status[i] === 1) return;  // carried: shown as the robot's mark
    sfDot(ctx, v, x, y, r);
    if (f.status[i] === 2) {
      ctx.strokeStyle = st.colors.collected;
      ctx.lineWidth = 1;
      ctx.stroke();
    } else {
      ctx.fillStyle = st.colors.resource;
      ctx.fill();
    }
  });
}

function sfDrawWaypoints(ctx, v, spec, points, st) {
  const r = Math.max(1.5 * st.sizes.point_radius_m * v.scale, st.sizes.min_point_px + 1);
  for (const [x, y, w] of points) {
    const alpha = Math.max(st.sizes.min_waypoint_alpha, w);
    ctx.strokeStyle = sfRgba(spec.color, 0.5 * alpha);
    ctx.lineWidth = 1;
    ctx.beginPath();
    ctx.moveTo(v.sx(0), v.sy(0));
    ctx.lineTo(v.sx(x), v.sy(y));
    ctx.stroke();
    sfDot(ctx, v, x, y, r);
    ctx.fillStyle = sfRgba(spec.color, alpha);
    ctx.fill();
  }
}

function sfDrawCircles(ctx, v, spec, circles, st) {
  const C = spec.color, font = Math.max(10, Math.round(v.size * 0.018));
  ctx.font = `${font}px sans-serif`;
  for (const c of circles) {
    sfDot(ctx, v, c.cx, c.cy, Math.max(c.radius * v.scale, 1));
    ctx.fillStyle = sfRgba(C, st.sizes.circle_fill_alpha);
    ctx.fill();
    ctx.strokeStyle = C;
    ctx.lineWidth = 1.5;
    ctx.stroke();
    const px = v.sx(c.cx), py = v.sy(c.cy), arm = 4;
    ctx.beginPath();
    ctx.moveTo(px - arm, py); ctx.lineTo(px + arm, py);
    ctx.moveTo(px, py - arm); ctx.lineTo(px, py + arm);
    ctx.stroke();
    ctx.fillStyle = C;
    ctx.fillText(String(c.count), px + arm + 2, py - arm - 2);
  }
}

function sfDrawPoints(ctx, v, spec, points, st) {
  const r = Math.max(st.sizes.point_radius_m * v.scale, st.sizes.min_point_px);
  ctx.fillStyle = spec.color;
  ctx.strokeStyle = spec.edge_color;
  ctx.lineWidth = 0.8;
  for (const p of points) {
    sfDot(ctx, v, p[0], p[1], r);
    ctx.fill();
    if (spec.edge_color) ctx.stroke();
  }
}

// The algorithm's layers: heat maps (under = true, over the floor) or the others (over the
// resources), each in the order the algorithm lists them.
function sfDrawLayers(ctx, v, f, st, under) {
  f.scene.layers.forEach((spec, k) => {
    if ((spec.kind === "heatmap") !== under || f.show[spec.key] === false) return;
    const layer = f.layers[k];
    if (spec.kind === "heatmap") sfDrawHeatmap(ctx, v, spec, layer, st);
    else if (spec.kind === "waypoints") sfDrawWaypoints(ctx, v, spec, layer, st);
    else if (spec.kind === "circles") sfDrawCircles(ctx, v, spec, layer, st);
    else sfDrawPoints(ctx, v, spec, layer, st);
  });
}

function sfDrawRobots(ctx, v, f, st) {
  if (!f.show.robots) return;
  const r = Math.max(f.scene.robot_radius_m * v.scale, st.sizes.min_robot_px);
  f.robots.forEach((b, k) => {
    sfDot(ctx, v, b.x, b.y, r);
    ctx.fillStyle = sfStateColor(st, b.state);
    ctx.fill();
    ctx.strokeStyle = k === f.selected ? "#000000" : "rgba(0,0,0,0.6)";
    ctx.lineWidth = k === f.selected ? 2.5 : 0.8;
    ctx.stroke();
    const px = v.sx(b.x), py = v.sy(b.y);
    ctx.strokeStyle = "#ffffff";
    ctx.lineWidth = Math.max(1, r * 0.25);
    ctx.beginPath();
    ctx.moveTo(px, py);
    ctx.lineTo(px + r * Math.cos(b.heading), py - r * Math.sin(b.heading));
    ctx.stroke();
    if (b.flags & 1) {
      sfDot(ctx, v, b.x, b.y, r * 0.42);
      ctx.fillStyle = st.colors.carry;
      ctx.fill();
    }
    if (b.flags & 8) {  // failed: a cross over the body (docs/failures.md)
      ctx.strokeStyle = "#000000";
      ctx.lineWidth = Math.max(1, r * 0.3);
      ctx.beginPath();
      ctx.moveTo(px - r, py - r);
      ctx.lineTo(px + r, py + r);
      ctx.moveTo(px + r, py - r);
      ctx.lineTo(px - r, py + r);
      ctx.stroke();
    }
  });
}

function sfDrawTarget(ctx, v, f, st) {
  const b = f.robots[f.selected];
  if (!f.show.target || !b || !(b.flags & 2)) return;
  const tx = v.sx(b.tx), ty = v.sy(b.ty), arm = 5;
  ctx.strokeStyle = st.colors.target;
  ctx.lineWidth = 1.5;
  ctx.setLineDash([5, 4]);
  ctx.beginPath();
  ctx.moveTo(v.sx(b.x), v.sy(b.y));
  ctx.lineTo(tx, ty);
  ctx.stroke();
  ctx.setLineDash([]);
  ctx.beginPath();
  ctx.moveTo(tx - arm, ty - arm); ctx.lineTo(tx + arm, ty + arm);
  ctx.moveTo(tx - arm, ty + arm); ctx.lineTo(tx + arm, ty - arm);
  ctx.stroke();
}

function sfDrawLabels(ctx, v, f, st) {
  const font = Math.max(11, Math.round(v.size * 0.022)), pad = Math.round(font * 0.4);
  const text = `t = ${sfMinutesLabel(f.tick / f.scene.ticks_per_second)}  \u00b7  ${f.delivered}/${f.total} delivered`;
  ctx.font = `${font}px sans-serif`;
  const x = v.margin + pad, y = v.margin + pad;
  ctx.fillStyle = "rgba(255,255,255,0.8)";
  ctx.fillRect(x, y, ctx.measureText(text).width + 2 * pad, font + 2 * pad);
  ctx.fillStyle = st.colors.text;
  ctx.fillText(text, x + pad, y + pad + font * 0.85);
  const len = sfScaleBarLength(f.scene.arena_size_m), barPx = len * v.scale;
  const bx = v.margin + 2 * pad, by = v.size - v.margin - 2 * pad;
  ctx.fillRect(bx, by - 3, barPx, 3);
  const label = `${len} m`;
  ctx.fillText(label, bx + (barPx - ctx.measureText(label).width) / 2, by - 3 - pad);
}

// frame: { scene, layers, robots[{x,y,heading,state,flags,tx,ty}], trails[[[x,y]...]],
//          status (per resource 0/1/2), tick, delivered, total, selected, show{key:bool} }
function sfDrawScene(ctx, sizePx, f, st) {
  const v = sfMakeView(f.scene, sizePx);
  sfDrawFloor(ctx, v, f, st);
  sfDrawLayers(ctx, v, f, st, true);
  sfDrawArena(ctx, v, f, st);
  sfDrawTrails(ctx, v, f, st);
  sfDrawResources(ctx, v, f, st);
  sfDrawLayers(ctx, v, f, st, false);
  sfDrawRobots(ctx, v, f, st);
  sfDrawTarget(ctx, v, f, st);
  sfDrawLabels(ctx, v, f, st);
  return v;
}
