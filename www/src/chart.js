// The strip chart: Δy(t) above, the floor force below, scrolling over the last
// `window` seconds of simulated time. Samples are taken at evenly spaced
// simulated times by the element (it steps the simulation exactly to each
// sample time), so the trace does not depend on the display's frame rate.
// Memory is a fixed ring buffer.

import { ticks, tickLabel } from "./canvas.js";

export const CHANNELS = ["t", "dy", "floor", "forcing", "speed", "theory"];

export class SampleBuffer {
  constructor(capacity = 3000) {
    this.capacity = capacity;
    /** @type {Record<string, Float64Array>} */
    this.data = Object.fromEntries(CHANNELS.map((k) => [k, new Float64Array(capacity)]));
    this.start = 0;
    this.length = 0;
  }
  clear() {
    this.start = 0;
    this.length = 0;
  }
  /** Appends one sample: t (s), Δy (m), F_floor (N), forcing (N), θ̇ (rad/s), X at θ̇ (m). */
  push(t, dy, floor, forcing, speed, theory) {
    const i = (this.start + this.length) % this.capacity;
    const d = this.data;
    d.t[i] = t;
    d.dy[i] = dy;
    d.floor[i] = floor;
    d.forcing[i] = forcing;
    d.speed[i] = speed;
    d.theory[i] = theory;
    if (this.length < this.capacity) this.length++;
    else this.start = (this.start + 1) % this.capacity;
  }
  /** Ring index of the k-th oldest sample. */
  at(k) {
    return (this.start + k) % this.capacity;
  }
  /** First sample index k with t ≥ t0 (binary search; times increase). */
  firstAfter(t0) {
    let lo = 0;
    let hi = this.length;
    const t = this.data.t;
    while (lo < hi) {
      const mid = (lo + hi) >> 1;
      if (t[this.at(mid)] < t0) lo = mid + 1;
      else hi = mid;
    }
    return lo;
  }
  /** CSV of every stored sample, SI units. */
  csv() {
    const rows = ["t_s,dy_m,floor_force_N,forcing_N,drum_speed_rad_s,steady_amplitude_m"];
    for (let k = 0; k < this.length; k++) {
      const i = this.at(k);
      rows.push(CHANNELS.map((c) => this.data[c][i]).join(","));
    }
    return rows.join("\n") + "\n";
  }
}

/** Grows at once, shrinks only when the data use less than half of it. */
class AutoScale {
  constructor(min) {
    this.min = min;
    this.value = min;
  }
  fit(need) {
    if (!(need < Infinity)) return this.value; // an infinite or NaN sample never sets the scale
    const target = Math.max(need * 1.15, this.min);
    if (target > this.value || target < this.value * 0.5) this.value = target;
    return this.value;
  }
  reset() {
    this.value = this.min;
  }
}

export class StripChart {
  constructor() {
    this.dyScale = new AutoScale(1e-4);
    this.forceScale = new AutoScale(1);
    this.envelopeShown = false; // whether the last frame drew the ±X envelope
  }
  reset() {
    this.dyScale.reset();
    this.forceScale.reset();
  }

