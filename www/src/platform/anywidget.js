// The anywidget front-end module (dist/anywidget.mjs, built by
// scripts/build-anywidget.sh): <washing-machine-sim> inside any anywidget
// host: JupyterLab, Notebook 7, VS Code and marimo through the Python package
// in python/, and MyST / Jupyter Book 2 pages through the {anywidget}
// directive, which implements only the render side.
//
// Hosts import this module from a blob: URL (anywidget with a string _esm)
// or under a hashed file name (MyST copies it), so it may not resolve
// anything against import.meta.url: the wasm is inside the bundle (esbuild's
// binary loader) and handed to the element as bytes.
//
// The model (every key optional; MyST's directive body is the same object):
//   preset                      restarts the run (see src/presets.js)
//   washerMass … initialVelocity any parameter by its API name, SI units;
//                               null means the preset's value. A change from
//                               the host applies mid-run, as a slider does.
//   panels, sliders             space-separated lists (or arrays)
//   timeScale, magnification, theme, autoplay   the view
// Written back by the widget (where the host has a kernel):
//   the parameters and preset after a student's change, timeScale and
//   magnification, params and derived (objects), error (the simulation's
//   message for a refused change, else ""), and _samples (the chart's
//   samples, see samplesBytes).
// Custom messages {cmd: "play" | "pause" | "reset"} drive the run.

import wasm from "../../pkg/washing_machine_sim_bg.wasm";
import { Simulation } from "../../pkg/washing_machine_sim.js";
import { useWasmBytes } from "../../washing-machine-sim.js";
import { PARAM_KEYS } from "../attributes.js";
import { PRESETS, DEFAULT_PRESET, presetNamed } from "../presets.js";

// esbuild's binary loader makes the .wasm import a Uint8Array.
useWasmBytes(/** @type {Uint8Array} */ (/** @type {unknown} */ (wasm)));

/** Model key → the element's attribute for the view settings. */
const VIEW = new Map([
  ["panels", "panels"],
  ["sliders", "sliders"],
  ["timeScale", "time-scale"],
  ["magnification", "magnification"],
  ["theme", "theme"],
]);
/** The columns of `_samples`, in order (SampleBuffer channel names). */
const SAMPLE_CHANNELS = ["t", "dy", "floor", "forcing", "speed"];
/** How often a playing widget sends its samples to the kernel, ms. */
const SAMPLE_PERIOD = 1000;
/**
 * Events that must not reach the host application: JupyterLab turns keys
 * into notebook commands ("0 0" restarts the kernel) and pointer presses into
 * cell selection and drags.
 */
const CONTAINED = ["keydown", "keyup", "keypress", "pointerdown", "pointerup", "mousedown", "mouseup", "click", "dblclick", "wheel", "touchstart", "touchend", "contextmenu"];

const message = (err) => (err instanceof Error ? err.message : String(err));
const list = (v) => (Array.isArray(v) ? v.join(" ") : String(v));

/** @type {Record<string, number> | null} */
let defaults = null;
/** A preset's value for one parameter (what `null` in the model means). */
function presetValue(preset, key) {
  if (!defaults) {
    const probe = new Simulation();
    defaults = probe.params();
    probe.free();
  }
  const p = presetNamed(preset) ?? PRESETS[DEFAULT_PRESET];
  const params = { ...defaults, ...p.params };
  if (key === "drumSpeed" && p.ratio !== undefined) {
    const probe = new Simulation(params);
    params.drumSpeed = p.ratio * probe.derived().naturalFrequency;
    probe.free();
  }
  return params[key];
}

/** JupyterLab's own theme marker (body data-jp-theme-light), or null outside JupyterLab. */
function jupyterTheme() {
  const v = document.body?.dataset.jpThemeLight;
  return v === "true" ? "light" : v === "false" ? "dark" : null;
}

/**
 * The chart's samples as one little-endian Float64Array, column after column
 * (t s, Δy m, F_floor N, forcing N, θ̇ rad/s), oldest first.
 * @param {any} samples the element's SampleBuffer
 */
