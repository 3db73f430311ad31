// The element's attributes: the one list of names it answers to, and how
// each value is read. The element and the standalone page's URL state both
// go through here, so a link can set exactly what an attribute can, with the
// same checks, and nothing else (no event handlers, no style).
//
// Every name → thing lookup is a Map or an own-property check, so names such
// as "constructor" or "__proto__" are unknown like any other.

import { PRESETS, presetNamed } from "./presets.js";
import { parseNumber, quote, fmt } from "./numbers.js";

/** The simulation's parameters (API names) with the labels a student sees. */
export const PARAM_LABELS = new Map([
  ["washerMass", "Housing mass m_w"],
  ["drumMass", "Drum mass m_d"],
  ["clothesMass", "Clothes lump m_c"],
  ["drumInertia", "Drum inertia I_cd"],
  ["eccentricity", "Eccentricity e"],
  ["stiffness", "Stiffness k"],
  ["damping", "Damping c"],
  ["drumSpeed", "Drum speed ω"],
  ["gravity", "Gravity g"],
  ["freeLength", "Free length y0"],
  ["spinUpTime", "Spin-up time T_s"],
  ["runDownTime", "Run-down time T_r"],
  ["initialDisplacement", "Initial displacement Δy(0)"],
  ["initialVelocity", "Initial velocity Δẏ(0)"],
  ["floorContact", "Floor contact"],
]);

/** The values of `floorContact`, the one parameter that is a word: the feet held to the floor, or able to leave it. */
export const FLOOR_CONTACTS = ["fixed", "unilateral"];
export const PARAM_KEYS = [...PARAM_LABELS.keys()];
/** The parameters that are numbers (all but floorContact). */
export const NUMERIC_PARAM_KEYS = PARAM_KEYS.filter((k) => k !== "floorContact");

const kebab = (k) => k.replace(/[A-Z]/g, (m) => "-" + m.toLowerCase());
/** Attribute name (HTML folds `drumSpeed` to `drumspeed`; `drum-speed` works too) → parameter key. */
export const ATTR_TO_KEY = new Map(PARAM_KEYS.flatMap((k) => [[k.toLowerCase(), k], [kebab(k), k]]));

/** The panels a figure may show; without a `panels` attribute, the first four (the others are chosen). */
export const ALL_PANELS = ["scene", "chart", "response", "controls", "equation", "energy", "transmissibility", "phase"];
export const DEFAULT_PANELS = ["scene", "chart", "response", "controls"];

/**
 * Time scale: simulated seconds per wall-clock second. The menu's smallest
 * is 0.02; attributes may go down to 1e-3, where the chart's 5 s window holds
 * 5 ms of simulated time, still hundreds of representable sample times.
 */
export const TIME_SCALE = { min: 1e-3, max: 1 };
export const MAGNIFICATION = { min: 1, max: 1000 };
/** The level of the panels' headings (h3 by default), so a widget fits the page's outline. */
export const HEADING_LEVEL = { min: 1, max: 6 };
/** The parts of the controls an author can keep (the `controls` attribute; all by default). */
export const CONTROL_PARTS = ["preset", "transport", "view", "sliders", "readouts"];

/** Attributes that only change how the widget looks; they never restart the run. */
export const VIEW_ATTRIBUTES = ["panels", "sliders", "time-scale", "magnification", "theme", "heading-level", "controls", "y-range", "force-range", "r-range", "ghost", "window"];
/** A second machine to compare against (see compare.js): `compare`, and `compare-` before any parameter attribute. */
export const COMPARE_ATTRIBUTES = ["compare", ...[...ATTR_TO_KEY.keys()].map((a) => `compare-${a}`)];
/** Every attribute the element reads (its observedAttributes). */
export const ELEMENT_ATTRIBUTES = ["preset", "autoplay", ...VIEW_ATTRIBUTES, ...ATTR_TO_KEY.keys(), ...COMPARE_ATTRIBUTES];
const KNOWN = new Set(ELEMENT_ATTRIBUTES);

