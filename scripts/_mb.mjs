import { chromium } from "@playwright/test";
import { serve } from "./serve.mjs";
import { launchOptions } from "./browser.mjs";
const server = await serve(process.env.DIST ?? "dist", 0);
const base = `http://127.0.0.1:${server.address().port}`;
const browser = await chromium.launch(launchOptions());
const page = await browser.newPage({ viewport: { width: 1800, height: 2400 } });
await page.goto(`${base}/index.html`);
await page.waitForFunction(() => document.querySelector("washing-machine-sim")?.sim);
await page.evaluate((panels) => {
  const presets = ["spin", "below", "resonance", "above", "spinup", "beats", "hop"];
  document.body.innerHTML = `<div style="display:grid;grid-template-columns:repeat(4,1fr);gap:8px">${Array.from({ length: 12 }, (_, i) => `<washing-machine-sim preset="${presets[i % 7]}" panels="${panels}" autoplay></washing-machine-sim>`).join("")}</div>`;
}, process.env.PANELS ?? "scene chart response");
await page.waitForTimeout(1000);
if (process.env.HACK) await page.evaluate((h) => { for (const el of document.querySelectorAll("washing-machine-sim")) eval(h); }, process.env.HACK);
await page.waitForTimeout(500);
const fps = await page.evaluate(() => new Promise((done) => { let n = 0; const t0 = performance.now(); requestAnimationFrame(function f(now) { n++; if (now - t0 < 4000) requestAnimationFrame(f); else done(n / ((now - t0) / 1000)); }); }));
console.log((process.env.HACK ?? "base").slice(0, 60), (process.env.PANELS ?? ""), fps.toFixed(1));
await browser.close(); server.close();
