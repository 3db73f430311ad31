// <washing-machine-sim>: the embeddable widget. One ES module; import it and
// write the element, as many times per page as you like:
//
//   <script type="module" src="washing-machine-sim.js"></script>
//   <washing-machine-sim preset="spinup" panels="scene chart" autoplay></washing-machine-sim>
//
// Attributes (src/attributes.js has the list and the checks): `preset` (see
// src/presets.js), any simulation parameter by its API name (`drumSpeed="40"`;
// HTML folds it to `drumspeed`, and `drum-speed` works too), `panels` (any of:
// scene chart response controls), `sliders` (by default all but the optional
// gravity and freeLength), `controls` (the parts of the controls kept: any of
// preset transport view sliders readouts), `heading-level` (1 to 6, default
// 3), `theme`, `autoplay` (read once, at start), `time-scale` (1e-3 to 1),
// `magnification` (1 to 1000), and the fixed axes of src/axes.js. Changing
// `preset` restarts the run; changing a parameter applies it mid-run as a
// slider does; the view attributes never touch the run. It fires `wms-change`
// when a user changes it.
//
// Screen readers get one live region (src/live.js), each canvas described in
// words and the data as hidden tables (src/describe.js), refreshed with the
// readouts on one clock shared by every widget on the page (src/loop.js: four
// times a second, the words once a second), never per frame.
//
// The element conducts: the DOM is in src/markup.js, the frame loop in
// src/loop.js, the physics all in the wasm `Simulation`: per frame one
// `advanceSampled` call (the simulation stops at each chart sample time
// itself and leaves the records in wasm memory) and a few numeric getters.

import init, { Simulation } from "./pkg/washing_machine_sim.js";
import { Surface, readColors } from "./src/canvas.js";
import { drawScene } from "./src/scene.js";
import { StripChart } from "./src/chart.js";
import { Sampling, WINDOW } from "./src/sampling.js";
import { writeReadouts, writePace, growthRate, HopFlag, minFloorOver, floorAmplitudeAt } from "./src/readouts.js";
import { Announcer, RunWatch } from "./src/live.js";
import { Describer } from "./src/describe.js";
import { ResponsePlot } from "./src/response.js";
import { AXIS_ATTRIBUTES, applyAxis, keepGhost } from "./src/axes.js";
import { PRESETS, DEFAULT_PRESET, presetNamed } from "./src/presets.js";
import * as attrs from "./src/attributes.js";
import { FIELDS, RPM, RPM_LABEL, DEFAULT_SLIDERS, fromSlider, toSlider, labelWithUnit } from "./src/fields.js";
import { widgetDom, showProblems, setHeadingLevel, TIME_SCALES } from "./src/markup.js";
import { styleSheets } from "./src/styles.js";
import { h, rich, plain, setText } from "./src/dom.js";
import { fmt, amplitude, mm, whole } from "./src/numbers.js";
import { run, pace, EVERY } from "./src/loop.js";
import { THEMES, resolveTheme, watchTheme, unwatchTheme } from "./src/theme.js";
import { watchPrint, unwatchPrint } from "./src/print.js";
import { download, responseCsv } from "./src/csv.js";
import { Comparison, DESIGN_KEYS } from "./src/compare.js";
import { HousingDrag } from "./src/drag.js";
import { Cursors } from "./src/cursor.js";

/** For the pages: which query keys may set which attributes, and how to say which it ignored. */
export const { attributesFromQuery, ignoredKeysMessage, applyQuery, queryAfterChange } = attrs;

const { ATTR_TO_KEY, PARAM_KEYS, ALL_PANELS } = attrs;
const SLIDER_NAMES = FIELDS.map((f) => f.key);

/** @type {Promise<unknown> | null} */
let wasmReady = null;
/** The wasm instance's memory, for typed-array views of sample records. */
let memory = /** @type {WebAssembly.Memory | null} */ (null);
/** The module's bytes, when a build carries them inline (the single file); else it is fetched beside this module. */
let wasmBytes = /** @type {Uint8Array | null} */ (null);

/**
 * For the single-file build (www/single.js): use these wasm bytes instead of
 * fetching `pkg/washing_machine_sim_bg.wasm`. Call it in the same task as
 * importing this module; loading waits for a microtask so it can.
 * @param {Uint8Array} bytes
 */
export function useWasmBytes(bytes) {
  wasmBytes = bytes;
}

const loadWasm = () =>
  (wasmReady ??= Promise.resolve()
    .then(() => init({ module_or_path: wasmBytes ?? new URL("./pkg/washing_machine_sim_bg.wasm", import.meta.url) }))
    .then((exports) => {
      memory = exports.memory;
    }));

/**
 * The optional panels, each a module of its own, loaded the first time a
 * widget on the page shows one (`import()`: fetched once per page, whatever
 * the number of widgets; the single-file and notebook builds carry them
 * inline). Which modules a `panels` list needs, and each one once loaded.
 */
const OPTIONAL = {
  equation: () => import("./src/equation.js"),
  energy: () => import("./src/energy-panel.js"),
  ratio: () => import("./src/ratio-plot.js"),
};
/** @type {{equation?: typeof import("./src/equation.js"), energy?: typeof import("./src/energy-panel.js"), ratio?: typeof import("./src/ratio-plot.js")}} */
const optional = {};
/** @type {Record<string, Promise<unknown>>} */
const optionalLoads = {};
/** @param {string[]} panels */
const optionalFor = (panels) =>
  /** @type {(keyof typeof OPTIONAL)[]} */ (["equation", "energy", "ratio"]).filter((m) => (m === "ratio" ? panels.includes("transmissibility") || panels.includes("phase") : panels.includes(m)));
/** Loads the modules `panels` needs; resolves when every one is there. @param {string[]} panels */
function loadOptional(panels) {
  return Promise.all(
    optionalFor(panels).map(
      (m) =>
        (optionalLoads[m] ??= OPTIONAL[m]().then(
          (mod) => (optional[m] = /** @type {any} */ (mod)),
          (err) => {
            delete optionalLoads[m]; // asked for again the next time a figure shows it
            throw err;
          },
        )),
    ),
  );
}

/** @type {Record<string, number> | null} */
let defaults = null;
/** The API's default parameters (read once; the probe is freed at once). */
function defaultParams() {
  if (!defaults) {
    const probe = new Simulation();
    defaults = probe.params();
    probe.free();
  }
  return defaults;
}

/** A preset's full parameter set: defaults, its overrides, and r·ω_n if it asks for a ratio. */
function presetParams(name) {
  const p = presetNamed(name) ?? PRESETS[DEFAULT_PRESET];
  const params = { ...defaultParams(), ...p.params };
  if (p.ratio !== undefined) {
    const probe = new Simulation(params);
    params.drumSpeed = p.ratio * probe.derived().naturalFrequency;
    probe.free();
  }
  return params;
}

const message = (err) => (err instanceof Error ? err.message : String(err));

/** What a widget says when the wasm cannot be loaded: a blocking policy names the directive to add. */
function loadFailure(err) {
  const m = message(err);
  if (/Content Security Policy|wasm-eval|unsafe-eval/i.test(m)) {
    return "This simulation could not start: this page's Content Security Policy does not allow WebAssembly. Add 'wasm-unsafe-eval' to its script-src directive, e.g. script-src 'self' 'wasm-unsafe-eval'.";
  }
  return `This simulation could not start: WebAssembly failed to load (${m}). It needs a current browser with WebAssembly enabled.`;
}

let uid = 0;

export class WashingMachineSim extends HTMLElement {
  static get observedAttributes() {
    return attrs.ELEMENT_ATTRIBUTES;
  }

