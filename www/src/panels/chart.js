// The strip chart: Δy(t) above, the floor force below, scrolling over the last
// `window` seconds of simulated time. Samples are taken at evenly spaced
// simulated times by the element (it steps the simulation exactly to each
// sample time), so the trace does not depend on the display's frame rate.
// Memory is a fixed ring buffer.
//
// Drawing costs the new columns per frame, and nothing more:
//  - a static layer (axes, horizontal grid, labels, legends, the weight
//    line, a ghost of the previous run) is redrawn only when the size,
//    theme, scales or options change;
//  - one column per device pixel, anchored to absolute simulated time. The
//    time axis stands still while the trace runs from left to right, and
//    when it reaches the right edge the axis jumps on by a quarter of the
//    window (JUMP), as myPhysicsLab's time graphs do: each frame paints only
//    the columns that came in, and the last few whose look depends on them,
//    over the static layer's copy of them (everything static inside a pane
//    is the same in every column), and a jump repaints the chart whole once.
//    A scrolling axis would write every pixel of both panes in every frame
//    (a copy of the panes, which is what Firefox and WebKit pay for by area).
//    A ghost is not the same in every column, so with one the traces are
//    painted in a layer of their own and the columns painted are composited
//    over the static layer;
//  - the time tick labels are stamped from cached bitmaps, in a jump only;
//  - a frame with nothing new draws nothing.
// Each column of a trace is the band from its lowest to its highest sample
// (joined to its neighbours), widened by the line's half width across the
// slope, so steep stretches keep their thickness instead of thinning.

import { ticks, tickLabel, Layer } from "../draw/canvas.js";
import { textSize, drawLabel, stampLabel, labelWidth } from "../draw/label.js";
import { canvasDom, h, setText } from "../dom.js";
import { fmt, mm, whole } from "../numbers.js";
import { table, fill, mmNumber, machineOf } from "../describe.js";

/** The share of the pane by which the time axis jumps on when the trace reaches its right edge. */
export const JUMP = 0.25;

export const CHANNELS = ["t", "dy", "floor", "forcing", "speed", "theory", "glued", "cmpDy", "cmpFloor"];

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
  /**
   * Appends one sample: t (s), Δy (m), F_floor (N), forcing (N), θ̇ (rad/s),
   * X at θ̇ (m), and with feet that may leave the floor the floor force the
   * glued-down model gives at the same time (N; NaN otherwise), and with a
   * comparison its Δy (m) and floor force (N) at the same time (NaN otherwise).
   */
  push(t, dy, floor, forcing, speed, theory, glued = NaN, cmpDy = NaN, cmpFloor = NaN) {
    const i = (this.start + this.length) % this.capacity;
    const d = this.data;
    d.t[i] = t;
    d.dy[i] = dy;
    d.floor[i] = floor;
    d.glued[i] = glued;
    d.cmpDy[i] = cmpDy;
    d.cmpFloor[i] = cmpFloor;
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
      rows.push(CHANNELS.slice(0, 6).map((c) => this.data[c][i]).join(","));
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
  /** The scale for data reaching `need`: in steps of 2^¼, so a growing trace rescales (and repaints) now and then, not every frame. */
  fit(need) {
    if (!(need < Infinity)) return this.value; // an infinite or NaN sample never sets the scale
    const target = Math.max(need * 1.15, this.min);
    if (target > this.value || target < this.value * 0.5) this.value = Math.max(this.min, 2 ** (Math.ceil(Math.log2(target) * 4 - 1e-9) / 4));
    return this.value;
  }
  reset() {
    this.value = this.min;
  }
}

/** @typedef {{x: number, y: number, w: number, h: number}} Rect */
/** @typedef {{text: string, x: number, y: number, w: number, h: number}} Box */

export class StripChart {
  constructor() {
    this.dyScale = new AutoScale(1e-4);
    this.forceScale = new AutoScale(1);
    this.envelopeShown = false; // whether the last frame drew the ±X envelope
    this.gluedShown = false; // whether it drew the glued-down model's floor force
    this.compareShown = ""; // the name of the comparison it drew, or ""
    /** Fixed axes (from attributes): Δy in mm, floor force in N, or null for automatic. */
    this.fixed = { dy: /** @type {[number, number] | null} */ (null), force: /** @type {[number, number] | null} */ (null) };
    /** The previous run's last window, drawn faintly (see keepGhost), or null. */
    this.fixedAboutWeight = false; // a one-number force-range: ± about the weight
    this.ghost = /** @type {{t: Float64Array, dy: Float64Array, floor: Float64Array, t0: number, window: number} | null} */ (null);
    this.static = new Layer();
    this.plot = new Layer();
    /** Absolute columns drawn in the plot layer: first shown, last painted; -1 when none. */
    this.shownFrom = 0;
    this.painted = -1;
    this.plotKey = "";
    this.frameKey = "";
    /** Label boxes of the last static drawing and frame (CSS px), for tests. @type {Box[]} */
    this.boxes = [];
    /** @type {Box[]} */ this.frameBoxes = [];
    this.stats = { full: 0, partial: 0, skipped: 0 };
  }
  reset() {
    this.dyScale.reset();
    this.forceScale.reset();
    this.painted = -1;
  }

