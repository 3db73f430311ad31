// The smoke test of every page dist/ serves (`npm run test:quick` runs only
// this spec in the browser; the full suite runs it too): each page loads with
// no page error, every widget starts and paints every panel it shows, and a
// step moves the run on.
import { test, expect, ready, pageErrors, frames } from "./support.mjs";

const PAGES = [
  ["the standalone page", "/index.html"],
  ["the textbook page (several widgets)", "/textbook.html"],
  ["the LMS embed", "/embed.html?preset=spinup"],
  ["the single file", "/washing-machine-sim.html?preset=resonance"],
];

for (const [what, path] of PAGES) {
  test(`smoke: ${what} (${path}) starts, paints and steps with no page error`, async ({ page }) => {
    const errors = pageErrors(page);
    await page.goto(path);
    await ready(page);
    const widgets = page.locator("washing-machine-sim");
    const n = await widgets.count();
    for (let i = 0; i < n; i++) {
      const w = widgets.nth(i);
      await w.scrollIntoViewIfNeeded(); // a widget paints when it is on screen
      await frames(page, 2);
      // Every shown panel's canvas has ink on it (not one colour all over).
      const blank = () => w.evaluate((el) =>
        el.shown.filter((name) => {
          if (name === "controls") return false; // the sliders and buttons
          const panel = el.panels[name];
          if (!panel) return true; // not made (its module did not come)
          if (!panel.surface) return false; // the equation panel: text, no canvas
          const c = panel.surface.canvas;
          if (!c.width || !c.height) return true;
          const d = c.getContext("2d").getImageData(0, 0, c.width, c.height).data;
          for (let k = 4; k < d.length; k += 4) if (d[k] !== d[0] || d[k + 1] !== d[1] || d[k + 2] !== d[2] || d[k + 3] !== d[3]) return false;
          return true;
        }),
      );
      await expect.poll(blank, { message: `widget ${i + 1} of ${n}: panels painted in one colour only` }).toEqual([]);
      const t0 = await w.evaluate((el) => el.sim.time);
      const step = w.locator('[data-act="step"]');
      if (await step.isVisible()) await step.click();
      else await w.evaluate((el) => el.singleStep()); // a figure without its buttons
      await expect.poll(() => w.evaluate((el) => el.sim.time), { message: `widget ${i + 1}'s time after Step` }).toBeGreaterThan(t0);
    }
    expect(errors).toEqual([]);
  });
}
