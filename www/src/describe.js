// The canvases in words, for screen readers: each canvas's description
// (aria-describedby) says what it shows now, and visually hidden tables give
// the response curve and the latest samples. Called from the element's
// readouts path, never per frame; the words and the sample table change on
// the shared clock's words ticks (once a second, src/loop.js) or after a
// change, the response table only when the parameters do.
//
//   scene:    "The housing moves ±4.9 mm (drawn ×10) …"
//   chart:    "Δy oscillates ±4.9 mm at 39 rad/s, lagging the forcing by 90° …"
//   response: "Steady amplitude X against r …, largest 4.9 mm at r = 1 …"

import { h, setText } from "./dom.js";
import { fmt, mm, whole } from "./numbers.js";

const CURVE_POINTS = 20;
const SAMPLE_ROWS = 10;

/** A table with a caption, a header row and `rows` rows of empty cells, each cell one text node. */
function table(caption, heads, rows) {
  const cell = (tag, text = "", extra = {}) => h(tag, extra, text);
  const body = h("tbody");
  for (let i = 0; i < rows; i++) body.append(h("tr", {}, heads.map((_, j) => cell(j ? "td" : "th", "", j ? {} : { scope: "row" }))));
  return h("table", {}, h("caption", {}, caption), h("thead", {}, h("tr", {}, heads.map((x) => cell("th", x, { scope: "col" })))), body);
}

/** Writes `values` (rows of strings) into a table built by `table`. @param {HTMLTableElement} t @param {string[][]} values */
function fill(t, values) {
  const rows = t.tBodies[0].rows;
  for (let i = 0; i < rows.length; i++) {
    const row = rows[i];
    row.hidden = !values[i];
    for (let j = 0; j < row.cells.length; j++) setText(row.cells[j], values[i]?.[j] ?? "");
  }
}

export class Describer {
  /** @param {(sel: string) => HTMLElement} $ the widget's query function */
  constructor($) {
    this.$ = $;
    this.curve = /** @type {HTMLTableElement} */ (
      table("Frequency response: steady amplitude and phase lag against the frequency ratio", ["r = θ̇/ωn", "X (mm)", "φ (°)"], CURVE_POINTS + 1)
    );
    this.recent = /** @type {HTMLTableElement} */ (table("Latest samples of the strip chart", ["t (s)", "Δy (mm)", "F floor (N)", "θ̇ (rad/s)"], SAMPLE_ROWS));
    $('[data-table="response"]').replaceChildren(this.curve);
    $('[data-table="samples"]').replaceChildren(this.recent);
    this.rMax = 3;
    this.peak = 0;
    this.peakR = 0;
  }

  /**
   * The response table for the present parameters (on every parameter change).
   * @param {{steadyAmplitudeAt(w: number): number, phaseAt(w: number): number}} sim
   * @param {number} wn natural frequency, rad/s @param {number} zeta damping ratio @param {number} rMax the plot's last r
   */
  setCurve(sim, wn, zeta, rMax) {
    this.rMax = rMax;
    const rows = [];
    for (let i = 0; i <= CURVE_POINTS; i++) {
      const r = (rMax * i) / CURVE_POINTS;
      const w = r * wn;
      rows.push([fmt(r), mmNumber(sim.steadyAmplitudeAt(w)), whole((sim.phaseAt(w) * 180) / Math.PI)]);
    }
    fill(this.curve, rows);
    // The curve's peak, for the words: the largest of the table's points and
    // of X at r = 1/√(1 − 2ζ²), where a rotating unbalance's X peaks (ζ < 1/√2).
    this.peak = 0;
    this.peakR = 0;
    const candidates = rows.map((_, i) => (rMax * i) / CURVE_POINTS);
    if (zeta < Math.SQRT1_2) candidates.push(1 / Math.sqrt(1 - 2 * zeta * zeta));
    for (const r of candidates) {
      const v = r <= rMax ? sim.steadyAmplitudeAt(r * wn) : 0;
      if (v > this.peak) [this.peak, this.peakR] = [v, r];
    }
  }

  /**
   * The words, and the sample table (the caller keeps the pace: src/loop.js's clock).
   * @param {{sim: any, samples: import("./chart.js").SampleBuffer, window: number, wn: number, measured: number, magnification: number, hop: boolean, compare?: {sim: any, label: string} | null}} s
   */
  update({ sim, samples, window, wn, measured, magnification, hop, compare = null }) {
    const speed = sim.drumSpeedNow;
    const d = this.$;
    // What the chart shows: the largest |Δy| and the floor force's range over its window.
    let amp = 0;
    let fMin = Infinity;
    let fMax = -Infinity;
    let cmpAmp = 0; // the comparison's largest |Δy| in the window (see compare.js)
    const rows = [];
    if (samples.length) {
      const data = samples.data;
      const t1 = data.t[samples.at(samples.length - 1)];
      const first = samples.firstAfter(t1 - window);
      for (let k = first; k < samples.length; k++) {
        const i = samples.at(k);
        amp = Math.max(amp, Math.abs(data.dy[i]));
        fMin = Math.min(fMin, data.floor[i]);
        fMax = Math.max(fMax, data.floor[i]);
        if (Math.abs(data.cmpDy[i]) > cmpAmp) cmpAmp = Math.abs(data.cmpDy[i]);
      }
      const n = samples.length - first;
      for (let j = 0; j < SAMPLE_ROWS && j < n; j++) {
        const i = samples.at(first + Math.round(((n - 1) * j) / Math.max(1, SAMPLE_ROWS - 1)));
        rows.push([fmt(data.t[i], 4), mmNumber(data.dy[i]), whole(data.floor[i]), fmt(data.speed[i])]);
      }
    }
    fill(this.recent, rows);
    const phase = whole((sim.phaseAt(speed) * 180) / Math.PI);
    const x = sim.steadyAmplitudeAt(speed);
    const moving = Number.isFinite(measured) ? measured : amp;
    setText(
      d('[data-describe="scene"]'),
      `The housing moves up and down about ±${mm(moving)} (drawn ×${fmt(magnification)}); the drum turns at ${fmt(speed)} rad/s; the floor force is ${whole(sim.floorForce)} N now${hop ? ", and the machine would hop" : ""}.`,
    );
    setText(
      d('[data-describe="chart"]'),
      (speed > 0
        ? `Δy oscillates ±${mm(amp)} at ${fmt(speed)} rad/s, lagging the forcing by ${phase}°; over the last ${fmt(window)} s the floor force ranges from ${whole(fMin)} to ${whole(fMax)} N.`
        : `The drum is at rest; Δy stays within ±${mm(amp)} over the last ${fmt(window)} s.`) +
        (compare ? ` The ${compare.label.replace(": ", " machine (")}) moves ±${mm(cmpAmp)}, drawn thinner in violet.` : ""),
    );
    setText(
      d('[data-describe="response"]'),
      `Steady amplitude X against the frequency ratio r from 0 to ${fmt(this.rMax)}: largest ${mm(this.peak)} at r = ${fmt(this.peakR)}. Now r = ${fmt(speed / wn)}, where X is ${mm(x)}${Number.isFinite(measured) ? ` and the measured amplitude ${mm(measured)}` : ""}` +
        (compare ? `; the ${compare.label.replace(": ", " machine (")})'s X there is ${mm(compare.sim.steadyAmplitudeAt(speed))}.` : "."),
    );
  }
}

/** Metres as a plain number of millimetres for a table cell (∞ where there is no steady amplitude). */
function mmNumber(v) {
  if (!Number.isFinite(v)) return v > 0 ? "∞" : "—";
  return fmt(v * 1000, 3);
}