  /**
   * Keeps (or with `on` false drops) the buffer's last window as a ghost.
   * @param {boolean} on @param {SampleBuffer} [buf] @param {number} [now] @param {number} [window]
   */
  keepGhost(on, buf = undefined, now = 0, window = 1) {
    if (!buf) {
      this.ghost = null;
      return;
    }
    if (!on || buf.length < 2) {
      this.ghost = null;
      return;
    }
    const t0 = Math.max(now, window) - window;
    const first = buf.firstAfter(t0);
    const n = buf.length - first;
    const g = { t: new Float64Array(n), dy: new Float64Array(n), floor: new Float64Array(n), t0, window };
    for (let k = 0; k < n; k++) {
      const i = buf.at(first + k);
      g.t[k] = buf.data.t[i];
      g.dy[k] = buf.data.dy[i];
      g.floor[k] = buf.data.floor[i];
    }
    this.ghost = g;
  }

  /**
   * @param {import("../draw/canvas.js").Surface} s
   * @param {Record<string, string>} c
   * @param {SampleBuffer} buf
   * @param {{now: number, window: number, weight: number, forcing: boolean, envelope: boolean, unbalance: number, stiffness: number, compare?: string}} o
   *   unbalance m_c e (kg m), stiffness k (N/m): for the forcing's scale
   */
  draw(s, c, buf, o) {
    const { width: w, height: h } = s;
    if (!(w > 0 && h > 0)) return;
    const size = textSize(w);
    const d = buf.data;
    // Columns: one per device pixel, numbered from t = 0.
    const L = this.layout(s, size);
    const W = L.dev1.w;
    if (!(W > 0)) return;
    const colDt = o.window / W;
    const last = Math.max(0, Math.floor(o.now / colDt + 1e-9));
    // The time axis moves on in jumps of a quarter of the pane (JUMP): the
    // first column shown is a multiple of it, and the trace runs on to the
    // right edge before the axis jumps.
    const J = Math.max(1, Math.ceil(W * JUMP));
    const from = Math.max(0, Math.ceil((last - (W - 1)) / J) * J);
    const t0 = from * colDt;
    const first = buf.firstAfter(t0 - colDt);

    // Ranges over the visible samples.
    let dyMax = 0;
    let fMax = 0;
    let forcingMax = 0;
    let theoryMax = 0;
    let bounded = false; // some sample in view has a steady amplitude (none at undamped resonance)
    let glued = false; // some sample in view has the glued-down model's floor force beside it
    let compared = false; // some sample in view has the comparison's beside it
    for (let k = first; k < buf.length; k++) {
      const i = buf.at(k);
      const finite = Number.isFinite(d.theory[i]);
      bounded ||= finite;
      const x = finite ? d.theory[i] : 0;
      if (x > theoryMax) theoryMax = x;
      const a = Math.abs(d.dy[i]);
      if (a > dyMax) dyMax = a;
      const f = Math.abs(d.floor[i] - o.weight);
      if (f > fMax) fMax = f;
      const fg = Math.abs(d.glued[i] - o.weight);
      if (fg > fMax) fMax = fg; // NaN (none) never wins
      glued ||= fg >= 0;
      const cd = Math.abs(d.cmpDy[i]);
      if (cd > dyMax) dyMax = cd; // NaN (no comparison) never wins
      const cf = Math.abs(d.cmpFloor[i] - o.weight);
      if (cf > fMax) fMax = cf;
      compared ||= cd >= 0;
      const g = Math.abs(d.forcing[i]);
      if (g > forcingMax) forcingMax = g;
    }
    if (o.envelope) dyMax = Math.max(dyMax, theoryMax);
    const ghost = this.ghost;
    if (ghost) for (let k = 0; k < ghost.t.length; k++) dyMax = Math.max(dyMax, Math.abs(ghost.dy[k]));
    const dyS = this.dyScale.fit(dyMax);
    const fS = this.forceScale.fit(Math.max(fMax, o.weight * 0.05));
    const [dyLo, dyHi] = this.fixed.dy ?? [-dyS * 1000, dyS * 1000]; // mm
    const ff = this.fixed.force;
    const [fLo, fHi] = ff ? (this.fixedAboutWeight ? [o.weight + ff[0], o.weight + ff[1]] : ff) : [o.weight - fS, o.weight + fS];
    this.envelopeShown = o.envelope && bounded;
    // The forcing is drawn in displacement units, each sample times the
    // machine's compliance at that instant's drum speed, X / F0 = X / (m_c e θ̇²)
    // (1/k at rest): in steady motion its amplitude is X, and during a
    // spin-up it follows X without a scale that changes the whole trace.
    // Where X is infinite (undamped resonance) one scale, the Δy axis over
    // the largest forcing in view, stands in, in steps so it seldom changes.
    const forcingScale = forcingMax > 0 ? dyS / forcingMax : 0;
    const fq = forcingScale > 0 ? 2 ** (Math.round(Math.log2(forcingScale) * 4) / 4) : 0;
    const me = o.unbalance;
    const k = o.stiffness;
    const forcingOf = (i) => {
      const w2 = d.speed[i] * d.speed[i];
      const x = d.theory[i];
      const h = !Number.isFinite(x) ? fq : me * w2 > 0 ? x / (me * w2) : 1 / k;
      return d.forcing[i] * h;
    };

    this.gluedShown = glued;
    this.compareShown = compared ? o.compare ?? "comparison" : "";
    const scales = `${dyLo},${dyHi},${fLo},${fHi},${this.envelopeShown},${o.forcing && forcingMax > 0},${bounded ? 0 : fq},${me},${k},${o.window},${c.fg},${c.accent},${glued},${this.compareShown}`;
    const staticKey = `${scales}:${o.weight}:${size}:${!!this.fixed.dy},${!!this.fixed.force}:${ghost ? ghost.t.length + ":" + ghost.t0 : ""}`;
    const staticChanged = this.static.stale(s, staticKey);
    if (staticChanged) {
      const pad = this.padKey;
      this.drawStatic(this.static.ctx, c, L, size, { t0, dyLo, dyHi, fLo, fHi, weight: o.weight, forcing: o.forcing && forcingMax > 0 });
      // The tick labels asked for another left margin: lay out again now (once), not at some later frame.
      if (this.padKey !== pad && !this.relayout) {
        this.relayout = true;
        this.static.key = "";
        try {
          this.draw(s, c, buf, o);
        } finally {
          this.relayout = false;
        }
        return;
      }
    }

    const plotKey = `${scales}:${s.canvas.width}x${s.canvas.height}:${W}:${L.dev1.x},${L.dev1.y},${L.dev2.y},${L.dev2.h}`;
    const frameKey = `${staticKey}|${plotKey}|${from}|${last}|${buf.length}|${buf.length ? d.t[buf.at(buf.length - 1)] : 0}`;
    if (frameKey === this.frameKey && !staticChanged) {
      this.stats.skipped++;
      return;
    }
    this.frameKey = frameKey;

    const P = {
      buf, d, colDt, from, last, W, L, c, s,
      yDy: (v) => L.dev1.y + ((dyHi - v * 1000) / (dyHi - dyLo)) * L.dev1.h,
      yF: (v) => L.dev2.y + ((fHi - v) / (fHi - fLo)) * L.dev2.h,
      forcing: o.forcing && forcingMax > 0 ? forcingOf : null,
      envelope: this.envelopeShown,
      glued,
      compared,
      bg: /** @type {HTMLCanvasElement | null} */ (null),
    };
    const m = s.ctx;
    // A new axis (a jump, new scales or size, a step back) repaints the panes whole; else only the columns that came in.
    const full = plotKey !== this.plotKey || this.painted < 0 || last < this.painted || from !== this.shownFrom || last - this.painted > W;
    this.plotKey = plotKey;
    m.setTransform(1, 0, 0, 1, 0, 0);
    const whole = staticChanged || full || this.mode !== (ghost ? "layered" : "direct");
    // Else from the columns whose look depends on the last one painted, which may have gained samples.
    const a = whole ? from : Math.max(from, this.painted - 2 - Math.ceil(0.9 * s.scale));
    if (!ghost) {
      // Straight onto the canvas: the columns painted again over the static
      // layer's copy of them (everything static inside a pane is the same in
      // every column: horizontal lines, shading).
      P.bg = this.static.canvas;
      if (whole) {
        m.clearRect(0, 0, s.canvas.width, s.canvas.height);
        m.drawImage(this.static.canvas, 0, 0);
      }
      this.paint(m, P, a, last);
      this.mode = "direct";
    } else {
      // With a ghost (static, under the traces, not the same in every
      // column) the traces are painted in a layer of their own, and only
      // the columns painted are composited over the static layer.
      const ctx = this.plot.ctx;
      this.plot.stale(s, "plot");
      ctx.setTransform(1, 0, 0, 1, 0, 0);
      if (whole) ctx.clearRect(0, 0, this.plot.canvas.width, this.plot.canvas.height);
      const spans = this.paint(ctx, P, a, last);
      if (whole) {
        m.clearRect(0, 0, s.canvas.width, s.canvas.height);
        m.drawImage(this.static.canvas, 0, 0);
        m.drawImage(this.plot.canvas, 0, 0);
      } else {
        for (const r of spans) {
          if (r.w <= 0) continue;
          m.clearRect(r.x, r.y, r.w, r.h);
          m.drawImage(this.static.canvas, r.x, r.y, r.w, r.h, r.x, r.y, r.w, r.h);
          m.drawImage(this.plot.canvas, r.x, r.y, r.w, r.h, r.x, r.y, r.w, r.h);
        }
      }
      this.mode = "layered";
    }
    if (whole) this.stats.full++;
    else this.stats.partial++;
    this.shownFrom = from;
    this.painted = last;
    s.reset();
    if (!whole) return;

    // The time ticks under the lower pane, stamped; none where the axis title "t (s)" sits.
    // They change only with the axis, so only in a whole repaint.
    this.frameBoxes = [];
    const scale = s.scale;
    for (const v of ticks(t0, t0 + o.window, 5)) {
      const x = (L.dev1.x + Math.floor(v / colDt + 1e-9) - from + 0.5) / scale;
      const text = tickLabel(v);
      const half = labelWidth(m, text, size) / 2;
      if (x - half < L.pane2.x - 2 || x + half > L.pane2.x + L.pane2.w + 4 || x + half > L.tTitle.x - 6) continue;
      this.frameBoxes.push({ text, ...stampLabel(m, text, x, L.ticks2.base, scale, { size, align: "center", color: c.muted }) });
    }
  }

