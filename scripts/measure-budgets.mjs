// Measures the widget's budgets against dist/ (run `npm run build` first):
// `node scripts/measure-budgets.mjs`. Items 2 and 3 in Chromium, Firefox and
// WebKitGTK through WebDriver (tests/engines/drivers.mjs; WMS_BUDGET_RUNS runs
// per engine, default 5, WMS_BUDGET_ENGINES=chromium,firefox to choose), one
// column per engine; the others in headless Chromium through Playwright
// (WMS_BUDGET_ONLY=engines skips them). WMS_BUDGET_PORT sets the pages' port
// (default 4183), WMS_BUDGET_DRIVER_PORT the first of the drivers' four
// (default the pages' port + 1). WMS_BUDGET_BREAKDOWN=1 also times each
// panel's draw, the step and the readouts inside every frame of the one-widget
// runs (performance.now() spans around the element's methods; the scene is
// the rest of draw()), and prints their medians and means per frame.
//   1. bytes the embed transfers (JS, wasm, CSS), gzipped at level 9;
//   2. script time per frame for one playing widget (its own step + draw
//      work), from the element's frameStats() after 5 s of a spin-up: with
//      the default panels, and with every panel;
//   3. frame rate with twelve playing widgets on one page;
//   4. time from navigation to the first frame drawn, served from localhost;
//   5. the embed page's transfer and the single file's size, gzipped;
//   6. the height embed.html posts, per panels combination and frame width;
//   7. item 2 in headless Chromium as the thread's CPU time: each animation
//      frame's callback from a trace (its `tdur`), beside its wall time
//      (`dur`). On this 2-core machine the browser's own raster and
//      compositor threads take the CPU from the page's thread in the middle
//      of a frame, and performance.now() spans count that too: the same
//      build reads 0.8 or 2.5 ms from one run to the next in wall time while
//      its CPU time stays put. WMS_BUDGET_ONLY=cpu runs this item alone.
// Wall-clock figures are medians; the machine is shared, so expect noise.
import { chromium } from "@playwright/test";
import { gzipSync } from "node:zlib";
import { readFile } from "node:fs/promises";
import { serve } from "./serve.mjs";
import { launchOptions } from "./browser.mjs";
import { engines, startSession, stopAll, toolchainEnv, viewport, widgetsDrawn } from "../tests/engines/drivers.mjs";
import { start } from "../tests/engines/server.mjs";

const DIST = process.env.WMS_DIST ?? "dist";
const server = await serve(DIST, 0);
const base = `http://127.0.0.1:${server.address().port}`;
const median = (v) => [...v].sort((a, b) => a - b)[v.length >> 1];
if (process.env.WMS_BUDGET_ONLY === "engines") {
  // Items 2 and 3 alone (WMS_BUDGET_ONLY=engines), e.g. to compare two builds back to back.
  await perEngine();
  server.close();
  process.exit(0);
}
const browser = await chromium.launch(launchOptions());
const ready = (page) =>
  page.waitForFunction(() => [...document.querySelectorAll("washing-machine-sim")].every((el) => el.sim && Number.isFinite(el.firstFrameAt)));
if (process.env.WMS_BUDGET_ONLY === "cpu") {
  await chromiumCpu();
  await browser.close();
  server.close();
  process.exit(0);
}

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

// 2 and 3 in every engine (ENGINE_RUNS runs each, medians reported).
await perEngine();

// 7. Item 2 in Chromium as CPU time.
await chromiumCpu();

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
  const single = await readFile(`${DIST}/washing-machine-sim.html`).catch(() => Buffer.alloc(0));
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

/**
 * Item 7: one widget's spin-up (1280 × 1000, the default panels, then every
 * panel) traced for 5 s from its first frame, WMS_BUDGET_RUNS times (default
 * 5). Per run, the median over its frames of the animation-frame callback's
 * thread CPU time and of its wall time; printed as the median of the runs
 * (range). The trace's own bookkeeping is inside both, so they read a little high.
 */
