// The widget's conductor: everything <washing-machine-sim> does that a page
// does not call (the element itself, www/washing-machine-sim.js, is its life
// in the page and the host page's API). It holds the run and hands each part
// its turn:
//   panels/         each panel a plug-in (panels/index.js has the interface),
//                   the optional ones loaded by import() when a figure shows one
//   draw/           the canvas plumbing and text the panels share
//   platform/       the wasm, the host's theme, printing, the notebook glue
//   tools/          the comparison, the read-off cursor, the drag, the CSV,
//                   each loaded on its first use
//   controls.js     the inputs; configure.js the attributes; markup.js the
//                   DOM; loop.js the frame loop and the readout clock
// and the physics all in the wasm `Simulation`: per frame one
// `advanceSampled` call (the simulation stops at each chart sample time
// itself and leaves the records in wasm memory) and a few numeric getters.
//
// Screen readers get one live region (live.js), each canvas described in
// words and the data as hidden tables (each panel's describe), refreshed
// with the readouts on one clock shared by every widget on the page
// (loop.js: four times a second, the words once a second), never per frame.

import { Simulation } from "../pkg/washing_machine_sim.js";
import { wasm, loadWasm, loadFailure } from "./platform/wasm.js";
import { Surface, readColors } from "./draw/canvas.js";
import { Frame, panelModule, loadPanels, LAZY_PANELS } from "./panels/index.js";
import { Sampling, startGlued, syncGlued } from "./sampling.js";
import { writeReadouts, writePace, HopFlag, minFloorOver, floorAmplitudeAt } from "./readouts.js";
import { Announcer, RunWatch } from "./live.js";
import { windowStats } from "./describe.js";
import { keepGhost } from "./axes.js";
import { PRESETS, DEFAULT_PRESET, presetNamed } from "./presets.js";
import * as attrs from "./attributes.js";
import * as configure from "./configure.js";
import { presetParams } from "./configure.js";
import { RPM } from "./fields.js";
import { widgetDom, showProblems } from "./markup.js";
import * as controls from "./controls.js";
import { styleSheets } from "./styles.js";
import { h, rich } from "./dom.js";
import { fmt, whole } from "./numbers.js";
import { run, pace, EVERY } from "./loop.js";
import { resolveTheme, watchTheme, unwatchTheme } from "./platform/theme.js";
import { watchPrint, unwatchPrint, printStill, liveAgain } from "./platform/print.js";
import { tool, loadTool, onFirstUse, cursorReady, dragReady } from "./tools/index.js";

const { PARAM_KEYS, ALL_PANELS } = attrs;

const message = (err) => (err instanceof Error ? err.message : String(err));
const warnPanel = (err) => console.warn("washing-machine-sim: a panel could not be loaded:", err);

let uid = 0;

