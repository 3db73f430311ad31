// Issue 10, item 4: frame pacing. An engine that draws only a few frames per
// second still runs the simulation in real time, and below what the loop can
// make up the widget says how far behind it is. The page's
// requestAnimationFrame is replaced by a timer at a chosen interval, so
// "a slow engine" is reproducible in any browser. The page's clock is
// Playwright's, paused once the page has started: the frames come when the
// test runs the clock on (`page.clock.runFor`), each at exactly its interval,
// so what is measured is the loop's arithmetic, the same on an idle machine
// and a loaded one (which only takes longer to run the same frames).
import { test, expect } from "./support.mjs";

test.use({ pageClock: true });

/** Loads index.html with frames every `ms` milliseconds of wall time. */
async function slowFrames(page, ms) {
  await page.addInitScript((interval) => {
    let next = 0;
    const timers = new Map();
    window.requestAnimationFrame = (cb) => {
      const id = ++next;
      timers.set(id, setTimeout(() => { timers.delete(id); const now = performance.now(); window.__frameAt = now; cb(now); }, interval));
      return id;
    };
    window.cancelAnimationFrame = (id) => (clearTimeout(timers.get(id)), timers.delete(id));
  }, ms);
  await page.goto("/index.html?preset=resonance");
  await expect
    .poll(() => page.evaluate(() => {
      const el = document.querySelector("washing-machine-sim");
      return !!el?.sim && Number.isFinite(el.firstFrameAt) && el.sim.time > 0;
    }), { message: "the widget started and ran a frame", timeout: 60_000 })
    .toBe(true);
  // From here the page's time moves only when the test runs it on. The clock
  // still runs while the pause is asked for, so it is asked for half a second
  // ahead (a loaded machine once took longer than 1 ms between the two).
  await page.clock.pauseAt(await page.evaluate(() => Date.now() + 500));
  // Past the start: the loop's first frame after it (re)starts is a nominal 1/60 s, and the
  // widget's visibility is settled a few frames in.
  await page.clock.runFor(1000);
}

/** Simulated seconds per second of the time scale between two frames `span` ms apart, and the pace note. */
async function measure(page, span) {
  const start = await page.evaluate(() => ({ t0: document.querySelector("washing-machine-sim").sim.time, w0: window.__frameAt }));
  await page.clock.runFor(span);
  return page.evaluate(async ({ t0, w0 }) => {
    const el = document.querySelector("washing-machine-sim");
    // Between two frames, by their own timestamps, of the chosen time scale (the preset plays in slow motion).
    const ratio = (el.sim.time - t0) / (((window.__frameAt - w0) / 1000) * el.timeScale);
    const note = el.shadowRoot.querySelector('.transport [data-out="pace"]');
    return { ratio, shown: !note.hidden, text: note.textContent, timeScale: el.timeScale, said: el.shadowRoot.querySelector("[aria-live]")?.textContent ?? "" };
  }, start);
}

test("at 3 frames/s the simulation keeps real time and says nothing", async ({ page }) => {
  await slowFrames(page, 300);
  const m = await measure(page, 3000);
  expect(m.timeScale).toBeGreaterThan(0);
  // Every frame's wall time integrated, none lost.
  expect(Math.abs(m.ratio - 1)).toBeLessThan(1e-6);
  expect(m.shown).toBe(false);
});

test("at 1 frame/s it falls behind, and the note says by how much; paused, the note goes", async ({ page }) => {
  await slowFrames(page, 1000);
  await page.clock.runFor(2500); // the pace is averaged over a few seconds
  const m = await measure(page, 3000);
  // Half a second integrated per second of wall time.
  expect(m.ratio).toBeGreaterThan(0.4);
  expect(m.ratio).toBeLessThan(0.6);
  expect(m.shown).toBe(true);
  const pct = Number(/(\d+) %/.exec(m.text)?.[1]);
  expect(Math.abs(pct / 100 - 0.5)).toBeLessThan(0.1);
  // The rate it names is the one it measured.
  const rate = Number(/Slower than real time: \d+ % \(this browser draws (\d\.\d) frames\/s\)/.exec(m.text)?.[1]);
  expect(rate).toBeGreaterThanOrEqual(0.8);
  expect(rate).toBeLessThanOrEqual(1.1);
  await page.locator("washing-machine-sim").locator('.transport [data-act="play"]').click();
  await page.clock.runFor(1000);
  await expect(page.locator("washing-machine-sim").locator('.transport [data-out="pace"]')).toBeHidden();
});

test("a long frame is stepped in calls the simulation accepts, even where maxStep is short", async ({ page }) => {
  await slowFrames(page, 700);
  const start = await page.evaluate(() => {
    const el = document.querySelector("washing-machine-sim");
    el.setAttribute("time-scale", "1");
    // Stiff, light and fast, spinning up: maxStep ≈ 0.34 s, under the 0.5 s a frame may integrate.
    el.setParams({ stiffness: 1e9, washerMass: 0.1, drumMass: 0.02, clothesMass: 0.004, damping: 0, drumSpeed: 9000, spinUpTime: 1e4 });
    return { maxStep: el.sim.maxStep, t0: el.sim.time, w0: performance.now() };
  });
  await page.clock.runFor(3500);
  const out = await page.evaluate(({ maxStep, t0, w0 }) => {
    const el = document.querySelector("washing-machine-sim");
    return { maxStep, ratio: (el.sim.time - t0) / ((performance.now() - w0) / 1000), halted: el.halted, problems: el.shadowRoot.querySelector("[data-problems]").textContent };
  }, start);
  expect(out.maxStep).toBeLessThan(0.5);
  expect(out.halted).toBeFalsy();
  expect(out.problems).toBe("");
  // 0.5 s of every 0.7 s frame.
  expect(out.ratio).toBeGreaterThan(0.55);
  expect(out.ratio).toBeLessThan(0.85);
});
