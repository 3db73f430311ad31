// Issue 11, item 7: dragging the housing in the scene, with a mouse or a
// finger, sets the initial displacement Δy(0) and starts the run from there.
// The expected Δy is computed from what the page reports: where the scene
// drew the housing (el.panels.scene.housing(): its bottom, the equilibrium line, pixels per
// metre, the magnification) and how far the pointer moved, never a constant.
import { test, expect, ready as readyAll, frames } from "./support.mjs";

async function ready(page) {
  await readyAll(page);
  await expect.poll(() => page.evaluate(() => !!document.querySelector("washing-machine-sim").panels.scene.housing()), { message: "the housing drawn" }).toBe(true);
  await wake(page);
}

/**
 * The drag's module comes with the scene's first pointer (tools/index.js): a
 * pointer comes over the scene, as a hand does before it presses, and the
 * tool is there. (The first press without it is its own test, below.)
 */
async function wake(page) {
  await page.evaluate(() => document.querySelector("washing-machine-sim").shadowRoot.querySelector(".scene canvas").dispatchEvent(new PointerEvent("pointerover", { bubbles: true })));
  await page.waitForFunction(() => document.querySelector("washing-machine-sim").drag, null, { timeout: 60_000 });
}

/** Console errors and uncaught exceptions, collected for the end of a test. */
function watchErrors(page) {
  const errors = [];
  page.on("console", (m) => m.type() === "error" && errors.push(m.text()));
  page.on("pageerror", (e) => errors.push(e.message));
  return errors;
}

/**
 * The housing as drawn now, in page coordinates: a point on it to grab, the
 * Δy it is drawn at (clipped as drawn), metres per CSS px, and the widest
 * Δy the scene draws unclipped.
 */
const housing = (page) =>
  page.evaluate(() => {
    const el = document.querySelector("washing-machine-sim");
    const r = el.shadowRoot.querySelector(".scene canvas").getBoundingClientRect();
    const g = el.panels.scene.housing();
    const perM = g.pxPerM * g.magnification;
    return {
      x: r.left + g.left + g.width / 2,
      y: r.top + g.top + g.height * 0.35,
      top: g.top,
      shown: (g.eqY - (g.top + g.height)) / perM,
      perPx: 1 / perM,
      limit: g.limit / perM,
      outside: { x: r.left + Math.max(2, g.left - 30), y: r.top + r.height * 0.5 },
      magnification: g.magnification,
    };
  });

/** Records each wms-change with the run as it is at that moment (before any frame). */
const recordChanges = (page) =>
  page.evaluate(() => {
    const el = document.querySelector("washing-machine-sim");
    window.__changes = [];
    el.addEventListener("wms-change", () =>
      window.__changes.push({ time: el.sim.time, displacement: el.sim.displacement, velocity: el.sim.velocity, params: el.sim.params(), playing: el.playing }),
    );
  });
/**
 * Loads index.html with `preset`, plays it (true), pauses it (false) or leaves
 * it as the preset starts (null), and records its wms-change events; returns
 * the page's errors, checked at the end of each test.
 */
async function open(page, preset, play) {
  const errors = watchErrors(page);
  await page.goto(`/index.html?preset=${preset}`);
  await ready(page);
  if (play !== null) await page.evaluate((on) => (on ? document.querySelector("washing-machine-sim").play() : document.querySelector("washing-machine-sim").pause()), play);
  await recordChanges(page);
  return errors;
}

/** Waits until the page has not scrolled for 10 frames. */
const settle = (page) =>
  page.evaluate(
    () =>
      new Promise((done) => {
        let last = scrollY;
        let still = 0;
        const f = () => {
          still = scrollY === last ? still + 1 : 0;
          last = scrollY;
          if (still >= 10) done(null);
          else requestAnimationFrame(f);
        };
        requestAnimationFrame(f);
      }),
  );
const changes = (page) => page.evaluate(() => window.__changes);