  constructor() {
    super();
    this.id_ = `wms${++uid}`;
    this.root = this.attachShadow({ mode: "open" });
    /** @type {Simulation | null} */ this.sim = null;
    /** Parameters and derived values, refreshed on every change (not per frame). */
    this.current = null;
    /** What the page asked for before the wasm had loaded: parameters, and play or pause. */
    this.pendingParams = null;
    this.pendingPlay = /** @type {boolean | null} */ (null);
    this.playing = false;
    this.visible = true;
    this.timeScale = 1;
    this.magnification = 10;
    this.overlays = { forcing: true, envelope: true };
    this.sampling = new Sampling();
    /** A second design run alongside, drawn in the same axes (see src/compare.js). */
    this.comparison = new Comparison(this.sampling.compare);
    this.compareLabel = "";
    this.samples = this.sampling.samples;
    this.chart = new StripChart();
    this.response = new ResponsePlot();
    this.ghost = false; // the ghost attribute: keep the previous run faintly after a change
    /** The scene's label boxes in the last frame (CSS px), for tests. */
    this.sceneBoxes = [];
    this.dTheta = 0;
    this.derived = null;
    this.trail = null;
    this.preset = DEFAULT_PRESET;
    /** While a run-down preset runs: the drum speed it stops from (Reset replays it). @type {{from: number} | null} */
    this.runDown = null;
    this.frameCosts = new Float64Array(240);
    this.frameCount = 0;
    this.firstFrameAt = NaN;
    this.hopFlag = new HopFlag();
    this.watch = new RunWatch();
    this.shown = { scene: true, chart: true, response: true, energy: false };
    /** Attribute name → what is wrong with its value. @type {Map<string, string>} */
    this.problems = new Map();
    /** Why the frame loop stopped this widget, or "" while it is healthy. */
    this.halted = "";
    this.resumeAfterHalt = false;
    /** The theme attribute's value (auto, light, dark) and what it resolved to. */
    this.themeSetting = "auto";
    this.theme = "";
    /** While printing: the live run, put aside for the still. */
    this.live = null;
  }

  connectedCallback() {
    if (!this.built) this.build();
    this.io = new IntersectionObserver((entries) => {
      this.visible = entries[entries.length - 1].isIntersecting;
      this.updateRunning();
    });
    this.io.observe(this);
    watchTheme(this);
    // The theme's sheets before anything is measured, so the page is laid
    // out once with them; every canvas measured, then every one sized.
    const adopted = this.adoptTheme();
    const boxes = this.surfaces.map((s) => s.start());
    // A canvas re-attached may come back without its pixels (an engine may
    // drop a detached canvas's bitmap): every one is painted whole again.
    this.surfaces.forEach((s, i) => s.fit(boxes[i]) || s.generation++);
    if (adopted || this.sim) this.guard(() => this.draw());
    watchPrint(this);
    // A widget moved in the page keeps its simulation; only a new one starts,
    // once the wasm and the optional panels it shows are there (loaded side by side).
    // A panel that cannot be loaded is left out (said in the console); the widget runs without it.
    const panels = loadOptional(this.panelList()).catch((err) => console.warn("washing-machine-sim: a panel could not be loaded:", err));
    Promise.all([loadWasm(), panels]).then(
      () => {
        if (!this.isConnected) return;
        if (!this.sim) return this.start();
        // Back in the page: panels asked for while it was out (their modules may have come meanwhile).
        this.guard(() => (this.usePanels(this.panelList()), this.draw()));
        this.updateRunning();
      },
      (err) => this.fail(err),
    );
  }

  disconnectedCallback() {
    run(this, false);
    this.io?.disconnect();
    for (const s of this.surfaces) s.stop();
    unwatchTheme(this);
    unwatchPrint(this);
    this.announcer?.stop();
  }

  /** A preset restarts; a parameter applies mid-run; a view attribute only redraws. */
  attributeChangedCallback(name, old, value) {
    if (!this.sim || old === value) return;
    const resume = this.unhalt(); // a fixed attribute may be what it needed
    this.guard(() => {
      if (name === "preset") this.configure();
      else if (ATTR_TO_KEY.has(name)) this.paramAttribute(name);
      else if (attrs.COMPARE_ATTRIBUTES.includes(name)) this.readCompare();
      else if (name !== "autoplay") this.viewAttribute(name);
      this.showProblems();
      if (resume) this.setPlaying(true);
    });
  }

  /** Runs `fn`; if it throws, this widget stops and says why, and nothing escapes to the page. */
  guard(fn) {
    try {
      fn();
    } catch (err) {
      this.halt(err);
    }
  }

  /** Stops this widget with a message inside it (the frame loop calls this too). */
  halt(err) {
    const wasPlaying = this.playing || this.resumeAfterHalt;
    this.setPlaying(false);
    this.halted = `This widget stopped: ${message(err).replace(/\.$/, "")}. Press Play or Reset to try again.`;
    this.resumeAfterHalt = wasPlaying;
    this.showProblems();
  }

  /**
   * Clears a stop; returns whether the widget was playing when it stopped
   * (kept until it plays again, so a second failure remembers it too).
   */
  unhalt() {
    const resume = !!this.halted && this.resumeAfterHalt;
    this.halted = "";
    return resume;
  }

  /** Re-resolves light or dark (attribute, host marker, OS) and repaints if it changed. */
  themeChanged() {
    if (this.adoptTheme()) this.guard(() => this.draw());
  }

  /** Adopts the sheets of the theme that now applies and reads its colours; true if it changed. */
  adoptTheme() {
    if (!this.built) return false;
    const theme = resolveTheme(this, this.themeSetting);
    if (theme === this.theme) return false;
    this.theme = theme;
    this.root.adoptedStyleSheets = styleSheets(theme);
    this.colors = readColors(this);
    return true;
  }

  // ---- DOM ------------------------------------------------------------------
  build() {
    this.built = true;
    this.root.replaceChildren(widgetDom(this.id_));
    const $ = (sel) => /** @type {HTMLElement} */ (this.root.querySelector(sel));
    this.$ = $;
    this.surfaces = [];
    const surface = (panel) => {
      const canvas = /** @type {HTMLCanvasElement} */ ($(`.${panel} canvas`));
      const s = new Surface(canvas, () => this.guard(() => this.draw()));
      this.surfaces.push(s);
      return s;
    };
    this.sceneSurface = surface("scene");
    this.chartSurface = surface("chart");
    this.responseSurface = surface("response");
    this.energySurface = surface("energy");
    this.trSurface = surface("transmissibility");
    this.phaseSurface = surface("phase");
    // The optional panels, made when first shown (see usePanels).
    /** @type {import("./src/ratio-plot.js").RatioPlot | null} */ this.trPlot = null;
    /** @type {import("./src/ratio-plot.js").RatioPlot | null} */ this.phasePlot = null;
    /** @type {import("./src/energy-panel.js").EnergyPanel | null} */ this.energy = null;
    /** @type {import("./src/equation.js").EquationPanel | null} */ this.equation = null;
    this.colors = null; // read by themeChanged once the sheets are adopted
    this.announcer = new Announcer($("[data-live]"));
    this.describer = new Describer($);
    this.problemText = "";
    this.wire();
    this.wireDrag();
    this.wireCursors();
  }