function samplesBytes(samples) {
  const n = samples.length;
  const out = new Float64Array(n * SAMPLE_CHANNELS.length);
  SAMPLE_CHANNELS.forEach((c, j) => {
    const col = samples.data[c];
    for (let k = 0; k < n; k++) out[j * n + k] = col[samples.at(k)];
  });
  return out;
}

/**
 * Mounts one widget in `el` for `model`; returns the cleanup the host calls
 * when the view goes (it frees the simulation).
 * @param {{ model: any, el: HTMLElement }} ctx
 */
function render({ model, el }) {
  const w = /** @type {any} */ (document.createElement("washing-machine-sim"));
  const get = (key) => {
    const v = model.get(key);
    return v === undefined ? null : v;
  };

  // ---- the model's initial state as attributes (the element checks them and
  // reports a bad value inside itself, with the simulation's message) --------
  const preset = get("preset");
  if (preset !== null) w.setAttribute("preset", String(preset));
  for (const key of PARAM_KEYS) {
    const v = get(key);
    if (v !== null) w.setAttribute(key, String(v));
  }
  for (const [key, attr] of VIEW) {
    const v = get(key);
    if (v !== null && !(key === "theme" && v === "auto")) w.setAttribute(attr, list(v));
  }
  const followJupyter = () => {
    const t = get("theme");
    if (t !== null && t !== "auto") return;
    const jt = jupyterTheme();
    if (jt) w.setAttribute("theme", jt);
  };
  followJupyter();
  if (get("autoplay") !== false) w.setAttribute("autoplay", "");

  // ---- writing back: only where the host can save (MyST's save_changes throws) --
  let canSave = typeof model.save_changes === "function";
  let applying = false; // set while this module writes the model, so its own writes are not applied back
  const save = () => {
    if (!canSave) return;
    try {
      model.save_changes();
    } catch {
      canSave = false;
    }
  };
  const write = (values) => {
    applying = true;
    try {
      for (const [k, v] of Object.entries(values)) model.set(k, v);
    } finally {
      applying = false;
    }
    save();
  };
  const problems = () => [w.halted, ...(w.problems?.values() ?? [])].filter(Boolean).join("\n");
  const state = () => ({ params: w.params() ?? {}, derived: w.derived ? { ...w.derived } : {}, error: problems() });

  // ---- host → widget ---------------------------------------------------------
  /** Parameter keys changed by the host, applied together in one setParams (all or nothing). */
  let queued = new Set();
  const flush = () => {
    const keys = queued;
    queued = new Set();
    const now = w.params();
    if (!now) return; // not started yet: the attributes above are read at start
    /** @type {Record<string, number | string>} */
    const values = {};
    for (const k of keys) {
      const v = get(k);
      // floorContact is a word ("fixed", "unilateral"); every other parameter a number.
      const want = v === null ? presetValue(w.preset, k) : k === "floorContact" ? String(v) : Number(v);
      if (!Object.is(want, now[k])) values[k] = want;
    }
    if (!Object.keys(values).length) return;
    try {
      w.setParams(values);
      write(state());
    } catch (err) {
      // Refused, all or nothing: the model goes back to what the widget runs, with the reason.
      /** @type {Record<string, unknown>} */
      const back = { error: message(err) };
      for (const k of Object.keys(values)) back[k] = Object.is(now[k], presetValue(w.preset, k)) ? null : now[k];
      write(back);
    }
  };
  /** @type {Array<[string, () => void]>} */
  const handlers = [];
  /** Set by the cleanup: a host that cannot detach handlers (MyST's model has no `off`) leaves them inert. */
  let closed = false;
  const onChange = (key, fn) => {
    const h = () => {
      if (!applying && !closed) fn();
    };
    model.on(`change:${key}`, h);
    handlers.push([`change:${key}`, h]);
  };
  for (const key of PARAM_KEYS) {
    onChange(key, () => {
      if (!queued.size) queueMicrotask(flush);
      queued.add(key);
    });
  }
  onChange("preset", () => {
    // A new preset restarts the run and re-reads the attributes: make the
    // parameter attributes the model's overrides first (host changes since the
    // start went through setParams, not attributes).
    for (const k of PARAM_KEYS) {
      const v = get(k);
      if (v === null) w.removeAttribute(k);
      else w.setAttribute(k, String(v));
    }
    const v = get("preset");
    if (v === null) w.removeAttribute("preset");
    else w.setAttribute("preset", String(v));
    setTimeout(() => write(state()));
  });
  for (const [key, attr] of VIEW) {
    onChange(key, () => {
      const v = get(key);
      if (v === null) w.removeAttribute(attr);
      else w.setAttribute(attr, list(v));
      if (key === "theme") followJupyter();
    });
  }
  onChange("autoplay", () => (get("autoplay") === false ? w.pause() : w.play()));
  const onMsg = (msg) => {
    if (closed) return;
    const cmd = msg?.cmd;
    if (cmd === "play") w.play();
    else if (cmd === "pause") w.pause();
    else if (cmd === "reset") w.reset();
    else return;
    sendSamples(true);
  };
  model.on("msg:custom", onMsg);
  handlers.push(["msg:custom", onMsg]);

  // ---- widget → host ---------------------------------------------------------
  const onUserChange = (/** @type {CustomEvent} */ e) => {
    const d = e.detail;
    /** @type {Record<string, unknown>} */
    const values = { preset: d.preset };
    // A parameter equal to its preset's value is null: "the preset's".
    for (const k of PARAM_KEYS) values[k] = Object.hasOwn(d.params, k) ? d.params[k] : null;
    if (d.timeScale !== undefined) values.timeScale = d.timeScale;
    if (d.magnification !== undefined) values.magnification = d.magnification;
    write({ ...values, ...state() });
    sendSamples(true);
  };
  const onReady = () => write(state());
  w.addEventListener("wms-change", onUserChange);
  w.addEventListener("wms-ready", onReady);

  let lastSentAt = NaN;
  /** Sends the chart's samples as bytes, if the run moved since the last send (or `force`). */
  const sendSamples = (force = false) => {
    if (!canSave || !w.sim || !w.samples) return;
    const t = w.sim.time;
    if (!force && t === lastSentAt) return;
    lastSentAt = t;
    write({ _samples: new DataView(samplesBytes(w.samples).buffer) });
  };
  const timer = setInterval(() => sendSamples(), SAMPLE_PERIOD);

  // ---- containment -----------------------------------------------------------
  // JupyterLab's shortcut handler skips targets under data-lm-suppress-shortcuts;
  // stopping propagation at the widget keeps the rest from every other host.
  el.setAttribute("data-lm-suppress-shortcuts", "true");
  const stop = (e) => e.stopPropagation();
  for (const type of CONTAINED) w.addEventListener(type, stop);

  const themeObserver = new MutationObserver(followJupyter);
  if (document.body) themeObserver.observe(document.body, { attributes: true, attributeFilter: ["data-jp-theme-light"] });

  el.appendChild(w);

  return () => {
    closed = true;
    clearInterval(timer);
    themeObserver.disconnect();
    w.removeEventListener("wms-change", onUserChange);
    w.removeEventListener("wms-ready", onReady);
    for (const type of CONTAINED) w.removeEventListener(type, stop);
    w.remove(); // stops its frame loop, observers and theme watch
    const sim = w.sim;
    w.sim = null;
    sim?.free();
    // Last, and each on its own: MyST's model throws "off not implemented
    // yet" (and a host may have no `off`); the handlers are inert already.
    for (const [name, h] of handlers) {
      try {
        model.off?.(name, h);
      } catch {
        // nothing to undo: `closed` keeps them from acting
      }
    }
  };
}

export default { render };