  /** Pane geometry in CSS px (whole pixels) and in device px. */
  layout(s, size) {
    const key = `${s.width}x${s.height}:${s.scale}:${size}:${this.padKey ?? ""}`;
    if (this.geom?.key === key) return this.geom;
    const { width: w, height: h } = s;
    const ctx = s.ctx;
    // Room for the rotated axis title and the widest tick label.
    const tickW = this.tickWidth ?? labelWidth(ctx, "-0000", size);
    const padL = Math.ceil(size * 1.4 + tickW + 8);
    const padR = Math.ceil(size * 0.6 + 4);
    const top = Math.ceil(size * 1.7);
    const row = Math.ceil(size * 1.45);
    const avail = Math.max(20, h - top - 2 * row - 6);
    const h1 = Math.round(avail * 0.6);
    const pane1 = { x: padL, y: top, w: Math.max(10, Math.floor(w - padL - padR)), h: h1 };
    const pane2 = { x: padL, y: top + h1 + row + 6, w: pane1.w, h: avail - h1 };
    const dev = (p) => {
      const x = Math.round(p.x * s.scale);
      const y = Math.round(p.y * s.scaleY);
      return { x, y, w: Math.round((p.x + p.w) * s.scale) - x, h: Math.round((p.y + p.h) * s.scaleY) - y };
    };
    const ticks1 = { x: pane1.x - size * 2, y: pane1.y + pane1.h + 1, w: pane1.w + size * 2 + padR, h: row, base: pane1.y + pane1.h + size * 1.15 };
    const ticks2 = { x: pane2.x - size * 2, y: pane2.y + pane2.h + 1, w: pane2.w + size * 2 + padR, h: row, base: pane2.y + pane2.h + size * 1.15 };
    const titleW = labelWidth(ctx, "t (s)", size);
    const tTitle = { x: pane2.x + pane2.w - titleW, y: ticks2.base };
    // Inside the frame line (1 CSS px on the pane's edge): what scrolls.
    const inner = (p) => {
      const e = Math.ceil(0.5 * s.scale);
      return { x: p.x + e, y: p.y + e, w: p.w - 2 * e, h: p.h - 2 * e };
    };
    const dev1 = dev(pane1);
    const dev2 = dev(pane2);
    this.geom = { key, pane1, pane2, ticks1, ticks2, tTitle, dev1, dev2, in1: inner(dev1), in2: inner(dev2) };
    return this.geom;
  }