export class Widget extends HTMLElement {
  constructor() {
    super();
    this.id_ = `wms${++uid}`;
    this.root = this.attachShadow({ mode: "open" });
    /** @type {Simulation | null} */ this.sim = null;
    /** Parameters and derived values, refreshed on every change (not per frame). */
    this.current = null;
    this.derived = null;
    /** What the page asked for before the wasm had loaded: parameters, and play or pause. */
    this.pendingParams = null;
    this.pendingPlay = /** @type {boolean | null} */ (null);
    this.playing = false;
    this.visible = true;
    this.timeScale = 1;
    this.magnification = 10;
    this.overlays = { forcing: true, envelope: true };
    this.sampling = new Sampling();
    this.samples = this.sampling.samples;
    /** A second design run alongside, drawn in the same axes (src/tools/compare.js, loaded when one is asked for). */
    this.comparison = null;
    /** The plots' read-off cursors and the housing's drag, each made on its first use (src/tools/index.js). */
    this.cursors = null;
    this.drag = null;
    this.compareLabel = "";
    this.ghost = false; // the ghost attribute: keep the previous run faintly after a change
    /** The panels made so far, by name (src/panels/index.js), and the ones shown. @type {Record<string, import("./panels/index.js").Panel>} */
    this.panels = {};
    this.shown = /** @type {string[]} */ ([]);
    this.frameState = new Frame(this);
    /** The scene's label boxes in the last frame (CSS px), for tests. */
    this.sceneBoxes = [];
    this.dTheta = 0;
    this.trail = null;
    this.preset = DEFAULT_PRESET;
    /** While a run-down preset runs: the drum speed it stops from (Reset replays it). @type {{from: number} | null} */
    this.runDown = null;
    this.frameCosts = new Float64Array(240);
    this.frameCount = 0;
    this.firstFrameAt = NaN;
    this.hopFlag = new HopFlag();
    this.watch = new RunWatch();
    /** Attribute name → what is wrong with its value. @type {Map<string, string>} */
    this.problems = new Map();
    /** Why the frame loop stopped this widget, or "" while it is healthy. */
    this.halted = "";
    this.resumeAfterHalt = false;
    /** The theme attribute's value (auto, light, dark) and what it resolved to. */
    this.themeSetting = "auto";
    this.theme = "";
    /** While printing: the live run, put aside for the still, and what waits for it to come back. */
    this.live = null;
    /** @type {(() => void)[]} */
    this.afterPrinting = [];
  }

  /** The wasm's memory (typed-array views of the sample and energy records). */
  get memory() {
    return wasm.memory;
  }

  /** Put in the page: measured, watched, and (the first time) started once the wasm and its panels are here. @param {() => URL} wasmUrl */
  connect(wasmUrl) {
    if (!this.built) {
      this.build();
      // The figure's own layout at once (its panels, sliders and parts), not
      // every panel until the wasm has come: the page is laid out and painted
      // once at its real size.
      if (!this.sim) configure.layout(this);
    }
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
    const panels = loadPanels(this.panelList()).catch(warnPanel);
    // A comparison the attributes ask for starts with the run too.
    const compare = attrs.COMPARE_ATTRIBUTES.some((a) => this.hasAttribute(a)) ? loadTool("compare").catch(() => {}) : null;
    Promise.all([loadWasm(wasmUrl), panels, compare]).then(
      () => {
        if (!this.isConnected) return;
        if (!this.sim) return this.start();
        // Back in the page: panels and a comparison asked for while it was out (their modules may have come meanwhile).
        this.guard(() => {
          this.usePanels(this.panelList());
          if (!this.comparison) this.readCompare();
          this.draw();
        });
        this.updateRunning();
      },
      (err) => this.fail(err),
    );
  }

  /** Taken out of the page: it stops and lets go of its observers (its run is kept). */
  disconnect() {
    run(this, false);
    this.io?.disconnect();
    for (const s of this.surfaces) s.stop();
    unwatchTheme(this);
    unwatchPrint(this);
    this.announcer?.stop();
  }

