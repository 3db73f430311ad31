// Attributes that fix the charts' axes, so side-by-side figures compare, and
// the ghost of the previous run:
//   y-range="-25 25" or "25" (±25)   Δy axis, mm
//   force-range="0 2000" or "800"    floor-force axis, N; one number is ± about the weight
//   r-range="0 3" or "3" (0 to 3)    the response plot's frequency-ratio axis
//   ghost                            keep the previous run, faint, after a change
// Each value is read as the other attributes are (src/attributes.js): a
// problem names the attribute, what was written and what is allowed, and
// leaves the axis automatic.

import { parseNumber, quote, fmt } from "./numbers.js";

export const AXIS_ATTRIBUTES = ["y-range", "force-range", "r-range", "ghost"];

const LIMITS = {
  "y-range": { max: 1e4, unit: " mm", one: "±" },
  "force-range": { max: 1e7, unit: " N", one: "± about the weight" },
  "r-range": { max: 100, unit: "", one: "0 to" },
};

/**
 * Reads a range attribute: two numbers "lo hi" (lo < hi), or one number a > 0
 * meaning ±a (y-range, force-range: about the weight) or 0 to a (r-range).
 * @param {"y-range" | "force-range" | "r-range"} name @param {string} raw
 * @returns {{value?: {lo: number, hi: number, one: boolean}, problem?: string}}
 */
export function readAxisRange(name, raw) {
  const lim = LIMITS[name];
  const words = raw.trim().split(/[\s,]+/).filter(Boolean);
  const expect = `(write "lo hi" with lo < hi, or one number a > 0 for ${lim.one} a${lim.unit})`;
  if (words.length < 1 || words.length > 2) return { problem: `${name}=${quote(raw)} needs one or two numbers ${expect}` };
  const nums = [];
  for (const w of words) {
    const n = parseNumber(w);
    if (!n.ok) return { problem: `${name}=${quote(raw)}: ${quote(w)} ${n.why} ${expect}` };
    if (Math.abs(n.value) > lim.max) return { problem: `${name}=${quote(raw)}: ${fmt(n.value)} is beyond ±${fmt(lim.max)}${lim.unit}` };
    nums.push(n.value);
  }
  if (nums.length === 1) {
    const a = nums[0];
    if (!(a > 0)) return { problem: `${name}=${quote(raw)} must be above 0 ${expect}` };
    return { value: name === "r-range" ? { lo: 0, hi: a, one: true } : { lo: -a, hi: a, one: true } };
  }
  const [lo, hi] = nums;
  if (!(lo < hi)) return { problem: `${name}=${quote(raw)}: the first number must be below the second ${expect}` };
  if (name === "r-range" && lo < 0) return { problem: `${name}=${quote(raw)}: r cannot be below 0 ${expect}` };
  return { value: { lo, hi, one: false } };
}

/**
 * Applies one of the axis attributes to a widget's charts (the element calls
 * this from axesAttribute). Returns the problem, if any, for the element's note.
 * @param {any} el the element (its chart and response panels, its ghost flag)
 * @param {string} name @param {string | null} raw
 */
export function applyAxis(el, name, raw) {
  if (name === "ghost") {
    el.ghost = raw !== null && raw !== "false";
    if (!el.ghost) {
      el.panels.chart.plot.keepGhost(false);
      el.panels.response.plot.keepGhost(false);
    }
    return raw !== null && !["", "ghost", "true", "false"].includes(raw.trim().toLowerCase())
      ? `ghost=${quote(raw)} is a boolean attribute: write ghost (or remove it)`
      : undefined;
  }
  const r = raw === null ? { value: null } : readAxisRange(/** @type {"y-range" | "force-range" | "r-range"} */ (name), raw);
  const v = r.value ?? null;
  if (name === "y-range") el.panels.chart.plot.fixed.dy = v ? [v.lo, v.hi] : null;
  else if (name === "force-range") {
    // One number: ± about the weight, which the chart adds when it draws.
    el.panels.chart.plot.fixed.force = v ? [v.lo, v.hi] : null;
    el.panels.chart.plot.fixedAboutWeight = !!v?.one;
  } else if (name === "r-range") el.panels.response.plot.rRange = v ? [v.lo, v.hi] : null;
  el.panels.chart.plot.frameKey = "";
  return r.problem;
}

/** Wall-clock time of the last change that kept a ghost, per widget. */
const lastGhost = new WeakMap();

/**
 * Before a parameter change takes effect: with `ghost` on and a run under
 * way, the chart's last window and the response curve become the ghost. A
 * burst of changes (a slider being dragged) keeps the run from before the
 * burst. A reset (t = 0) drops the ghost.
 * @param {any} el the element (its chart and response panels, run, samples and window)
 */
export function keepGhost(el) {
  const now = performance.now();
  const running = !!el.ghost && !!el.sim && el.sim.time > 0 && el.samples.length > 1;
  if (!running) {
    el.panels.chart.plot.keepGhost(false);
    el.panels.response.plot.keepGhost(false);
    lastGhost.delete(el);
    return;
  }
  const last = lastGhost.get(el);
  lastGhost.set(el, now);
  if (last !== undefined && now - last < 1000) return; // the same change, still being made
  el.panels.chart.plot.keepGhost(true, el.samples, el.sim.time, el.sampling.window);
  el.panels.response.plot.keepGhost(true);
}
