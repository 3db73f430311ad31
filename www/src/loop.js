// One requestAnimationFrame loop for every widget on the page. Each widget's
// frame runs guarded: if it throws, that widget is stopped and told why
// (`halt`), and every other widget keeps running. The next frame is asked
// for before any widget runs, so nothing a widget does can end the loop.
//
// Frame pacing. Each frame integrates the wall time since the last one, so
// simulated time keeps up with real time however often the engine draws, up
// to a cap per frame that absorbs stalls (a modal dialog, a debugger, a
// swapping machine). The cap is MAX_FRAME while the page is visible: a
// software-rendered engine that manages 3 frames/s still runs in real time
// (the integrator is exact, so a long step is as accurate as a short one). A
// hidden page gets no frames, and its first frame back is a normal one. Below
// 1 / MAX_FRAME frames/s, or after a stall, simulated time falls behind; the
// loop keeps the fraction of real time kept (`pace`) over the last few
// seconds, and the widget says so beside its buttons while it is under PACE_OK.
//
// Not the page's focus: a student watching the textbook in one window while
// writing in another expects real time, and an LMS iframe never has focus
// while its parent page does.

// One readout clock for every widget. Text in the DOM (readouts, the pace
// note, the screen-reader words and tables) changes only in the frames this
// clock marks, in all widgets together: each change makes the engine
// recompute style and layout for the whole page, so forty widgets on phases
// of their own would change the DOM in almost every frame. The numbers every
// 250 ms (as often as a reader can follow them), the words every 1 s.

const MAX_FRAME = 0.5; // s of wall time integrated per frame at most
const READOUT_MS = 250;
const WORDS_EVERY = 4; // readout ticks per update of the words (1 s)

/**
 * What a frame is for, beside the motion: readouts (numbers), and words too.
 * @typedef {{ readouts: boolean, words: boolean }} Tick
 */
/** The frame being run: given to every widget's `frame`. @type {Tick} */
const clock = { readouts: false, words: false };
/** A frame outside the loop (a step, a redraw, a test's frame): everything is brought up to date. @type {Tick} */
export const EVERY = Object.freeze({ readouts: true, words: true });
let readoutAt = -Infinity;
let readoutTicks = 0;
const PACE_TIME = 3; // s, the memory of the pace averages
export const PACE_OK = 0.9; // below this fraction of real time the widget says it is slow

/** @typedef {{ frame(dt: number, tick: Tick): void, halt(err: unknown): void }} Runner */

/** @type {Set<Runner>} */
const running = new Set();
let rafHandle = 0;
let lastFrame = 0;
// Exponentially weighted sums of wall time, simulated (integrated) time and frames.
let wall = 0;
let kept = 0;
let frames = 0;

/**
 * The loop's pace over the last few seconds: `ratio` the fraction of real time
 * that was integrated (1 when it keeps up), `fps` the frames per second drawn.
 */
export function pace() {
  return wall > 0.5 ? { ratio: kept / wall, fps: frames / wall } : { ratio: 1, fps: NaN };
}

function tick(now) {
  const raw = lastFrame ? (now - lastFrame) / 1000 : 1 / 60;
  const dt = Math.min(raw, MAX_FRAME);
  if (lastFrame && raw > 0) {
    const keep = Math.exp(-raw / PACE_TIME);
    wall = wall * keep + raw;
    kept = kept * keep + dt;
    frames = frames * keep + 1;
  }
  lastFrame = now;
  // A frame a little early (60 Hz frames are 16.7 ms, not 250 / 15) still counts.
  clock.readouts = now - readoutAt >= READOUT_MS - 8;
  clock.words = false;
  if (clock.readouts) {
    readoutAt = now;
    clock.words = readoutTicks++ % WORDS_EVERY === 0;
  }
  rafHandle = requestAnimationFrame(tick);
  for (const w of running) {
    try {
      w.frame(dt, clock);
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
    restartPace();
  }
}

/** A fresh start (nothing playing, or the page hidden): no frame since, no pace to report. */
function restartPace() {
  lastFrame = 0;
  wall = kept = frames = 0;
}

/** Adds a widget to the loop or takes it out. @param {Runner} w @param {boolean} on */
export function run(w, on) {
  if (on) running.add(w);
  else running.delete(w);
  if (running.size && !rafHandle) {
    restartPace();
    rafHandle = requestAnimationFrame(tick);
  }
}

document.addEventListener("visibilitychange", restartPace); // a hidden tab resumes where it was, not with one huge step