  /** A preset restarts; a parameter applies mid-run; a view attribute only redraws. */
  /** One of its attributes changed. */
  attributeChanged(name, old, value) {
    if (old === value) return;
    // Before the run starts only the layout follows (configure reads the rest at start).
    if (!this.sim) return void (this.built && configure.LAYOUT.includes(name) && configure.layout(this));
    const resume = this.unhalt(); // a fixed attribute may be what it needed
    this.guard(() => {
      configure.attributeChanged(this, name);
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
    this.useTheme(theme);
    return true;
  }

  /** Adopts theme `theme`'s sheets and colours (printing uses the light ones). @param {string} theme */
  useTheme(theme) {
    this.theme = theme;
    this.root.adoptedStyleSheets = styleSheets(theme);
    this.colors = readColors(this);
  }

  // ---- DOM and panels ---------------------------------------------------------
  build() {
    this.built = true;
    this.root.replaceChildren(widgetDom(this.id_));
    const $ = (sel) => /** @type {HTMLElement} */ (this.root.querySelector(sel));
    this.$ = $;
    /** Every panel's canvas (each fitted to its box, and counted in never-blank's generation). @type {Surface[]} */
    this.surfaces = [];
    this.colors = null; // read by themeChanged once the sheets are adopted
    this.announcer = new Announcer($("[data-live]"));
    this.problemText = "";
    controls.wire(this);
    // The panels in the element's bundle are made at once (drawn only when shown).
    for (const name of ["scene", "chart", "response"]) this.makePanel(name);
    // The housing can be dragged: drag.js comes with the scene's first pointer.
    const scene = this.panels.scene.surface.canvas;
    dragReady(scene, $(".panel.scene"), this.id_, () => this.panels.scene.housing(), () => !!this.drag);
    const pointer = ["pointerdown", "pointermove", "pointerup", "pointercancel", "pointerleave"];
    onFirstUse(scene, ["pointerover", "pointerdown"], pointer, "drag", (mod) => (this.drag = new mod.HousingDrag(this, this.panels.scene.surface, $(".panel.scene"), (key) => attrs.acceptedRange(this.sim, key))), (d, e) => d.handle(e));
  }

  /** A Surface for a panel's canvas, redrawn whole when resized or restored. @param {HTMLCanvasElement} canvas */
  surfaceFor(canvas) {
    const s = new Surface(canvas, () => this.guard(() => this.draw()));
    this.surfaces.push(s);
    if (this.isConnected) s.fit(s.start());
    return s;
  }

  /** Makes panel `name` if its module is here; true if it exists now. @param {string} name */
  makePanel(name) {
    if (this.panels[name]) return true;
    const mod = panelModule(name);
    if (!mod) return false;
    const panel = mod.make(this, this.$(`[data-panel="${name}"]`), this.id_);
    this.panels[name] = panel;
    // A plot's read-off cursor: cursor.js comes with the plot's first pointer or focus.
    if (panel.surface && name !== "scene" && name !== "energy") {
      const canvas = panel.surface.canvas;
      cursorReady(canvas, name);
      const kept = ["pointermove", "pointerdown", "pointerleave", "click", "keydown", "blur"];
      onFirstUse(canvas, ["pointerover", "pointerdown", "focus"], kept, "cursor", (c) => (this.cursors ??= new c.Cursors(this)).attach(name), (c, e) => c.handle(e));
    }
    if (this.derived) {
      panel.setCurve?.(this);
      panel.setCompare?.(this);
    }
    return true;
  }

  /** The panels the `panels` attribute asks for (the default ones when it is absent). */
  panelList() {
    const raw = this.getAttribute("panels");
    return raw === null ? attrs.DEFAULT_PANELS : attrs.readList("panels", raw, ALL_PANELS).value;
  }

  /**
   * Makes the panels of `panels` whose modules are here and asks for the
   * others; when those arrive they are made, given the present curves and
   * drawn (their measured trails start then). A panel whose module is on its
   * way says so (aria-busy: "Loading…", for the seconds a slow network takes).
   * @param {string[]} panels
   */
  usePanels(panels) {
    let missing = false;
    for (const name of LAZY_PANELS) {
      const waiting = panels.includes(name) && !this.makePanel(name);
      missing ||= waiting;
      const box = this.$(`[data-panel="${name}"]`);
      if (waiting) box.setAttribute("aria-busy", "true");
      else box.removeAttribute("aria-busy");
    }
    if (missing)
      loadPanels(panels).then(
        () =>
          this.isConnected &&
          this.sim &&
          this.guard(() => {
            this.usePanels(this.panelList());
            this.draw();
            this.readouts(true); // the new panel says what it shows (a paused widget has no words tick to wait for)
          }),
        (err) => {
          warnPanel(err);
          for (const b of this.root.querySelectorAll('.panel[aria-busy="true"]')) b.removeAttribute("aria-busy");
        },
      );
  }

  /** Shows the panels `panels` (and the compact bar without the controls), and lays them out. @param {string[]} panels */
  showPanels(panels) {
    this.usePanels(panels);
    for (const p of ALL_PANELS) {
      for (const el of this.root.querySelectorAll(`[data-panel="${p}"]`)) /** @type {HTMLElement} */ (el).hidden = !panels.includes(p);
    }
    this.shown = panels;
    // Without the controls panel a compact bar keeps play/pause, reset and the
    // key numbers, so no figure is stuck or silent.
    this.$('[data-panel="mini"]').hidden = panels.includes("controls");
    const wms = this.$(".wms");
    wms.classList.toggle("full", attrs.DEFAULT_PANELS.every((p) => panels.includes(p)));
    for (const p of ["equation", "energy", "transmissibility", "phase", "scene"]) wms.classList.toggle(`has-${p}`, panels.includes(p));
    // The layout by how many figures there are (so one figure fills a wide container), and whether sliders go with them.
    wms.setAttribute("data-figs", String(["scene", "chart", "response"].filter((p) => panels.includes(p)).length));
    wms.classList.toggle("with-controls", panels.includes("controls"));
    controls.showParts(this, panels);
    this.draw();
    // The panels shown now say what they show (a paused widget has no words tick to wait for).
    if (this.sim && this.derived) this.readouts(true);
  }

  /** Records (or, with no text, clears) what is wrong with one attribute. */
  note(name, problem) {
    if (problem) this.problems.set(name, problem);
    else this.problems.delete(name);
  }

  /** Fills the problem box; new text is said in the live region (the box itself is not live: one region per widget). */
  showProblems() {
    const text = showProblems(this.$("[data-problems]"), this.halted, [...this.problems.values()]);
    if (text && text !== this.problemText) {
      this.announce(text);
      this.dispatchError(text);
    }
    this.problemText = text;
  }

  /** Tells the host page what the widget now says is wrong (`wms-error`, detail: message). @param {string} message */
  dispatchError(message) {
    this.dispatchEvent(new CustomEvent("wms-error", { bubbles: true, composed: true, detail: { message } }));
  }

  /** `wms-ready`, then the first `wms-state`. */
  dispatchReady() {
    this.dispatchEvent(new CustomEvent("wms-ready", { bubbles: true, composed: true }));
    this.dispatchState();
  }

  /**
   * Tells the host page where the run stands (`wms-state`, detail: preset,
   * params, time, playing): after every change of parameters, preset or
   * play state, and while it plays on the readout clock (four a second).
   * None before `wms-ready`.
   */
  dispatchState() {
    if (!this.sim || this.starting || Number.isNaN(this.firstFrameAt)) return;
    const detail = { preset: this.preset, params: { ...this.current }, time: this.sim.time, playing: this.playing };
    this.dispatchEvent(new CustomEvent("wms-state", { bubbles: true, composed: true, detail }));
  }

  // ---- the run ------------------------------------------------------------------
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
      this.dispatchReady();
    }
  }