async function chromiumCpu() {
  const runs = Number(process.env.WMS_BUDGET_RUNS ?? 5);
  const every = "scene chart response controls equation energy transmissibility phase";
  const rows = [];
  for (const [name, query] of [["default panels", ""], ["every panel", `&panels=${encodeURIComponent(every)}`]]) {
    const cpu = [], wall = [];
    let frames = 0;
    for (let run = 0; run < runs; run++) {
      const page = await browser.newPage({ viewport: { width: 1280, height: 1000 } });
      await page.goto(`${base}/index.html?preset=spinup${query}`);
      await ready(page);
      await browser.startTracing(page, { categories: ["devtools.timeline"] });
      await page.waitForTimeout(5000);
      const trace = JSON.parse((await browser.stopTracing()).toString());
      await page.close();
      const fired = (trace.traceEvents ?? trace).filter((e) => e.name === "FireAnimationFrame" && e.ph === "X" && e.tdur !== undefined);
      if (fired.length < 100) throw new Error(`chromium CPU: only ${fired.length} frames traced in 5 s`);
      frames += fired.length;
      cpu.push(median(fired.map((e) => e.tdur / 1000)));
      wall.push(median(fired.map((e) => e.dur / 1000)));
    }
    const fmt = (v) => `${median(v).toFixed(2)} (${Math.min(...v).toFixed(2)}–${Math.max(...v).toFixed(2)})`;
    rows.push(`| one widget, ${name}, spin-up: median per frame, ms (budget ≤ 1) | ${fmt(cpu)} | ${fmt(wall)} | ${frames} |`);
  }
  console.log(`cpu       headless Chromium ${browser.version()}, animation-frame callbacks traced, median of ${runs} runs (range):`);
  console.log("| | thread CPU | wall | frames |");
  console.log("|---|---|---|---|");
  for (const r of rows) console.log(r);
}

/**
 * Items 2 and 3 in each engine through WebDriver: per run, a fresh load of
 * the spin-up (one widget, every panel, 1280 × 1000) read after 5 s, then
 * twelve playing widgets (1800 × 2400) counted over 5 s. One column per engine.
 */