  /**
   * @param {import("./canvas.js").Surface} s
   * @param {Record<string, string>} c
   * @param {SampleBuffer} buf
   * @param {{now: number, window: number, weight: number, forcing: boolean, envelope: boolean}} o
   */
  draw(s, c, buf, o) {
    const { ctx, width: w, height: h } = s;
    s.clear();
    const padL = 52;
    const padR = 16;
    const gap = 26;
    const topH = (h - 22 - gap) * 0.62;
    const botH = h - 22 - gap - topH;
    const pane1 = { x: padL, y: 18, w: w - padL - padR, h: topH - 12 };
    const pane2 = { x: padL, y: 6 + topH + gap, w: w - padL - padR, h: botH };
    const t1 = Math.max(o.now, o.window);
    const t0 = t1 - o.window;
    const first = buf.firstAfter(t0);
    const d = buf.data;

    // Ranges over the visible samples.
    let dyMax = 0;
    let fMax = 0;
    let forcingMax = 0;
    let theoryMax = 0;
    let bounded = false; // some sample in view has a steady amplitude (none at undamped resonance)
    for (let k = first; k < buf.length; k++) {
      const i = buf.at(k);
      const finite = Number.isFinite(d.theory[i]);
      bounded ||= finite;
      const x = finite ? d.theory[i] : 0;
      theoryMax = Math.max(theoryMax, x);
      dyMax = Math.max(dyMax, Math.abs(d.dy[i]), o.envelope ? x : 0);
      fMax = Math.max(fMax, Math.abs(d.floor[i] - o.weight));
      forcingMax = Math.max(forcingMax, Math.abs(d.forcing[i]));
    }
    const dyS = this.dyScale.fit(dyMax);
    const fS = this.forceScale.fit(Math.max(fMax, o.weight * 0.05));
    const xOf = (t) => pane1.x + ((t - t0) / o.window) * pane1.w;

    ctx.font = "11px system-ui, sans-serif";
    axes(ctx, c, pane1, t0, t1, -dyS * 1000, dyS * 1000, "Δy (mm)");
    axes(ctx, c, pane2, t0, t1, (o.weight - fS), (o.weight + fS), "F_floor (N)");
    ctx.fillStyle = c.muted;
    ctx.textAlign = "right";
    ctx.fillText("t (s)", pane2.x - 6, pane2.y + pane2.h + 12);

    const yDy = (v) => pane1.y + pane1.h / 2 - (v / dyS) * (pane1.h / 2);
    const yF = (v) => pane2.y + pane2.h / 2 - ((v - o.weight) / fS) * (pane2.h / 2);

    ctx.save();
    clip(ctx, pane1);
    // At undamped resonance there is no steady envelope (X = ∞: Δy grows ∝ t),
    // so none is drawn there and the Δy axis follows the motion alone.
    this.envelopeShown = o.envelope && bounded;
    if (this.envelopeShown) {
      ctx.setLineDash([4, 3]);
      ctx.strokeStyle = c.ok;
      ctx.lineWidth = 1.5;
      for (const sign of [1, -1]) trace(ctx, buf, first, xOf, (i) => yDy(sign * d.theory[i]));
      ctx.setLineDash([]);
    }
    if (o.forcing && forcingMax > 0) {
      // Shape and phase of the forcing, its peak scaled to the largest steady
      // amplitude X in view, so it neither dwarfs Δy nor hides under it.
      const scale = (theoryMax > 0 ? theoryMax : dyS) / forcingMax;
      ctx.fillStyle = c["accent-2"];
      band(ctx, buf, first, xOf, (i) => yDy(d.forcing[i] * scale), pane1.x, Math.ceil(pane1.w), 1.2);
    }
    ctx.fillStyle = c.accent;
    band(ctx, buf, first, xOf, (i) => yDy(d.dy[i]), pane1.x, Math.ceil(pane1.w), 1.8);
    ctx.restore();

    ctx.save();
    clip(ctx, pane2);
    ctx.strokeStyle = c.muted;
    ctx.setLineDash([5, 4]);
    ctx.lineWidth = 1;
    hline(ctx, pane2, yF(o.weight));
    ctx.setLineDash([]);
    const zeroY = yF(0);
    if (zeroY <= pane2.y + pane2.h) {
      ctx.fillStyle = c.warn;
      ctx.globalAlpha = 0.12;
      ctx.fillRect(pane2.x, zeroY, pane2.w, pane2.y + pane2.h - zeroY);
      ctx.globalAlpha = 1;
      ctx.strokeStyle = c.warn;
      hline(ctx, pane2, zeroY);
    }
    ctx.fillStyle = c.fg;
    band(ctx, buf, first, xOf, (i) => yF(d.floor[i]), pane2.x, Math.ceil(pane2.w), 1.5);
    ctx.restore();

    // Legends.
    ctx.textAlign = "right";
    ctx.font = "11px system-ui, sans-serif";
    let lx = pane1.x + pane1.w - 4;
    const legend = (label, color) => {
      ctx.fillStyle = color;
      ctx.fillText(label, lx, pane1.y - 5);
      lx -= ctx.measureText(label).width + 12;
    };
    legend("Δy", c.accent);
    if (this.envelopeShown) legend("±X steady", c.ok);
    if (o.forcing) legend("forcing (scaled)", c["accent-2"]);
    ctx.fillStyle = c.muted;
    tag(ctx, c, `weight ${Math.round(o.weight)} N`, pane2.x + 4, yF(o.weight) - 3, "left");
    if (zeroY <= pane2.y + pane2.h && zeroY >= pane2.y + 10) {
      ctx.fillStyle = c.warn;
      tag(ctx, c, "0: lift-off", pane2.x + pane2.w - 4, Math.min(zeroY + 12, pane2.y + pane2.h - 2), "right");
    }
    ctx.textAlign = "left";
  }
}

function clip(ctx, p) {
  ctx.beginPath();
  ctx.rect(p.x, p.y, p.w, p.h);
  ctx.clip();
}

function hline(ctx, p, y) {
  ctx.beginPath();
  ctx.moveTo(p.x, y);
  ctx.lineTo(p.x + p.w, y);
  ctx.stroke();
}

/** Scratch columns for `band`, grown once to the widest chart. */
let colTop = new Float64Array(0);
let colBottom = new Float64Array(0);