  /** The element's own inputs; each handler is guarded like a frame. */
  wire() {
    const $ = this.$;
    const on = (el, type, fn) => el.addEventListener(type, (e) => this.sim && this.guard(() => fn(e)));
    const value = (e) => /** @type {HTMLInputElement} */ (e.target).value;
    on(this.root, "click", (e) => {
      // Several buttons share an action (the compact bar repeats play and reset).
      const act = /** @type {HTMLElement} */ (e.target).closest?.("[data-act]")?.getAttribute("data-act");
      if (act === "play") this.setPlaying(!this.playing);
      else if (act === "step") this.singleStep();
      else if (act === "reset") this.userReset();
      else if (act === "spinup") this.spinUp();
      else if (act === "stop") this.stopDrum();
      else if (act === "csv") this.downloadCsv();
      else if (act === "csv-response") this.downloadResponseCsv();
      else if (act === "pin") this.togglePin();
    });
    this.wirePresetMenu(on);
    on($('[data-act="mag"]'), "input", (e) => {
      this.magnification = Math.round(10 ** Number(value(e)));
      this.syncView();
      this.draw();
    });
    on($('[data-act="timescale"]'), "change", (e) => {
      this.setTimeScale(Number(value(e)));
      this.changed(`Time scale ×${fmt(this.timeScale)}.`);
    });
    for (const k of ["forcing", "envelope"]) {
      on($(`[data-act="${k}"]`), "change", (e) => {
        this.overlays[k] = /** @type {HTMLInputElement} */ (e.target).checked;
        this.draw();
      });
    }
    for (const f of FIELDS) {
      const range = /** @type {HTMLInputElement} */ ($(`#${this.id_}-${f.key}-r`));
      const num = /** @type {HTMLInputElement} */ ($(`#${this.id_}-${f.key}-n`));
      on(range, "input", () => this.setParam(f.key, fromSlider(f, Number(range.value)), num));
      on(num, "change", () => this.typed(f.key, num, f.label, 1));
    }
    on($('[data-act="contact"]'), "change", (e) => {
      const free = /** @type {HTMLInputElement} */ (e.target).checked;
      this.sim.setParams({ floorContact: free ? "unilateral" : "fixed" });
      this.paramsChanged();
      this.markModified();
      this.changed(free ? "The feet may now leave the floor: they push on it but never pull." : "The feet are held to the floor, as the notebook's model assumes.");
    });
    const rpm = /** @type {HTMLInputElement} */ ($(`#${this.id_}-rpm`));
    on(rpm, "change", () => this.typed("drumSpeed", rpm, RPM_LABEL, 1 / RPM));
  }

  /** The housing in the scene can be dragged to where a run starts (src/drag.js). */
  wireDrag() {
    this.drag = new HousingDrag(this, this.sceneSurface, this.$(".panel.scene"), this.id_);
  }

  /** The read-off cursors of the plots (src/cursor.js); each shown one is redrawn after the frame's draw. */
  wireCursors() {
    this.cursors = new Cursors(this);
  }

  /**
   * The preset menu loads a preset when the choice is committed, not while
   * the student arrows through it: Chromium (and others) fire `change` on
   * every arrow key of a closed <select>, and each load restarts the run. A
   * change that follows a key which only moves the selection (arrows,
   * Home/End, Page keys, type-ahead) waits for Enter or for the menu to lose
   * focus; Escape puts the loaded preset back. A mouse or touch choice, or
   * one made in the open list (whose keys the page does not see, and which
   * fires one change when it closes), applies at once.
   */
  wirePresetMenu(on) {
    const menu = /** @type {HTMLSelectElement} */ (this.$('[data-act="preset"]'));
    let browsing = false; // the last key only moved the selection
    let pending = false; // a change is waiting for Enter or blur
    const commit = () => {
      pending = false;
      if (menu.value === this.preset || !presetNamed(menu.value)) return;
      this.applyPreset(menu.value, {});
      this.changed(`Preset: ${PRESETS[this.preset].label}.`);
    };
    menu.addEventListener("pointerdown", () => (browsing = false));
    on(menu, "keydown", (e) => {
      const k = /** @type {KeyboardEvent} */ (e);
      if (k.key === "Enter") {
        browsing = false;
        // A choice waiting is loaded; Enter then does not also open the list (Chromium on Linux opens it on Enter).
        if (pending) k.preventDefault();
        commit();
      } else if (k.key === "Escape" && pending) {
        pending = false;
        menu.value = this.preset;
      } else {
        // Alt+arrow, space and F4 open the list, whose keys the page does not see.
        browsing = !k.altKey && (/^(Arrow(Up|Down|Left|Right)|Home|End|Page(Up|Down))$/.test(k.key) || (k.key.length === 1 && k.key !== " "));
      }
    });
    on(menu, "change", () => {
      if (browsing) pending = menu.value !== this.preset;
      else commit();
    });
    on(menu, "blur", () => pending && commit());
  }

  // ---- configuration ----------------------------------------------------------
  start() {
    try {
      this.sim = new Simulation();
    } catch (err) {
      this.fail(err);
      return;
    }
    // wms-ready waits until the widget has started: a handler that pauses,
    // sets parameters or removes the element then has the last word.
    this.starting = true;
    try {
      this.startRun();
    } finally {
      this.starting = false;
    }
    if (this.readyPending) {
      this.readyPending = false;
      this.dispatchEvent(new CustomEvent("wms-ready", { bubbles: true, composed: true }));
    }
  }

  /** start()'s configuration, the parameters set before it, and autoplay. */
  startRun() {
    this.guard(() => {
      this.configure();
      this.showProblems();
    });
    if (this.pendingParams) {
      const values = this.pendingParams;
      this.pendingParams = null;
      try {
        this.sim.setParams(values);
        this.guard(() => this.paramsChanged());
      } catch (err) {
        this.note("setParams", `setParams: ${message(err)}`);
        this.showProblems();
      }
    }
    const reduced = matchMedia("(prefers-reduced-motion: reduce)").matches;
    const autoplay = this.pendingPlay ?? (this.hasAttribute("autoplay") && !reduced);
    if (this.halted) this.resumeAfterHalt = autoplay;
    else this.setPlaying(autoplay);
  }

  /** Reads every attribute: preset and parameters (a fresh run), then the view. */
  configure() {
    this.problems.clear();
    const preset = attrs.readPreset(this.getAttribute("preset"), DEFAULT_PRESET);
    this.note("preset", preset.problem);
    /** @type {Record<string, number | string>} */
    const overrides = {};
    /** Parameter key → [attribute, as written], for messages. @type {Map<string, [string, string]>} */
    const typed = new Map();
    for (const attr of this.getAttributeNames()) {
      const key = ATTR_TO_KEY.get(attr);
      if (!key) continue;
      const raw = this.getAttribute(attr) ?? "";
      const r = attrs.readParam(key, raw, undefined, this.sim);
      if (r.problem) this.note(attr, `${r.problem} (attribute ${attr})`);
      else {
        overrides[key] = r.value;
        typed.set(key, [attr, raw]);
      }
    }
    this.applyPreset(preset.value, overrides, typed);
    this.readCompare();
    for (const name of attrs.VIEW_ATTRIBUTES) this.viewAttribute(name);
  }

  /** A parameter attribute changed mid-run: applied as a slider would be, without a restart. */
  paramAttribute(attr) {
    const key = /** @type {string} */ (ATTR_TO_KEY.get(attr));
    this.problems.delete(attr);
    let raw = this.getAttribute(attr);
    if (raw === null) {
      // Removed: another spelling of the same parameter, else the preset's value.
      const other = this.getAttributeNames().find((a) => a !== attr && ATTR_TO_KEY.get(a) === key);
      if (other) return this.paramAttribute(other);
      raw = String(presetParams(this.preset)[key]);
    }
    const r = attrs.readParam(key, raw, undefined, this.sim);
    if (r.problem) return this.note(attr, `${r.problem} (attribute ${attr})`);
    try {
      this.sim.setParams({ [key]: r.value });
    } catch (err) {
      return this.note(attr, `${attrs.refusal(key, raw, err)} (attribute ${attr})`);
    }
    this.paramsChanged();
  }

