// Comparing two designs: a second machine, the comparison, runs beside the
// one the student drives, on the same sample grid, and the chart and the
// response plot draw it in the same axes (a thinner line in its own colour).
//
// Which parameters it has: the student's machine's, except those it keeps
// fixed (`overrides`). An author fixes them with attributes
// (`compare-damping="1600"`, any parameter attribute with `compare-` in
// front; a bare `compare` keeps the design the widget loaded with). "Pin this
// run" fixes the design parameters as they are now (masses, inertia,
// eccentricity, k, c, g, free length, floor contact), so the next change of
// a slider shows how the changed design differs from the pinned one. The
// operating parameters (the drum speed and its ramps, the initial
// conditions) follow the student's machine unless an attribute fixes them,
// so both machines always run the same spin cycle.
//
// From a reset both start afresh (the comparison built from its own
// parameters at t = 0). Started mid-run (pinned, or an attribute changed), it
// starts as a copy of the student's machine at that instant with its
// overrides applied, so the two traces part where the designs part.

import { PARAM_LABELS, PARAM_KEYS, ATTR_TO_KEY, COMPARE_ATTRIBUTES, readParam, refusal } from "../attributes.js";
import { setText } from "../dom.js";
import { FIELDS } from "../fields.js";
import { fmt } from "../numbers.js";

/** Parameters that belong to the spin cycle, not the machine: a pin leaves them following the student's. */
export const OPERATING_KEYS = ["drumSpeed", "spinUpTime", "runDownTime", "initialDisplacement", "initialVelocity"];
export const DESIGN_KEYS = PARAM_KEYS.filter((k) => !OPERATING_KEYS.includes(k));

const UNITS = new Map(/** @type {[string, string][]} */ ([...FIELDS.map((f) => [f.key, f.unit]), ["drumInertia", "kg·m²"]]));

/** "c = 1600 N·s/m": a parameter as its symbol, value and unit. */
function term(key, value) {
  if (key === "floorContact") return value === "unilateral" ? "feet may leave the floor" : "feet held down";
  const symbol = (PARAM_LABELS.get(key) ?? key).split(" ").at(-1);
  const unit = UNITS.get(key);
  return `${symbol} = ${fmt(Number(value))}${unit ? ` ${unit}` : ""}`;
}

export class Comparison {
  /**
   * @param {import("../sampling.js").Shadow} shadow where its machine is stepped (the sampling's `compare`)
   * @param {new (p: Record<string, any>) => any} Simulation the wasm's class (given, so this module needs no wasm glue of its own)
   */
  constructor(shadow, Simulation) {
    this.shadow = shadow;
    this.Simulation = Simulation;
    /** What it keeps fixed; null: no comparison. @type {Record<string, number | string> | null} */
    this.overrides = null;
    /** "attributes" or "pin": where the overrides came from. */
    this.source = "";
    /** Parameter key → the attribute that fixed it and its value as written, for messages. @type {Map<string, [string, string]>} */
    this.names = new Map();
  }

  /** The machine compared against, or null (none shown, or it stopped). */
  get sim() {
    return this.shadow.sim;
  }
  set sim(g) {
    this.shadow.sim = g;
  }

  /**
   * Reads the `compare` attributes of `el`: the overrides they fix, or null
   * when none is present, and what is wrong with each that cannot be read.
   * @param {Element} el
   * @param {Record<string, number | string>} loaded the parameters the widget loaded with (a bare `compare` keeps their design)
   * @returns {{overrides: Record<string, number | string> | null, problems: [string, string][], names: Map<string, [string, string]>}}
   */
  static fromAttributes(el, loaded) {
    /** @type {Record<string, number | string>} */
    const overrides = {};
    /** @type {[string, string][]} */
    const problems = [];
    /** Parameter key → the attribute that set it and its value as written (for messages). @type {Map<string, [string, string]>} */
    const names = new Map();
    let any = el.hasAttribute("compare");
    for (const attr of el.getAttributeNames()) {
      if (!attr.startsWith("compare-")) continue;
      const key = ATTR_TO_KEY.get(attr.slice("compare-".length));
      if (!key) continue;
      any = true;
      const raw = el.getAttribute(attr) ?? "";
      const r = readParam(key, raw, undefined, /** @type {any} */ (el).sim);
      if (r.problem) problems.push([attr, `${r.problem} (attribute ${attr})`]);
      else {
        overrides[key] = r.value;
        names.set(key, [attr, raw]);
      }
    }
    // None, or one that cannot be read: no comparison (as for a value the simulation refuses).
    if (!any || problems.length) return { overrides: null, problems, names };
    if (!Object.keys(overrides).length) for (const k of DESIGN_KEYS) overrides[k] = loaded[k];
    return { overrides, problems, names };
  }

  /**
   * Sets what the comparison keeps fixed (null: none) and starts it from the
   * state of `main` now, or at t = 0 if `main` is at t = 0. Returns a
   * problem (the simulation's refusal, naming the parameter) or "".
   * @param {Record<string, number | string> | null} overrides
   * @param {string} source
   * @param {any} main the student's simulation
   * @param {{from: number} | null} runDown a run-down being replayed from `from` (rad/s)
   * @param {number} index the run's next sample index (the comparison's samples line up with it)
   */
  set(overrides, source, main, runDown, index) {
    this.overrides = overrides;
    this.source = source;
    const problem = main.time > 0 ? this.startFrom(main) : this.start(main, runDown);
    this.shadow.index = index;
    return problem;
  }