  /** Axes, grid lines along the value axis, titles, legend, weight line, ghost. */
  drawStatic(ctx, c, L, size, o) {
    const { pane1, pane2 } = L;
    this.boxes = [];
    const boxes = this.boxes;
    const label = (text, x, y, align, color) => {
      ctx.fillStyle = color;
      const b = drawLabel(ctx, text, x, y, { size, align });
      boxes.push({ text, ...b });
      return b;
    };
    const yAxis = (p, lo, hi, title, titleBox) => {
      ctx.strokeStyle = c.grid;
      ctx.lineWidth = 1;
      ctx.beginPath();
      let widest = 0;
      let lastY = -Infinity;
      // As many ticks as fit a label's height apart (up to 4), and a label only where it clears the one before.
      for (const v of ticks(lo, hi, Math.max(1, Math.min(4, Math.floor(p.h / (size * 1.5)))))) {
        const y = p.y + p.h - ((v - lo) / (hi - lo)) * p.h;
        ctx.moveTo(p.x, y);
        ctx.lineTo(p.x + p.w, y);
        const base = Math.min(Math.max(y + size * 0.35, p.y + size * 0.7), p.y + p.h + size * 0.35);
        if (Math.abs(base - lastY) < size * 1.25) continue;
        lastY = base;
        const b = label(tickLabel(v), p.x - 5, base, "right", c.muted);
        widest = Math.max(widest, b.w);
      }
      ctx.stroke();
      ctx.strokeStyle = c.muted;
      ctx.strokeRect(p.x, p.y, p.w, p.h);
      // The title, rotated, left of the tick labels.
      ctx.save();
      ctx.translate(size * 1.0, p.y + p.h / 2);
      ctx.rotate(-Math.PI / 2);
      ctx.fillStyle = c.muted;
      const b = drawLabel(ctx, title, 0, 0, { size, align: "center" });
      ctx.restore();
      // Its box on the canvas (rotated a quarter turn).
      boxes.push({ text: title, x: size * 1.0 - size * 0.95, y: p.y + p.h / 2 - b.w / 2, w: b.h, h: b.w, ...titleBox });
      return widest;
    };
    const widest = Math.max(
      yAxis(pane1, o.dyLo, o.dyHi, this.fixed.dy ? "Δy (mm, fixed)" : "Δy (mm)"),
      yAxis(pane2, o.fLo, o.fHi, this.fixed.force ? "F_floor (N, fixed)" : "F_floor (N)"),
    );
    // If the tick labels need another width than the layout gave them, lay out again (see draw).
    const need = Math.ceil(widest);
    if (need !== this.tickWidth) {
      this.tickWidth = need;
      this.padKey = need;
    }
    label("t (s)", L.tTitle.x, L.tTitle.y, "left", c.muted);

    // Weight line and lift-off shading in the force pane.
    const yF = (v) => pane2.y + ((o.fHi - v) / (o.fHi - o.fLo)) * pane2.h;
    ctx.save();
    ctx.beginPath();
    ctx.rect(pane2.x, pane2.y, pane2.w, pane2.h);
    ctx.clip();
    // Solid: a dash pattern would not survive the chart's scrolling by copy.
    ctx.strokeStyle = c.muted;
    ctx.beginPath();
    ctx.moveTo(pane2.x, yF(o.weight));
    ctx.lineTo(pane2.x + pane2.w, yF(o.weight));
    ctx.stroke();
    const zeroY = yF(0);
    if (zeroY <= pane2.y + pane2.h) {
      ctx.fillStyle = c.warn;
      ctx.globalAlpha = 0.12;
      ctx.fillRect(pane2.x, zeroY, pane2.w, pane2.y + pane2.h - zeroY);
      ctx.globalAlpha = 1;
      ctx.strokeStyle = c.warn;
      ctx.beginPath();
      ctx.moveTo(pane2.x, zeroY);
      ctx.lineTo(pane2.x + pane2.w, zeroY);
      ctx.stroke();
    }
    ctx.restore();

    // The ghost: the previous run's last window, faint, at its place in the window.
    const g = this.ghost;
    if (g) {
      ctx.save();
      ctx.globalAlpha = 0.4;
      ctx.lineWidth = 1.2;
      ctx.lineJoin = "round";
      ctx.setLineDash([3, 2]);
      for (const [p, ys, color] of [
        [pane1, (k) => pane1.y + ((o.dyHi - g.dy[k] * 1000) / (o.dyHi - o.dyLo)) * pane1.h, c.accent],
        [pane2, (k) => yF(g.floor[k]), c.fg],
      ]) {
        ctx.save();
        ctx.beginPath();
        ctx.rect(p.x, p.y, p.w, p.h);
        ctx.clip();
        ctx.strokeStyle = color;
        ctx.beginPath();
        let col = NaN;
        for (let k = 0; k < g.t.length; k++) {
          const x = p.x + ((g.t[k] - g.t0) / g.window) * p.w;
          if (Math.floor(x * 2) === col) continue; // a vertex per half pixel is plenty
          col = Math.floor(x * 2);
          if (k === 0) ctx.moveTo(x, ys(k));
          else ctx.lineTo(x, ys(k));
        }
        ctx.stroke();
        ctx.restore();
      }
      ctx.restore();
    }

    // Legend above the top pane, right-aligned, in the order drawn.
    let lx = pane1.x + pane1.w - 2;
    const ly = pane1.y - size * 0.55;
    // The names in the longest forms that all fit the row (every name shortened alike, then any that
    // still does not fit left out, last first).
    /** @type {[string[], string][]} */
    const names = [[["Δy"], c.accent]];
    if (this.envelopeShown) names.push([["±X steady", "±X"], c.ok]);
    if (this.compareShown) names.push([[this.compareShown, this.compareShown.split(":")[0]], c.compare]);
    if (o.forcing) names.push([["forcing (scaled to X)", "forcing"], c["accent-2"]]);
    if (g) names.push([["previous run", "previous"], c.muted]);
    if (this.fixed.dy || this.fixed.force) names.push([["▮ off scale", "▮"], c.warn]);
    const form = (texts, level) => texts[Math.min(level, texts.length - 1)];
    const rowWidth = (level) => names.reduce((w, [texts]) => w + labelWidth(ctx, form(texts, level), size) + size * 0.9, 0);
    const level = rowWidth(0) <= lx - pane1.x ? 0 : 1;
    for (const [texts, color] of names) {
      const text = form(texts, level);
      if (lx - labelWidth(ctx, text, size) < pane1.x) continue;
      lx = label(text, lx, ly, "right", color).x - size * 0.9;
    }
    // The force pane's lines, named between the panes (the time axis is labelled once, below).
    lx = pane2.x + pane2.w - 2;
    const ly2 = L.ticks1.base;
    const zero = yF(0);
    const swatch = (color, y) => {
      ctx.strokeStyle = color;
      ctx.beginPath();
      ctx.moveTo(lx - size * 1.4, y);
      ctx.lineTo(lx, y);
      ctx.stroke();
      lx -= size * 1.4 + 4;
    };
    if (zero <= pane2.y + pane2.h && zero >= pane2.y) {
      const b = label("0: lift-off", lx, ly2, "right", c.warn);
      lx = b.x - 4;
      swatch(c.warn, ly2 - size * 0.35);
      lx -= size * 0.5;
    }
    const b = label(`weight m_T g = ${Math.round(o.weight)} N`, lx, ly2, "right", c.muted);
    lx = b.x - 4;
    swatch(c.muted, ly2 - size * 0.35);
    if (this.gluedShown) {
      // The dashed comparison's name, shorter where the row is narrow (never off the canvas).
      lx -= size * 0.5;
      const text = ["glued to the floor (dashed)", "glued (dashed)"].find((t) => lx - labelWidth(null, t, size) >= 2);
      if (text) lx = label(text, lx, ly2, "right", c.muted).x - 4;
    }
  }