  /** One view attribute (or its absence, which means the preset's choice). */
  viewAttribute(name) {
    const raw = this.getAttribute(name);
    this.problems.delete(name);
    if (AXIS_ATTRIBUTES.includes(name)) return this.axesAttribute(name);
    if (name === "window") {
      // The chart's span, s of simulated time; absent: 5 wall-clock seconds' worth at the time scale.
      const r = raw === null ? { value: null } : attrs.readRange(name, raw, WINDOW, " s");
      this.note(name, r.problem);
      if (r.value === undefined || r.value === this.sampling.fixedWindow) return;
      this.sampling.setWindow(r.value, this.sim.time);
      this.chart.reset();
      this.advance(0);
      this.draw();
    } else if (name === "panels") {
      this.note(name, raw === null ? undefined : attrs.readList("panels", raw, ALL_PANELS).problem);
      this.showPanels(this.panelList());
    } else if (name === "sliders") {
      const r = raw === null ? { value: DEFAULT_SLIDERS } : attrs.readList("sliders", raw, SLIDER_NAMES);
      this.note(name, r.problem);
      for (const el of this.root.querySelectorAll(".field")) {
        /** @type {HTMLElement} */ (el).hidden = !r.value.includes(el.getAttribute("data-key") ?? "");
      }
    } else if (name === "time-scale") {
      const r = raw === null ? { value: presetNamed(this.preset).view.timeScale } : attrs.readRange(name, raw, attrs.TIME_SCALE);
      this.note(name, r.problem);
      if (r.value !== undefined && r.value !== this.timeScale) this.setTimeScale(r.value);
    } else if (name === "theme") {
      const r = raw === null ? { value: ["auto"] } : attrs.readList("theme", raw, THEMES);
      if (r.value.length > 1) r.problem = `theme: ${raw} names more than one (choose one of ${THEMES.join(", ")})`;
      this.note(name, r.problem);
      this.themeSetting = r.value.length === 1 ? r.value[0] : "auto";
      this.themeChanged();
    } else if (name === "heading-level") {
      const r = raw === null ? { value: 3 } : attrs.readWhole(name, raw, attrs.HEADING_LEVEL);
      this.note(name, r.problem);
      setHeadingLevel(this.root, r.value ?? 3);
    } else if (name === "controls") {
      const r = raw === null ? { value: attrs.CONTROL_PARTS } : attrs.readList("controls", raw, attrs.CONTROL_PARTS);
      this.note(name, r.problem);
      this.parts = r.value;
      this.showParts();
    } else if (name === "magnification") {
      const r = raw === null ? { value: presetNamed(this.preset).view.magnification } : attrs.readRange(name, raw, attrs.MAGNIFICATION);
      this.note(name, r.problem);
      if (r.value !== undefined) this.magnification = r.value;
      this.syncView();
      this.draw();
    }
  }

  /** y-range, force-range, r-range (fixed axes) and ghost: see src/axes.js. */
  axesAttribute(name) {
    this.note(name, applyAxis(this, name, this.getAttribute(name)));
    if (name === "r-range" && this.current) this.setCurve(this.response, this.current, this.derived);
    this.draw();
  }

  /** The panels the `panels` attribute asks for (the default ones when it is absent). */
  panelList() {
    const raw = this.getAttribute("panels");
    return raw === null ? attrs.DEFAULT_PANELS : attrs.readList("panels", raw, ALL_PANELS).value;
  }

  /**
   * Makes the optional panels of `panels` whose modules are loaded, and asks
   * for the others; when those arrive they are made, given the present
   * curves and drawn (their measured trails start then).
   * @param {string[]} panels
   */
  usePanels(panels) {
    const { equation, energy, ratio } = optional;
    if (equation && panels.includes("equation") && !this.equation) {
      this.equation = new equation.EquationPanel();
      this.$("[data-equation]").replaceWith(this.equation.el);
      if (this.current) this.equation.update(this.current, this.derived);
    }
    if (energy && panels.includes("energy")) this.energy ??= new energy.EnergyPanel();
    if (ratio && (panels.includes("transmissibility") || panels.includes("phase")) && !this.trPlot) {
      this.trPlot = new ratio.RatioPlot("transmissibility");
      this.phasePlot = new ratio.RatioPlot("phase");
      if (this.derived) {
        for (const q of [this.trPlot, this.phasePlot]) q.setCurve(this.sim, this.derived.naturalFrequency, this.response.rMin, this.response.rMax);
        this.showCompare();
      }
    }
    const missing = optionalFor(panels).filter((m) => !optional[m]);
    // A panel whose module is on its way says so (for the seconds a slow network takes).
    const made = { equation: this.equation, energy: this.energy, transmissibility: this.trPlot, phase: this.phasePlot };
    for (const [p, obj] of Object.entries(made)) {
      const box = this.$(`[data-panel="${p}"]`);
      if (panels.includes(p) && !obj) box.setAttribute("aria-busy", "true");
      else box.removeAttribute("aria-busy");
    }
    if (missing.length)
      loadOptional(panels).then(
        () => this.isConnected && this.sim && this.guard(() => (this.usePanels(this.panelList()), this.draw())),
        (err) => {
          console.warn("washing-machine-sim: a panel could not be loaded:", err);
          for (const b of this.root.querySelectorAll('.panel[aria-busy="true"]')) b.removeAttribute("aria-busy");
        },
      );
  }

  showPanels(panels) {
    this.usePanels(panels);
    for (const p of ALL_PANELS) {
      for (const el of this.root.querySelectorAll(`[data-panel="${p}"]`)) /** @type {HTMLElement} */ (el).hidden = !panels.includes(p);
    }
    // Without the controls panel a compact bar keeps play/pause, reset and the
    // key numbers, so no figure is stuck or silent.
    this.$('[data-panel="mini"]').hidden = panels.includes("controls");
    const wms = this.$(".wms");
    wms.classList.toggle("full", attrs.DEFAULT_PANELS.every((p) => panels.includes(p)));
    wms.classList.toggle("has-equation", panels.includes("equation"));
    wms.classList.toggle("has-energy", panels.includes("energy"));
    wms.classList.toggle("has-transmissibility", panels.includes("transmissibility"));
    wms.classList.toggle("has-phase", panels.includes("phase"));
    this.shown = {
      scene: panels.includes("scene"),
      chart: panels.includes("chart"),
      response: panels.includes("response"),
      energy: panels.includes("energy"),
      transmissibility: panels.includes("transmissibility"),
      phase: panels.includes("phase"),
    };
    // The layout by how many figures there are (so one figure fills a wide container), and whether sliders go with them.
    wms.setAttribute("data-figs", String(["scene", "chart", "response"].filter((p) => panels.includes(p)).length));
    wms.classList.toggle("has-scene", this.shown.scene);
    wms.classList.toggle("with-controls", panels.includes("controls"));
    this.showParts();
    this.draw();
  }

  /**
   * The parts of the controls the author kept (`controls`), and the view
   * controls of figures that are shown (no chart: no overlays, no CSV; no
   * scene: no magnification). A controls panel left empty is hidden.
   */
  showParts() {
    const parts = this.parts ?? attrs.CONTROL_PARTS;
    for (const el of this.root.querySelectorAll("[data-part]")) /** @type {HTMLElement} */ (el).hidden = !parts.includes(el.getAttribute("data-part") ?? "");
    for (const el of this.root.querySelectorAll("[data-needs]")) /** @type {HTMLElement} */ (el).hidden = !this.shown?.[el.getAttribute("data-needs") ?? ""];
    const panelsShown = this.getAttribute("panels") === null ? ALL_PANELS : attrs.readList("panels", this.getAttribute("panels") ?? "", ALL_PANELS).value;
    const transport = this.$(".transport");
    const controls = this.$(".controls");
    transport.hidden = !panelsShown.includes("controls") || !["preset", "transport", "readouts"].some((p) => parts.includes(p));
    controls.hidden = !panelsShown.includes("controls") || !["sliders", "view"].some((p) => parts.includes(p));
  }

