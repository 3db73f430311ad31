// The frequency response: steady amplitude X against the frequency ratio r for
// the current machine, with X m_T / (m_c e) on the right axis (the notebook's
// dimensionless form, which tends to 1 far above resonance). The curve comes
// from the simulation (steadyAmplitudeAt), the live point and the trace of the
// measured amplitude from the motion.

import { ticks, tickLabel, Layer, restoreTrail, trailBox } from "../draw/canvas.js";
import { textSize, drawLabel, labelWidth } from "../draw/label.js";
import { canvasDom, h, rich, setText } from "../dom.js";
import { fmt, mm, whole } from "../numbers.js";
import { table, fill, mmNumber, machineOf } from "../describe.js";

export class ResponsePlot {
  constructor() {
    /** @type {Float64Array} */ this.r = new Float64Array(0);
    /** @type {Float64Array} */ this.x = new Float64Array(0);
    this.rMin = 0;
    this.rMax = 3.5;
    /** A fixed r axis [lo, hi] from the r-range attribute, or null. @type {[number, number] | null} */
    this.rRange = null;
    /** The previous run's curve, drawn faintly, or null. @type {{r: Float64Array, x: Float64Array} | null} */
    this.ghost = null;
    /** The comparison's curve (see compare.js), or null. @type {{r: Float64Array, x: Float64Array, label: string} | null} */
    this.compare = null;
    /** Label boxes of the static layer (CSS px), for tests. @type {{text: string, x: number, y: number, w: number, h: number}[]} */
    this.boxes = [];
    this.unit = 1; // m_c e / m_T, m
    this.trail = { r: new Float64Array(1200), x: new Float64Array(1200), n: 0 };
    // Axes, grid and curve change only with the parameters, the size or the
    // theme, so they are drawn once into this layer and copied each frame.
    this.layer = new Layer();
    /** The layer with the trail's final points stroked over it. */
    this.base = new Layer();
    this.lastFrame = "";
    this.version = 0;
    /** What the canvas shows over the base: the layer it came from, the trail's points in the base, and the boxes of what was drawn over it (CSS px), for partial repaints. @type {{key: string, based: number, marks: {x: number, y: number, w: number, h: number}[]} | null} */
    this.drawn = null;
  }

  /**
   * The theory curve X(r) over [0, rMax] (or the fixed `rRange`): 600 even
   * steps, and 200 more within ±0.25 of r = 1, so a sharp peak keeps its top.
   * @param {(omega: number) => number} amplitudeAt @param {number} wn @param {number} rMax @param {number} unit
   */
  setCurve(amplitudeAt, wn, rMax, unit, points = 600) {
    const [lo, hi] = this.rRange ?? [0, rMax];
    this.rMin = lo;
    this.rMax = hi;
    this.unit = unit;
    const rs = [];
    for (let i = 0; i <= points; i++) rs.push(lo + (i / points) * (hi - lo));
    for (let i = 0; i <= 200; i++) {
      const r = 0.75 + i / 400;
      if (r > lo && r < hi) rs.push(r);
    }
    rs.sort((a, b) => a - b);
    this.r = Float64Array.from(rs);
    this.x = this.r.map((r) => amplitudeAt(r * wn));
    this.version++;
  }

  /**
   * The comparison's curve over the same r axis (null: none), `amplitudeAt`
   * its steady amplitude at drum speed ω, `wn` the student's machine's ω_n
   * (the axis's), and its name for the legend.
   * @param {((omega: number) => number) | null} amplitudeAt @param {number} wn @param {string} label
   */
  setCompare(amplitudeAt, wn, label) {
    this.compare = amplitudeAt ? { r: this.r, x: this.r.map((r) => amplitudeAt(r * wn)), label } : null;
    this.version++;
  }

  /** Keeps (or with `on` false drops) the present curve as the ghost of the previous run. */
  keepGhost(on) {
    this.ghost = on && this.r.length ? { r: this.r, x: this.x } : null;
    this.version++;
  }

  clearTrail() {
    this.trail.n = 0;
    this.lastFrame = "";
    this.drawn = null;
  }