async function perEngine() {
  const runs = Number(process.env.WMS_BUDGET_RUNS ?? 5);
  const wanted = process.env.WMS_BUDGET_ENGINES?.split(",");
  const pagePort = Number(process.env.WMS_BUDGET_PORT ?? 4183);
  const list = engines(Number(process.env.WMS_BUDGET_DRIVER_PORT ?? pagePort + 1), toolchainEnv()).filter((e) => !wanted || wanted.includes(e.name));
  const rows = { one: [], p95: [], all: [], allP95: [], fps: [], gap: [], script: [] };
  const breakdown = ["1", "calls"].includes(process.env.WMS_BUDGET_BREAKDOWN ?? "");
  const calls = process.env.WMS_BUDGET_BREAKDOWN === "calls";
  /** Per engine and page: the per-frame spans of every run, joined. @type {Record<string, Record<string, number[]>>} */
  const spans = {};
  const fmt = (v, d) => {
    const m = median(v);
    return v.length > 1 ? `${m.toFixed(d)} (${Math.min(...v).toFixed(d)}–${Math.max(...v).toFixed(d)})` : m.toFixed(d);
  };
  const versions = [];
  // Cross-origin isolated pages, so that frameStats() reads a fine clock in every engine.
  const isolated = await start(DIST, pagePort, { isolate: true });
  const base = isolated.url;
  for (const engine of list) {
    const { driver, stop } = await startSession(engine, console.log);
    try {
      versions.push(`${engine.name} ${(await driver.getCapabilities()).get("browserVersion")}`);
      await driver.manage().setTimeouts({ script: 30_000, pageLoad: 30_000 });
      const size = (w, h) => viewport(driver, w, h);
      const ready = () => widgetsDrawn(driver, engine.name, 20_000);
      const one = [], p95 = [], all = [], allP95 = [], fps = [], gap = [], script = [];
      // A fresh load of the spin-up, read after 5 s: its frameStats(), and with WMS_BUDGET_BREAKDOWN the spans.
      const spinUp = async (query, name) => {
        await driver.get("about:blank");
        await size(1280, 1000);
        await driver.get(`${base}/index.html?preset=spinup${query}`);
        await ready();
        if (!(await driver.executeScript("return crossOriginIsolated"))) throw new Error(`${engine.name}: the page is not cross-origin isolated`);
        if (breakdown) await driver.executeScript(spanScript(calls));
        await new Promise((ok) => setTimeout(ok, 5000));
        const s = await driver.executeScript('return document.querySelector("washing-machine-sim").frameStats()');
        if (breakdown) {
          const got = await driver.executeScript("return window.__wmsSpans.splice(0)");
          const into = (spans[`${engine.name}, ${name}`] ??= {});
          for (const frame of got) for (const [k, v] of Object.entries(frame)) (into[k] ??= []).push(v);
        }
        return s;
      };
      for (let run = 0; run < runs; run++) {
        const s = await spinUp("", "default panels");
        one.push(s.median);
        p95.push(s.p95);
        const a = await spinUp(`&panels=${encodeURIComponent("scene chart response controls equation energy transmissibility phase")}`, "every panel");
        all.push(a.median);
        allP95.push(a.p95);

        await driver.get("about:blank");
        await size(1800, 2400);
        await driver.get(`${base}/index.html`);
        await ready();
        await driver.executeScript(`
          const presets = ["spin", "below", "resonance", "above", "spinup", "beats", "hop"];
          document.body.innerHTML = '<div style="display:grid;grid-template-columns:repeat(4,1fr);gap:8px">' + Array.from({ length: 12 },
            (_, i) => '<washing-machine-sim preset="' + presets[i % presets.length] + '" panels="scene chart response" autoplay></washing-machine-sim>').join("") + "</div>";`);
        await ready();
        await new Promise((ok) => setTimeout(ok, 1000));
        const r = await driver.executeAsyncScript(`
          const done = arguments[arguments.length - 1];
          const stamps = [];
          const t0 = performance.now();
          requestAnimationFrame(function f(now) {
            stamps.push(now);
            if (now - t0 < 5000) requestAnimationFrame(f);
            else {
              const gaps = stamps.slice(1).map((t, i) => t - stamps[i]).sort((a, b) => a - b);
              const costs = [...document.querySelectorAll("washing-machine-sim")].map((el) => el.frameStats().median);
              done({ fps: (stamps.length - 1) / ((stamps.at(-1) - stamps[0]) / 1000), gap: gaps[gaps.length >> 1], script: costs.reduce((a, b) => a + b, 0) });
            }
          });`);
        fps.push(r.fps);
        gap.push(r.gap);
        script.push(r.script);
      }
      rows.one.push(fmt(one, 2));
      rows.p95.push(fmt(p95, 2));
      rows.all.push(fmt(all, 2));
      rows.allP95.push(fmt(allP95, 2));
      rows.fps.push(fmt(fps, 1));
      rows.gap.push(fmt(gap, 1));
      rows.script.push(fmt(script, 2));
    } finally {
      await stop();
    }
  }
  await stopAll();
  await isolated.close();
  console.log(`engines   ${versions.join(", ")}; median of ${runs} runs (range):`);
  console.log(`| | ${list.map((e) => e.name).join(" | ")} |\n|---|${list.map(() => "---").join("|")}|`);
  console.log(`| one widget, default panels, spin-up: median script per frame, ms (budget ≤ 1) | ${rows.one.join(" | ")} |`);
  console.log(`| the same, p95 per frame, ms | ${rows.p95.join(" | ")} |`);
  console.log(`| one widget, every panel, spin-up: median script per frame, ms (budget ≤ 1) | ${rows.all.join(" | ")} |`);
  console.log(`| the same, p95 per frame, ms | ${rows.allP95.join(" | ")} |`);
  console.log(`| twelve widgets: frames/s (budget 60) | ${rows.fps.join(" | ")} |`);
  console.log(`| twelve widgets: median frame interval, ms | ${rows.gap.join(" | ")} |`);
  console.log(`| twelve widgets: summed median script per frame, ms | ${rows.script.join(" | ")} |`);
  for (const [name, by] of Object.entries(spans)) {
    const frames = by.total?.length ?? 0;
    const mean = (v) => v.reduce((a, b) => a + b, 0) / v.length;
    const parts = Object.entries(by)
      .filter(([k, v]) => !k.includes(".") || mean(v) >= 0.005)
      .sort(([a], [b]) => (a < b ? -1 : 1))
      .map(([k, v]) => `${k} ${median(v).toFixed(3)}/${mean(v).toFixed(3)}`);
    console.log(`breakdown ${name} (${frames} frames), ms per frame, median/mean: ${parts.join(", ")}`);
  }
}

