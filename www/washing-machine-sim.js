// <washing-machine-sim>: the embeddable widget. One ES module; import it and
// write the element, as many times per page as you like:
//
//   <script type="module" src="washing-machine-sim.js"></script>
//   <washing-machine-sim preset="spinup" panels="scene chart" autoplay></washing-machine-sim>
//
// Attributes: `preset` (see src/presets.js), any simulation parameter by its
// API name (`drumSpeed="40"`; HTML folds it to `drumspeed`, and `drum-speed`
// works too), `panels` (any of: scene chart response controls), `sliders`,
// `autoplay`, `time-scale`, `magnification`. It fires `wms-change` when a user
// changes it.
//
// The element owns the DOM and the frame loop; the physics is all in the wasm
// `Simulation`: per frame one `advanceSampled` call (the simulation stops at
// each chart sample time itself and leaves the records in wasm memory) and a
// few numeric getters.

import init, { Simulation } from "./pkg/washing_machine_sim.js";
import { CSS } from "./src/styles.js";
import { Surface, readColors } from "./src/canvas.js";
import { drawScene } from "./src/scene.js";
import { SampleBuffer, StripChart } from "./src/chart.js";
import { ResponsePlot } from "./src/response.js";
import { PRESETS, DEFAULT_PRESET } from "./src/presets.js";

const WASM_URL = new URL("./pkg/washing_machine_sim_bg.wasm", import.meta.url);
/** @type {Promise<unknown> | null} */
let wasmReady = null;
/** The wasm instance's memory, for typed-array views of sample records. */
let memory = /** @type {WebAssembly.Memory | null} */ (null);
const loadWasm = () =>
  (wasmReady ??= init({ module_or_path: WASM_URL }).then((exports) => {
    memory = exports.memory;
  }));
const RECORD = 6; // t, Δy, F_floor, forcing, θ̇, X(θ̇): see Simulation.advanceSampled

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
  const p = PRESETS[name];
  const params = { ...defaultParams(), ...p.params };
  if (p.ratio !== undefined) {
    const probe = new Simulation(params);
    params.drumSpeed = p.ratio * probe.derived().naturalFrequency;
    probe.free();
  }
  return params;
}

const RPM = 60 / (2 * Math.PI);
const TIME_SCALES = [1, 0.5, 0.25, 0.1, 0.05, 0.02];
const CHART_WALL_SECONDS = 5; // the chart shows about this much wall-clock history
const MAX_FRAME = 0.1; // s of wall time integrated per frame at most (tab switches, stalls)

/**
 * The sliders: key, label, unit, range, step; `log` sliders move through
 * [lo, hi] geometrically (with 0 at the far left when `zero`), so light
 * damping gets as much travel as heavy. Number boxes accept anything the API does.
 */
const SLIDER_STEPS = 1000;
const FIELDS = [
  { key: "drumSpeed", label: "Drum speed ω", unit: "rad/s", min: 0, max: 180, step: 0.1 },
  { key: "clothesMass", label: "Clothes lump m_c", unit: "kg", min: 0.1, max: 8, step: 0.1 },
  { key: "eccentricity", label: "Eccentricity e", unit: "m", min: 0, max: 0.3, step: 0.005 },
  { key: "damping", label: "Damping c", unit: "N·s/m", log: { lo: 2, hi: 1e4, zero: true } },
  { key: "stiffness", label: "Stiffness k", unit: "N/m", log: { lo: 1e4, hi: 1e6 } },
  { key: "washerMass", label: "Housing mass m_w", unit: "kg", min: 10, max: 150, step: 1 },
  { key: "drumMass", label: "Drum mass m_d", unit: "kg", min: 2, max: 50, step: 0.5 },
  { key: "spinUpTime", label: "Spin-up time T_s", unit: "s", min: 0, max: 30, step: 0.5 },
];