/** The state a cancelled or ignored drag must leave exactly as it was. */
const state = (page) =>
  page.evaluate(() => {
    const el = document.querySelector("washing-machine-sim");
    const canvas = el.shadowRoot.querySelector(".scene canvas");
    return {
      params: el.sim.params(),
      playing: el.playing,
      held: el.drag?.held ?? null,
      label: el.shadowRoot.querySelector("[data-drag]").hidden ? null : el.shadowRoot.querySelector("[data-drag]").textContent,
      touchAction: getComputedStyle(canvas).touchAction,
      cursor: getComputedStyle(canvas).cursor,
    };
  });

/** Upward pointer travel (CSS px) that moves the housing from Δy `shown` to about half the other side of the line, within what is drawn unclipped. */
const travel = (h) => {
  const px = h.shown / h.perPx;
  return Math.round(-px - Math.sign(px || 1) * Math.min(20, (0.5 * h.limit) / h.perPx));
};

/** Free-vibration check: after the release, Δy swings through the equilibrium line within two damped periods. */
const swings = (page) =>
  page.evaluate(
    () =>
      new Promise((done) => {
        const el = document.querySelector("washing-machine-sim");
        const d = el.sim.derived();
        const until = (2 * 2 * Math.PI) / (d.dampedFrequency || d.naturalFrequency);
        // From every chart sample of the first two periods, not the frames' ends: a loaded
        // machine may draw a frame or two per period.
        const f = () => {
          if (el.sim.time < until) return void requestAnimationFrame(f);
          const s = el.samples;
          let lo = Infinity;
          let hi = -Infinity;
          for (let k = 0; k < s.length; k++) {
            const i = s.at(k);
            if (s.data.t[i] > until) break;
            lo = Math.min(lo, s.data.dy[i]);
            hi = Math.max(hi, s.data.dy[i]);
          }
          done({ lo, hi, time: el.sim.time });
        };
        f();
      }),
  );

const CASES = [
  { name: "×5, 1 device px per CSS px, light", query: "preset=free", dpr: 1 },
  { name: "×50, HiDPI, dark, after a resize", query: "preset=free&magnification=50&theme=dark", dpr: 2, resize: { width: 800, height: 900 } },
];

