// Browser test of a swarmforage report.html in real headless Chromium (Debian's
// /usr/bin/chromium driven by playwright-core). Run by tests/cli/report_browser.sh:
//   node tests/browser/report.test.mjs REPORT.html [--claims] [--screenshot FILE]
// Checks, in a 1400 x 900 window: no console errors or network requests; no horizontal
// overflow (the page is no wider than the window and no element sticks out past its right
// edge; wide tables scroll inside their own box); every figure image loaded and fits; the
// results come before the sweep metadata; with --claims, the claims table is the first
// section. Exit status 0 = pass.
import { resolve } from "node:path";
import { pathToFileURL } from "node:url";
import { check, inChromium, watch } from "./harness.mjs";

const WIDTH = 1400;

function parseArgs(argv) {
  const opts = { page: null, claims: false, screenshot: null };
  for (let i = 0; i < argv.length; i++) {
    if (argv[i] === "--claims") opts.claims = true;
    else if (argv[i] === "--screenshot") opts.screenshot = argv[++i];
    else opts.page = argv[i];
  }
  if (!opts.page) throw new Error("usage: report.test.mjs REPORT.html [--claims] [--screenshot FILE]");
  return opts;
}

// Elements whose right edge is past the window, outside any box that scrolls on its own.
const overflowing = (page) => page.evaluate((width) => {
  const scrolls = (el) => {
    for (let p = el.parentElement; p; p = p.parentElement) {
      const style = getComputedStyle(p);
      if ((style.overflowX === "auto" || style.overflowX === "scroll") && p.clientWidth <= width) return true;
    }
    return false;
  };
  const out = [];
  for (const el of document.body.querySelectorAll("*")) {
    const box = el.getBoundingClientRect();
    if (box.width > 0 && box.right > width + 0.5 && !scrolls(el)) {
      out.push(`${el.tagName.toLowerCase()}${el.id ? "#" + el.id : ""} right=${Math.round(box.right)}`);
    }
  }
  return out;
}, WIDTH);

async function main() {
  const opts = parseArgs(process.argv.slice(2));
  await inChromium({ width: WIDTH, height: 900 }, async (context) => {
    const page = await context.newPage();
    const { errors, requests } = watch(page);
    await page.goto(pathToFileURL(resolve(opts.page)).href, { waitUntil: "load" });
    check(errors.length === 0, `no console errors${errors.length ? ": " + errors.join(" | ") : ""}`);
    check(requests.length === 0, `no network requests${requests.length ? ": " + requests.join(" ") : ""}`);
    const size = await page.evaluate(() => ({
      scroll: document.documentElement.scrollWidth, client: document.documentElement.clientWidth,
      images: [...document.images].map((i) => ({ ok: i.complete && i.naturalWidth > 0, right: i.getBoundingClientRect().right })),
      headings: [...document.querySelectorAll("h2")].map((h) => h.textContent),
    }));
    console.log(`     page ${size.scroll} px wide in a ${size.client} px window, ${size.images.length} figures`);
    check(size.scroll <= size.client, `no horizontal scroll bar (scrollWidth ${size.scroll} <= ${size.client})`);
    const outside = await overflowing(page);
    check(outside.length === 0, `no element past the right edge${outside.length ? ": " + outside.slice(0, 5).join(", ") : ""}`);
    check(size.images.length > 0 && size.images.every((i) => i.ok), "every figure image loaded");
    check(size.images.every((i) => i.right <= WIDTH), "every figure fits the window");
    const meta = size.headings.findIndex((h) => /Sweep metadata$/.test(h));
    const firstResult = size.headings.findIndex((h) => !/metadata/i.test(h));
    check(meta > 0 && firstResult >= 0 && firstResult < meta, `results before the metadata (${size.headings.join(" | ")})`);
    if (opts.claims) {
      check(size.headings[0] === "The paper's claims, checked", `the claims table comes first (${size.headings[0]})`);
      const rows = await page.evaluate(() => document.querySelectorAll("table.claims tbody tr").length);
      check(rows > 0, `the claims table has rows (${rows})`);
    }
    if (opts.screenshot) await page.screenshot({ path: opts.screenshot, fullPage: false });
  }, "all report browser checks passed");
}

main().catch((e) => { console.error(e); process.exit(1); });