  /** start()'s configuration, the parameters set before it, and autoplay. */
  startRun() {
    this.guard(() => {
      configure.configure(this);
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

  /** One parameter from a control (src/controls.js), applied mid-run or refused under its box. */
  setParam(key, value, input, raw, label, aside) {
    controls.setParam(this, key, value, input, raw, label, aside);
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

  /** After any parameter change: derived values, the panels' curves, controls. */
  paramsChanged() {
    const d = (this.derived = this.sim.derived());
    const p = (this.current = this.sim.params());
    this.sampling.record.noteParams(this.sim.time, p); // the CSV's header lists each change
    syncGlued(this.sampling, p);
    const lost = this.comparison?.sync(p);
    if (lost) this.note("compare", lost);
    // What the measured-amplitude trace needs while the speed changes; the
    // panels against r trace the transmitted force and the phase from the same state.
    this.trail = {
      drumSpeed: p.drumSpeed,
      naturalFrequency: d.naturalFrequency,
      addTrail: (r, x, replace) => {
        for (const name in this.panels) this.panels[name].trail?.(r, x, replace, this);
      },
    };
    keepGhost(this);
    this.setCurves();
    controls.syncInputs(this, p, d);
    this.readouts(true);
    this.draw();
    this.dispatchState();
  }

  /** Every panel's static inputs anew (the response first: the others share its r axis). */
  setCurves() {
    for (const name in this.panels) this.panels[name].setCurve?.(this);
    if (this.comparison) tool("compare").showCompare(this);
  }

  restart() {
    if (this.runDown) {
      // Replayed from the speed it ran down from (stopDrum set the target to 0).
      this.sim.setParams({ drumSpeed: this.runDown.from });
      this.sim.reset();
      this.sim.stopDrum();
    } else this.sim.reset();
    startGlued(this.sampling, this.sim, this.runDown, Simulation);
    this.note("compare", this.comparison?.start(this.sim, this.runDown));
    for (const name in this.panels) this.panels[name].reset?.();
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
    this.panels.chart.reset();
    this.advance(0); // records a sample now if now is on the grid
    controls.syncView(this);
    if (redraw) this.draw();
  }

  setPlaying(on) {
    this.playing = on;
    if (on) this.unhalt();
    this.resumeAfterHalt = false;
    // The name stays "Play"; pressed means playing (CSS draws ▶ or ❚❚).
    for (const b of this.root.querySelectorAll('[data-act="play"]')) b.setAttribute("aria-pressed", String(on));
    this.showProblems();
    this.updateRunning();
    if (!on) writePace((sel) => [...this.root.querySelectorAll(sel)], pace(), false); // paused: nothing is behind
    this.dispatchState();
  }

  updateRunning() {
    run(this, this.playing && this.visible && !!this.sim && !this.halted && !this.live);
  }

  /** Back to t = 0 and the initial conditions, playing or paused as before (the host API's reset, and Reset). */
  resetRun() {
    if (!this.sim) return;
    const resume = this.unhalt();
    this.guard(() => {
      this.restart();
      this.showProblems();
      if (resume) this.setPlaying(true);
    });
  }

  userReset() {
    this.resetRun();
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

  /** "Stop the drum": the motor brings it to rest over runDownTime, from the speed now. */
  stopDrum() {
    this.sim.stopDrum();
    this.sampling.glued.sim?.stopDrum();
    this.comparison?.stopDrum();
    this.paramsChanged();
    this.markModified();
    this.setPlaying(true);
    const t = this.sim.params().runDownTime;
    this.changed(t > 0 ? `The motor stops the drum over ${fmt(t)} s, from ${whole(this.sim.drumSpeedNow * RPM)} rpm.` : "The drum stops at once.");
  }

  /** "Pin this run", or (pressed again) no comparison: src/tools/compare.js. */
  togglePin() {
    // The design as it is when pressed, whatever changes before the module is here.
    const at = this.sim.params();
    this.withCompare(true, (mod) => mod.togglePin(this, at));
  }

  /** The compare attributes, read at start and when one changes (src/configure.js). */
  readCompare() {
    this.withCompare(attrs.COMPARE_ATTRIBUTES.some((a) => this.hasAttribute(a)), (mod) => mod.readCompare(this));
  }

  /**
   * Runs `fn` with the comparison's module, at once if it is here, else once
   * it has loaded (if `wanted`; without it there is nothing to compare).
   * @param {boolean} wanted @param {(mod: any) => void} fn
   */
  withCompare(wanted, fn) {
    // While printing the run is put aside for the still: the comparison waits for it to come back.
    if (this.live) return void this.afterPrinting.push(() => this.withCompare(wanted, fn));
    const mod = tool("compare");
    if (mod) {
      this.comparison ??= new mod.Comparison(this.sampling.compare, Simulation);
      return fn(mod);
    }
    if (!wanted) return;
    loadTool("compare").then(
      () => {
        if (!this.isConnected || !this.sim) return;
        this.problems.delete("compare"); // a load that failed before has come now
        this.guard(() => (this.withCompare(wanted, fn), this.showProblems()));
      },
      (err) => {
        console.warn("washing-machine-sim: the comparison could not be loaded:", err);
        this.note("compare", `the comparison could not be loaded (${message(err)}); reload the page to try again`);
        this.showProblems();
      },
    );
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
   * @param {number} dt @param {import("./loop.js").Tick} tick
   */
  frame(dt, tick = EVERY) {
    const t0 = performance.now();
    this.advance(dt * this.timeScale);
    this.draw(tick);
    if (tick.readouts) {
      this.readouts(false, tick.words);
      this.dispatchState();
    }
    this.frameCosts[this.frameCount++ % this.frameCosts.length] = performance.now() - t0;
  }

  /** Advances `span` simulated seconds, sampling the chart on the way. */
  advance(span) {
    this.dTheta = this.sampling.advance(this.sim, wasm.memory, span, this.trail);
  }

  /** The amplitude measured from the motion now, m (NaN below r = 1/4): see sampling.js. */
  measured() {
    return this.sampling.amplitudeNow(this.sim, this.derived.naturalFrequency);
  }

  // ---- printing (src/platform/print.js) -------------------------------------------
  beforePrint() {
    printStill(this);
  }

  afterPrint() {
    liveAgain(this);
  }

  // ---- drawing ----------------------------------------------------------------
  /**
   * Paints every shown panel; numbers drawn on canvas (the scene's clock, the
   * energy books) are new only when `tick.readouts` (always, outside the loop).
   * @param {import("./loop.js").Tick} tick
   */
  draw(tick = EVERY) {
    if (!this.sim || !this.derived) return;
    const f = this.frameState.begin(tick);
    for (const name of this.shown) this.panels[name]?.draw(f);
    this.cursors?.draw();
    if (Number.isNaN(this.firstFrameAt)) {
      this.firstFrameAt = performance.now();
      if (this.starting) this.readyPending = true;
      else this.dispatchReady();
    }
  }

  /**
   * Text readouts: forced (a change, a step, a print), or in the frames the
   * shared clock marks (src/loop.js, through frame), with the screen reader's
   * words too when `words` (each change costs a layout of the page).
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
    if (!words) return;
    const compare = this.comparison?.sim ? { sim: this.comparison.sim, label: this.compareLabel } : null;
    const window = this.sampling.window;
    const s = { sim, samples: this.samples, window, wn: d.naturalFrequency, measured, magnification: this.magnification, hop, compare, ...windowStats(this.samples, window) };
    for (const name of this.shown) this.panels[name]?.describe?.(s);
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

  /** The CSV behind button `act`: the run (the chart's) or the response curve (src/tools/csv.js, loaded for it). @param {string} act */
  downloadCsv(act = "csv") {
    const panel = Object.values(this.panels).find((q) => q.csv?.act === act);
    if (!panel?.csv) return;
    const { text, file } = panel.csv;
    return loadTool("csv").then(
      (csv) => this.sim && this.guard(() => csv.download(text(this, csv), file)),
      (err) => this.announcer.say(`The CSV could not be prepared: its module did not load (${message(err)}).`, true),
    );
  }

  /**
   * The wasm did not load: say why, and show the element's own light-DOM
   * children (a page's fallback image and caption) through a slot.
   */
  fail(err) {
    run(this, false);
    const text = loadFailure(err);
    this.root.replaceChildren(h("div", { class: "wms failed" }, h("p", { class: "error", role: "alert" }, text), h("slot")));
    this.dispatchError(text);
  }
}
