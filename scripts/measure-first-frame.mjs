// The first frame of two builds, A/B: `node scripts/measure-first-frame.mjs dist other/dist 9`
// loads index.html from each in turn, N times (default 9), and prints each
// build's median `firstFrameAt` (ms after navigation start) with when the
// module and the wasm had arrived and DOMContentLoaded. Ports 4611 and 4612.
import { chromium } from "@playwright/test";
import { launchOptions } from "./browser.mjs";
import { serve } from "./serve.mjs";
const [a, b] = [process.argv[2], process.argv[3]];
const N = Number(process.argv[4] ?? 9);
const sa = await serve(a, 4611);
const sb = await serve(b, 4612);
const browser = await chromium.launch(launchOptions());
const out = [[], []];
const phases = [[], []];
for (let i = 0; i < N; i++) {
  for (const [k, port] of [[0, 4611], [1, 4612]]) {
    const page = await browser.newPage();
    await page.goto(`http://127.0.0.1:${port}/index.html`);
    await page.waitForFunction(() => Number.isFinite(document.querySelector("washing-machine-sim")?.firstFrameAt));
    const r = await page.evaluate(() => {
      const res = Object.fromEntries(performance.getEntriesByType("resource").map((e) => [new URL(e.name).pathname, Math.round(e.responseEnd)]));
      return { first: document.querySelector("washing-machine-sim").firstFrameAt, js: res["/washing-machine-sim.js"], wasm: res["/pkg/washing_machine_sim_bg.wasm"], dcl: Math.round(performance.getEntriesByType("navigation")[0].domContentLoadedEventEnd) };
    });
    out[k].push(r.first);
    phases[k].push(r);
    await page.close();
  }
}
const med = (v) => [...v].sort((x, y) => x - y)[v.length >> 1];
for (const [k, d] of [a, b].entries()) {
  const p = phases[k];
  console.log(`${d}: first frame median ${med(out[k]).toFixed(0)} ms (${out[k].map((x) => x.toFixed(0)).join(", ")}); module arrived ${med(p.map((x) => x.js))}, wasm ${med(p.map((x) => x.wasm))}, DOMContentLoaded ${med(p.map((x) => x.dcl))} ms (medians)`);
}
await browser.close();
sa.close?.();
sb.close?.();
process.exit(0);