  /** Records (or, with no text, clears) what is wrong with one attribute. */
  note(name, problem) {
    if (problem) this.problems.set(name, problem);
    else this.problems.delete(name);
  }

  /** Fills the problem box; new text is said in the live region (the box itself is not live: one region per widget). */
  showProblems() {
    const text = showProblems(this.$("[data-problems]"), this.halted, [...this.problems.values()]);
    if (text && text !== this.problemText) this.announce(text);
    this.problemText = text;
  }

  /**
   * Loads a preset with extra parameter overrides (restarting the run). A
   * refused set of overrides is retried one at a time, so each refusal names
   * its own attribute.
   * @param {string} name @param {Record<string, number | string>} overrides
   * @param {Map<string, [string, string]>} [typed]
   */
  applyPreset(name, overrides, typed = new Map()) {
    const p = presetNamed(name) ?? PRESETS[DEFAULT_PRESET];
    this.preset = presetNamed(name) ? name : DEFAULT_PRESET;
    this.sim.setParams(presetParams(this.preset));
    try {
      this.sim.setParams(overrides);
    } catch {
      for (const [key, v] of Object.entries(overrides)) {
        try {
          this.sim.setParams({ [key]: v });
        } catch (err) {
          const [attr, raw] = typed.get(key) ?? [key, String(v)];
          this.note(attr, `${attrs.refusal(key, raw, err)} (attribute ${attr})`);
        }
      }
    }
    const ownStart = Object.hasOwn(overrides, "initialDisplacement") || Object.hasOwn(overrides, "initialVelocity");
    if (p.steady && !ownStart) {
      try {
        this.sim.setParams(this.sim.steadyStart());
      } catch (err) {
        this.note("preset", `preset "${this.preset}" cannot start on its steady motion: ${message(err)}`);
      }
    }
    // A run-down preset: the speed it runs down from, for Reset to replay.
    this.runDown = p.stop ? { from: this.sim.params().drumSpeed } : null;
    this.timeScale = p.view.timeScale;
    this.magnification = p.view.magnification;
    /** @type {HTMLSelectElement} */ (this.$('[data-act="preset"]')).value = this.preset;
    this.modified = false;
    this.$("[data-note]").replaceChildren(...rich(p.note));
    this.showSpinUpTime(false);
    this.restart();
  }

  /** A number box's text, parsed as written, times `scale` (1/RPM for the rpm box). */
  typed(key, input, label, scale) {
    const shown = scale === 1 ? labelWithUnit(key) : label;
    // The range only in the box's own unit (the rpm box's would be in rad/s).
    const r = attrs.readParam(key, input.value, shown, scale === 1 ? this.sim : null);
    if (r.problem) return this.inputProblem(key, input, r.problem);
    const v = Number(r.value) * scale;
    this.setParam(key, v, input, input.value, shown, scale === 1 ? "" : ` (that is ${fmt(v)} rad/s)`);
  }

  /** A number box's refusal, under the box (the label in notation, what was typed as text) and in the live region. */
  inputProblem(key, input, text) {
    input.setAttribute("aria-invalid", "true");
    const label = [labelWithUnit(key), RPM_LABEL].find((l) => text.startsWith(l));
    const msg = this.$(`#${this.id_}-${key}-m`);
    if (label) msg.replaceChildren(...rich(label), text.slice(label.length));
    else msg.textContent = text;
    this.announce(plain(text));
  }

  setParam(key, value, input, raw = String(value), label = labelWithUnit(key), aside = "") {
    const before = this.derived?.equilibrium;
    const dy = this.sim.displacement;
    try {
      this.sim.setParams({ [key]: value });
    } catch (err) {
      return this.inputProblem(key, input, attrs.refusal(key, raw, err, label) + aside);
    }
    if (key === "drumSpeed") this.runDown = null; // a new target speed: no run-down to replay
    input.removeAttribute("aria-invalid");
    this.$(`#${this.id_}-${key}-m`).textContent = "";
    if (key === "spinUpTime") this.showSpinUpTime(false);
    // Initial conditions are where a run starts: the run starts again from them.
    if (key === "initialDisplacement" || key === "initialVelocity") this.restart();
    else this.paramsChanged();
    this.markModified();
    const d = this.derived;
    let jump = "";
    // Δy is measured from the static equilibrium; a new k, mass, g or free length moves it, and Δy jumps while the housing does not.
    if (before !== undefined && Math.abs(d.equilibrium - before) > 1e-7) {
      const moved = `Δy jumped by ${mm(this.sim.displacement - dy)}: the equilibrium y_eq moved from ${mm(before)} to ${mm(d.equilibrium)} above the floor; the housing itself did not move.`;
      this.$("[data-note]").replaceChildren(...rich(moved));
      this.modified = true;
      jump = ` ${plain(moved)}`;
    }
    this.changed(
      `${plain(attrs.PARAM_LABELS.get(key) ?? key)} ${fmt(value, 4)}: r = ${fmt(d.frequencyRatio)}, steady amplitude ${amplitude(d.steadyAmplitude, growthRate(d, d.frequencyRatio * d.naturalFrequency))}.${jump}`,
    );
  }

  /** The preset's note no longer describes what is on screen: say so. */
  markModified() {
    if (this.modified) return;
    this.modified = true;
    this.$("[data-note]").replaceChildren(...rich(`Changed from “${PRESETS[this.preset].label}”: ${PRESETS[this.preset].note}`));
  }

  /** The spin-up time Spin up from rest set (shown beside the buttons until T_s is changed or a preset loaded). @param {boolean} on */
  showSpinUpTime(on) {
    const el = this.$('[data-out="ts"]');
    el.hidden = !on;
    if (on) el.replaceChildren(...rich(`T_s set to ${fmt(this.sim.params().spinUpTime)} s: speed changes now ramp over it.`));
  }

  /** After any parameter change: derived values, response curve, controls. */
  paramsChanged() {
    const d = (this.derived = this.sim.derived());
    const p = (this.current = this.sim.params());
    this.sampling.record.noteParams(this.sim.time, p); // the CSV's header lists each change
    this.equation?.update(p, d);
    this.syncGlued(p);
    const lost = this.comparison.sync(p);
    if (lost) this.note("compare", lost);
    // What the measured-amplitude trace needs while the speed changes.
    // The transmitted force and the phase are traced with it, from the same state.
    this.trail = {
      drumSpeed: p.drumSpeed,
      naturalFrequency: d.naturalFrequency,
      addTrail: (r, x, replace) => {
        this.response.addTrail(r, x, replace);
        if (!this.trPlot || !this.phasePlot || !optional.ratio) return;
        this.trPlot.addTrail(r, optional.ratio.transmissibilityOf(p, x, r * d.naturalFrequency), replace);
        this.phasePlot.addTrail(r, (this.sampling.phaseNow() * 180) / Math.PI, replace);
      },
    };
    keepGhost(this);
    this.setCurve(this.response, p, d);
    this.describer.setCurve(this.sim, d.naturalFrequency, d.dampingRatio, Math.max(3, Math.ceil(d.frequencyRatio * 1.15 * 2) / 2));
    this.syncInputs(p, d);
    this.readouts(true);
    this.draw();
  }