/**
 * Draws a signal as a filled band of vertical thickness `width`: per pixel
 * column, from the lowest to the highest sample in it (and the previous
 * column's last sample, so steep stretches stay joined). Where the trace is
 * sparse this is a line; where a column holds many cycles it is the solid band
 * those cycles make. One polygon fill costs far less to rasterize than
 * stroking thousands of tiny segments, which is what held twelve widgets
 * below 60 frames per second.
 */
function band(ctx, buf, first, xOf, yOf, x0, columns, width) {
  if (colTop.length < columns + 1) {
    colTop = new Float64Array(columns + 1);
    colBottom = new Float64Array(columns + 1);
  }
  colTop.fill(Infinity, 0, columns + 1);
  colBottom.fill(-Infinity, 0, columns + 1);
  const t = buf.data.t;
  let prev = NaN;
  let prevCol = -1;
  for (let k = first; k < buf.length; k++) {
    const i = buf.at(k);
    const c = Math.min(columns, Math.max(0, Math.floor(xOf(t[i]) - x0)));
    const y = yOf(i);
    if (c !== prevCol && !Number.isNaN(prev)) {
      // Join to the previous sample across any skipped columns.
      for (let j = prevCol + 1; j <= c; j++) {
        colTop[j] = Math.min(colTop[j], prev, y);
        colBottom[j] = Math.max(colBottom[j], prev, y);
      }
    }
    if (y < colTop[c]) colTop[c] = y;
    if (y > colBottom[c]) colBottom[c] = y;
    prev = y;
    prevCol = c;
  }
  const half = width / 2;
  ctx.beginPath();
  let started = false;
  let lastCol = -1;
  for (let c = 0; c <= columns; c++) {
    if (colTop[c] === Infinity) continue;
    if (!started) ctx.moveTo(x0 + c, colTop[c] - half);
    else ctx.lineTo(x0 + c, colTop[c] - half);
    started = true;
    lastCol = c;
  }
  if (!started) return;
  ctx.lineTo(x0 + lastCol + 1, colTop[lastCol] - half);
  ctx.lineTo(x0 + lastCol + 1, colBottom[lastCol] + half);
  for (let c = lastCol; c >= 0; c--) {
    if (colTop[c] === Infinity) continue;
    ctx.lineTo(x0 + c, colBottom[c] + half);
  }
  ctx.closePath();
  ctx.fill();
}

/** A dashed or smooth curve: one point per pixel column. */
function trace(ctx, buf, first, xOf, yOf) {
  ctx.beginPath();
  const t = buf.data.t;
  let col = NaN;
  for (let k = first; k < buf.length; k++) {
    const i = buf.at(k);
    const x = xOf(t[i]);
    const c = Math.floor(x);
    if (c === col) continue;
    const y = yOf(i);
    if (!Number.isFinite(y)) {
      col = NaN; // a gap (X = ∞): the path starts again after it
      continue;
    }
    if (Number.isNaN(col)) ctx.moveTo(x, y);
    else ctx.lineTo(x, y);
    col = c;
  }
  ctx.stroke();
}

/** A label with the panel's colour behind it, so traces never strike it out. */
function tag(ctx, c, text, x, y, align) {
  ctx.textAlign = align;
  const w = ctx.measureText(text).width;
  const x0 = align === "right" ? x - w : x;
  const fill = ctx.fillStyle;
  ctx.fillStyle = c.panel;
  ctx.globalAlpha = 0.85;
  ctx.fillRect(x0 - 2, y - 10, w + 4, 13);
  ctx.globalAlpha = 1;
  ctx.fillStyle = fill;
  ctx.fillText(text, x, y);
}

function axes(ctx, c, p, t0, t1, lo, hi, label) {
  ctx.strokeStyle = c.grid;
  ctx.fillStyle = c.muted;
  ctx.lineWidth = 1;
  ctx.textAlign = "right";
  ctx.beginPath();
  for (const v of ticks(lo, hi, 4)) {
    const y = p.y + p.h - ((v - lo) / (hi - lo)) * p.h;
    ctx.moveTo(p.x, y);
    ctx.lineTo(p.x + p.w, y);
    ctx.fillText(tickLabel(v), p.x - 4, y + 4);
  }
  ctx.textAlign = "center";
  for (const v of ticks(t0, t1, 5)) {
    const x = p.x + ((v - t0) / (t1 - t0)) * p.w;
    ctx.moveTo(x, p.y);
    ctx.lineTo(x, p.y + p.h);
    ctx.fillText(tickLabel(v), x, p.y + p.h + 12);
  }
  ctx.stroke();
  ctx.strokeStyle = c.muted;
  ctx.strokeRect(p.x, p.y, p.w, p.h);
  ctx.save();
  ctx.translate(11, p.y + p.h / 2);
  ctx.rotate(-Math.PI / 2);
  ctx.textAlign = "center";
  ctx.fillText(label, 0, 0);
  ctx.restore();
}
