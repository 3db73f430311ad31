// Issue 18, "pictures stay the same": what the frames draw bit by bit (each
// panel repainting only what moved) is the picture a whole repaint of the
// same state draws, for every preset, light and dark, at DPR 1 and 2, with
// every panel shown. Each preset is driven in simulated time (el.frame at
// 60 frames/s, with the loop's readout clock), then painted whole again from
// that very state; every canvas must agree within antialiasing. The chart's
// jumps and the readout clock are meant to look as they do (the README's
// Budgets say so); this holds the incremental drawing to its own whole
// repaint.
import { test, expect } from "./support.mjs";

const PANELS = "scene chart response controls equation energy transmissibility phase";

for (const dpr of [1, 2]) {
  for (const theme of ["light", "dark"]) {
    test.describe(`DPR ${dpr}, ${theme}`, () => {
      test.use({ deviceScaleFactor: dpr });
      test(`every preset: the frames' picture is a whole repaint's (${theme}, DPR ${dpr})`, async ({ page }) => {
        test.setTimeout(120_000);
        await page.goto(`/embed.html?theme=${theme}&panels=${encodeURIComponent(PANELS)}`);
        await page.waitForFunction(() => {
          const el = /** @type {any} */ (document.querySelector("washing-machine-sim"));
          return el?.sim && Number.isFinite(el.firstFrameAt) && el.panels.transmissibility?.plot && el.panels.energy?.plot && el.panels.equation?.plot;
        });
        const rows = await page.evaluate(async () => {
          const el = /** @type {any} */ (document.querySelector("washing-machine-sim"));
          const presets = [...el.shadowRoot.querySelectorAll('[data-act="preset"] option')].map((o) => o.value).filter(Boolean);
          const frames = (n) => new Promise((ok) => { let k = 0; const f = () => (++k >= n ? ok(null) : requestAnimationFrame(f)); requestAnimationFrame(f); });
          const snap = () =>
            [...el.shadowRoot.querySelectorAll("canvas")]
              .filter((c) => c.getBoundingClientRect().width > 0)
              .map((c) => ({ panel: c.closest(".panel")?.classList[1] ?? "?", w: c.width, h: c.height, data: c.getContext("2d").getImageData(0, 0, c.width, c.height).data }));
          const out = [];
          for (const preset of presets) {
            el.setAttribute("preset", preset);
            el.pause();
            el.reset();
            await frames(2); // a layout change (the hop flag, a caption) settles its canvases' sizes
            for (let i = 0; i < 150; i++) el.frame(1 / 60, { readouts: i % 15 === 0, words: i % 60 === 0 });
            el.draw(); // paused: the numbers on canvas are this moment's
            const shown = snap();
            for (const s of el.surfaces) s.generation++;
            el.draw();
            const whole = snap();
            shown.forEach((a, i) => {
              const b = whole[i];
              let off = 0;
              for (let p = 0; p < a.data.length; p += 4) {
                for (let q = 0; q < 4; q++) if (Math.abs(a.data[p + q] - b.data[p + q]) > 48) { off++; break; }
              }
              out.push({ preset, panel: a.panel, off: off / (a.w * a.h) });
            });
          }
          return out;
        });
        expect(rows.length).toBeGreaterThan(12 * 5);
        const bad = rows.filter((r) => !(r.off < 0.002)).map((r) => `${r.preset} ${r.panel}: ${(100 * r.off).toFixed(2)} % of pixels unlike a whole repaint`);
        expect(bad).toEqual([]);
      });
    });
  }
}