  /** The frequency-response curve for parameters `p` (derived `d`). @param {ResponsePlot} plot */
  setCurve(plot, p, d) {
    const rMax = Math.max(3, Math.ceil((d.frequencyRatio * 1.15) * 2) / 2);
    plot.setCurve((w) => this.sim.steadyAmplitudeAt(w), d.naturalFrequency, rMax, (p.clothesMass * p.eccentricity) / d.totalMass);
    if (plot === this.response) {
      this.showCompare(); // over the new r axis
      // The same r axis for the transmissibility and phase views.
      for (const q of [this.trPlot, this.phasePlot]) q?.setCurve(this.sim, d.naturalFrequency, plot.rMin, plot.rMax);
    }
  }

  restart() {
    if (this.runDown) {
      // Replayed from the speed it ran down from (stopDrum set the target to 0).
      this.sim.setParams({ drumSpeed: this.runDown.from });
      this.sim.reset();
      this.sim.stopDrum();
    } else this.sim.reset();
    this.startGlued();
    this.note("compare", this.comparison.start(this.sim, this.runDown));
    this.energy?.reset();
    this.response.clearTrail();
    this.trPlot?.clearTrail();
    this.phasePlot?.clearTrail();
    this.sampling.clearTrail();
    this.dTheta = 0;
    this.hopFlag.reset();
    this.watch.reset();
    this.setTimeScale(this.timeScale, false); // clears the chart and re-anchors sampling at t = 0
    this.paramsChanged();
  }

  /** Changes the time scale without touching the run: the chart restarts its sampling at the present t. */
  setTimeScale(s, redraw = true) {
    this.sampling.setTimeScale(s, this.sim.time);
    this.timeScale = s;
    this.chart.reset();
    this.advance(0); // records a sample now if now is on the grid
    this.syncView();
    if (redraw) this.draw();
  }

  syncInputs(p, d) {
    for (const f of FIELDS) {
      const v = p[f.key];
      const num = /** @type {HTMLInputElement} */ (this.$(`#${this.id_}-${f.key}-n`));
      const range = /** @type {HTMLInputElement} */ (this.$(`#${this.id_}-${f.key}-r`));
      if (this.root.activeElement !== num) num.value = String(Number(v.toPrecision(5)));
      num.removeAttribute("aria-invalid");
      range.value = String(toSlider(f, v));
      range.setAttribute("aria-valuetext", `${fmt(v, 4)} ${f.unit}`);
      if (f.key === "damping") setText(this.$(`#${this.id_}-zeta`), `ζ = ${fmt(d.dampingRatio)}`);
      const msg = this.$(`#${this.id_}-${f.key}-m`);
      if (msg.firstChild) msg.replaceChildren();
    }
    /** @type {HTMLInputElement} */ (this.$('[data-act="contact"]')).checked = p.floorContact === "unilateral";
    const rpm = /** @type {HTMLInputElement} */ (this.$(`#${this.id_}-rpm`));
    rpm.removeAttribute("aria-invalid");
    if (this.root.activeElement !== rpm) rpm.value = String(Math.round(p.drumSpeed * RPM));
  }

  syncView() {
    const mag = /** @type {HTMLInputElement} */ (this.$('[data-act="mag"]'));
    mag.value = String(Math.log10(this.magnification));
    mag.setAttribute("aria-valuetext", `×${fmt(this.magnification)}`);
    setText(this.$('[data-out="mag"]'), fmt(this.magnification));
    // A scale off the menu shows in its one spare option, so syncing never adds options.
    const ts = /** @type {HTMLSelectElement} */ (this.$('[data-act="timescale"]'));
    const custom = /** @type {HTMLOptionElement} */ (ts.querySelector("[data-custom]"));
    custom.hidden = TIME_SCALES.includes(this.timeScale);
    custom.value = custom.hidden ? "" : String(this.timeScale);
    setText(custom, custom.hidden ? "" : `×${fmt(this.timeScale)} slow motion`);
    ts.value = String(this.timeScale);
    /** @type {HTMLInputElement} */ (this.$('[data-act="forcing"]')).checked = this.overlays.forcing;
    /** @type {HTMLInputElement} */ (this.$('[data-act="envelope"]')).checked = this.overlays.envelope;
  }

  // ---- running ----------------------------------------------------------------
  setPlaying(on) {
    this.playing = on;
    if (on) this.unhalt();
    this.resumeAfterHalt = false;
    // The name stays "Play"; pressed means playing (CSS draws ▶ or ❚❚).
    for (const b of this.root.querySelectorAll('[data-act="play"]')) b.setAttribute("aria-pressed", String(on));
    this.showProblems();
    this.updateRunning();
    if (!on) writePace((sel) => [...this.root.querySelectorAll(sel)], pace(), false); // paused: nothing is behind
  }

  updateRunning() {
    run(this, this.playing && this.visible && !!this.sim && !this.halted && !this.live);
  }

  userReset() {
    this.reset();
    this.changed("Reset to t = 0.");
  }

  spinUp() {
    this.runDown = null;
    const set = !(this.sim.params().spinUpTime > 0);
    if (set) this.sim.setParams({ spinUpTime: 12 });
    // A spin-up is about the chart and the response curve: show it in real time.
    this.timeScale = 1;
    this.sim.setParams({ initialDisplacement: 0, initialVelocity: 0 });
    this.restart();
    this.markModified();
    if (set) this.showSpinUpTime(true);
    this.setPlaying(true);
    this.changed(
      `Spin-up from rest to ${fmt(this.sim.params().drumSpeed * RPM)} rpm over ${fmt(this.sim.params().spinUpTime)} s, in real time.` +
        (set ? " The spin-up time T s is now 12 s, so later speed changes ramp over it too; set it to 0 for instant changes." : ""),
    );
  }

  /**
   * With feet that may leave the floor, the same run with them glued down,
   * from t = 0 (the chart's dashed comparison); none otherwise.
   */
  startGlued() {
    const glued = this.sampling.glued;
    glued.drop();
    const p = this.sim.params();
    if (p.floorContact !== "unilateral") return;
    const g = new Simulation({ ...p, floorContact: "fixed", ...(this.runDown ? { drumSpeed: this.runDown.from } : {}) });
    if (this.runDown) g.stopDrum();
    glued.sim = g;
  }

  /** Keeps the glued-down copy's parameters those of the run (it is dropped when the feet are held down again). */
  syncGlued(p) {
    const g = this.sampling.glued.sim;
    if (!g) return;
    if (p.floorContact !== "unilateral") {
      this.sampling.glued.drop();
      return;
    }
    const q = g.params();
    /** @type {Record<string, number>} */
    const changes = {};
    for (const k of attrs.NUMERIC_PARAM_KEYS) if (!Object.is(q[k], p[k])) changes[k] = p[k];
    try {
      if (Object.keys(changes).length) g.setParams(changes);
    } catch {
      this.sampling.glued.drop();
    }
  }

  /** The compare attributes (none: no comparison unless one is pinned): see src/compare.js. */
  readCompare() {
    for (const a of attrs.COMPARE_ATTRIBUTES) this.problems.delete(a);
    const { overrides, problems, names } = Comparison.fromAttributes(this, this.sim.params());
    for (const [a, m] of problems) this.note(a, m);
    if (overrides || this.comparison.source !== "pin") {
      this.comparison.names = names;
      this.note("compare", this.comparison.set(overrides, "attributes", this.sim, this.runDown, this.sampling.index));
      // At t = 0 the first sample was taken without it: take it again.
      if (this.comparison.sim && this.sim.time === 0) this.setTimeScale(this.timeScale, false);
    }
    if (!this.comparison.sim) this.forgetCompare();
    this.showCompare();
    this.draw();
  }

