// The panels as plug-ins. Each panel is one module exporting `make(host, box,
// id)`, which builds the panel's DOM inside its box (markup.js gives every
// panel a box with its heading, so the layout and a "Loading…" stand before
// the module arrives) and returns an object with this one interface:
//
//   name        the `panels` token it answers to
//   surface     its canvas (a Surface, draw/canvas.js), or null; the element
//               fits it to its box and counts its generation (never blank)
//   plot        the drawing object (for the cursor, the axes and tests)
//   draw(f)     per frame: what it shows at frame `f` (a Frame, below). Its
//               static layer (axes, grid, curves, captions) is drawn once per
//               change of size, theme, parameters or data range (Layer.stale
//               in draw/canvas.js), never partially restored
//   setCurve(h) optional: the parameters or an axis changed
//   setCompare(h) optional: the comparison changed (or came, or went)
//   reset()     optional: the run restarted (traces and books are cleared)
//   trail(r, x, replace, h)
//               optional: a new point of the measured amplitude X(r) while
//               the drum speed changes (the response, transmissibility, phase)
//   describe(s) optional: its words for screen readers (and its hidden
//               table), on the words clock of src/loop.js, never per frame
//   housing()   the scene's only: where it last drew the housing (the drag's)
//   csv         optional: { act, file, text(h, csv) }: the CSV its button
//               downloads (csv: the tools/csv.js module, loaded for it)
//
// The scene, the chart and the response are in the element's bundle; the
// others are loaded by `import()` the first time a figure on the page shows
// one (each module fetched once, whatever the number of widgets). The
// single-file and notebook builds carry them inline.
//
// A panel reads the host's state (the element: sim, current, derived,
// sampling, samples, colors, overlays, magnification, timeScale,
// compareLabel, comparison) and never changes the run.

import * as scene from "./scene.js";
import * as chart from "./chart.js";
import * as response from "./response.js";

/**
 * @typedef {object} Panel
 * @property {string} name
 * @property {import("../draw/canvas.js").Surface | null} surface
 * @property {any} plot
 * @property {(f: Frame) => void} draw
 * @property {(host: any) => void} [setCurve]
 * @property {(host: any) => void} [setCompare]
 * @property {() => void} [reset]
 * @property {(r: number, x: number, replace: boolean, host: any) => void} [trail]
 * @property {(s: Words) => void} [describe]
 * @property {{act: string, file: string, text: (host: any, csv: typeof import("../tools/csv.js")) => string}} [csv]
 * @property {() => {left: number, top: number, width: number, height: number, eqY: number, pxPerM: number, magnification: number, limit: number} | null} [housing] the scene's only: where its housing was last drawn
 */
/**
 * What the words are made from (src/describe.js): the simulation, the
 * chart's samples and window, ω_n, the measured amplitude, and the rest.
 * @typedef {{sim: any, samples: import("./chart.js").SampleBuffer, window: number, wn: number, measured: number, magnification: number, hop: boolean, compare: {sim: any, label: string} | null} & ReturnType<typeof import("../describe.js").windowStats>} Words
 */

/** A panel module: makes the panel inside its box. @typedef {{make: (host: any, box: HTMLElement, id: string) => Panel}} PanelModule */

/** The modules in the element's bundle, by panel. @type {Record<string, PanelModule>} */
const loaded = { scene, chart, response };

/** The modules loaded on demand, by panel. @type {Record<string, () => Promise<PanelModule>>} */
const LAZY = {
  equation: () => import("./equation.js"),
  energy: () => import("./energy.js"),
  // Both draw with ratio-plot.js: asked for beside them, so it costs no second round trip.
  transmissibility: () => Promise.all([import("./transmissibility.js"), import("./ratio-plot.js")]).then(([m]) => m),
  phase: () => Promise.all([import("./phase.js"), import("./ratio-plot.js")]).then(([m]) => m),
};

/** The panels whose module comes on demand. */
export const LAZY_PANELS = Object.keys(LAZY);

/** @type {Record<string, Promise<unknown>>} */
const loads = {};

/** The module of panel `name` if it is here, else null. @param {string} name */
export const panelModule = (name) => loaded[name] ?? null;

/**
 * Loads the modules `names` need; resolves when every one is here. A module
 * that fails is asked for again the next time (the promise is forgotten).
 * @param {string[]} names
 */
export function loadPanels(names) {
  return Promise.all(
    names
      .filter((n) => !loaded[n] && LAZY[n])
      .map(
        (n) =>
          (loads[n] ??= LAZY[n]().then(
            (mod) => (loaded[n] = mod),
            (err) => {
              delete loads[n];
              throw err;
            },
          )),
      ),
  );
}

/**
 * One frame's shared readings, made once per draw and reused (no allocation
 * per frame): the simulation, parameters, derived values and colours, the
 * drum speed now and r, and two readings that cost crossings, taken only if
 * a panel asks for them (the measured amplitude and the theory's X now).
 */
export class Frame {
  constructor(host) {
    this.host = host;
    this.sim = null;
    this.p = null;
    this.d = null;
    this.colors = null;
    this.tick = null;
    this.speed = 0;
    this.rNow = 0;
    this.m = NaN;
    this.x = NaN;
    this.has = 0; // bit 1: m read, bit 2: x read
  }
  /** @param {import("../loop.js").Tick} tick */
  begin(tick) {
    const h = this.host;
    this.sim = h.sim;
    this.p = h.current;
    this.d = h.derived;
    this.colors = h.colors;
    this.tick = tick;
    this.speed = this.sim.drumSpeedNow;
    this.rNow = this.speed / this.d.naturalFrequency;
    this.has = 0;
    return this;
  }
  /** The amplitude measured from the motion now, m (NaN below r = 1/4). */
  get measured() {
    if (!(this.has & 1)) (this.m = this.host.measured()), (this.has |= 1);
    return this.m;
  }
  /** The theory's steady amplitude at the drum speed now, m. */
  get xNow() {
    if (!(this.has & 2)) (this.x = this.sim.steadyAmplitudeAt(this.speed)), (this.has |= 2);
    return this.x;
  }
}
