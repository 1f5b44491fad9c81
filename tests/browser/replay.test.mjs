// Browser test of a swarmforage replay page in real headless Chromium (Debian's
// /usr/bin/chromium driven by playwright-core). Run by tests/cli/viewer_browser.sh:
//   node tests/browser/replay.test.mjs PAGE.html [--all-delivered] [--screenshots DIR --at 60,120]
// Checks: loads without console errors or network requests; Play advances the time counter;
// toggling a layer changes the canvas pixels; scrubbing to the end shows every resource
// delivered; clicking a robot selects it. Exit status 0 = pass.
import { mkdirSync } from "node:fs";
import { join, resolve } from "node:path";
import { pathToFileURL } from "node:url";
import { check, inChromium, watch } from "./harness.mjs";

function parseArgs(argv) {
  const opts = { page: null, allDelivered: false, screenshots: null, at: [] };
  for (let i = 0; i < argv.length; i++) {
    if (argv[i] === "--all-delivered") opts.allDelivered = true;
    else if (argv[i] === "--screenshots") opts.screenshots = argv[++i];
    else if (argv[i] === "--at") opts.at = argv[++i].split(",").map(Number);
    else opts.page = argv[i];
  }
  if (!opts.page) throw new Error("usage: replay.test.mjs PAGE.html [--all-delivered] [--screenshots DIR --at s,s]");
  return opts;
}

const canvasPixels = (page) => page.evaluate(() => document.getElementById("view").toDataURL("image/png"));
const viewerState = (page) => page.evaluate(() => window.sfViewer.state());

async function testPlay(page) {
  const before = await page.textContent("#time");
  const t0 = (await viewerState(page)).time_s;
  await page.click("#play");
  await page.waitForTimeout(1500);
  await page.click("#play");
  const s = await viewerState(page);
  check(s.time_s > t0 && !s.playing, `play advances time (${t0} s -> ${s.time_s.toFixed(1)} s, then paused)`);
  check((await page.textContent("#time")) !== before, "time counter text changes while playing");
}

async function testLayerToggle(page) {
  const s = await viewerState(page);
  await page.evaluate((t) => window.sfViewer.seek(t), s.end_s / 2);
  for (const key of ["robots", "resources", "clusters", "repulsive"]) {
    const builtin = key === "robots" || key === "resources";
    if (!builtin && !(await viewerState(page)).layers[key]) continue;  // absent or empty now
    const on = await canvasPixels(page);
    await page.click(`#layer-${key}`);
    const off = await canvasPixels(page);
    await page.click(`#layer-${key}`);
    const back = await canvasPixels(page);
    check(on !== off, `toggling layer '${key}' changes the canvas`);
    check(on === back, `toggling '${key}' back restores the canvas`);
  }
}

// Random access (checkpoint + replay) and sequential decoding must give the same layers.
async function testSeekConsistency(page) {
  const n = (await viewerState(page)).samples;
  const picks = [n - 1, 0, Math.floor(n / 2), Math.floor(n / 3) + 5, 1].map((i) => Math.min(n - 1, i));
  const jumping = [];
  for (const i of picks) jumping.push(await page.evaluate((k) => window.sfViewer.layerSummary(k), i));
  const walking = await page.evaluate((wanted) => {
    const out = {};
    for (let i = 0; i < window.sfViewer.state().samples; i++) {
      if (wanted.includes(i)) out[i] = window.sfViewer.layerSummary(i);
      else window.sfViewer.touch(i);
    }
    return out;
  }, picks);
  const same = picks.every((i, j) => walking[i] === jumping[j]);
  check(same, `seeking and sequential decoding give the same layer state (samples ${picks.join(", ")})`);
}

async function testScrubToEnd(page, allDelivered) {
  await page.focus("#timeline");
  await page.keyboard.press("End");
  const s = await viewerState(page);
  check(Math.abs(s.time_s - s.end_s) < 1e-6, `End on the timeline scrubs to the end (${s.time_s} s of ${s.end_s} s)`);
  const text = await page.textContent("#delivered");
  console.log(`     delivered counter at the end: ${text}`);
  if (allDelivered) {
    check(s.delivered === s.total && text === `${s.total}/${s.total}`, `all ${s.total} resources delivered at the end`);
  }
  await page.keyboard.press("Home");
  check((await viewerState(page)).time_s === 0, "Home scrubs back to the start");
}

async function testSelect(page) {
  await page.evaluate((t) => window.sfViewer.seek(t), (await viewerState(page)).end_s / 3);
  const p = await page.evaluate(() => window.sfViewer.robotPixel(0));
  const box = await page.locator("#view").boundingBox();
  await page.mouse.click(box.x + p.x, box.y + p.y);
  const s = await viewerState(page);
  check(s.selected === 0, "clicking a robot selects it");
  check((await page.textContent("#selection")).startsWith("robot 0"), "selection panel describes the robot");
}

async function screenshots(page, dir, times) {
  mkdirSync(dir, { recursive: true });
  for (const t of times) {
    await page.evaluate((x) => window.sfViewer.seek(x), t);
    const file = join(dir, `replay_${String(t).padStart(5, "0")}s.png`);
    await page.screenshot({ path: file, fullPage: true });
    console.log(`     screenshot ${file}`);
  }
}

async function main() {
  const opts = parseArgs(process.argv.slice(2));
  await inChromium({ width: 1200, height: 800 }, async (context) => {
    const page = await context.newPage();
    const { errors, requests } = watch(page);
    await page.goto(pathToFileURL(resolve(opts.page)).href);
    try {
      await page.waitForFunction(() => window.sfViewer && window.sfViewer.ready, null, { timeout: 30000 });
    } catch (e) {
      throw new Error(`the player did not start: ${errors.join(" | ") || e.message}`);
    }
    const s = await viewerState(page);
    console.log(`     loaded: ${s.samples} samples, ${s.end_s} s, ${s.total} resources`);
    check(errors.length === 0, `no console errors${errors.length ? ": " + errors.join(" | ") : ""}`);
    check(requests.length === 0, `no network requests${requests.length ? ": " + requests.join(" ") : ""}`);
    check(s.samples > 1, "the recording has samples");
    await testPlay(page);
    await testLayerToggle(page);
    await testSeekConsistency(page);
    await testScrubToEnd(page, opts.allDelivered);
    await testSelect(page);
    if (opts.screenshots) await screenshots(page, opts.screenshots, opts.at);
    check(errors.length === 0, `still no console errors${errors.length ? ": " + errors.join(" | ") : ""}`);
  }, "all browser checks passed");
}

main().catch((e) => { console.error(e); process.exit(1); });