/** Slider position → parameter value, and back. */
function fromSlider(f, pos) {
  if (!f.log) return pos;
  if (f.log.zero && pos <= 0) return 0;
  return Number((f.log.lo * (f.log.hi / f.log.lo) ** (pos / SLIDER_STEPS)).toPrecision(3));
}
function toSlider(f, v) {
  if (!f.log) return v;
  if (v <= 0) return 0;
  return Math.round((Math.log(v / f.log.lo) / Math.log(f.log.hi / f.log.lo)) * SLIDER_STEPS);
}

const PARAM_KEYS = [
  "washerMass", "drumMass", "clothesMass", "drumInertia", "eccentricity", "stiffness", "damping",
  "drumSpeed", "gravity", "freeLength", "spinUpTime", "initialDisplacement", "initialVelocity",
];
const kebab = (k) => k.replace(/[A-Z]/g, (m) => "-" + m.toLowerCase());
const ATTR_TO_KEY = new Map(PARAM_KEYS.flatMap((k) => [[k.toLowerCase(), k], [kebab(k), k]]));
const ALL_PANELS = ["scene", "chart", "response", "controls"];

// ---- one frame loop for every widget on the page -------------------------
/** @type {Set<WashingMachineSim>} */
const running = new Set();
let rafHandle = 0;
let lastFrame = 0;
function tick(now) {
  const dt = lastFrame ? Math.min((now - lastFrame) / 1000, MAX_FRAME) : 1 / 60;
  lastFrame = now;
  for (const w of running) w.frame(dt);
  rafHandle = running.size ? requestAnimationFrame(tick) : 0;
  if (!rafHandle) lastFrame = 0;
}
function run(w, on) {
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

// ---- formatting -----------------------------------------------------------
const fmt = (v, digits = 3) => (Number.isFinite(v) ? String(Number(v.toPrecision(digits))) : v > 0 ? "∞" : "—");
const mm = (v) => (Number.isFinite(v) ? `${(v * 1000).toFixed(Math.abs(v) < 0.01 ? 2 : 1)} mm` : v > 0 ? "∞" : "—");

let uid = 0;

export class WashingMachineSim extends HTMLElement {
  static get observedAttributes() {
    return ["preset", "panels", "sliders", "autoplay", "time-scale", "magnification", ...ATTR_TO_KEY.keys()];
  }

  constructor() {
    super();
    this.id_ = `wms${++uid}`;
    this.root = this.attachShadow({ mode: "open" });
    /** @type {Simulation | null} */ this.sim = null;
    /** Parameters and derived values, refreshed on every change (not per frame). */
    this.params = null;
    this.playing = false;
    this.visible = true;
    this.timeScale = 1;
    this.magnification = 10;
    this.overlays = { forcing: true, envelope: true };
    this.samples = new SampleBuffer();
    this.chart = new StripChart();
    this.response = new ResponsePlot();
    this.sampleIndex = 0;
    this.sampleStep = 0.005;
    this.lastTrail = -Infinity;
    this.lastReadout = 0;
    this.dTheta = 0;
    this.derived = null;
    this.preset = DEFAULT_PRESET;
    this.frameCosts = new Float64Array(240);
    this.frameCount = 0;
    this.firstFrameAt = NaN;
    this.hopAnnounced = false;
    this.shown = { scene: true, chart: true, response: true };
  }

  connectedCallback() {
    if (!this.built) this.build();
    this.io = new IntersectionObserver((entries) => {
      this.visible = entries[entries.length - 1].isIntersecting;
      this.updateRunning();
    });
    this.io.observe(this);
    for (const s of this.surfaces) s.start();
    this.scheme = matchMedia("(prefers-color-scheme: dark)");
    this.onScheme = () => {
      this.colors = readColors(this);
      this.draw();
    };
    this.scheme.addEventListener("change", this.onScheme);
    // A widget moved in the page keeps its simulation; only a new one starts.
    loadWasm().then(
      () => this.isConnected && (this.sim ? this.updateRunning() : this.start()),
      (err) => this.fail(err),
    );
  }

  disconnectedCallback() {
    run(this, false);
    this.io?.disconnect();
    for (const s of this.surfaces) s.stop();
    this.scheme?.removeEventListener("change", this.onScheme);
  }

  attributeChangedCallback() {
    if (!this.sim) return;
    this.configure();
  }

  // ---- DOM ------------------------------------------------------------------
  build() {
    this.built = true;
    const id = this.id_;
    const field = (f) => `
      <div class="field" data-key="${f.key}">
        <label for="${id}-${f.key}-n">${f.label}</label>
        <span class="num"><input id="${id}-${f.key}-n" type="number" inputmode="decimal" step="any" ${f.key === "drumSpeed" ? 'class="short"' : ""}
          aria-describedby="${id}-${f.key}-m"><span>${f.unit}</span>${f.key === "drumSpeed"
            ? `<input id="${id}-rpm" class="short" type="number" inputmode="decimal" step="any" aria-label="Drum speed in rpm"><span>rpm</span>`
            : ""}</span>
        <input type="range" min="${f.log ? 0 : f.min}" max="${f.log ? SLIDER_STEPS : f.max}" step="${f.log ? 1 : f.step}"
          aria-label="${f.label} slider${f.log ? " (logarithmic)" : ""}" id="${id}-${f.key}-r">
        ${f.key === "damping" ? `<span class="extra" id="${id}-zeta"></span>` : ""}
        <span class="msg" id="${id}-${f.key}-m" role="status"></span>
      </div>`;
    const presetOptions = Object.entries(PRESETS).map(([k, p]) => `<option value="${k}">${p.label}</option>`).join("");
    this.root.innerHTML = `<style>${CSS}</style>
      <div class="wms" part="widget">
        <div class="panel scene" data-panel="scene"><canvas role="img" aria-label="Animated washing machine on its feet"></canvas></div>
        <div class="panel chart" data-panel="chart"><h3>Displacement Δy(t) and floor force</h3><canvas role="img" aria-label="Strip chart of displacement and floor force against time"></canvas></div>
        <div class="panel response" data-panel="response"><h3>Frequency response</h3><canvas role="img" aria-label="Steady amplitude against frequency ratio"></canvas>
          <p class="caption">Green: the steady amplitude theory predicts for each speed; blue: the amplitude measured from the motion (traced while the speed changes); ring: the target speed.</p></div>
        <div class="panel mini bar" data-panel="mini">
          <button class="primary" data-act="play" aria-pressed="false">Play</button>
          <button data-act="reset">Reset</button>
          <span class="summary" data-out="summary"></span>
        </div>
        <div class="panel transport" data-panel="controls">
          <div class="bar">
            <button class="primary" data-act="play" aria-pressed="false">Play</button>
            <button data-act="step" aria-label="Single step">Step</button>
            <button data-act="reset">Reset</button>
            <button data-act="spinup">Spin up from rest</button>
          </div>
          <div class="bar"><label for="${id}-preset">Preset</label>
            <select id="${id}-preset" data-act="preset">${presetOptions}</select></div>
          <p class="note" data-note></p>
          <dl class="readouts">
            <div><dt>natural frequency ω_n</dt><dd data-out="wn"></dd></div>
            <div><dt>damping ratio ζ</dt><dd data-out="zeta"></dd></div>
            <div><dt>drum speed now θ̇</dt><dd data-out="speed"></dd></div>
            <div><dt>frequency ratio r</dt><dd data-out="r"></dd></div>
            <div><dt>steady amplitude X</dt><dd data-out="x"></dd></div>
            <div><dt>amplitude measured</dt><dd data-out="xm"></dd></div>
            <div><dt>phase lag φ</dt><dd data-out="phase"></dd></div>
            <div><dt>floor force F_floor</dt><dd data-out="floor"></dd></div>
          </dl>
        </div>
        <div class="panel controls" data-panel="controls">
          <div class="sliders">${FIELDS.map(field).join("")}</div>
          <div class="view">
            <label>Motion ×<input type="range" min="0" max="2.3" step="0.01" data-act="mag" aria-label="Motion magnification"><output data-out="mag"></output></label>
            <label>Time <select data-act="timescale" aria-label="Time scale">${TIME_SCALES.map((s) => `<option value="${s}">${s === 1 ? "real time" : `×${s} slow motion`}</option>`).join("")}</select></label>
            <label><input type="checkbox" data-act="forcing"> forcing overlay</label>
            <label><input type="checkbox" data-act="envelope"> ±X envelope</label>
            <button data-act="csv">Download CSV</button>
          </div>
        </div>
        <p class="sr" aria-live="polite" data-live></p>
      </div>`;
    const $ = (sel) => /** @type {HTMLElement} */ (this.root.querySelector(sel));
    this.$ = $;
    this.surfaces = [];
    const surface = (panel) => {
      const canvas = /** @type {HTMLCanvasElement} */ ($(`.${panel} canvas`));
      const s = new Surface(canvas, () => this.draw());
      this.surfaces.push(s);
      return s;
    };
    this.sceneSurface = surface("scene");
    this.chartSurface = surface("chart");
    this.responseSurface = surface("response");
    this.colors = readColors(this);
    this.wire();
  }

  wire() {
    const $ = this.$;
    this.root.addEventListener("click", (e) => {
      // Several buttons share an action (the compact bar repeats play and reset).
      const act = /** @type {HTMLElement} */ (e.target).closest?.("[data-act]")?.getAttribute("data-act");
      if (act === "play") this.setPlaying(!this.playing);
      else if (act === "step") this.singleStep();
      else if (act === "reset") this.reset();
      else if (act === "spinup") this.spinUp();
      else if (act === "csv") this.downloadCsv();
    });
    $('[data-act="preset"]').addEventListener("change", (e) => {
      this.applyPreset(/** @type {HTMLSelectElement} */ (e.target).value, {});
      this.changed(`Preset: ${PRESETS[this.preset].label}.`);
    });
    $('[data-act="mag"]').addEventListener("input", (e) => {
      this.magnification = Math.round(10 ** Number(/** @type {HTMLInputElement} */ (e.target).value));
      this.syncView();
      this.draw();
    });
    $('[data-act="timescale"]').addEventListener("change", (e) => {
      this.setTimeScale(Number(/** @type {HTMLSelectElement} */ (e.target).value));
      this.changed(`Time scale ×${this.timeScale}.`);
    });
    for (const k of ["forcing", "envelope"]) {
      $(`[data-act="${k}"]`).addEventListener("change", (e) => {
        this.overlays[k] = /** @type {HTMLInputElement} */ (e.target).checked;
        this.draw();
      });
    }
    for (const f of FIELDS) {
      const range = /** @type {HTMLInputElement} */ ($(`#${this.id_}-${f.key}-r`));
      const num = /** @type {HTMLInputElement} */ ($(`#${this.id_}-${f.key}-n`));
      range.addEventListener("input", () => this.setParam(f.key, fromSlider(f, Number(range.value)), num));
      num.addEventListener("change", () => this.setParam(f.key, num.value.trim() === "" ? NaN : Number(num.value), num));
    }
    const rpm = /** @type {HTMLInputElement} */ ($(`#${this.id_}-rpm`));
    rpm.addEventListener("change", () => this.setParam("drumSpeed", Number(rpm.value) / RPM, rpm));
  }

  // ---- configuration ----------------------------------------------------------
  start() {
    try {
      this.sim = new Simulation();
    } catch (err) {
      this.fail(err);
      return;
    }
    this.configure();
    const reduced = matchMedia("(prefers-reduced-motion: reduce)").matches;
    this.setPlaying(this.hasAttribute("autoplay") && !reduced);
  }

  /** Reads every attribute: preset first, then parameters, panels and view. */
  configure() {
    const preset = this.getAttribute("preset") ?? DEFAULT_PRESET;
    /** @type {Record<string, number>} */
    const overrides = {};
    const problems = [];
    for (const attr of this.getAttributeNames()) {
      const key = ATTR_TO_KEY.get(attr);
      if (!key) continue;
      const raw = this.getAttribute(attr) ?? "";
      const v = raw.trim() === "" ? NaN : Number(raw);
      overrides[key] = v;
    }
    if (!PRESETS[preset]) problems.push(`unknown preset "${preset}" (choose one of ${Object.keys(PRESETS).join(", ")})`);
    const err = this.applyPreset(PRESETS[preset] ? preset : DEFAULT_PRESET, overrides);
    if (err) problems.push(err);
    const ts = Number(this.getAttribute("time-scale"));
    if (this.hasAttribute("time-scale")) {
      if (ts > 0 && ts <= 1) this.setTimeScale(ts);
      else problems.push(`time-scale="${this.getAttribute("time-scale")}" must be a number > 0 and ≤ 1`);
    }
    const mag = Number(this.getAttribute("magnification"));
    if (this.hasAttribute("magnification")) {
      if (mag >= 1 && mag <= 1000) this.magnification = mag;
      else problems.push(`magnification="${this.getAttribute("magnification")}" must be a number from 1 to 1000`);
    }
    const panels = (this.getAttribute("panels") ?? ALL_PANELS.join(" ")).split(/[\s,]+/).filter(Boolean);
    for (const p of ALL_PANELS) {
      for (const el of this.root.querySelectorAll(`[data-panel="${p}"]`)) /** @type {HTMLElement} */ (el).hidden = !panels.includes(p);
    }
    // Without the controls panel a compact bar keeps play/pause, reset and the
    // key numbers, so no figure is stuck or silent.
    this.$('[data-panel="mini"]').hidden = panels.includes("controls");
    const sliders = this.getAttribute("sliders")?.split(/[\s,]+/).filter(Boolean);
    for (const el of this.root.querySelectorAll(".field")) {
      /** @type {HTMLElement} */ (el).hidden = !!sliders && !sliders.includes(el.getAttribute("data-key") ?? "");
    }
    this.$(".wms").classList.toggle("full", ALL_PANELS.every((p) => panels.includes(p)));
    this.shown = { scene: panels.includes("scene"), chart: panels.includes("chart"), response: panels.includes("response") };
    this.showProblems(problems);
    this.syncView();
    this.draw();
  }

  showProblems(problems) {
    let box = this.root.querySelector(".error");
    if (!problems.length) return box?.remove();
    if (!box) {
      box = document.createElement("p");
      box.className = "error";
      box.setAttribute("role", "alert");
      this.$(".wms").prepend(box);
    }
    box.textContent = `Check this widget's attributes: ${problems.join("; ")}.`;
  }

  /** Loads a preset with extra parameter overrides; returns an error message or "". */
  applyPreset(name, overrides) {
    const p = PRESETS[name];
    this.preset = name;
    let error = "";
    try {
      this.sim.setParams(presetParams(name));
      this.sim.setParams(overrides);
      const ownStart = "initialDisplacement" in overrides || "initialVelocity" in overrides;
      if (p.steady && !ownStart) this.sim.setParams(this.sim.steadyStart());
    } catch (e) {
      error = /** @type {Error} */ (e).message;
    }
    this.timeScale = p.view.timeScale;
    this.magnification = p.view.magnification;
    /** @type {HTMLSelectElement} */ (this.$('[data-act="preset"]')).value = name;
    this.modified = false;
    this.$("[data-note]").textContent = p.note;
    this.restart();
    return error;
  }

  setParam(key, value, input) {
    const msg = this.$(`#${this.id_}-${key}-m`);
    try {
      this.sim.setParams({ [key]: value });
      input.removeAttribute("aria-invalid");
      msg.textContent = "";
    } catch (e) {
      input.setAttribute("aria-invalid", "true");
      msg.textContent = /** @type {Error} */ (e).message;
      return;
    }
    this.paramsChanged();
    this.markModified();
    const d = this.derived;
    this.changed(`${FIELDS.find((f) => f.key === key)?.label} ${fmt(value, 4)}: r = ${fmt(d.frequencyRatio)}, steady amplitude ${mm(d.steadyAmplitude)}.`);
  }

  /** The preset's note no longer describes what is on screen: say so. */
  markModified() {
    if (this.modified) return;
    this.modified = true;
    this.$("[data-note]").textContent = `Changed from “${PRESETS[this.preset].label}”: ${PRESETS[this.preset].note}`;
  }

  /** After any parameter change: derived values, response curve, controls. */
  paramsChanged() {
    const d = (this.derived = this.sim.derived());
    const p = (this.params = this.sim.params());
    const rMax = Math.max(3, Math.ceil((d.frequencyRatio * 1.15) * 2) / 2);
    this.response.setCurve((w) => this.sim.steadyAmplitudeAt(w), d.naturalFrequency, rMax, (p.clothesMass * p.eccentricity) / d.totalMass);
    this.syncInputs(p, d);
    this.readouts(true);
    this.draw();
  }

  restart() {
    this.sim.reset();
    this.response.clearTrail();
    this.lastTrail = -Infinity;
    this.dTheta = 0;
    this.hopAnnounced = false;
    this.setTimeScale(this.timeScale, false); // clears the chart and re-anchors sampling at t = 0
    this.paramsChanged();
  }

  setTimeScale(s, redraw = true) {
    this.timeScale = s;
    // About 24 samples per cycle of the fastest drum the sliders reach
    // (180 rad/s), at most 1200 per window; slow motion needs far fewer.
    const n = Math.round(Math.min(1200, Math.max(300, (24 * CHART_WALL_SECONDS * s * 180) / (2 * Math.PI))));
    const window = CHART_WALL_SECONDS * s;
    // Keep the sample grid anchored at t = 0 so samples stay evenly spaced.
    this.sampleStep = window / n;
    this.chartWindow = window;
    this.sampleIndex = Math.ceil(this.sim.time / this.sampleStep);
    this.samples.clear();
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
      range.setAttribute("aria-valuetext", `${Number(v.toPrecision(4))} ${f.unit}`);
      this.$(`#${this.id_}-${f.key}-m`).textContent = "";
    }
    const rpm = /** @type {HTMLInputElement} */ (this.$(`#${this.id_}-rpm`));
    if (this.root.activeElement !== rpm) rpm.value = String(Math.round(p.drumSpeed * RPM));
    this.$(`#${this.id_}-zeta`).textContent = `ζ = ${fmt(d.dampingRatio)}`;
  }

  syncView() {
    const mag = /** @type {HTMLInputElement} */ (this.$('[data-act="mag"]'));
    mag.value = String(Math.log10(this.magnification));
    mag.setAttribute("aria-valuetext", `×${this.magnification}`);
    this.$('[data-out="mag"]').textContent = String(this.magnification);
    const ts = /** @type {HTMLSelectElement} */ (this.$('[data-act="timescale"]'));
    if (!TIME_SCALES.includes(this.timeScale)) {
      ts.insertAdjacentHTML("beforeend", `<option value="${this.timeScale}">×${this.timeScale} slow motion</option>`);
    }
    ts.value = String(this.timeScale);
    /** @type {HTMLInputElement} */ (this.$('[data-act="forcing"]')).checked = this.overlays.forcing;
    /** @type {HTMLInputElement} */ (this.$('[data-act="envelope"]')).checked = this.overlays.envelope;
  }

  // ---- running ----------------------------------------------------------------
  setPlaying(on) {
    this.playing = on;
    for (const b of this.root.querySelectorAll('[data-act="play"]')) {
      b.textContent = on ? "Pause" : "Play";
      b.setAttribute("aria-pressed", String(on));
    }
    this.updateRunning();
  }

  updateRunning() {
    run(this, this.playing && this.visible && !!this.sim);
  }

  reset() {
    this.restart();
    this.changed("Reset to t = 0.");
  }

  spinUp() {
    if (!(this.sim.params().spinUpTime > 0)) this.sim.setParams({ spinUpTime: 12 });
    // A spin-up is about the chart and the response curve: show it in real time.
    this.timeScale = 1;
    this.sim.setParams({ initialDisplacement: 0, initialVelocity: 0 });
    this.restart();
    this.markModified();
    this.setPlaying(true);
    this.changed(
      `Spin-up from rest to ${fmt(this.sim.params().drumSpeed * RPM)} rpm over ${fmt(this.sim.params().spinUpTime)} s, in real time. ` +
        "Speed changes now ramp over the spin-up time; set it to 0 for instant changes.",
    );
  }

  singleStep() {
    this.setPlaying(false);
    this.advance((1 / 60) * this.timeScale);
    this.readouts(true);
    this.draw();
  }

  /** Called by the shared loop with the wall-clock frame time, s. */
  frame(dt) {
    const t0 = performance.now();
    this.advance(dt * this.timeScale);
    this.draw();
    this.readouts(false);
    this.frameCosts[this.frameCount++ % this.frameCosts.length] = performance.now() - t0;
  }

  /**
   * Advances `span` simulated seconds. The simulation stops exactly at each
   * chart sample time itself and hands the records over in wasm memory: one
   * call per frame, however many samples fall in it.
   */
  advance(span) {
    const sim = this.sim;
    const until = sim.time + span;
    const theta0 = sim.drumAngle;
    for (let calls = 0; calls < 64; calls++) {
      const n = sim.advanceSampled(until, this.sampleStep, this.sampleIndex);
      if (n) this.consume(n);
      this.sampleIndex += n;
      if (sim.time >= until) break;
    }
    this.dTheta = sim.drumAngle - theta0;
  }

  /** Copies `n` fresh records into the chart's buffer (the view is made anew: memory may have grown). */
  consume(n) {
    const rec = new Float64Array(memory.buffer, this.sim.sampleRecords(), n * RECORD);
    for (let o = 0; o < rec.length; o += RECORD) {
      const t = rec[o];
      const speed = rec[o + 4];
      this.samples.push(t, rec[o + 1], rec[o + 2], rec[o + 3], speed, rec[o + 5]);
      // During a speed change, trace the measured amplitude over the response curve.
      if (this.params && Math.abs(speed - this.params.drumSpeed) > 1e-9 && t - this.lastTrail >= this.chartWindow / 100) {
        this.lastTrail = t;
        // The amplitude measured over the last few periods belongs to the
        // speed at the middle of that window, not at its end.
        const span = this.measureSpan(speed);
        const mid = this.samples.speedAt(t - span / 2);
        this.response.addTrail(mid / this.derived.naturalFrequency, this.measuredAmplitude(speed, t));
      }
    }
  }

  /** The window the measured amplitude looks back over: three forcing periods, s. */
  measureSpan(speed) {
    return Math.min(Math.max(speed > 0 ? (3 * 2 * Math.PI) / speed : 0.3, 0.3 * this.timeScale), this.chartWindow);
  }

  /** Half the peak-to-peak Δy over the three forcing periods (or 0.3 s) before `now`. */
  measuredAmplitude(speed, now = this.sim.time) {
    const span = this.measureSpan(speed);
    if (now < span * 0.99) return NaN;
    return this.samples.amplitudeSince(now - span);
  }

  // ---- drawing ----------------------------------------------------------------
  draw() {
    if (!this.sim) return;
    const sim = this.sim;
    const c = this.colors;
    const p = this.params;
    const speed = sim.drumSpeedNow;
    const d = this.derived;
    if (this.shown.scene) {
      drawScene(this.sceneSurface, c, {
        dy: sim.displacement,
        magnification: this.magnification,
        theta: sim.drumAngle,
        dTheta: this.dTheta,
        eccentricity: p.eccentricity,
        floorForce: sim.floorForce,
        time: sim.time,
        timeScale: this.timeScale,
      });
    }
    if (this.shown.chart) {
      this.chart.draw(this.chartSurface, c, this.samples, {
        now: sim.time,
        window: this.chartWindow,
        weight: d.totalMass * p.gravity,
        forcing: this.overlays.forcing,
        envelope: this.overlays.envelope,
      });
    }
    if (this.shown.response) {
      this.response.draw(this.responseSurface, c, {
        rNow: speed / d.naturalFrequency,
        xNow: sim.steadyAmplitudeAt(speed),
        rTarget: d.frequencyRatio,
        measured: this.measuredAmplitude(speed),
      });
    }
    if (Number.isNaN(this.firstFrameAt)) {
      this.firstFrameAt = performance.now();
      this.dispatchEvent(new CustomEvent("wms-ready", { bubbles: true, composed: true }));
    }
  }

  /** Text readouts, at most 4 times a second unless forced (each change costs a layout). */
  readouts(force) {
    const now = performance.now();
    if (!force && now - this.lastReadout < 250) return;
    this.lastReadout = now;
    const sim = this.sim;
    const d = this.derived;
    const speed = sim.drumSpeedNow;
    const r = fmt(speed / d.naturalFrequency);
    const x = mm(sim.steadyAmplitudeAt(speed));
    const measured = mm(this.measuredAmplitude(speed));
    const out = (k, v) => (this.$(`[data-out="${k}"]`).textContent = v);
    out("wn", `${fmt(d.naturalFrequency)} rad/s · ${Math.round(d.naturalFrequency * RPM)} rpm`);
    out("zeta", fmt(d.dampingRatio));
    out("speed", `${fmt(speed)} rad/s · ${Math.round(speed * RPM)} rpm`);
    out("r", r);
    out("x", x);
    out("xm", measured);
    out("phase", `${Math.round((sim.phaseAt(speed) * 180) / Math.PI)}°`);
    const ff = sim.floorForce;
    const hop = ff < 0;
    const floor = this.$('[data-out="floor"]');
    floor.textContent = `${Math.round(ff)} N${hop ? " — hops!" : ""}`;
    floor.classList.toggle("hop", hop);
    const summary = this.$('[data-out="summary"]');
    summary.textContent = `r = ${r} · X = ${x} · measured ${measured} · F_floor ${Math.round(ff)} N${hop ? " (hops!)" : ""}`;
    summary.classList.toggle("hop", hop);
    if (hop && !this.hopAnnounced) {
      this.hopAnnounced = true;
      this.announce("The floor force went below zero: the machine would hop, so the model's no-lift-off assumption fails.");
    }
  }

  announce(text) {
    this.$("[data-live]").textContent = text;
  }

  /** A user-made change: tell screen readers and the page (for URL state). */
  changed(text) {
    this.announce(text);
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

  downloadCsv() {
    const blob = new Blob([this.samples.csv()], { type: "text/csv" });
    const a = document.createElement("a");
    a.href = URL.createObjectURL(blob);
    a.download = "washing-machine-dy.csv";
    a.click();
    setTimeout(() => URL.revokeObjectURL(a.href), 1000);
  }

  fail(err) {
    run(this, false);
    const reason = err instanceof Error ? err.message : String(err);
    this.root.innerHTML = `<style>${CSS}</style><p class="error" role="alert">This simulation could not start:
      WebAssembly failed to load (${reason.replace(/[<&]/g, "")}). It needs a current browser with WebAssembly enabled.</p>`;
  }
}

if (!customElements.get("washing-machine-sim")) customElements.define("washing-machine-sim", WashingMachineSim);