  /**
   * Paints absolute columns [a, b] of the plot layer (device px, identity
   * transform): clears them, then the vertical grid and the traces.
   */
  paint(ctx, P, a, b) {
    const { L, c, from, colDt, buf, d } = P;
    if (b < a) return [];
    const s = P.s;
    // The columns' span inside each pane's frame, device px.
    const span = (dev, inn) => {
      const x0 = Math.max(inn.x, dev.x + a - from);
      const x1 = Math.min(inn.x + inn.w, dev.x + b + 1 - from);
      return { x: x0, y: inn.y, w: x1 - x0, h: inn.h };
    };
    const spans = [span(L.dev1, L.in1), span(L.dev2, L.in2)];
    for (const r of spans) {
      if (r.w <= 0) continue;
      ctx.clearRect(r.x, r.y, r.w, r.h);
      if (P.bg) ctx.drawImage(P.bg, r.x, r.y, r.w, r.h, r.x, r.y, r.w, r.h);
    }
    // Vertical grid at the time ticks.
    ctx.fillStyle = c.grid;
    const gw = Math.max(1, Math.round(s.scale));
    const step = ticks(0, P.W * colDt, 5);
    const dt = step.length > 1 ? step[1] - step[0] : P.W * colDt;
    for (let v = Math.ceil((a * colDt) / dt - 1e-9) * dt; v <= (b + 1) * colDt; v += dt) {
      const col = Math.floor(v / colDt + 1e-9);
      if (col < a || col > b || col === from) continue;
      for (const [i, p] of [L.dev1, L.dev2].entries()) {
        const r = spans[i];
        const x = p.x + col - from;
        if (x >= r.x && x + gw <= r.x + r.w) ctx.fillRect(x, r.y, gw, r.h);
      }
    }
    const k0 = Math.max(0, buf.firstAfter((a - 6) * colDt) - 1);
    const k1 = Math.min(buf.length, buf.firstAfter((b + 4) * colDt) + 1);
    const clip = (r) => {
      ctx.save();
      ctx.beginPath();
      ctx.rect(r.x, r.y, Math.max(0, r.w), r.h);
      ctx.clip();
    };
    const sc = s.scale;
    clip(spans[0]);
    if (P.envelope) {
      ctx.fillStyle = c.ok;
      const dash = Math.max(1, Math.round(7 * sc));
      for (const sign of [1, -1]) {
        band(ctx, buf, d.t, k0, k1, colDt, from, L.dev1, a, b, (i) => P.yDy(sign * d.theory[i]), 1.5 * sc, (col) => col % dash < dash * 0.57);
      }
    }
    if (P.forcing) {
      ctx.fillStyle = c["accent-2"];
      band(ctx, buf, d.t, k0, k1, colDt, from, L.dev1, a, b, (i) => P.yDy(P.forcing(i)), 1.2 * sc, null);
    }
    ctx.fillStyle = c.accent;
    const over1 = band(ctx, buf, d.t, k0, k1, colDt, from, L.dev1, a, b, (i) => P.yDy(d.dy[i]), 1.8 * sc, null);
    if (P.compared) {
      // The comparison's Δy, over the run's (under it, it was lost where they
      // cross) and a hair line, so that the run's own trace still shows around it.
      ctx.fillStyle = c.compare;
      band(ctx, buf, d.t, k0, k1, colDt, from, L.dev1, a, b, (i) => P.yDy(d.cmpDy[i]), 0.9 * sc, null);
    }
    ctx.restore();
    clip(spans[1]);
    if (P.glued) {
      // The glued-down model's floor force, dashed and faint: where it dips below 0 the real feet lift off.
      ctx.fillStyle = c.muted;
      const dash = Math.max(1, Math.round(5 * sc));
      band(ctx, buf, d.t, k0, k1, colDt, from, L.dev2, a, b, (i) => P.yF(d.glued[i]), 1.2 * sc, (col) => col % dash < dash * 0.6);
    }
    ctx.fillStyle = c.fg;
    const over2 = band(ctx, buf, d.t, k0, k1, colDt, from, L.dev2, a, b, (i) => P.yF(d.floor[i]), 1.5 * sc, null);
    if (P.compared) {
      ctx.fillStyle = c.compare;
      band(ctx, buf, d.t, k0, k1, colDt, from, L.dev2, a, b, (i) => P.yF(d.cmpFloor[i]), 0.9 * sc, null);
    }
    ctx.restore();
    // Where a fixed axis cuts the data off: a mark along the pane's edge.
    if (over1 || over2) {
      ctx.fillStyle = c.warn;
      const m = Math.max(2, Math.round(3 * sc));
      for (const [i, over] of [over1, over2].entries()) {
        if (!over) continue;
        const p = [L.dev1, L.dev2][i];
        const r = spans[i];
        for (let col = a; col <= b; col++) {
          const f = over[col - a];
          const x = p.x + col - from;
          if (x < r.x || x >= r.x + r.w) continue;
          if (f & 1) ctx.fillRect(x, r.y, 1, m);
          if (f & 2) ctx.fillRect(x, r.y + r.h - m, 1, m);
        }
      }
    }
    return spans;
  }