/**
 * The attribute a URL query key sets, or null if it is not one of the
 * element's own. Case does not matter (as in HTML); `timeScale` is the page's
 * spelling of `time-scale`.
 * @param {string} key
 */
export function attributeForKey(key) {
  const name = key.toLowerCase();
  if (name === "timescale") return "time-scale";
  if (KNOWN.has(name)) return name;
  // The page's camelCase for a comparison: compareStiffness is compare-stiffness.
  const cmp = /^compare(?!-)(.+)$/.exec(name);
  return cmp && KNOWN.has(`compare-${cmp[1]}`) ? `compare-${cmp[1]}` : null;
}

/**
 * Splits a query string into the attributes it may set and the keys it may
 * not (reported by the page, never applied).
 * @param {string} search
 * @returns {{ apply: [string, string][], ignored: string[] }}
 */
export function attributesFromQuery(search) {
  /** @type {Map<string, string>} */
  const apply = new Map();
  const ignored = [];
  for (const [key, value] of new URLSearchParams(search)) {
    const name = attributeForKey(key);
    if (name) apply.set(name, value);
    else if (!ignored.includes(key)) ignored.push(key);
  }
  return { apply: [...apply], ignored };
}

/**
 * The standalone page's query after a student's change (`wms-change`'s
 * detail): the preset, every parameter, the time scale and the magnification
 * as they are now, and every other key of the link (panels, theme,
 * compare-…, the axes, even keys the page ignored) kept as it was, so the
 * address goes on sharing what the link shared.
 * @param {string} search
 * @param {{preset: string, params: Record<string, number | string>, timeScale: number, magnification: number}} detail
 */
export function queryAfterChange(search, { preset, params, timeScale, magnification }) {
  // Whatever spells the same thing (drum-speed, drumSpeed, Damping, time-scale) is rewritten once.
  const rewritten = (k) => {
    const attr = attributeForKey(k) ?? "";
    return ["preset", "time-scale", "magnification"].includes(attr) || Object.hasOwn(params, ATTR_TO_KEY.get(attr) ?? "");
  };
  const u = new URLSearchParams({ preset });
  for (const [k, v] of Object.entries(params)) u.set(k, typeof v === "number" ? String(Number(v.toPrecision(6))) : String(v));
  u.set("timeScale", String(timeScale));
  u.set("magnification", String(magnification));
  for (const [k, v] of new URLSearchParams(search)) if (!rewritten(k)) u.append(k, v);
  return `?${u}`;
}

/** The page's sentence about query keys it ignored (at most five quoted). @param {string[]} ignored */
export function ignoredKeysMessage(ignored) {
  const shown = ignored.slice(0, 5).map(quote);
  if (ignored.length > 5) shown.push(`and ${ignored.length - 5} more`);
  return `This link contains ${ignored.length === 1 ? "a setting" : "settings"} the widget does not have, ignored: ${shown.join(", ")}.`;
}

/**
 * What the pages do with their query string: set the attributes it may set on
 * `el`, and show the sentence about the keys it may not in `note`.
 * @param {HTMLElement} el @param {HTMLElement} note @param {string} search
 */
export function applyQuery(el, note, search) {
  const { apply, ignored } = attributesFromQuery(search);
  for (const [name, value] of apply) el.setAttribute(name, value);
  if (ignored.length) {
    note.textContent = ignoredKeysMessage(ignored);
    note.hidden = false;
  }
}

// ---- reading values: each returns { value } or { problem } ------------------

/** @param {string | null} raw */
export function readPreset(raw, fallback) {
  if (raw === null) return { value: fallback };
  if (presetNamed(raw)) return { value: raw };
  return { value: fallback, problem: `unknown preset ${quote(raw)} (choose one of ${Object.keys(PRESETS).join(", ")})` };
}