  /** No comparison (removed, or refused): none of its trace stays on the chart. */
  forgetCompare() {
    this.sampling.forgetCompare();
    this.chart.reset();
  }

  /** "Pin this run": keep this design to compare against, or (pressed again) drop the comparison. */
  togglePin() {
    const cmp = this.comparison;
    this.problems.delete("compare");
    if (cmp.sim) {
      cmp.clear();
      this.forgetCompare();
      this.changed("The comparison is gone.");
    } else {
      const p = this.sim.params();
      /** @type {Record<string, number | string>} */
      const design = {};
      for (const k of DESIGN_KEYS) design[k] = p[k];
      cmp.names = new Map();
      this.note("compare", cmp.set(design, "pin", this.sim, this.runDown, this.sampling.index));
      this.changed("This run's design is pinned: change a parameter and both machines run on, the pinned one drawn thinner in violet.");
    }
    this.showCompare();
    this.showProblems();
    this.draw();
  }

  /** The comparison's curve on the response plot, its name, and the pin button's words. */
  showCompare() {
    const cmp = this.comparison;
    const g = cmp.sim;
    this.compareLabel = g && this.current ? cmp.label(this.current) : "";
    if (this.derived) {
      const wn = this.derived.naturalFrequency;
      this.response.setCompare(g ? (w) => g.steadyAmplitudeAt(w) : null, wn, this.compareLabel);
      for (const q of [this.trPlot, this.phasePlot]) q?.setCompare(g ? () => cmp.sim : null, wn, this.compareLabel);
    }
    for (const b of this.root.querySelectorAll('[data-act="pin"]')) setText(b, g ? "Remove the comparison" : "Pin this run");
    // The run's CSV names the comparison its columns came from, even after it is gone.
    if (g) this.sampling.record.compare = { label: this.compareLabel, params: g.params() };
    const caption = this.$('[data-out="compare"]');
    caption.hidden = !this.compareLabel;
    if (this.compareLabel) {
      const [lead, how] = this.compareLabel.split(": ");
      setText(caption, ` Violet, thinner: the ${lead === "pinned" ? "pinned run" : "comparison"} (${how}), its steady amplitude at each drum speed of this axis; in the chart, its Δy and floor force.`);
    }
  }

  /** "Stop the drum": the motor brings it to rest over runDownTime, from the speed now. */
  stopDrum() {
    this.sim.stopDrum();
    this.sampling.glued.sim?.stopDrum();
    this.comparison.stopDrum();
    this.paramsChanged();
    this.markModified();
    this.setPlaying(true);
    const t = this.sim.params().runDownTime;
    this.changed(t > 0 ? `The motor stops the drum over ${fmt(t)} s, from ${whole(this.sim.drumSpeedNow * RPM)} rpm.` : "The drum stops at once.");
  }

  singleStep() {
    this.setPlaying(false);
    this.advance((1 / 60) * this.timeScale);
    this.readouts(true);
    this.draw();
  }

  /**
   * Called by the shared loop with the wall-clock frame time, s, and what the
   * frame is for beside the motion (src/loop.js: numbers on canvas and in the
   * DOM change only on its readout clock); a throw halts this widget only.
   * @param {number} dt @param {import("./src/loop.js").Tick} tick
   */
  frame(dt, tick = EVERY) {
    const t0 = performance.now();
    this.advance(dt * this.timeScale);
    this.draw(tick);
    if (tick.readouts) this.readouts(false, tick.words);
    this.frameCosts[this.frameCount++ % this.frameCosts.length] = performance.now() - t0;
  }

  /** Advances `span` simulated seconds, sampling the chart on the way. */
  advance(span) {
    this.dTheta = this.sampling.advance(this.sim, memory, span, this.trail);
  }

  /** The amplitude measured from the motion now, m (NaN below r = 1/4): see sampling.js. */
  measured() {
    return this.sampling.amplitudeNow(this.sim, this.derived.naturalFrequency);
  }

  // ---- the host page's API ------------------------------------------------------
  // For pages and notebook front ends that drive the widget from script. None
  // of these fires `wms-change`, which reports a student's own changes only.

  /**
   * Sets simulation parameters (API names: `{ damping: 200, drumSpeed: 40 }`)
   * mid-run, as a slider does: the motion goes on from where it is, and a new
   * drum speed ramps over `spinUpTime`. All or nothing: a refused set throws
   * the simulation's `Error` (naming the key, the value and the range) and
   * changes nothing. Before the wasm has loaded the values are kept and
   * applied when the widget starts (a refusal is then shown in the widget).
   * @param {Record<string, number>} values
   */
  setParams(values) {
    // One read of the caller's object (a getter or a Proxy answers once), before anything changes.
    if (values !== null && typeof values === "object") {
      try {
        values = Object.fromEntries(Object.entries(values));
      } catch (err) {
        let why = "an exception";
        try {
          why = message(err);
        } catch {
          // a thrown value that cannot be said either
        }
        throw new Error(`setParams: reading its argument threw ${why}; nothing was changed`);
      }
    }
    if (!this.sim) {
      this.pendingParams = { ...this.pendingParams, ...values };
      return;
    }
    this.sim.setParams(values); // throws, leaving everything as it was
    if (Object.hasOwn(values, "drumSpeed")) this.runDown = null;
    const resume = this.unhalt();
    this.problems.delete("setParams");
    this.guard(() => {
      this.paramsChanged();
      this.markModified();
      this.showProblems();
      if (resume) this.setPlaying(true);
    });
  }

  /** The simulation's present parameters (a copy), or null until the wasm has loaded (`wms-ready`). */
  params() {
    return this.sim ? this.sim.params() : null;
  }

  /** Starts the animation (before `wms-ready`: starts it as soon as it can). */
  play() {
    if (!this.sim) this.pendingPlay = true;
    else this.setPlaying(true);
  }

  /** Stops the animation where it is. */
  pause() {
    if (!this.sim) this.pendingPlay = false;
    else this.setPlaying(false);
  }

  /** Back to t = 0 and the initial conditions, with the present parameters; playing or paused as before. */
  reset() {
    if (!this.sim) return;
    const resume = this.unhalt();
    this.guard(() => {
      this.restart();
      this.showProblems();
      if (resume) this.setPlaying(true);
    });
  }

  // ---- printing ---------------------------------------------------------------

  /**
   * Swaps in the preset's characteristic moment for the printed page: a
   * second simulation with the same parameters, run from t = 0 to the end of
   * any spin-up plus one chart window (so the chart is full and, after a
   * spin-up, the measured amplitude is traced over the response curve), in
   * light colours. The live run is untouched and comes back after printing.
   */
  beforePrint() {
    this.cursors?.hide();
    if (this.live || !this.sim || this.halted) return;
    try {
      const params = this.sim.params();
      const still = new Simulation(params);
      this.live = { sim: this.sim, sampling: this.sampling, samples: this.samples, response: this.response, dTheta: this.dTheta };
      this.sim = still;
      this.sampling = new Sampling();
      this.sampling.fixedWindow = this.live.sampling.fixedWindow;
      this.samples = this.sampling.samples;
      this.response = new ResponsePlot();
      this.setCurve(this.response, params, this.derived);
      this.sampling.setTimeScale(this.timeScale, 0);
      this.chart.reset();
      const frame = this.timeScale / 60;
      const until = Math.max(params.spinUpTime, 0) + this.sampling.window - frame;
      const chunk = this.sampling.window / 50;
      this.advance(0);
      while (still.time < until - 1e-12) this.advance(Math.min(chunk, until - still.time));
      this.advance(frame); // the last step one frame long, so the drum's blur is a frame's
      this.updateRunning();
      // The print sheet is light whatever the screen's theme; the canvases follow it.
      this.root.adoptedStyleSheets = styleSheets("light");
      this.colors = readColors(this);
      this.draw();
      this.readouts(true);
    } catch (err) {
      this.afterPrint();
      console.warn("washing-machine-sim: no still for printing:", err);
    }
  }

