// CPU per frame across the browser's processes, read from /proc (Linux):
// `node scripts/measure-cpu.mjs` after `npm run build`. Issue 18's measure:
// script time alone hides the raster, compositing and hand-off that follow a
// frame's callback, on the page's thread and in the browser's other
// processes. For each engine that tests/engines/drivers.mjs can start
// (Chromium, Firefox, WebKitGTK through WebDriver), and each page below, the
// widgets play for a second, then for SECONDS the CPU time (utime + stime)
// of every process descended from the driver (the driver itself left out;
// Xvfb, WebKitGTK's display server here, counted: it composites the
// window) is read before and after while the page counts its animation
// frames. Printed per frame, ms: `total` over the whole tree, `main` the
// content process's main thread (Chromium's renderer, Firefox's web content
// process, WebKit's WebProcess: the thread whose id is the process's); and
// frames/s. Median of WMS_CPU_RUNS runs (default 3), with the range.
//   one:    embed.html, a spin-up, default panels (scene chart response controls)
//   all:    the same with every panel
//   12, 48: that many widgets (scene chart response) in a grid, all on screen
//   page:   one widget below 2 000 static elements, against `one`
// WMS_CPU_ENGINES=chromium,firefox chooses engines, WMS_CPU_CASES cases;
// WMS_DIST another build (compare two back to back: the machine is shared).
import { readFileSync, readdirSync } from "node:fs";
import { engines, startSession, stopAll, toolchainEnv, viewport, widgetsDrawn } from "../tests/engines/drivers.mjs";
import { serve } from "./serve.mjs";

const SECONDS = Number(process.env.WMS_CPU_SECONDS ?? 5);
const RUNS = Number(process.env.WMS_CPU_RUNS ?? 3);
const TICK = 100; // clock ticks per second (USER_HZ, 100 on Linux)
const DIST = process.env.WMS_DIST ?? "dist";
const wanted = process.env.WMS_CPU_ENGINES?.split(",");
const cases = (process.env.WMS_CPU_CASES ?? "one,all,12,48,page").split(",");

/** Every process: pid → {ppid, cmd, ticks}; and one thread's ticks. */
function processes() {
  const out = new Map();
  for (const d of readdirSync("/proc")) {
    if (!/^\d+$/.test(d)) continue;
    try {
      const stat = readFileSync(`/proc/${d}/stat`, "utf8");
      const f = stat.slice(stat.lastIndexOf(")") + 2).split(" ");
      const cmd = readFileSync(`/proc/${d}/cmdline`, "utf8").replace(/\0/g, " ");
      out.set(Number(d), { ppid: Number(f[1]), cmd, ticks: Number(f[11]) + Number(f[12]) });
    } catch {
      // gone meanwhile
    }
  }
  return out;
}
const threadTicks = (pid) => {
  try {
    const stat = readFileSync(`/proc/${pid}/task/${pid}/stat`, "utf8");
    const f = stat.slice(stat.lastIndexOf(")") + 2).split(" ");
    return Number(f[11]) + Number(f[12]);
  } catch {
    return 0;
  }
};
/** The driver's descendants (not the driver), with which are content processes. */
function tree(root) {
  const all = processes();
  const kids = new Map();
  for (const [pid, p] of all) (kids.get(p.ppid) ?? kids.set(p.ppid, []).get(p.ppid)).push(pid);
  const out = [];
  const walk = (pid) => {
    for (const k of kids.get(pid) ?? []) {
      const p = all.get(k);
      if (!/chromedriver|geckodriver|WebKitWebDriver|xvfb-run/.test(p.cmd.split(" ")[0])) out.push({ pid: k, ...p });
      walk(k);
    }
  };
  walk(root);
  return out.map((p) => ({ ...p, content: /--type=renderer|-isForBrowser|WebKitWebProcess/.test(p.cmd) }));
}
/** CPU ticks now: the whole tree, and the content processes' main threads. */
function sample(root) {
  const t = tree(root);
  return { total: t.reduce((a, p) => a + p.ticks, 0), main: t.filter((p) => p.content).reduce((a, p) => a + threadTicks(p.pid), 0), pids: new Set(t.map((p) => p.pid)) };
}