  /** Appends a point to the measured trace, or with `replace` moves the latest one. */
  addTrail(r, x, replace = false) {
    const t = this.trail;
    if (!Number.isFinite(x)) return;
    if (replace && t.n > 0) t.n--;
    else if (t.n >= t.r.length) return;
    t.r[t.n] = r;
    t.x[t.n] = x;
    t.n++;
  }

  /**
   * @param {import("../draw/canvas.js").Surface} s
   * @param {Record<string, string>} c
   * @param {{rNow: number, xNow: number, rTarget: number, measured: number}} o
   */
  draw(s, c, o) {
    const { ctx, width: w, height: h } = s;
    if (!(w > 0 && h > 0)) return;
    const size = textSize(w);
    // The target speed's ring stands still through a run, so it is part of
    // the static picture (drawn again once, when the speed reaches it and it goes).
    const ring = Math.abs(o.rTarget - o.rNow) > 1e-6 && o.rTarget >= this.rMin && o.rTarget <= this.rMax;
    if (this.layer.stale(s, `${this.version}:${c.fg}:${c.accent}:${c.muted}:${size}:${ring ? o.rTarget : "-"}`)) {
      this.geometry = this.drawStatic(this.layer.ctx, w, h, c, size);
      if (ring) {
        const g = this.layer.ctx;
        const { X: x, p: q } = this.geometry;
        g.lineWidth = 1.5;
        g.strokeStyle = c.muted;
        g.beginPath();
        g.arc(x(o.rTarget), q.y + q.h - 5, 4, 0, 2 * Math.PI);
        g.stroke();
      }
      this.lastFrame = "";
    }
    // Skip the redraw when nothing would move by half a pixel (steady running).
    const { X, Y, p, yMax } = this.geometry;
    const q = (v) => (Number.isFinite(v) ? Math.round(v * 2) : -1);
    const frame = `${q(X(o.rNow))},${q(Y(o.xNow))},${q(Y(o.measured))},${q(X(o.rTarget))},${this.trail.n},${this.layer.key}`;
    if (frame === this.lastFrame) return;
    this.lastFrame = frame;
    // Only what moved is painted again. The trail's points up to the one
    // before last are final (addTrail with replace moves only the last):
    // they are stroked, one polyline, into a base picture over the layer,
    // made again when 32 more are final. Each frame the rectangles that the
    // newer stretch and the markers covered are restored from it and those
    // are drawn again. After a new layer, or a cleared trail, all of it.
    const t = this.trail;
    const d = this.drawn;
    const settled = Math.max(0, t.n - 1);
    const base = this.base;
    /** Strokes the trail through points [from, to] (clipped to the plot). */
    const trail = (g, from, to) => {
      if (to - from < 1) return;
      g.save();
      g.beginPath();
      g.rect(p.x, p.y, p.w, p.h);
      g.clip();
      g.lineJoin = "round";
      g.lineCap = "round";
      g.strokeStyle = c.accent;
      g.lineWidth = 1.5;
      g.beginPath();
      g.moveTo(X(t.r[from]), Y(t.x[from]));
      for (let i = from + 1; i <= to; i++) g.lineTo(X(t.r[i]), Y(t.x[i]));
      g.stroke();
      g.restore();
    };
    /** The box around points [from, to] and the line's width, CSS px. */
    const around = (from, to) => trailBox(t.r, t.x, from, to, X, Y, 2);
    const whole = !d || d.key !== this.layer.key || settled < d.based;
    const rebuild = whole || settled - d.based >= 32;
    const based = rebuild ? settled : d.based;
    restoreTrail(s, this.layer, base, rebuild, whole, d?.marks ?? [], (g) => trail(g, 0, based - 1));
    /** @type {{x: number, y: number, w: number, h: number}[]} */
    const marks = [];
    const mark = (x, y, r) => marks.push({ x: x - r, y: y - r, w: 2 * r, h: 2 * r });
    // The trail beyond the base, from a point before its end so that the join is drawn as in one polyline.
    if (t.n > 1) {
      const from = Math.max(0, based - 2);
      trail(ctx, from, t.n - 1);
      marks.push(around(from, t.n - 1));
    }
    // The markers are not clipped to the plot: the top margin leaves room
    // for a ring at the top of the scale.
    if (o.rNow >= this.rMin && o.rNow <= this.rMax) {
      // The live operating point on the curve: a dot with a thin dark rim
      // (no background-coloured rim, which cut a gap into the curve).
      const yNow = Y(Number.isFinite(o.xNow) ? o.xNow : yMax * 2);
      ctx.fillStyle = c.ok;
      ctx.strokeStyle = c.fg;
      ctx.lineWidth = 1;
      ctx.beginPath();
      ctx.arc(X(o.rNow), yNow, 5, 0, 2 * Math.PI);
      ctx.fill();
      ctx.stroke();
      mark(X(o.rNow), yNow, 8);
      // The measured amplitude as a ring on top, so it shows even where it
      // coincides with the theory point (the steady state).
      if (Number.isFinite(o.measured)) {
        ctx.strokeStyle = c.accent;
        ctx.lineWidth = 2.5;
        ctx.beginPath();
        ctx.arc(X(o.rNow), Y(o.measured), 8, 0, 2 * Math.PI);
        ctx.stroke();
        mark(X(o.rNow), Y(o.measured), 11);
      }
    }
    this.drawn = { key: this.layer.key, based, marks };
  }