  /**
   * For the read-off cursor (cursor.js): the mapping of the last draw, CSS px,
   * or null before one. The columns (one per device pixel, numbered from
   * t = 0, the first shown being `shownFrom`) and the value ranges (the auto
   * scales' present values, or the fixed axes) are those draw() used.
   * @param {import("../draw/canvas.js").Surface} s @param {number} window s @param {number} weight m_T g, N
   */
  cursorMap(s, window, weight) {
    const L = this.geom;
    if (!L || this.painted < 0 || !(L.dev1.w > 0)) return null;
    const colDt = window / L.dev1.w;
    const from = this.shownFrom;
    const dyS = this.dyScale.value;
    const [dyLo, dyHi] = this.fixed.dy ?? [-dyS * 1000, dyS * 1000];
    const ff = this.fixed.force;
    const fS = this.forceScale.value;
    const [fLo, fHi] = ff ? (this.fixedAboutWeight ? [weight + ff[0], weight + ff[1]] : ff) : [weight - fS, weight + fS];
    return {
      pane1: L.pane1,
      pane2: L.pane2,
      colDt,
      /** The centre of the column holding time t. */
      xOfT: (t) => (L.dev1.x + Math.floor(t / colDt + 1e-9) - from + 0.5) / s.scale,
      /** The time at the centre of the column under x. */
      tOfX: (x) => (Math.floor(x * s.scale) - L.dev1.x + from + 0.5) * colDt,
      yDy: (v) => (L.dev1.y + ((dyHi - v * 1000) / (dyHi - dyLo)) * L.dev1.h) / s.scaleY,
      yF: (v) => (L.dev2.y + ((fHi - v) / (fHi - fLo)) * L.dev2.h) / s.scaleY,
    };
  }
}

