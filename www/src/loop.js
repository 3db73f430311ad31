// One requestAnimationFrame loop for every widget on the page. Each widget's
// frame runs guarded: if it throws, that widget is stopped and told why
// (`halt`), and every other widget keeps running. The next frame is asked
// for before any widget runs, so nothing a widget does can end the loop.

const MAX_FRAME = 0.1; // s of wall time integrated per frame at most (tab switches, stalls)

/** @typedef {{ frame(dt: number): void, halt(err: unknown): void }} Runner */

/** @type {Set<Runner>} */
const running = new Set();
let rafHandle = 0;
let lastFrame = 0;

function tick(now) {
  const dt = lastFrame ? Math.min((now - lastFrame) / 1000, MAX_FRAME) : 1 / 60;
  lastFrame = now;
  rafHandle = requestAnimationFrame(tick);
  for (const w of running) {
    try {
      w.frame(dt);
    } catch (err) {
      running.delete(w);
      try {
        w.halt(err);
      } catch (e) {
        console.error("washing-machine-sim: a widget could not report its error", e);
      }
    }
  }
  if (!running.size) {
    cancelAnimationFrame(rafHandle);
    rafHandle = 0;
    lastFrame = 0;
  }
}

/** Adds a widget to the loop or takes it out. @param {Runner} w @param {boolean} on */
export function run(w, on) {
  if (on) running.add(w);
  else running.delete(w);
  if (running.size && !rafHandle) {
    lastFrame = 0;
    rafHandle = requestAnimationFrame(tick);
  }
}

document.addEventListener("visibilitychange", () => {
  lastFrame = 0; // a hidden tab resumes where it was, not with one huge step
});