  /** Axes, grid, the theory curve (and its ghost) and the legend; returns the mapping. */
  drawStatic(ctx, w, h, c, size) {
    this.boxes = [];
    const boxes = this.boxes;
    const label = (text, x, y, align, color) => {
      ctx.fillStyle = color;
      const b = drawLabel(ctx, text, x, y, { size, align });
      boxes.push({ text, ...b });
      return b;
    };
    let peak = 0;
    for (const v of this.x) if (Number.isFinite(v)) peak = Math.max(peak, v);
    const cap = 25 * this.unit;
    const yMax = Math.max(Math.min(peak, cap) * 1.1, this.unit * 1.5, 1e-9);
    // The legend's rows come first (they set the plot's height, and so how many ticks fit).


    // The legend, in as many right-aligned rows as the width needs.
    /** @type {[string, string, string][]} */
    const items = [
      ["line", "theory X(r)", c.ok],
      ["dot", "now, theory", c.ok],
      ["ring", "measured (trace and now)", c.accent],
      ["small", "target speed", c.muted],
      ["dash", "X → m_c e / m_T as r → ∞", c.muted],
    ];
    if (this.ghost) items.push(["ghost", "previous run", c.muted]);
    if (this.compare) {
      // Its name says how it differs; where that is wider than the plot, just "pinned" or "compare".
      const full = this.compare.label;
      items.push(["compare", size * 1.5 + 4 + labelWidth(ctx, full, size) <= w - 8 ? full : full.split(":")[0], c.compare]);
    }
    const sw = size * 1.5; // swatch width
    const gapX = size * 0.9;
    const avail = w - 8;
    const lineH = size * 1.35;
    const bottom = Math.ceil(size * 3.0);
    /** @param {[string, string, string][]} list */
    const layOut = (list) => {
      /** @type {{kind: string, text: string, color: string, w: number}[][]} */
      const rows = [[]];
      let rowW = 0;
      for (const [kind, text, color] of list) {
        const iw = sw + 4 + labelWidth(ctx, text, size);
        if (rows.at(-1).length && rowW + gapX + iw > avail) {
          rows.push([]);
          rowW = 0;
        }
        rowW += (rows.at(-1).length ? gapX : 0) + iw;
        rows.at(-1).push({ kind, text, color, w: iw });
      }
      return rows;
    };
    // A short plot keeps at least about half its height for the curves: the
    // legend drops the marks the caption also explains, least needed first.
    let shown = items;
    let rows = layOut(shown);
    for (const kind of ["small", "dash", "dot"]) {
      if (h - Math.ceil(rows.length * lineH + size * 0.6 + 6) - bottom >= Math.max(70, h * 0.45)) break;
      shown = shown.filter((it) => it[0] !== kind);
      rows = layOut(shown);
    }
    const top = Math.ceil(rows.length * lineH + size * 0.6 + 6);
    const ph = Math.max(10, h - top - bottom);
    const count = Math.max(1, Math.min(4, Math.floor(ph / (size * 1.5))));
    const leftTicks = ticks(0, yMax * 1000, count);
    const rightTicks = ticks(0, yMax / this.unit, count);
    const tw = (v) => labelWidth(ctx, tickLabel(v), size);
    const padL = Math.ceil(size * 1.4 + Math.max(...leftTicks.map(tw)) + 8);
    const padR = Math.ceil(size * 1.4 + Math.max(...rightTicks.map(tw)) + 10);
    const p = { x: padL, y: top, w: Math.max(10, w - padL - padR), h: ph };
    const X = (r) => p.x + ((r - this.rMin) / (this.rMax - this.rMin)) * p.w;
    const Y = (v) => p.y + p.h - (Math.min(v, yMax * 1.02) / yMax) * p.h;

    ctx.lineWidth = 1;
    ctx.strokeStyle = c.grid;
    let last = Infinity;
    for (const v of leftTicks) {
      const y = Y(v / 1000);
      hline(ctx, p, y);
      if (last - y < size * 1.25) continue; // a label only where it clears the one below
      last = y;
      label(tickLabel(v), p.x - 5, y + size * 0.35, "right", c.muted);
    }
    last = Infinity;
    for (const v of rightTicks) {
      const y = Y(v * this.unit);
      if (last - y < size * 1.25) continue;
      last = y;
      label(tickLabel(v), p.x + p.w + 5, y + size * 0.35, "left", c.muted);
    }
    ctx.beginPath();
    for (const v of ticks(this.rMin, this.rMax, 6)) {
      const x = X(v);
      ctx.moveTo(x, p.y);
      ctx.lineTo(x, p.y + p.h);
      label(tickLabel(v), x, p.y + p.h + size * 1.15, "center", c.muted);
    }
    ctx.stroke();
    label("frequency ratio r = θ̇ / ω_n", p.x + p.w / 2, h - size * 0.5, "center", c.muted);
    ctx.strokeStyle = c.muted;
    ctx.strokeRect(p.x, p.y, p.w, p.h);
    const vertical = (text, x, turn) => {
      ctx.save();
      ctx.translate(x, p.y + p.h / 2);
      ctx.rotate(turn);
      ctx.fillStyle = c.muted;
      const b = drawLabel(ctx, text, 0, size * 0.35, { size, align: "center" });
      ctx.restore();
      boxes.push({ text, x: x - b.h / 2, y: p.y + p.h / 2 - b.w / 2, w: b.h, h: b.w });
    };
    vertical("X (mm)", size * 0.75, -Math.PI / 2);
    vertical("X m_T / (m_c e)", w - size * 0.75, Math.PI / 2);

    ctx.save();
    ctx.beginPath();
    ctx.rect(p.x, p.y, p.w, p.h);
    ctx.clip();
    // r = 1 and the high-speed limit X = m_c e / m_T (1 on the right axis).
    ctx.setLineDash([4, 4]);
    ctx.strokeStyle = c.muted;
    ctx.beginPath();
    if (1 > this.rMin && 1 < this.rMax) {
      ctx.moveTo(X(1), p.y);
      ctx.lineTo(X(1), p.y + p.h);
    }
    ctx.moveTo(p.x, Y(this.unit));
    ctx.lineTo(p.x + p.w, Y(this.unit));
    ctx.stroke();
    ctx.setLineDash([]);
    ctx.lineJoin = "round";
    ctx.lineCap = "round";
    const curve = (rs, xs) => {
      ctx.beginPath();
      for (let i = 0; i < rs.length; i++) {
        const y = Y(Number.isFinite(xs[i]) ? xs[i] : yMax * 2);
        if (i === 0) ctx.moveTo(X(rs[i]), y);
        else ctx.lineTo(X(rs[i]), y);
      }
      ctx.stroke();
    };
    if (this.ghost) {
      ctx.strokeStyle = c.muted;
      ctx.lineWidth = 1.5;
      ctx.setLineDash([5, 4]);
      curve(this.ghost.r, this.ghost.x);
      ctx.setLineDash([]);
    }
    if (this.compare) {
      ctx.strokeStyle = c.compare;
      ctx.lineWidth = 1.5;
      curve(this.compare.r, this.compare.x);
    }
    ctx.strokeStyle = c.ok;
    ctx.lineWidth = 2;
    curve(this.r, this.x);
    ctx.restore();
    // What the dashed lines are, on them.
    // (below the curve, which peaks at r = 1); the horizontal one is in the legend.
    if (1 > this.rMin && 1 < this.rMax) label("r = 1", X(1) + 4, p.y + p.h - 5, "left", c.muted);

    // Legend rows, each item a swatch of what is drawn and its name.
    rows.forEach((row, ri) => {
      const rw = row.reduce((a, it) => a + it.w, 0) + gapX * (row.length - 1);
      let x = Math.max(4, p.x + p.w - rw);
      const y = 4 + (ri + 0.5) * lineH;
      for (const it of row) {
        ctx.strokeStyle = it.color;
        ctx.fillStyle = it.color;
        ctx.lineWidth = it.kind === "ring" ? 2 : 1.5;
        ctx.beginPath();
        const mx = x + sw / 2;
        if (it.kind === "line" || it.kind === "ghost" || it.kind === "dash" || it.kind === "compare") {
          ctx.lineWidth = it.kind === "line" ? 2 : it.kind === "dash" ? 1 : 1.5;
          if (it.kind === "ghost" || it.kind === "dash") ctx.setLineDash(it.kind === "ghost" ? [4, 3] : [4, 4]);
          ctx.moveTo(x, y);
          ctx.lineTo(x + sw, y);
          ctx.stroke();
          ctx.setLineDash([]);
        } else if (it.kind === "dot") {
          ctx.arc(mx, y, 5, 0, 2 * Math.PI);
          ctx.fill();
          ctx.strokeStyle = c.fg;
          ctx.lineWidth = 1;
          ctx.stroke();
        } else if (it.kind === "ring") {
          ctx.arc(mx, y, size * 0.42, 0, 2 * Math.PI);
          ctx.stroke();
        } else {
          ctx.arc(mx, y, 4, 0, 2 * Math.PI);
          ctx.stroke();
        }
        const b = label(it.text, x + sw + 4, y + size * 0.35, "left", it.color);
        boxes.push({ text: `swatch:${it.text}`, x, y: y - size * 0.5, w: sw, h: size });
        x = b.x + b.w + gapX;
      }
    });
    return { X, Y, p, yMax };
  }

