// Measures the widget's budgets in headless Chromium against dist/ (run
// `npm run build` first): `node scripts/measure-budgets.mjs`.
//   1. bytes the embed transfers (JS, wasm, CSS), gzipped at level 9;
//   2. script time per frame for one playing widget (its own step + draw work);
//   3. frame rate with twelve playing widgets on one page;
//   4. time from navigation to the first frame drawn, served from localhost;
//   5. the embed page's transfer and the single file's size, gzipped;
//   6. the height embed.html posts, per panels combination and frame width.
// Wall-clock figures are medians; the machine is shared, so expect noise.
import { chromium } from "@playwright/test";
import { gzipSync } from "node:zlib";
import { readFile } from "node:fs/promises";
import { serve } from "./serve.mjs";
import { launchOptions } from "./browser.mjs";

const server = await serve("dist", 0);
const base = `http://127.0.0.1:${server.address().port}`;
const browser = await chromium.launch(launchOptions());
const median = (v) => [...v].sort((a, b) => a - b)[v.length >> 1];
const ready = (page) =>
  page.waitForFunction(() => [...document.querySelectorAll("washing-machine-sim")].every((el) => el.sim && Number.isFinite(el.firstFrameAt)));

// 1. Transfer size.
{
  const page = await browser.newPage();
  const bodies = [];
  page.on("response", async (r) => {
    const url = r.url();
    if (/\.(js|wasm|css)$/.test(new URL(url).pathname)) bodies.push([new URL(url).pathname, await r.body()]);
  });
  await page.goto(`${base}/textbook.html`);
  await ready(page);
  await page.waitForTimeout(300);
  let total = 0;
  for (const [path, body] of bodies) {
    const gz = gzipSync(body, { level: 9 }).length;
    total += gz;
    console.log(`transfer  ${path}: ${body.length} B, ${gz} B gzipped`);
  }
  console.log(`transfer  total gzipped: ${(total / 1024).toFixed(1)} KiB (budget 60 KB)`);
  await page.close();
}

// 2. Script time per frame, one widget, every panel, during a spin-up.
{
  const page = await browser.newPage({ viewport: { width: 1280, height: 1000 } });
  await page.goto(`${base}/index.html?preset=spinup`);
  await ready(page);
  await page.waitForTimeout(5000);
  const s = await page.evaluate(() => document.querySelector("washing-machine-sim").frameStats());
  console.log(`frame     one widget: median ${s.median.toFixed(3)} ms, p95 ${s.p95.toFixed(3)} ms of script per frame over the last ${Math.min(s.frames, 240)} frames (budget: median ≤ 1 ms)`);
  await page.close();
}

// 3. Twelve playing widgets, all on screen.
{
  const page = await browser.newPage({ viewport: { width: 1800, height: 2400 } });
  await page.goto(`${base}/index.html`);
  await ready(page);
  await page.evaluate(() => {
    const presets = ["spin", "below", "resonance", "above", "spinup", "beats", "hop"];
    document.body.innerHTML = `<div style="display:grid;grid-template-columns:repeat(4,1fr);gap:8px">${Array.from(
      { length: 12 },
      (_, i) => `<washing-machine-sim preset="${presets[i % presets.length]}" panels="scene chart response" autoplay></washing-machine-sim>`,
    ).join("")}</div>`;
  });
  await ready(page);
  await page.waitForTimeout(1000);
  const r = await page.evaluate(
    () =>
      new Promise((done) => {
        const stamps = [];
        const t0 = performance.now();
        requestAnimationFrame(function f(now) {
          stamps.push(now);
          if (now - t0 < 5000) requestAnimationFrame(f);
          else {
            const gaps = stamps.slice(1).map((t, i) => t - stamps[i]).sort((a, b) => a - b);
            const costs = [...document.querySelectorAll("washing-machine-sim")].map((el) => el.frameStats().median);
            done({ fps: (stamps.length - 1) / ((stamps.at(-1) - stamps[0]) / 1000), gap: gaps[gaps.length >> 1], worst: gaps.at(-1), script: costs.reduce((a, b) => a + b, 0) });
          }
        });
      }),
  );
  console.log(`twelve    ${r.fps.toFixed(1)} frames/s over 5 s, median frame interval ${r.gap.toFixed(2)} ms, longest ${r.worst.toFixed(1)} ms; summed median script ${r.script.toFixed(2)} ms per frame (budget: 60 frames/s)`);
  await page.close();
}

// 4. First frame after navigation.
{
  const times = [];
  for (let i = 0; i < 7; i++) {
    const page = await browser.newPage();
    await page.goto(`${base}/index.html`);
    await ready(page);
    times.push(await page.evaluate(() => document.querySelector("washing-machine-sim").firstFrameAt));
    await page.close();
  }
  console.log(`first     frame drawn ${median(times).toFixed(0)} ms after navigation start (median of 7; all: ${times.map((t) => t.toFixed(0)).join(", ")}) (budget 300 ms)`);
}

// 5. The embed page's transfer, and the single file.
{
  const page = await browser.newPage();
  const bodies = [];
  page.on("response", async (r) => bodies.push([new URL(r.url()).pathname, await r.body()]));
  await page.goto(`${base}/embed.html?autoplay`);
  await ready(page);
  await page.waitForTimeout(300);
  let total = 0;
  for (const [path, body] of bodies) {
    const gz = gzipSync(body, { level: 9 }).length;
    total += gz;
    console.log(`embed     ${path}: ${body.length} B, ${gz} B gzipped`);
  }
  console.log(`embed     total gzipped: ${(total / 1024).toFixed(1)} KiB (budget 60 KB)`);
  const single = await readFile("dist/washing-machine-sim.html");
  console.log(`single    dist/washing-machine-sim.html: ${(single.length / 1024).toFixed(1)} KiB, ${(gzipSync(single, { level: 9 }).length / 1024).toFixed(1)} KiB gzipped`);
  await page.close();
}

// 6. Heights embed.html posts (the fixed height a no-script host needs).
{
  const combos = ["scene chart response controls", "scene chart response", "scene chart", "chart response", "scene", "chart", "response"];
  const widths = [320, 480, 800];
  const page = await browser.newPage({ viewport: { width: 1000, height: 900 } });
  const rows = [];
  for (const panels of combos) {
    const row = [];
    for (const width of widths) {
      const html = `<!doctype html><meta charset="utf-8"><body style="margin:0"><iframe style="width:${width}px;height:200px;border:0" src="/embed.html?panels=${encodeURIComponent(panels)}"></iframe>
<script>addEventListener("message", (e) => { if (e.data?.type === "washing-machine-sim:resize") { document.querySelector("iframe").style.height = e.data.height + "px"; window.last = e.data.height; } });</script>`;
      await page.route("**/heights.html", (r) => r.fulfill({ contentType: "text/html", body: html }));
      await page.goto(`${base}/heights.html`);
      await page.waitForFunction(() => window.last > 0 && Math.abs(document.querySelector("iframe").getBoundingClientRect().height - window.last) < 1);
      await page.waitForTimeout(400);
      row.push(await page.evaluate(() => window.last));
      await page.unroute("**/heights.html");
    }
    rows.push(`| ${panels === combos[0] ? "all (default)" : panels} | ${row.join(" | ")} |`);
  }
  console.log(`heights   posted by embed.html, CSS px, at frame widths ${widths.join(", ")}:`);
  console.log(`| panels | ${widths.map((w) => `${w} px`).join(" | ")} |\n|---|${widths.map(() => "---").join("|")}|\n${rows.join("\n")}`);
  await page.close();
}

await browser.close();
server.close();
