// Reading the element's attributes: at start every one (the preset and the
// parameters make a fresh run, then the view), and later each as it changes.
// A preset restarts the run; a parameter applies mid-run as a slider would;
// a view attribute never touches the run. What is wrong with a value is
// noted under the attribute's name (the element shows the notes), and the
// rest of the widget goes on.

import * as attrs from "./attributes.js";
import { AXIS_ATTRIBUTES, applyAxis } from "./axes.js";
import { WINDOW } from "./sampling.js";
import { PRESETS, DEFAULT_PRESET, presetNamed } from "./presets.js";
import { FIELDS, DEFAULT_SLIDERS } from "./fields.js";
import { setHeadingLevel } from "./markup.js";
import { THEMES } from "./platform/theme.js";
import { syncView, showParts } from "./controls.js";
import { Simulation } from "../pkg/washing_machine_sim.js";

const { ATTR_TO_KEY, ALL_PANELS } = attrs;
const SLIDER_NAMES = FIELDS.map((f) => f.key);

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

/** A preset's full parameter set: defaults, its overrides, and r·ω_n if it asks for a ratio. @param {string} name */
export function presetParams(name) {
  const p = presetNamed(name) ?? PRESETS[DEFAULT_PRESET];
  const params = { ...defaultParams(), ...p.params };
  if (p.ratio !== undefined) {
    const probe = new Simulation(params);
    params.drumSpeed = p.ratio * probe.derived().naturalFrequency;
    probe.free();
  }
  return params;
}

/** Reads every attribute: preset and parameters (a fresh run), then the view. @param {any} el the element */
export function configure(el) {
  el.problems.clear();
  const preset = attrs.readPreset(el.getAttribute("preset"), DEFAULT_PRESET);
  el.note("preset", preset.problem);
  /** @type {Record<string, number | string>} */
  const overrides = {};
  /** Parameter key → [attribute, as written], for messages. @type {Map<string, [string, string]>} */
  const typed = new Map();
  for (const attr of el.getAttributeNames()) {
    const key = ATTR_TO_KEY.get(attr);
    if (!key) continue;
    const raw = el.getAttribute(attr) ?? "";
    const r = attrs.readParam(key, raw, undefined, el.sim);
    if (r.problem) el.note(attr, `${r.problem} (attribute ${attr})`);
    else {
      overrides[key] = r.value;
      typed.set(key, [attr, raw]);
    }
  }
  el.applyPreset(preset.value, overrides, typed);
  el.readCompare();
  for (const name of attrs.VIEW_ATTRIBUTES) viewAttribute(el, name);
}

/** Before the run starts: the view attributes that need no simulation (which panels, sliders and parts of the controls; heading levels). @param {any} el */
export function layout(el) {
  for (const name of LAYOUT) viewAttribute(el, name);
}
export const LAYOUT = ["panels", "sliders", "controls", "heading-level"];

/** One attribute changed after start. @param {any} el @param {string} name */
export function attributeChanged(el, name) {
  if (name === "preset") configure(el);
  else if (ATTR_TO_KEY.has(name)) paramAttribute(el, name);
  else if (attrs.COMPARE_ATTRIBUTES.includes(name)) el.readCompare();
  else if (name !== "autoplay") viewAttribute(el, name);
}

/** A parameter attribute changed mid-run: applied as a slider would be, without a restart. */
function paramAttribute(el, attr) {
  const key = /** @type {string} */ (ATTR_TO_KEY.get(attr));
  el.problems.delete(attr);
  let raw = el.getAttribute(attr);
  if (raw === null) {
    // Removed: another spelling of the same parameter, else the preset's value.
    const other = el.getAttributeNames().find((a) => a !== attr && ATTR_TO_KEY.get(a) === key);
    if (other) return paramAttribute(el, other);
    raw = String(presetParams(el.preset)[key]);
  }
  const r = attrs.readParam(key, raw, undefined, el.sim);
  if (r.problem) return el.note(attr, `${r.problem} (attribute ${attr})`);
  try {
    el.sim.setParams({ [key]: r.value });
  } catch (err) {
    return el.note(attr, `${attrs.refusal(key, raw, err)} (attribute ${attr})`);
  }
  el.paramsChanged();
}

/** One view attribute (or its absence, which means the preset's choice). */
function viewAttribute(el, name) {
  const raw = el.getAttribute(name);
  el.problems.delete(name);
  if (AXIS_ATTRIBUTES.includes(name)) {
    // y-range, force-range, r-range (fixed axes) and ghost: see axes.js.
    el.note(name, applyAxis(el, name, raw));
    if (name === "r-range" && el.current) el.setCurves();
    el.draw();
  } else if (name === "window") {
    // The chart's span, s of simulated time; absent: 5 wall-clock seconds' worth at the time scale.
    const r = raw === null ? { value: null } : attrs.readRange(name, raw, WINDOW, " s");
    el.note(name, r.problem);
    if (r.value === undefined || r.value === el.sampling.fixedWindow) return;
    el.sampling.setWindow(r.value, el.sim.time);
    el.panels.chart.reset();
    el.advance(0);
    el.draw();
  } else if (name === "panels") {
    el.note(name, raw === null ? undefined : attrs.readList("panels", raw, ALL_PANELS).problem);
    el.showPanels(el.panelList());
  } else if (name === "sliders") {
    const r = raw === null ? { value: DEFAULT_SLIDERS } : attrs.readList("sliders", raw, SLIDER_NAMES);
    el.note(name, r.problem);
    for (const f of el.root.querySelectorAll(".field")) {
      /** @type {HTMLElement} */ (f).hidden = !r.value.includes(f.getAttribute("data-key") ?? "");
    }
  } else if (name === "time-scale") {
    const r = raw === null ? { value: presetNamed(el.preset).view.timeScale } : attrs.readRange(name, raw, attrs.TIME_SCALE);
    el.note(name, r.problem);
    if (r.value !== undefined && r.value !== el.timeScale) el.setTimeScale(r.value);
  } else if (name === "theme") {
    const r = raw === null ? { value: ["auto"] } : attrs.readList("theme", raw, THEMES);
    if (r.value.length > 1) r.problem = `theme: ${raw} names more than one (choose one of ${THEMES.join(", ")})`;
    el.note(name, r.problem);
    el.themeSetting = r.value.length === 1 ? r.value[0] : "auto";
    el.themeChanged();
  } else if (name === "heading-level") {
    const r = raw === null ? { value: 3 } : attrs.readWhole(name, raw, attrs.HEADING_LEVEL);
    el.note(name, r.problem);
    setHeadingLevel(el.root, r.value ?? 3);
  } else if (name === "controls") {
    const r = raw === null ? { value: attrs.CONTROL_PARTS } : attrs.readList("controls", raw, attrs.CONTROL_PARTS);
    el.note(name, r.problem);
    el.parts = r.value;
    showParts(el, el.panelList());
  } else if (name === "magnification") {
    const r = raw === null ? { value: presetNamed(el.preset).view.magnification } : attrs.readRange(name, raw, attrs.MAGNIFICATION);
    el.note(name, r.problem);
    if (r.value !== undefined) el.magnification = r.value;
    syncView(el);
    el.draw();
  }
}