for (const c of CASES) {
  test.describe(c.name, () => {
    test.use({ deviceScaleFactor: c.dpr });
    test("a mouse drag of the housing sets Δy(0) to the pointer's travel over the scale, and the run starts there and oscillates", async ({ page }) => {
      const errors = watchErrors(page);
      await page.goto(`/index.html?${c.query}`);
      await ready(page);
      if (c.resize) {
        await page.setViewportSize(c.resize);
        await frames(page, 4);
      }
      await page.evaluate(() => document.querySelector("washing-machine-sim").play());
      await frames(page, 2);
      await recordChanges(page);
      // Grabbed while it plays: the press holds the housing where it was drawn, and the run pauses.
      const at = await housing(page);
      await page.mouse.move(at.x, at.y);
      await page.mouse.down();
      const h = { ...(await housing(page)), x: at.x, y: at.y };
      expect(Math.abs((await page.evaluate(() => document.querySelector("washing-machine-sim").drag.held)) - h.shown)).toBeLessThan(1e-12);
      expect(h.magnification).toBe(c.query.includes("magnification=50") ? 50 : 5);
      const n = travel(h);
      const expected = h.shown + n * h.perPx;
      expect(Math.abs(expected)).toBeLessThan(h.limit);
      const t0 = await page.evaluate(() => document.querySelector("washing-machine-sim").sim.time);
      await page.mouse.move(h.x, h.y - n / 2, { steps: 3 });
      await page.mouse.move(h.x, h.y - n, { steps: 3 });
      await frames(page, 3);
      const held = await page.evaluate(() => {
        const el = document.querySelector("washing-machine-sim");
        return { held: el.drag.held, top: el.panels.scene.housing().top, time: el.sim.time, playing: el.playing, label: el.shadowRoot.querySelector("[data-drag]").textContent, labelShown: el.shadowRoot.querySelector("[data-drag]").checkVisibility() };
      });
      // Held: paused, the housing drawn where the pointer took it, the value shown.
      expect(held.playing).toBe(false);
      expect(held.time).toBe(t0);
      // Pointer coordinates are single precision in Chromium: to a thousandth of a CSS px.
      expect(Math.abs(held.held - expected)).toBeLessThan(1e-3 * h.perPx);
      expect(Math.abs(held.top - (h.top - n))).toBeLessThan(1e-3);
      expect(held.labelShown).toBe(true);
      const shownMm = Number(/^Δy\(0\) = (-?[\d.]+) mm$/.exec(held.label)?.[1]);
      expect(Math.abs(shownMm - expected * 1000)).toBeLessThanOrEqual(0.05);

      // Clamped where the scene would start clipping it (far inside the API's ±1e3 m), either way; then back.
      for (const dir of [1, -1]) {
        await page.mouse.move(h.x, h.y - dir * 3 * (h.limit / h.perPx), { steps: 3 });
        expect(await page.evaluate(() => document.querySelector("washing-machine-sim").drag.held)).toBeCloseTo(dir * h.limit, 12);
      }
      await page.mouse.move(h.x, h.y - n, { steps: 3 });
      await page.mouse.up();
      await expect.poll(() => changes(page).then((l) => l.length)).toBe(1);
      const [r] = await changes(page);
      const set = Number(expected.toPrecision(4));
      expect(r.params.initialDisplacement).toBe(set);
      expect(Math.abs(set - expected)).toBeLessThanOrEqual(5e-4 * Math.abs(expected)); // a small fraction of a pixel
      expect(r.params.initialVelocity).toBe(0);
      expect(r.time).toBe(0);
      expect(r.displacement).toBe(set);
      expect(r.velocity).toBe(0);
      expect(r.playing).toBe(true);
      // The controls follow: the Δy(0) number box shows the value set.
      const w = page.locator("washing-machine-sim");
      await expect(w.locator(`.field[data-key="initialDisplacement"] input[type="text"]`)).toHaveValue(String(Number(set.toPrecision(5))));
      await expect(w.locator("[data-live]")).toContainText("a free vibration");
      // A free vibration: through the equilibrium line and back.
      const s = await swings(page);
      expect(Math.sign(s.lo)).not.toBe(Math.sign(s.hi));
      expect(Math.max(Math.abs(s.lo), Math.abs(s.hi))).toBeLessThanOrEqual(Math.abs(set) * (1 + 1e-9));
      expect(errors).toEqual([]);
    });
  });
}

test("with the drum turning, the release starts a forced vibration from the dragged Δy(0), at rest", async ({ page }) => {
  const errors = await open(page, "spin", null);
  const before = await page.evaluate(() => document.querySelector("washing-machine-sim").sim.params());
  expect(before.initialVelocity).not.toBe(0); // the preset starts on its steady motion
  const h = await housing(page);
  const n = travel(h);
  await page.mouse.move(h.x, h.y);
  await page.mouse.down();
  await page.mouse.move(h.x, h.y - n, { steps: 4 });
  await page.mouse.up();
  await expect.poll(() => changes(page).then((l) => l.length)).toBe(1);
  const [r] = await changes(page);
  // The grab point's Δy was read while the run played; the housing is held from the first pointerdown, so compare with the box at release.
  expect(r.params.initialVelocity).toBe(0);
  expect(r.displacement).toBe(r.params.initialDisplacement);
  expect(r.time).toBe(0);
  expect(r.params.drumSpeed).toBe(before.drumSpeed);
  await expect(page.locator("washing-machine-sim [data-live]")).toContainText("a forced vibration");
  await frames(page, 20);
  const later = await page.evaluate(() => ({ t: document.querySelector("washing-machine-sim").sim.time, speed: document.querySelector("washing-machine-sim").sim.drumSpeedNow }));
  expect(later.t).toBeGreaterThan(0);
  expect(later.speed).toBeGreaterThan(0);
  expect(errors).toEqual([]);
});

