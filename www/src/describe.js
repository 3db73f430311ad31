// The canvases in words, for screen readers: what the panels share to say
// what they show. Each panel (src/panels/) keeps its canvas's description
// (aria-describedby) current and, for the data panels, a visually hidden
// table: the chart its latest samples, the response its curve. They change
// on the shared clock's words ticks (once a second, src/loop.js) or after a
// change, the response table only when the parameters do; never per frame.

import { h, setText } from "./dom.js";
import { fmt } from "./numbers.js";

/** A table with a caption, a header row and `rows` rows of empty cells, each cell one text node. */
export function table(caption, heads, rows) {
  const cell = (tag, text = "", extra = {}) => h(tag, extra, text);
  const body = h("tbody");
  for (let i = 0; i < rows; i++) body.append(h("tr", {}, heads.map((_, j) => cell(j ? "td" : "th", "", j ? {} : { scope: "row" }))));
  return /** @type {HTMLTableElement} */ (h("table", {}, h("caption", {}, caption), h("thead", {}, h("tr", {}, heads.map((x) => cell("th", x, { scope: "col" })))), body));
}

/** Writes `values` (rows of strings) into a table built by `table`. @param {HTMLTableElement} t @param {string[][]} values */
export function fill(t, values) {
  const rows = t.tBodies[0].rows;
  for (let i = 0; i < rows.length; i++) {
    const row = rows[i];
    row.hidden = !values[i];
    for (let j = 0; j < row.cells.length; j++) setText(row.cells[j], values[i]?.[j] ?? "");
  }
}

/** Metres as a plain number of millimetres for a table cell (∞ where there is no steady amplitude). */
export function mmNumber(v) {
  if (!Number.isFinite(v)) return v > 0 ? "∞" : "—";
  return fmt(v * 1000, 3);
}

/** "the comparison machine (…)" from a comparison's label "comparison: …". @param {{label: string}} compare */
export const machineOf = (compare) => compare.label.replace(": ", " machine (") + ")";

/**
 * What the chart shows over its window, for the words: the largest |Δy| and
 * the floor force's range, the comparison's largest |Δy|, and the first
 * sample in the window (its index in the buffer's order).
 * @param {import("./panels/chart.js").SampleBuffer} samples @param {number} window s
 */
export function windowStats(samples, window) {
  const s = { amplitude: 0, fMin: Infinity, fMax: -Infinity, cmpAmplitude: 0, first: samples.length };
  if (!samples.length) return s;
  const data = samples.data;
  const t1 = data.t[samples.at(samples.length - 1)];
  s.first = samples.firstAfter(t1 - window);
  for (let k = s.first; k < samples.length; k++) {
    const i = samples.at(k);
    s.amplitude = Math.max(s.amplitude, Math.abs(data.dy[i]));
    s.fMin = Math.min(s.fMin, data.floor[i]);
    s.fMax = Math.max(s.fMax, data.floor[i]);
    if (Math.abs(data.cmpDy[i]) > s.cmpAmplitude) s.cmpAmplitude = Math.abs(data.cmpDy[i]);
  }
  return s;
}
