// Printing: every widget on the page swaps in a still for as long as the
// page is printed (or print-previewed, or emulated as print), then goes back
// to its live run exactly where it was. Both `beforeprint` and
// `matchMedia("print")` are listened to: browsers differ in which comes
// first, and tools that emulate print media fire only the second.

import { Simulation } from "../../pkg/washing_machine_sim.js";
import { Sampling } from "../sampling.js";
import { ResponsePlot } from "../panels/response.js";

/** @type {Set<{ beforePrint(): void, afterPrint(): void }>} */
const widgets = new Set();
let listening = false;

const each = (fn) => () => {
  for (const w of widgets) fn(w);
};
const before = each((w) => w.beforePrint());
const after = each((w) => w.afterPrint());

/**
 * Calls `w.beforePrint()` and `w.afterPrint()` around printing. Each may come
 * twice (the event and the media change), in either order at the end: both
 * must be idempotent, and the first "after" restores.
 */
export function watchPrint(w) {
  widgets.add(w);
  if (listening) return;
  listening = true;
  addEventListener("beforeprint", before);
  addEventListener("afterprint", after);
  matchMedia("print").addEventListener("change", (e) => (e.matches ? before() : after()));
}

export function unwatchPrint(w) {
  widgets.delete(w);
}

/**
 * Swaps in the preset's characteristic moment for the printed page: a
 * second simulation with the same parameters, run from t = 0 to the end of
 * any spin-up plus one chart window (so the chart is full and, after a
 * spin-up, the measured amplitude is traced over the response curve), in
 * light colours. The live run is untouched and comes back after printing.
 * @param {any} el the element
 */
export function printStill(el) {
  el.cursors?.hide();
  if (el.live || !el.sim || el.halted) return;
  const response = el.panels.response;
  try {
    const params = el.sim.params();
    const still = new Simulation(params);
    el.live = { sim: el.sim, sampling: el.sampling, samples: el.samples, plot: response.plot, dTheta: el.dTheta };
    el.sim = still;
    el.sampling = new Sampling();
    el.sampling.fixedWindow = el.live.sampling.fixedWindow;
    el.samples = el.sampling.samples;
    response.plot = new ResponsePlot();
    response.plot.rRange = el.live.plot.rRange;
    response.setCurve(el);
    response.setCompare(el);
    el.sampling.setTimeScale(el.timeScale, 0);
    el.panels.chart.plot.reset();
    const frame = el.timeScale / 60;
    const until = Math.max(params.spinUpTime, 0) + el.sampling.window - frame;
    const chunk = el.sampling.window / 50;
    el.advance(0);
    while (still.time < until - 1e-12) el.advance(Math.min(chunk, until - still.time));
    el.advance(frame); // the last step one frame long, so the drum's blur is a frame's
    el.updateRunning();
    // The print sheet is light whatever the screen's theme; the canvases follow it.
    el.useTheme("light");
    el.draw();
    el.readouts(true);
  } catch (err) {
    liveAgain(el);
    console.warn("washing-machine-sim: no still for printing:", err);
  }
}

/** Back to the live run, as it was, after printing. @param {any} el the element */
export function liveAgain(el) {
  const live = el.live;
  if (!live) return;
  const still = el.sim;
  el.live = null;
  el.sim = live.sim;
  el.sampling = live.sampling;
  el.samples = live.samples;
  el.dTheta = live.dTheta;
  el.panels.response.plot = live.plot;
  el.panels.chart.plot.reset();
  still.free();
  el.theme = ""; // re-adopt the screen's sheets
  el.themeChanged();
  el.guard(() => {
    el.draw();
    el.readouts(true);
  });
  el.updateRunning();
  // What waited for the live run (a comparison whose module came while printing).
  for (const fn of el.afterPrinting.splice(0)) fn();
}
