// The sliders and number boxes: which parameters, their ranges and units.
// `log` sliders move through [lo, hi] geometrically (with 0 at the far left
// when `zero`), so light damping gets as much travel as heavy. Number boxes
// accept anything the API does, written as a decimal or scientific number.

import { PARAM_LABELS } from "./attributes.js";
import { h, rich, plain } from "./dom.js";

export const SLIDER_STEPS = 1000;
export const RPM = 60 / (2 * Math.PI);

/**
 * `optional` sliders are left out unless the `sliders` attribute names them.
 * @typedef {{key: string, label: string, unit: string, min?: number, max?: number, step?: number, log?: {lo: number, hi: number, zero?: boolean}, optional?: boolean}} Field
 */

/** @type {Field[]} */
export const FIELDS = [
  { key: "drumSpeed", unit: "rad/s", min: 0, max: 180, step: 0.1 },
  { key: "clothesMass", unit: "kg", min: 0.1, max: 8, step: 0.1 },
  { key: "eccentricity", unit: "m", min: 0, max: 0.3, step: 0.005 },
  { key: "damping", unit: "N·s/m", log: { lo: 2, hi: 1e4, zero: true } },
  { key: "stiffness", unit: "N/m", log: { lo: 1e4, hi: 1e6 } },
  { key: "washerMass", unit: "kg", min: 10, max: 150, step: 1 },
  { key: "drumMass", unit: "kg", min: 2, max: 50, step: 0.5 },
  { key: "spinUpTime", unit: "s", min: 0, max: 30, step: 0.5 },
  // The initial conditions: a change starts the run again from them.
  { key: "initialDisplacement", unit: "m", min: -0.05, max: 0.05, step: 0.0005 },
  { key: "initialVelocity", unit: "m/s", min: -1, max: 1, step: 0.01 },
  { key: "runDownTime", unit: "s", min: 0, max: 30, step: 0.5, optional: true },
  { key: "gravity", unit: "m/s²", min: 0, max: 25, step: 0.01, optional: true },
  { key: "freeLength", unit: "m", min: 0.05, max: 1.5, step: 0.01, optional: true },
].map((f) => ({ ...f, label: PARAM_LABELS.get(f.key) ?? f.key }));

/** The sliders shown when the `sliders` attribute does not choose. */
export const DEFAULT_SLIDERS = FIELDS.filter((f) => !f.optional).map((f) => f.key);

/** A field's label with its unit, as messages name it: "Damping c (N·s/m)". @param {string} key */
export function labelWithUnit(key) {
  const f = FIELDS.find((g) => g.key === key);
  const label = PARAM_LABELS.get(key) ?? key;
  return f ? `${label} (${f.unit})` : label;
}

/** The label of the rpm box beside the drum speed. */
export const RPM_LABEL = "Drum speed (rpm)";

/** Slider position → parameter value. @param {Field} f @param {number} pos */
export function fromSlider(f, pos) {
  if (!f.log) return pos;
  if (f.log.zero && pos <= 0) return 0;
  return Number((f.log.lo * (f.log.hi / f.log.lo) ** (pos / SLIDER_STEPS)).toPrecision(3));
}

/** Parameter value → slider position. @param {Field} f @param {number} v */
export function toSlider(f, v) {
  if (!f.log) return v;
  if (v <= 0) return 0;
  return Math.round((Math.log(v / f.log.lo) / Math.log(f.log.hi / f.log.lo)) * SLIDER_STEPS);
}

/** One slider with its number box(es) and message line. @param {Field} f @param {string} id */
export function fieldDom(f, id) {
  const speed = f.key === "drumSpeed";
  const box = (bid, cls, extra) =>
    h("input", { id: bid, type: "text", inputmode: "decimal", autocomplete: "off", spellcheck: "false", class: cls || null, ...extra });
  const described = { "aria-describedby": `${id}-${f.key}-m` };
  return h(
    "div",
    { class: "field", "data-key": f.key },
    h("label", { for: `${id}-${f.key}-n` }, rich(f.label)),
    h(
      "span",
      { class: "num" },
      box(`${id}-${f.key}-n`, speed ? "short" : "", described),
      h("span", {}, f.unit),
      speed && [box(`${id}-rpm`, "short", { "aria-label": RPM_LABEL, ...described }), h("span", {}, "rpm")],
    ),
    h("input", {
      type: "range",
      min: f.log ? 0 : f.min,
      max: f.log ? SLIDER_STEPS : f.max,
      step: f.log ? 1 : f.step,
      "aria-label": `${plain(f.label)} slider${f.log ? " (logarithmic)" : ""}`,
      id: `${id}-${f.key}-r`,
    }),
    // ζ in one text node, updated through its .data (see setText in dom.js).
    f.key === "damping" && h("span", { class: "extra", id: `${id}-zeta` }, "ζ ="),
    // Not a live region itself: the widget's one live region repeats what is written here.
    h("span", { class: "msg", id: `${id}-${f.key}-m` }),
  );
}