/** A number attribute within [min, max]. @param {string} name @param {string} raw */
export function readRange(name, raw, { min, max }, unit = "") {
  const n = parseNumber(raw);
  if (!n.ok) return { problem: `${name}=${quote(raw)} ${n.why}` };
  if (!(n.value >= min && n.value <= max)) return { problem: `${name}=${quote(raw)} must be from ${fmt(min)} to ${fmt(max)}${unit}` };
  return { value: n.value };
}

/** A whole number within [min, max]. @param {string} name @param {string} raw */
export function readWhole(name, raw, range) {
  const r = readRange(name, raw, range);
  if (r.problem || Number.isInteger(r.value)) return r;
  return { problem: `${name}=${quote(raw)} must be a whole number from ${fmt(range.min)} to ${fmt(range.max)}` };
}

/**
 * A list of names out of `allowed` (space or comma separated); unknown names
 * are reported and left out.
 * @param {string} name @param {string} raw @param {string[]} allowed
 */
export function readList(name, raw, allowed) {
  const words = raw.split(/[\s,]+/).filter(Boolean);
  const unknown = words.filter((w) => !allowed.includes(w));
  const value = words.filter((w) => allowed.includes(w));
  if (!unknown.length) return { value };
  return { value, problem: `${name}: unknown ${unknown.map(quote).join(", ")} (choose from ${allowed.join(", ")})` };
}

/**
 * A parameter value as typed (attribute or number box), labelled as the
 * student sees it: `Damping c: "lots" is not a number`.
 * @param {string} key @param {string} raw
 */
export function readParam(key, raw, label = PARAM_LABELS.get(key) ?? key, sim = null) {
  if (key === "floorContact") {
    const word = raw.trim();
    return FLOOR_CONTACTS.includes(word) ? { value: word } : { problem: `${label}: ${quote(raw)} must be ${FLOOR_CONTACTS.join(" or ")}` };
  }
  const n = parseNumber(raw);
  if (n.ok) return { value: n.value };
  // With the simulation at hand, the range it accepts too, in its own words.
  const range = sim ? rangeWords(sim, key) : "";
  return { problem: `${label}: ${quote(raw)} ${n.why}${range ? `; ${range}` : ""}` };
}

/**
 * What `sim` accepts for `key`, as its refusal of a non-number says it
 * ("it must be ≥ 0 and ≤ 1e8 N·s/m"), or "". A refused set changes nothing.
 * @param {{ setParams(v: Record<string, number>): void }} sim @param {string} key
 */
export function rangeWords(sim, key) {
  try {
    sim.setParams({ [key]: NaN });
  } catch (err) {
    return /(it must be [^]*)$/.exec(err instanceof Error ? err.message : "")?.[1] ?? "";
  }
  return "";
}

/**
 * The simulation's refusal of a value, restated with the student's label and
 * what was typed: `stiffness = -3 is out of range: …` becomes
 * `Stiffness k: "-3" is out of range: …`.
 * @param {string} key @param {string} raw @param {unknown} err
 */
export function refusal(key, raw, err, label = PARAM_LABELS.get(key) ?? key) {
  const msg = err instanceof Error ? err.message : String(err);
  const m = /^(\w+) = \S+ (is [^]*)$/.exec(msg);
  if (m && m[1] === key) return `${label}: ${quote(raw)} ${m[2]}`;
  return `${label}: ${quote(raw)} was refused: ${msg}`;
}

/** @type {Map<string, {min: number, max: number} | null>} */
const ranges = new Map();

/**
 * The range the simulation accepts for `key`, as numbers, from the words it
 * refuses a non-number with ("it must be ≥ -1e3 and ≤ 1e3 m": rangeWords).
 * Null if they do not say.
 * @param {{ setParams(v: Record<string, number>): void }} sim @param {string} key
 */
export function acceptedRange(sim, key) {
  if (!ranges.has(key)) {
    const m = /≥ (\S+) and ≤ (\S+)/.exec(rangeWords(sim, key));
    const min = Number(m?.[1]);
    const max = Number(m?.[2]);
    ranges.set(key, min < max ? { min, max } : null);
  }
  return ranges.get(key) ?? null;
}