/** Scratch columns for `band`, grown once to the widest chart. */
let colTop = new Float64Array(0);
let colBottom = new Float64Array(0);
let overFlags = new Uint8Array(0);

/**
 * Fills a signal's band over absolute columns [a, b] of pane `p` (device
 * px). Per column: the range of the trace within it (its samples, and the
 * trace's value where it crosses the column's edges, interpolated), widened
 * by half the line's `width` across its slope (h·√(1 + s²) up and down, s
 * the column's rise), so steep and flat stretches look equally thick. The
 * band's edges join the column centres, one vertex per pixel column. One
 * polygon fill costs far less than stroking thousands of tiny segments.
 * `on(col)` false leaves a column out (a dash). Returns per-column flags
 * (1: data above the pane, 2: below), or null if there are none.
 */
function band(ctx, buf, t, k0, k1, colDt, from, p, a, b, yOf, width, on) {
  const half = width / 2;
  const R = Math.ceil(half); // columns within the line's half width
  const lo = a - 1 - R; // raw columns lo … b + 1 + R
  const n = b + 2 + R - lo;
  if (colTop.length < n) {
    colTop = new Float64Array(n * 2);
    colBottom = new Float64Array(n * 2);
    overFlags = new Uint8Array(n * 2);
  }
  colTop.fill(Infinity, 0, n);
  colBottom.fill(-Infinity, 0, n);
  const put = (j, y) => {
    if (j < 0 || j >= n) return;
    if (y < colTop[j]) colTop[j] = y;
    if (y > colBottom[j]) colBottom[j] = y;
  };
  let px = NaN;
  let py = NaN;
  for (let k = k0; k < k1; k++) {
    const i = buf.at(k);
    const y = yOf(i);
    if (!Number.isFinite(y)) {
      px = NaN; // a gap (X = ∞)
      continue;
    }
    const x = t[i] / colDt - lo + 1e-9;
    if (!Number.isNaN(px)) {
      // Where the trace crosses column edges between the two samples.
      const e1 = Math.min(Math.floor(x), n);
      for (let e = Math.max(Math.floor(px) + 1, 0); e <= e1; e++) {
        const yb = py + ((y - py) * (e - px)) / (x - px);
        put(e - 1, yb);
        put(e, yb);
      }
    }
    put(Math.floor(x), y);
    px = x;
    py = y;
  }
  let over = null;
  const top = p.y;
  const bottom = p.y + p.h;
  for (let col = a; col <= b; col++) {
    const j = col - lo;
    if (colTop[j] !== Infinity && (colTop[j] < top || colBottom[j] > bottom)) {
      over ??= overFlags.fill(0, 0, b - a + 1);
      over[col - a] = (colTop[j] < top ? 1 : 0) | (colBottom[j] > bottom ? 2 : 0);
    }
  }
  // Pieces of consecutive columns with data (and, dashed, switched on).
  ctx.beginPath();
  const x0 = p.x - from + lo + 0.5; // device x of raw column 0's centre
  const edge = (j, upper) => {
    const rise = colBottom[j] - colTop[j];
    const hv = half * Math.sqrt(1 + rise * rise);
    // Never beyond the trace within a half width, plus the half width (no horns at the peaks).
    let reach = upper ? colTop[j] : colBottom[j];
    for (let r = -R; r <= R; r++) {
      const q = j + r;
      if (q < 0 || q >= n || colTop[q] === Infinity) continue;
      reach = upper ? Math.min(reach, colTop[q]) : Math.max(reach, colBottom[q]);
    }
    return upper ? Math.max(colTop[j] - hv, reach - half, top - 2) : Math.min(colBottom[j] + hv, reach + half, bottom + 2);
  };
  const ok = (j) => colTop[j] !== Infinity && (!on || on(lo + j));
  for (let j = a - lo - 1; j < n - R; j++) {
    if (!ok(j)) continue;
    let e = j;
    while (e + 1 < n - R && ok(e + 1)) e++;
    ctx.moveTo(x0 + j - 0.5, edge(j, true));
    for (let q = j; q <= e; q++) ctx.lineTo(x0 + q, edge(q, true));
    ctx.lineTo(x0 + e + 0.5, edge(e, true));
    ctx.lineTo(x0 + e + 0.5, edge(e, false));
    for (let q = e; q >= j; q--) ctx.lineTo(x0 + q, edge(q, false));
    ctx.lineTo(x0 + j - 0.5, edge(j, false));
    ctx.closePath();
    j = e;
  }
  ctx.fill();
  return over;
}