  /** At a reset: a fresh machine with the student's parameters and the overrides. */
  start(main, runDown) {
    this.drop();
    if (!this.overrides) return "";
    const p = { ...main.params(), ...(runDown ? { drumSpeed: runDown.from } : {}), ...this.overrides };
    try {
      this.sim = new this.Simulation(p);
      if (runDown && !Object.hasOwn(this.overrides, "drumSpeed")) this.sim.stopDrum();
    } catch (err) {
      this.drop();
      return this.refused(err);
    }
    return "";
  }

  /** Mid-run: a copy of the student's machine now, with the overrides applied from here on. */
  startFrom(main) {
    this.drop();
    if (!this.overrides) return "";
    try {
      this.sim = main.copy();
      this.sim.setParams(this.overrides);
    } catch (err) {
      this.drop();
      return this.refused(err);
    }
    return "";
  }

  /** The overrides the simulation refused, said for the attribute (or the pin) that set them. */
  refused(err) {
    const keys = Object.keys(this.overrides ?? {});
    const key = keys.find((k) => String(err?.message ?? "").startsWith(`${k} `)) ?? keys[0] ?? "";
    // As the author wrote it ("1e99", not "1e+99"); a pinned value as it is.
    const [attr, raw] = this.names.get(key) ?? ["", String(this.overrides?.[key] ?? "")];
    return `The comparison could not start: ${refusal(key, raw, err)}${attr ? ` (attribute ${attr})` : ""}`;
  }

  /**
   * After the student's parameters changed: the comparison takes every one it
   * does not keep fixed. A refusal (a combination the fixed values make
   * impossible) ends the comparison and is returned.
   * @param {Record<string, number | string>} p
   */
  sync(p) {
    const g = this.sim;
    if (!g || !this.overrides) return "";
    const q = g.params();
    /** @type {Record<string, number | string>} */
    const changes = {};
    for (const k of PARAM_KEYS) if (!Object.hasOwn(this.overrides, k) && !Object.is(q[k], p[k])) changes[k] = p[k];
    if (!Object.keys(changes).length) return "";
    try {
      g.setParams(changes);
    } catch (err) {
      this.drop();
      return `The comparison stopped: ${err instanceof Error ? err.message : String(err)}`;
    }
    return "";
  }

  /** The student stopped the drum: so does the comparison (unless its speed is fixed). */
  stopDrum() {
    if (this.sim && !Object.hasOwn(this.overrides ?? {}, "drumSpeed")) this.sim.stopDrum();
  }

  drop() {
    this.shadow.drop();
  }

  /** Removes the comparison altogether. */
  clear() {
    this.drop();
    this.overrides = null;
    this.source = "";
    this.names = new Map();
  }

  /**
   * Its name in legends: how it differs from the student's machine `p`,
   * e.g. "pinned: c = 200 N·s/m", or "pinned: the same design" before any change.
   * @param {Record<string, number | string>} p
   */
  label(p) {
    const q = this.sim?.params();
    if (!q) return "";
    const lead = this.source === "pin" ? "pinned" : "compare";
    const diff = PARAM_KEYS.filter((k) => !Object.is(q[k], p[k])).map((k) => term(k, q[k]));
    return diff.length ? `${lead}: ${diff.join(", ")}` : `${lead}: the same design`;
  }
}

// ---- the element's comparison: what its attributes, the pin and the panels see ----

/** The compare attributes (none: no comparison unless one is pinned). @param {any} el the element */
export function readCompare(el) {
  const cmp = el.comparison;
  for (const a of COMPARE_ATTRIBUTES) el.problems.delete(a);
  const { overrides, problems, names } = Comparison.fromAttributes(el, el.sim.params());
  for (const [a, m] of problems) el.note(a, m);
  if (overrides || cmp.source !== "pin") {
    cmp.names = names;
    el.note("compare", cmp.set(overrides, "attributes", el.sim, el.runDown, el.sampling.index));
    // At t = 0 the first sample was taken without it: take it again.
    if (cmp.sim && el.sim.time === 0) el.setTimeScale(el.timeScale, false);
  }
  if (!cmp.sim) forgetCompare(el);
  showCompare(el);
  el.draw();
}

/** No comparison (removed, or refused): none of its trace stays on the chart. @param {any} el */
function forgetCompare(el) {
  el.sampling.forgetCompare();
  el.panels.chart.reset();
}

/**
 * "Pin this run": keep this design to compare against, or (pressed again)
 * drop the comparison. `at` is the run's parameters when it was pressed.
 * @param {any} el @param {Record<string, any>} [at]
 */
export function togglePin(el, at = el.sim.params()) {
  const cmp = el.comparison;
  el.problems.delete("compare");
  if (cmp.sim) {
    cmp.clear();
    forgetCompare(el);
    el.changed("The comparison is gone.");
  } else {
    /** @type {Record<string, number | string>} */
    const design = {};
    for (const k of DESIGN_KEYS) design[k] = at[k];
    cmp.names = new Map();
    el.note("compare", cmp.set(design, "pin", el.sim, el.runDown, el.sampling.index));
    el.changed("This run's design is pinned: change a parameter and both machines run on, the pinned one drawn thinner in violet.");
  }
  showCompare(el);
  el.showProblems();
  el.draw();
}

/** The comparison's curves on the panels against r, its name, and the pin button's words. @param {any} el */
export function showCompare(el) {
  const cmp = el.comparison;
  const g = cmp.sim;
  el.compareLabel = g && el.current ? cmp.label(el.current) : "";
  for (const name in el.panels) el.panels[name].setCompare?.(el);
  for (const b of el.root.querySelectorAll('[data-act="pin"]')) setText(b, g ? "Remove the comparison" : "Pin this run");
  // The run's CSV names the comparison its columns came from, even after it is gone.
  if (g) el.sampling.record.compare = { label: el.compareLabel, params: g.params() };
}