test("a drag that starts outside the housing does nothing; the cursor offers grab only over the housing", async ({ page }) => {
  const errors = await open(page, "free", true);
  const canvas = page.locator("washing-machine-sim .scene canvas");
  await expect(canvas).toHaveAccessibleDescription(/The housing can be dragged up or down/);
  const h = await housing(page);
  const before = await state(page);
  expect(before.playing).toBe(true);
  await page.mouse.move(h.x, h.y);
  expect((await state(page)).cursor).toBe("grab");
  await page.mouse.move(h.outside.x, h.outside.y);
  expect((await state(page)).cursor).toBe("auto");
  await page.mouse.down();
  await page.mouse.move(h.outside.x, h.outside.y - 40, { steps: 4 });
  await page.mouse.move(h.x, h.y - 40, { steps: 4 }); // across the housing, still not a grab
  const during = await state(page);
  expect(during.held).toBeNull();
  expect(during.playing).toBe(true);
  await page.mouse.up();
  await frames(page, 3);
  expect(await state(page)).toMatchObject({ params: before.params, playing: true, held: null, label: null });
  expect(await changes(page)).toEqual([]);
  expect(errors).toEqual([]);
});

test("Escape while dragging, and a click that never moved, put everything back as it was", async ({ page }) => {
  const errors = await open(page, "free", true);
  const h = await housing(page);
  const before = await state(page);
  await page.mouse.move(h.x, h.y);
  await page.mouse.down();
  await page.mouse.move(h.x, h.y + 15, { steps: 3 });
  const during = await state(page);
  expect(during.held).not.toBeNull();
  expect(during.playing).toBe(false);
  expect(during.touchAction).toBe("none");
  expect(during.cursor).toBe("grabbing");
  expect(during.label).toMatch(/^Δy\(0\) = /);
  await page.keyboard.press("Escape");
  expect(await state(page)).toMatchObject({ params: before.params, playing: true, held: null, label: null, touchAction: before.touchAction });
  await page.mouse.move(h.x, h.y + 30, { steps: 2 });
  await page.mouse.up();
  expect((await state(page)).params).toEqual(before.params);
  // A press and release on the spot is a click, not a drag.
  const h2 = await housing(page);
  await page.mouse.move(h2.x, h2.y);
  await page.mouse.down();
  await page.mouse.up();
  expect(await state(page)).toMatchObject({ params: before.params, playing: true, held: null });
  // The scene hidden while the housing is held: the drag ends as if cancelled, not at the clamp.
  const h3 = await housing(page);
  await page.mouse.move(h3.x, h3.y);
  await page.mouse.down();
  await page.mouse.move(h3.x, h3.y - 30, { steps: 3 });
  expect((await state(page)).held).not.toBeNull();
  await page.evaluate(() => document.querySelector("washing-machine-sim").setAttribute("panels", "chart controls"));
  await page.mouse.move(h3.x, h3.y - 40, { steps: 2 });
  await page.mouse.up();
  expect(await state(page)).toMatchObject({ params: before.params, playing: true, held: null });
  expect(await changes(page)).toEqual([]);
  expect(errors).toEqual([]);
});