const SAMPLE_ROWS = 10;

/**
 * The chart panel (src/panels/index.js has the interface): Δy(t) and the
 * floor force over the last window, its latest samples as a hidden table,
 * and the run's CSV.
 * @param {any} host the element @param {HTMLElement} box @param {string} id
 */
export function make(host, box, id) {
  const [canvas, words] = canvasDom(id, "chart", "Strip chart of displacement and floor force against time");
  const recent = table("Latest samples of the strip chart", ["t (s)", "Δy (mm)", "F floor (N)", "θ̇ (rad/s)"], SAMPLE_ROWS);
  box.append(canvas, words, h("div", { class: "sr", "data-table": "samples" }, recent));
  const surface = host.surfaceFor(canvas);
  const plot = new StripChart();
  const o = { now: 0, window: 1, weight: 0, forcing: true, envelope: true, compare: "", unbalance: 0, stiffness: 1 };
  return {
    name: "chart",
    surface,
    plot,
    /** @param {import("./index.js").Frame} f */
    draw(f) {
      const { p, d } = f;
      o.now = f.sim.time;
      o.window = host.sampling.window;
      o.weight = d.totalMass * p.gravity;
      o.forcing = host.overlays.forcing;
      o.envelope = host.overlays.envelope;
      o.compare = host.compareLabel;
      o.unbalance = p.clothesMass * p.eccentricity;
      o.stiffness = p.stiffness;
      plot.draw(surface, f.colors, host.samples, o);
    },
    reset: () => plot.reset(),
    /** @param {import("./index.js").Words} s */
    describe(s) {
      const { samples, window, compare } = s;
      const speed = s.sim.drumSpeedNow;
      const rows = [];
      const n = samples.length - s.first;
      const data = samples.data;
      for (let j = 0; j < SAMPLE_ROWS && j < n; j++) {
        const i = samples.at(s.first + Math.round(((n - 1) * j) / Math.max(1, SAMPLE_ROWS - 1)));
        rows.push([fmt(data.t[i], 4), mmNumber(data.dy[i]), whole(data.floor[i]), fmt(data.speed[i])]);
      }
      fill(recent, rows);
      const phase = whole((s.sim.phaseAt(speed) * 180) / Math.PI);
      setText(
        words,
        (speed > 0
          ? `Δy oscillates ±${mm(s.amplitude)} at ${fmt(speed)} rad/s, lagging the forcing by ${phase}°; over the last ${fmt(window)} s the floor force ranges from ${whole(s.fMin)} to ${whole(s.fMax)} N.`
          : `The drum is at rest; Δy stays within ±${mm(s.amplitude)} over the last ${fmt(window)} s.`) +
          (compare ? ` The ${machineOf(compare)} moves ±${mm(s.cmpAmplitude)}, drawn thinner in violet.` : ""),
      );
    },
    csv: { act: "csv", file: "washing-machine-run.csv", text: (_host, csv) => csv.runCsv(host.sampling.record) },
  };
}