const median = (v) => [...v].sort((a, b) => a - b)[v.length >> 1];
const fmt = (v, d) => (v.length > 1 ? `${median(v).toFixed(d)} (${Math.min(...v).toFixed(d)}–${Math.max(...v).toFixed(d)})` : median(v).toFixed(d));

const server = await serve(DIST, 0);
const base = `http://127.0.0.1:${server.address().port}`;
const list = engines(Number(process.env.WMS_CPU_DRIVER_PORT ?? 4291), toolchainEnv()).filter((e) => !wanted || wanted.includes(e.name));
const ALL = "scene chart response controls equation energy transmissibility phase";
const grid = (n, cols) => `
  const presets = ["spin", "below", "resonance", "above", "spinup", "beats", "hop"];
  const g = document.createElement("div");
  g.style.cssText = "display:grid;grid-template-columns:repeat(${cols},1fr);gap:4px";
  for (let i = 0; i < ${n}; i++) {
    const el = document.createElement("washing-machine-sim");
    el.setAttribute("preset", presets[i % presets.length]);
    el.setAttribute("panels", "scene chart response");
    el.setAttribute("autoplay", "");
    g.append(el);
  }
  document.body.replaceChildren(g);`;
const statics = `
  const main = document.querySelector("main");
  const pad = document.createElement("div");
  for (let i = 0; i < 2000; i++) {
    const p = document.createElement(i % 10 ? "span" : "p");
    p.textContent = "Static text of the textbook page, item " + i + ". ";
    pad.append(p);
  }
  main.before(pad);
  main.scrollIntoView();`;
/** name → [window size, path, script after load] */
const CASES = {
  one: [[1280, 1000], "/embed.html?preset=spinup&autoplay", ""],
  all: [[1280, 1000], `/embed.html?preset=spinup&autoplay&panels=${encodeURIComponent(ALL)}`, ""],
  12: [[1800, 2400], "/embed.html", grid(12, 4)],
  48: [[1800, 2400], "/embed.html", grid(48, 8)],
  page: [[1280, 1000], "/embed.html?preset=spinup&autoplay", statics],
};

const results = {};
const versions = [];
for (const engine of list) {
  const { driver, stop, pid } = await startSession(engine, console.log);
  try {
    versions.push(`${engine.name} ${(await driver.getCapabilities()).get("browserVersion")}`);
    await driver.manage().setTimeouts({ script: 60_000, pageLoad: 30_000 });
    const size = (w, h) => viewport(driver, w, h);
    const ready = () => widgetsDrawn(driver, engine.name);
    for (const name of cases) {
      const [[w, h], path, script] = CASES[name];
      for (let run = 0; run < RUNS; run++) {
        await driver.get("about:blank");
        await size(w, h);
        await driver.get(base + path);
        await ready();
        if (script) {
          await driver.executeScript(script);
          await ready();
        }
        await new Promise((ok) => setTimeout(ok, 1000));
        await driver.executeScript("window.__frames = 0; requestAnimationFrame(function f() { window.__frames++; requestAnimationFrame(f); });");
        const a = sample(pid);
        const t0 = performance.now();
        await new Promise((ok) => setTimeout(ok, SECONDS * 1000));
        const frames = await driver.executeScript("return window.__frames");
        const b = sample(pid);
        const secs = (performance.now() - t0) / 1000;
        const ms = (d) => ((d / TICK) * 1000) / Math.max(frames, 1);
        const r = (results[`${engine.name}|${name}`] ??= { total: [], main: [], fps: [] });
        r.total.push(ms(b.total - a.total));
        r.main.push(ms(b.main - a.main));
        r.fps.push(frames / secs);
      }
    }
  } finally {
    await stop();
  }
}
await stopAll();
server.close();
console.log(`${versions.join(", ")}; ${SECONDS} s per run, median of ${RUNS} runs (range); CPU ms per frame from /proc`);
console.log(`| case | ${list.map((e) => `${e.name} total | main | frames/s`).join(" | ")} |`);
console.log(`|---|${list.map(() => "---|---|---").join("|")}|`);
for (const name of cases) {
  const cells = list.map((e) => {
    const r = results[`${e.name}|${name}`];
    return r ? `${fmt(r.total, 2)} | ${fmt(r.main, 2)} | ${fmt(r.fps, 1)}` : "— | — | —";
  });
  console.log(`| ${name} | ${cells.join(" | ")} |`);
}