test.describe("touch", () => {
  test.use({ hasTouch: true, isMobile: true, viewport: { width: 390, height: 844 }, deviceScaleFactor: 3 });

  /**
   * One finger down at (x, ys[0]), moved through the heights ys (CSS px, a
   * few touchMoves each), then lifted (or cancelled); what was held before it lifted.
   */
  async function swipe(cdp, page, x, ys, end = "touchEnd") {
    await cdp.send("Input.dispatchTouchEvent", { type: "touchStart", touchPoints: [{ x, y: ys[0] }] });
    for (let k = 1; k < ys.length; k++) {
      for (let i = 1; i <= 5; i++) {
        await cdp.send("Input.dispatchTouchEvent", { type: "touchMove", touchPoints: [{ x, y: ys[k - 1] + ((ys[k] - ys[k - 1]) * i) / 5 }] });
        await frames(page, 1);
      }
    }
    const held = await page.evaluate(() => ({ held: document.querySelector("washing-machine-sim").drag.held, scrollY }));
    await cdp.send("Input.dispatchTouchEvent", { type: end, touchPoints: [] });
    return held;
  }

  test("a finger drags the housing (the page does not scroll), one elsewhere on the scene scrolls the page, and a cancelled touch changes nothing", async ({ page }) => {
    const errors = await open(page, "free", false);
    const cdp = await page.context().newCDPSession(page);

    // Elsewhere on the scene: the page scrolls, the run is untouched.
    const before = await state(page);
    const y0 = await page.evaluate(() => scrollY);
    const h0 = await housing(page);
    const away = await swipe(cdp, page, h0.outside.x, [h0.outside.y, h0.outside.y - 80]);
    expect(away.held).toBeNull();
    await expect.poll(() => page.evaluate(() => scrollY)).toBeGreaterThan(y0);
    expect((await state(page)).params).toEqual(before.params);
    // Room to scroll either way, so a drag that let the page scroll would show (after the fling has settled).
    await settle(page);
    await page.evaluate(() => scrollTo(0, 120));
    await frames(page, 2);
    expect(await page.evaluate(() => scrollY)).toBe(120);

    // A cancelled touch on the housing: everything as it was.
    const h1 = await housing(page);
    const cancelled = await swipe(cdp, page, h1.x, [h1.y, h1.y + 60, h1.y - travel(h1)], "touchCancel");
    expect(cancelled.held).not.toBeNull();
    expect(await state(page)).toMatchObject({ params: before.params, playing: false, held: null, label: null });

    // On the housing: it follows the finger, the page stays put, and the release sets Δy(0).
    const h = await housing(page);
    const n = travel(h);
    const expected = h.shown + n * h.perPx;
    const y1 = await page.evaluate(() => scrollY);
    // Well past the scroll slop first (60 px down: clamped where the scene stops drawing it unclipped), then to its place.
    const held = await swipe(cdp, page, h.x, [h.y, h.y + 60, h.y - n]);
    expect(Math.abs(held.held - expected)).toBeLessThan(1e-3 * h.perPx);
    expect(held.scrollY).toBe(y1);
    await expect.poll(() => changes(page).then((l) => l.length)).toBe(1);
    const [r] = await changes(page);
    expect(r.params.initialDisplacement).toBe(Number(expected.toPrecision(4)));
    expect(r.displacement).toBe(r.params.initialDisplacement);
    expect(r.time).toBe(0);
    expect(r.playing).toBe(true);
    expect(await page.evaluate(() => scrollY)).toBe(y1);
    const s = await swings(page);
    expect(Math.sign(s.lo)).not.toBe(Math.sign(s.hi));
    expect(errors).toEqual([]);
  });
});

test("the first press, before the drag's module is here, still grabs the housing: its events are kept and handed over", async ({ page }) => {
  const errors = watchErrors(page);
  // A slow network: drag.js arrives well after the press, the moves and the release.
  await page.route("**/src/tools/drag.js", async (route) => {
    await new Promise((ok) => setTimeout(ok, 600));
    await route.continue();
  });
  await page.goto("/index.html?preset=free");
  await page.waitForFunction(() => {
    const el = document.querySelector("washing-machine-sim");
    return el?.sim && Number.isFinite(el.firstFrameAt) && el.panels.scene.housing();
  });
  await page.evaluate(() => document.querySelector("washing-machine-sim").pause());
  await recordChanges(page);
  const h = await housing(page);
  expect(await page.evaluate(() => document.querySelector("washing-machine-sim").drag)).toBeNull();
  await page.mouse.move(h.x, h.y);
  await page.mouse.down();
  await page.mouse.move(h.x, h.y - 20, { steps: 4 });
  await page.mouse.up();
  // Handed over when the module came: the release set Δy(0) where the pointer let go, and the run plays from there.
  await page.waitForFunction(() => window.__changes.length > 0, null, { timeout: 60_000 });
  const [change] = await changes(page);
  // 20 px up from where it was drawn, kept to 4 significant digits on release.
  const want = h.shown + 20 * h.perPx;
  expect(Math.abs(change.params.initialDisplacement - want)).toBeLessThanOrEqual(Math.abs(want) * 5e-4);
  expect(change.playing).toBe(true);
  expect(errors).toEqual([]);
});