/**
 * Injected with WMS_BUDGET_BREAKDOWN: times the element's frame and, inside
 * it, the step, each panel's draw and the readouts; the scene is draw() less
 * the panels it calls. Each frame's spans go to window.__wmsSpans. With
 * `calls` (WMS_BUDGET_BREAKDOWN=calls) every 2D-context method and style
 * setter is timed too, as "panel.method" (the wrapping adds its own cost).
 */
function spanScript(calls) {
  return `
  const el = document.querySelector("washing-machine-sim");
  const acc = {};
  const out = (window.__wmsSpans = []);
  let current = "other";
  const wrap = (obj, name, label) => {
    if (!obj || typeof obj[name] !== "function") return;
    const f = obj[name];
    obj[name] = function (...a) {
      const outer = current;
      if (label !== "draw") current = label;
      else current = "scene";
      const t = performance.now();
      try { return f.apply(this, a); } finally { acc[label] = (acc[label] ?? 0) + performance.now() - t; current = outer; }
    };
  };
  if (${calls}) {
    const P = CanvasRenderingContext2D.prototype;
    for (const name of Object.getOwnPropertyNames(P)) {
      const d = Object.getOwnPropertyDescriptor(P, name);
      if (typeof d.value === "function" && name !== "constructor") {
        const f = d.value;
        P[name] = function (...a) {
          const t = performance.now();
          try { return f.apply(this, a); } finally { const k = current + "." + name; acc[k] = (acc[k] ?? 0) + performance.now() - t; }
        };
      } else if (d.set && ["font", "fillStyle", "strokeStyle", "globalAlpha", "lineWidth", "textAlign"].includes(name)) {
        const set = d.set;
        Object.defineProperty(P, name, { ...d, set(v) {
          const t = performance.now();
          try { set.call(this, v); } finally { const k = current + ".=" + name; acc[k] = (acc[k] ?? 0) + performance.now() - t; }
        } });
      }
    }
  }
  wrap(el, "advance", "step");
  wrap(el, "readouts", "readouts");
  wrap(el, "draw", "draw");
  const panels = { chart: el.panels.chart.plot, response: el.panels.response.plot, transmissibility: el.panels.transmissibility?.plot, phase: el.panels.phase?.plot, energy: el.panels.energy?.plot };
  const shown = Object.keys(panels).filter((k) => el.shown.includes(k));
  for (const k of shown) wrap(panels[k], "draw", k);
  const frame = el.frame;
  el.frame = function (dt) {
    for (const k of Object.keys(acc)) acc[k] = 0;
    const t = performance.now();
    frame.call(this, dt);
    const f = { total: performance.now() - t, ...acc };
    f.scene = f.draw - shown.reduce((s, k) => s + (f[k] ?? 0), 0);
    delete f.draw;
    out.push(f);
  };`;
}
