// What the browser specs share: waiting for the widgets with a message that
// names what was awaited, collecting page errors, and moving the page's time
// on without waiting for the wall clock. No test sleeps:
//
//   advance(page, ms)  runs the running widgets' own frames for `ms` of their
//                      time, now (the widget's frame stepping): the same
//                      motion on an idle machine and a loaded one;
//   frames(page, n)    waits for n of the page's own animation frames, for a
//                      check that nothing moves while frames go by, or that
//                      the engine has painted;
//   tick(page, ms)     with `test.use({ pageClock: true })`, runs Playwright's
//                      clock on by `ms`, firing every timer and frame of that
//                      span at once (for what runs on timers: the notebook
//                      module's sample sync, the pace of slow frames).
import { test as base, expect } from "@playwright/test";

export { expect };

/**
 * Playwright's `test`, with `pageClock`: when true, the page's clock (Date,
 * performance.now, timers, requestAnimationFrame) is Playwright's, installed
 * before the first navigation and running at the wall's pace until a test
 * pauses it or `tick`s it on.
 */
export const test = base.extend({
  pageClock: [false, { option: true }],
  page: async ({ page, pageClock }, use) => {
    if (pageClock) {
      await page.clock.install();
      clocked.add(page);
    }
    await use(page);
  },
});
/** The pages whose clock is Playwright's. @type {WeakSet<import("@playwright/test").Page>} */
const clocked = new WeakSet();

/** How long a page may take to load and start its widgets on a busy machine. */
export const READY_MS = 60_000;

/**
 * Waits until every widget on the page (or frame) has its simulation and has
 * drawn its first frame; fails naming what was awaited and how far it got.
 * @param {import("@playwright/test").Page | import("@playwright/test").Frame} where
 * @param {{ count?: number, timeout?: number }} [opts] `count`: at least so many widgets
 */
export async function ready(where, { count = 1, timeout = READY_MS } = {}) {
  const state = () =>
    where.evaluate((n) => {
      const all = [...document.querySelectorAll("washing-machine-sim")];
      const started = all.filter((el) => el.sim && Number.isFinite(el.firstFrameAt)).length;
      return { ok: all.length >= n && started === all.length, all: all.length, started };
    }, count);
  let last = { all: 0, started: 0 };
  try {
    await expect.poll(async () => ((last = await state()), last.ok), { timeout, intervals: [50, 100, 250] }).toBe(true);
  } catch {
    throw new Error(`waited ${timeout / 1000} s for ${count > 1 ? `${count} widgets` : "the widgets"} on ${where.url()} to start and draw: ${last.started} of ${last.all} had`);
  }
}

/**
 * Runs the page's clock (Playwright's, with `test.use({ pageClock: true })`)
 * on by `ms`, firing every timer and animation frame of the span at once.
 * @param {import("@playwright/test").Page} page
 */
export async function tick(page, ms) {
  if (!clocked.has(page)) throw new Error("tick() needs the page's clock: test.use({ pageClock: true })");
  await page.clock.runFor(ms);
}

/**
 * Moves every running widget of the page (or frame) on by `ms` of its own
 * time, now: each one the shared loop would run (playing, on screen, not
 * stopped or printing) gets the frames of those `ms` at 60 frames/s through
 * its `frame()`, with the readout clock the loop gives (numbers every 15
 * frames, words every 60), and then the engine paints one frame of its own.
 * What the widgets show is the same on any machine; only the wall time it
 * takes differs. A widget that is paused or parked does not move, as with
 * the loop.
 * @param {import("@playwright/test").Page | import("@playwright/test").Frame} where
 */
export async function advance(where, ms) {
  await where.evaluate(async (span) => {
    const running = [...document.querySelectorAll("washing-machine-sim")].filter(
      (/** @type {any} */ el) => el.playing && el.visible && el.sim && !el.halted && !el.live,
    );
    const n = Math.round((span / 1000) * 60);
    const w = /** @type {any} */ (window);
    for (let i = 1; i <= n; i++) {
      // The readout clock counts on across calls, as the loop's does.
      const k = (w.__advanced = (w.__advanced ?? 0) + 1);
      const tick = { readouts: k % 15 === 0, words: k % 60 === 0 };
      for (const el of running) /** @type {any} */ (el).frame(1 / 60, tick);
    }
    await new Promise((done) => requestAnimationFrame(() => done(undefined)));
  }, ms);
}

/**
 * Waits for `n` of the page's own animation frames, however long they take:
 * for a test that holds that nothing happens while frames go by.
 * @param {import("@playwright/test").Page | import("@playwright/test").Frame} where
 */
export async function frames(where, n) {
  await where.evaluate(
    (count) =>
      new Promise((done) => {
        let k = 0;
        const step = () => (++k >= count ? done(undefined) : requestAnimationFrame(step));
        requestAnimationFrame(step);
      }),
    n,
  );
}

/** Every uncaught error and console error or warning on the page, for a test to assert empty. */
export function pageErrors(page) {
  /** @type {string[]} */
  const seen = [];
  page.on("pageerror", (e) => seen.push(`uncaught: ${e.message}`));
  page.on("console", (m) => {
    if (m.type() === "error" || m.type() === "warning") seen.push(`console ${m.type()}: ${m.text()}`);
  });
  return seen;
}