  /**
   * For the read-off cursor (cursor.js): the plot area and the maps of the
   * static layer's last drawing, CSS px, or null before one.
   */
  cursorMap() {
    const g = this.geometry;
    if (!g) return null;
    const { X, Y, p, yMax } = g;
    return { p, X, Y, yMax, rAt: (x) => this.rMin + ((x - p.x) / p.w) * (this.rMax - this.rMin) };
  }
}

function hline(ctx, p, y) {
  ctx.beginPath();
  ctx.moveTo(p.x, y);
  ctx.lineTo(p.x + p.w, y);
  ctx.stroke();
}

const CURVE_POINTS = 20;

/** The response plot's last r for parameters whose target ratio is `r`: at least 3, past the target by 15 %, in halves. */
export const responseRMax = (r) => Math.max(3, Math.ceil(r * 1.15 * 2) / 2);

/**
 * The response panel (src/panels/index.js has the interface): X(r) in
 * theory, the amplitude measured while the speed changes, the comparison's
 * curve; its curve as a hidden table; the response CSV.
 * @param {any} host the element @param {HTMLElement} box @param {string} id
 */
export function make(host, box, id) {
  const [canvas, words] = canvasDom(id, "response", "Steady amplitude against frequency ratio");
  const curve = table("Frequency response: steady amplitude and phase lag against the frequency ratio", ["r = θ̇/ωn", "X (mm)", "φ (°)"], CURVE_POINTS + 1);
  const compareCaption = h("span", { "data-out": "compare", hidden: true });
  box.append(
    canvas,
    words,
    h(
      "p",
      { class: "caption" },
      rich(
        "Green line: theory X(r), the steady amplitude at each speed; green dot: theory at the speed now. Blue: the amplitude measured from the motion, traced while the speed changes, with a ring at the speed now. Small grey ring: the target speed. Dashed: X = m_c e / m_T, the amplitude approached far above resonance (1 on the right-hand scale, X m_T / (m_c e)).",
      ),
      compareCaption,
    ),
    h("div", { class: "sr", "data-table": "response" }, curve),
  );
  const surface = host.surfaceFor(canvas);
  let plot = new ResponsePlot();
  // The words' view of the curve: its last r and its peak.
  const said = { rMax: 3, peak: 0, peakR: 0 };
  const o = { rNow: 0, xNow: 0, rTarget: 0, measured: NaN };
  const panel = {
    name: "response",
    surface,
    get plot() {
      return plot;
    },
    set plot(q) {
      plot = q; // the print still draws a plot of its own (platform/print.js)
    },
    /** @param {import("./index.js").Frame} f */
    draw(f) {
      o.rNow = f.rNow;
      o.xNow = f.xNow;
      o.rTarget = f.d.frequencyRatio;
      o.measured = f.measured;
      plot.draw(surface, f.colors, o);
    },
    /** The theory's curve for the present parameters, over the axis they need (or the fixed r-range). */
    setCurve(host) {
      const { sim, current: p, derived: d } = host;
      const rMax = responseRMax(d.frequencyRatio);
      plot.setCurve((w) => sim.steadyAmplitudeAt(w), d.naturalFrequency, rMax, (p.clothesMass * p.eccentricity) / d.totalMass);
      said.rMax = rMax;
      const rows = [];
      for (let i = 0; i <= CURVE_POINTS; i++) {
        const r = (rMax * i) / CURVE_POINTS;
        const w = r * d.naturalFrequency;
        rows.push([fmt(r), mmNumber(sim.steadyAmplitudeAt(w)), whole((sim.phaseAt(w) * 180) / Math.PI)]);
      }
      fill(curve, rows);
      // The peak, for the words: the largest of the table's points and of X at
      // r = 1/√(1 − 2ζ²), where a rotating unbalance's X peaks (ζ < 1/√2).
      said.peak = 0;
      said.peakR = 0;
      const zeta = d.dampingRatio;
      const candidates = rows.map((_, i) => (rMax * i) / CURVE_POINTS);
      if (zeta < Math.SQRT1_2) candidates.push(1 / Math.sqrt(1 - 2 * zeta * zeta));
      for (const r of candidates) {
        const v = r <= rMax ? sim.steadyAmplitudeAt(r * d.naturalFrequency) : 0;
        if (v > said.peak) [said.peak, said.peakR] = [v, r];
      }
    },
    /** The comparison's curve over this r axis (after setCurve: the same points), and its caption. */
    setCompare(host) {
      const g = host.comparison?.sim;
      const label = host.compareLabel;
      if (host.derived) plot.setCompare(g ? (w) => g.steadyAmplitudeAt(w) : null, host.derived.naturalFrequency, label);
      compareCaption.hidden = !label;
      if (label) {
        const [lead, how] = label.split(": ");
        setText(compareCaption, ` Violet, thinner: the ${lead === "pinned" ? "pinned run" : "comparison"} (${how}), its steady amplitude at each drum speed of this axis; in the chart, its Δy and floor force.`);
      }
    },
    trail: (r, x, replace) => plot.addTrail(r, x, replace),
    reset: () => plot.clearTrail(),
    /** @param {import("./index.js").Words} s */
    describe(s) {
      const speed = s.sim.drumSpeedNow;
      const x = s.sim.steadyAmplitudeAt(speed);
      const { measured, compare } = s;
      setText(
        words,
        `Steady amplitude X against the frequency ratio r from 0 to ${fmt(said.rMax)}: largest ${mm(said.peak)} at r = ${fmt(said.peakR)}. Now r = ${fmt(speed / s.wn)}, where X is ${mm(x)}${Number.isFinite(measured) ? ` and the measured amplitude ${mm(measured)}` : ""}` +
          (compare ? `; the ${machineOf(compare)}'s X there is ${mm(compare.sim.steadyAmplitudeAt(speed))}.` : "."),
      );
    },
    csv: {
      act: "csv-response",
      file: "washing-machine-response.csv",
      text: (_host, csv) => csv.responseCsv(host.sim, host.sim.params(), host.derived, plot.rMax ?? 3),
    },
  };
  return panel;
}