  /** Back to the live run, as it was, after printing. */
  afterPrint() {
    if (!this.live) return;
    const still = this.sim;
    Object.assign(this, this.live);
    this.live = null;
    this.chart.reset();
    still.free();
    this.theme = ""; // re-adopt the screen's sheets
    this.themeChanged();
    this.guard(() => {
      this.draw();
      this.readouts(true);
    });
    this.updateRunning();
  }

  // ---- drawing ----------------------------------------------------------------
  /**
   * Paints every shown panel; numbers drawn on canvas (the scene's clock, the
   * energy books) are new only when `tick.readouts` (always, outside the loop).
   * @param {import("./src/loop.js").Tick} tick
   */
  draw(tick = EVERY) {
    if (!this.sim || !this.derived) return;
    const sim = this.sim;
    const c = this.colors;
    const p = this.current;
    const speed = sim.drumSpeedNow;
    const d = this.derived;
    if (this.shown.scene) {
      this.sceneBoxes = drawScene(this.sceneSurface, c, {
        dy: this.drag?.held ?? sim.displacement,
        magnification: this.magnification,
        theta: sim.drumAngle,
        dTheta: this.dTheta,
        eccentricity: p.eccentricity,
        floorForce: sim.floorForce,
        time: sim.time,
        timeScale: this.timeScale,
        sag: (d.totalMass * p.gravity) / p.stiffness,
        equilibrium: d.equilibrium,
        mayFly: p.floorContact === "unilateral",
        clearance: sim.clearance,
        newText: tick.readouts,
      });
    }
    if (this.shown.chart) {
      this.chart.draw(this.chartSurface, c, this.samples, {
        now: sim.time,
        window: this.sampling.window,
        weight: d.totalMass * p.gravity,
        forcing: this.overlays.forcing,
        envelope: this.overlays.envelope,
        compare: this.compareLabel,
        unbalance: p.clothesMass * p.eccentricity,
        stiffness: p.stiffness,
      });
    }
    // Read once for the panels that show them (each is a few crossings).
    const rNow = speed / d.naturalFrequency;
    const measured = this.shown.response || this.shown.transmissibility || this.shown.phase ? this.measured() : NaN;
    const xNow = this.shown.response || this.shown.energy ? sim.steadyAmplitudeAt(speed) : NaN;
    if (this.shown.response) {
      this.response.draw(this.responseSurface, c, { rNow, xNow, rTarget: d.frequencyRatio, measured });
    }
    const ratio = optional.ratio;
    if ((this.shown.transmissibility || this.shown.phase) && ratio && this.trPlot && this.phasePlot) {
      if (this.shown.transmissibility) {
        this.trPlot.draw(this.trSurface, c, { rNow, theory: sim.transmissibilityAt(speed), measured: ratio.transmissibilityOf(p, measured, speed) });
      }
      if (this.shown.phase) {
        const phi = this.sampling.phaseNow();
        this.phasePlot.draw(this.phaseSurface, c, { rNow, theory: (sim.phaseAt(speed) * 180) / Math.PI, measured: Number.isFinite(measured) ? (phi * 180) / Math.PI : NaN });
      }
    }
    if (this.shown.energy && memory && this.energy) {
      this.energy.draw(this.energySurface, c, this.energy.read(memory, sim), { t: sim.time, speed, theory: 0.5 * p.damping * speed * speed * xNow * xNow, newText: tick.readouts });
    }
    this.cursors?.draw();
    if (Number.isNaN(this.firstFrameAt)) {
      this.firstFrameAt = performance.now();
      if (this.starting) this.readyPending = true;
      else this.dispatchEvent(new CustomEvent("wms-ready", { bubbles: true, composed: true }));
    }
  }

  /**
   * Text readouts: forced (a change, a step, a print), or in the frames the
   * shared clock marks (src/loop.js, through frame), with the screen reader's words too when
   * `words` (each change costs a layout of the page).
   */
  readouts(force, words = force) {
    const now = performance.now();
    const sim = this.sim;
    const p = this.current;
    const d = this.derived;
    const speed = sim.drumSpeedNow;
    const measured = this.measured();
    const weight = d.totalMass * p.gravity;
    const ft = floorAmplitudeAt(sim, p, speed);
    const twoPeriods = speed > 0 ? (4 * Math.PI) / speed : this.sampling.window;
    const hop = this.hopFlag.update(ft, weight, minFloorOver(this.samples, Math.min(twoPeriods, this.sampling.window)), now);
    writeReadouts(this.$, sim, d, p, measured, hop, { phase: this.sampling.phaseNow(), decrement: this.sampling.peaks.decrement() });
    const said = this.watch.update({ speed, target: p.drumSpeed, wn: d.naturalFrequency, measured, hopping: hop, floorAmplitude: ft, weight });
    writePace((sel) => [...this.root.querySelectorAll(sel)], pace(), this.playing);
    if (said.length) this.announce(said.join(" "));
    const compare = this.comparison.sim ? { sim: this.comparison.sim, label: this.compareLabel } : null;
    if (!words) return;
    this.describer.update({ sim, samples: this.samples, window: this.sampling.window, wn: d.naturalFrequency, measured, magnification: this.magnification, hop, compare });
    // The energy panel's words, with the others'.
    if (this.shown.energy && this.energy) setText(this.$('[data-describe="energy"]'), this.energy.describe());
  }

  /** Says `text` in the widget's one live region (rate-limited there). */
  announce(text) {
    this.announcer.say(text);
  }

  /** A user-made change: tell screen readers and the page (for URL state). */
  changed(text) {
    this.announcer.say(text, true);
    const preset = presetParams(this.preset);
    const p = this.sim.params();
    /** @type {Record<string, number>} */
    const params = {};
    for (const k of PARAM_KEYS) if (p[k] !== preset[k]) params[k] = p[k];
    this.dispatchEvent(
      new CustomEvent("wms-change", {
        bubbles: true,
        composed: true,
        detail: { preset: this.preset, params, timeScale: this.timeScale, magnification: this.magnification },
      }),
    );
  }

  /** Median script time per frame over the last frames, ms (for the budget script). */
  frameStats() {
    const n = Math.min(this.frameCount, this.frameCosts.length);
    const v = Array.from(this.frameCosts.subarray(0, n)).sort((a, b) => a - b);
    return { frames: this.frameCount, median: n ? v[n >> 1] : NaN, p95: n ? v[Math.floor(n * 0.95)] : NaN };
  }

  /** The whole run since the last reset, with its parameters (see src/csv.js). */
  downloadCsv() {
    download(this.sampling.record.csv(), "washing-machine-run.csv");
  }

  /** The frequency-response curve over the response plot's range of r (see src/csv.js). */
  downloadResponseCsv() {
    download(responseCsv(this.sim, this.sim.params(), this.derived, this.response.rMax ?? 3), "washing-machine-response.csv");
  }

  /**
   * The wasm did not load: say why, and show the element's own light-DOM
   * children (a page's fallback image and caption) through a slot.
   */
  fail(err) {
    run(this, false);
    this.root.replaceChildren(h("div", { class: "wms failed" }, h("p", { class: "error", role: "alert" }, loadFailure(err)), h("slot")));
  }
}

if (!customElements.get("washing-machine-sim")) customElements.define("washing-machine-sim", WashingMachineSim);
