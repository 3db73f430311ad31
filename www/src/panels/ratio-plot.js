// Two more views of the steady response against the frequency ratio
// r = ω/ω_n, for the `transmissibility` and `phase` panels:
//
//   TR(r)    = F_T / F0 = √(1 + (2ζr)²) / √((1 − r²)² + (2ζr)²)
//              the floor-force amplitude over the unbalance force F0 = m_c e ω²:
//              every damping's curve passes TR = 1 at r = √2, and below it beyond
//              (the isolation region, shaded);
//   F_T / (m_c e ω_n²) = r² TR(r)
//              the same force for this rotating unbalance, whose F0 grows with
//              r²: beyond √2 the ratio falls, the force itself need not;
//   φ(r)     = atan2(2ζr, 1 − r²), 0 to 180°, 90° at r = 1 for every ζ.
//
// Curves come from the simulation (`transmissibilityAt`, `phaseAt`; exact
// near resonance), on a log scale for TR. The live operating point is drawn
// at the drum speed now; the measured point comes from the motion: the
// transmitted amplitude X_measured √(k² + (cθ̇)²) over m_c e θ̇², and the phase
// lag from one state (measure.js), traced while the speed changes. With a
// comparison (compare.js) its TR or φ is drawn too, thinner, in its colour,
// over the same r axis (the student's ω_n).

import { ticks, tickLabel, Layer, restoreTrail, trailBox } from "../draw/canvas.js";
import { textSize, drawLabel, labelWidth } from "../draw/label.js";
import { canvasDom, setText } from "../dom.js";

const LO = 1e-2; // TR axis, log scale

/**
 * The transmissibility of a motion of amplitude `x` (m) at drum speed `w`
 * (rad/s): the floor-force amplitude x √(k² + (cω)²) over m_c e ω².
 * @param {Record<string, any>} p parameters
 */
export function transmissibilityOf(p, x, w) {
  return (x * Math.hypot(p.stiffness, p.damping * w)) / (p.clothesMass * p.eccentricity * w * w);
}
const POINTS = 480;

export class RatioPlot {
  /** @param {"transmissibility" | "phase"} kind */
  constructor(kind) {
    this.kind = kind;
    this.r = new Float64Array(0);
    this.a = new Float64Array(0); // TR, or φ in degrees
    this.b = new Float64Array(0); // r² TR (transmissibility only)
    this.rMin = 0;
    this.rMax = 3;
    this.top = 10;
    this.layer = new Layer();
    /** The layer with the trail's final points stroked over it. */
    this.base = new Layer();
    /** What the canvas shows over the base, for partial repaints (null: paint all). @type {{frame: string, based: number, colors: string, marks: {x: number, y: number, w: number, h: number}[]} | null} */
    this.drawn = null;
    this.version = 0;
    this.trail = { r: new Float64Array(1200), v: new Float64Array(1200), n: 0 };
    /** The comparison's TR or φ (°) on this.r, and its name for the legend; null: none. @type {{v: Float64Array, label: string} | null} */
    this.compare = null;
    /**
     * Where the comparison's values come from, kept so that a new r axis
     * recomputes them: `machine()` is the machine compared against now (null
     * once it is gone; a freed one is never asked).
     */
    this.compareSource = /** @type {{machine: () => {transmissibilityAt(w: number): number, phaseAt(w: number): number} | null, wn: number, label: string} | null} */ (null);
    /** The live and measured values last drawn, for tests and descriptions. */
    this.now = { r: NaN, theory: NaN, measured: NaN };
  }

  /**
   * The curves over [rMin, rMax] for a simulation's present parameters.
   * @param {{transmissibilityAt(w: number): number, phaseAt(w: number): number}} sim @param {number} wn @param {number} rMin @param {number} rMax
   */
  setCurve(sim, wn, rMin, rMax) {
    this.rMin = rMin;
    this.rMax = rMax;
    const rs = [];
    for (let i = 0; i <= POINTS; i++) rs.push(rMin + ((rMax - rMin) * i) / POINTS);
    for (let i = 0; i <= 160; i++) {
      const r = 0.8 + i / 400;
      if (r > rMin && r < rMax) rs.push(r);
    }
    rs.sort((x, y) => x - y);
    this.r = Float64Array.from(rs);
    if (this.kind === "transmissibility") {
      this.a = this.r.map((r) => sim.transmissibilityAt(r * wn));
      this.b = this.r.map((r, i) => r * r * this.a[i]);
    } else {
      this.a = this.r.map((r) => (sim.phaseAt(r * wn) * 180) / Math.PI);
    }
    this.computeCompare();
  }

  /**
   * The comparison's curve over the present r axis (null: none): `machine()`
   * the machine compared against, `wn` the student's ω_n (the axis's),
   * `label` its name.
   * @param {(() => {transmissibilityAt(w: number): number, phaseAt(w: number): number} | null) | null} machine @param {number} wn @param {string} label
   */
  setCompare(machine, wn, label) {
    this.compareSource = machine ? { machine, wn, label } : null;
    this.computeCompare();
  }

  /** The comparison's values on the present r axis, and the TR axis's top decade over every curve shown. */
  computeCompare() {
    const src = this.compareSource;
    const g = src?.machine();
    const tr = this.kind === "transmissibility";
    this.compare = null;
    if (src && g) {
      const v = this.r.map((r) => (tr ? g.transmissibilityAt(r * src.wn) : (g.phaseAt(r * src.wn) * 180) / Math.PI));
      this.compare = { v, label: src.label };
    }
    if (tr) {
      let peak = 1;
      for (let i = 0; i < this.r.length; i++) {
        if (Number.isFinite(this.a[i])) peak = Math.max(peak, this.a[i], this.b[i]);
        const v = this.compare?.v[i] ?? NaN;
        if (Number.isFinite(v)) peak = Math.max(peak, v);
      }
      this.top = 10 ** Math.ceil(Math.log10(Math.min(peak * 1.5, 1e4)));
    }
    this.version++;
  }

  clearTrail() {
    this.trail.n = 0;
    this.drawn = null;
  }

  /** A measured point (r, value) of the trace; with `replace` the latest one moves. */
  addTrail(r, v, replace = false) {
    const t = this.trail;
    if (!Number.isFinite(v)) return;
    if (replace && t.n > 0) t.n--;
    else if (t.n >= t.r.length) return;
    t.r[t.n] = r;
    t.v[t.n] = v;
    t.n++;
  }

  /**
   * @param {import("../draw/canvas.js").Surface} s @param {Record<string, string>} c
   * @param {{rNow: number, theory: number, measured: number}} o the value now from theory and measured from the motion (NaN if none)
   */
  draw(s, c, o) {
    const { ctx, width: w, height: h } = s;
    if (!(w > 0 && h > 0)) return;
    const now = this.now; // kept, not made anew: nothing allocated per frame
    now.r = o.rNow;
    now.theory = o.theory;
    now.measured = o.measured;
    const size = textSize(w);
    const rows = this.legendRows(size, w);
    const pad = { l: size * 3.6, r: size * 0.8, t: size * (1.5 * rows.length + 1.8), b: size * 2.6 };
    const pw = Math.max(10, w - pad.l - pad.r);
    const ph = Math.max(10, h - pad.t - pad.b);
    const xOf = (r) => pad.l + ((r - this.rMin) / (this.rMax - this.rMin)) * pw;
    const tr = this.kind === "transmissibility";
    const yOf = tr
      ? (v) => pad.t + ph * (1 - (Math.log10(Math.max(v, LO)) - Math.log10(LO)) / (Math.log10(this.top) - Math.log10(LO)))
      : (v) => pad.t + ph * (1 - v / 180);
    if (this.layer.stale(s, `${this.version}:${c.fg}:${c.bg}:${c.compare}`)) {
      this.drawStatic(this.layer.ctx, c, size, pad, pw, ph, xOf, yOf, rows);
      this.drawn = null;
    }
    const inRange = o.rNow >= this.rMin && o.rNow <= this.rMax;
    const showMeasured = Number.isFinite(o.measured) && inRange;
    const showTheory = Number.isFinite(o.theory) && inRange;
    // Nothing to do when nothing would move by half a pixel.
    const q = (v) => Math.round(v * 2);
    const t = this.trail;
    const colors = `${c["accent-2"]},${c.ok}`;
    const frame = `${this.layer.key}|${t.n},${t.n ? q(xOf(t.r[t.n - 1])) + "," + q(yOf(t.v[t.n - 1])) : ""}|${showMeasured ? q(xOf(o.rNow)) + "," + q(yOf(o.measured)) : ""}|${showTheory ? q(xOf(o.rNow)) + "," + q(yOf(o.theory)) : ""}|${colors}`;
    if (this.drawn && frame === this.drawn.frame) return;
    // The trail's points before the last are final (addTrail with replace
    // moves only the last). They are stroked, one polyline, into a base
    // picture over the layer, made again when 32 more are final; each frame
    // only the rectangles that the newer stretch and the points covered are
    // restored from it and drawn again, that stretch from a point before the
    // base's end so that its join is drawn as in one polyline.
    const settled = Math.max(0, t.n - 1);
    const d = this.drawn;
    const base = this.base;
    const trail = (g, from, to) => {
      if (to - from < 1) return;
      g.strokeStyle = c["accent-2"];
      g.lineWidth = 2;
      g.beginPath();
      g.moveTo(xOf(t.r[from]), yOf(t.v[from]));
      for (let i = from + 1; i <= to; i++) g.lineTo(xOf(t.r[i]), yOf(t.v[i]));
      g.stroke();
    };
    // The box around points [from, to], with room for the line's mitred joins.
    const around = (from, to) => trailBox(t.r, t.v, from, to, xOf, yOf, 11);
    const whole = !d || settled < d.based || d.colors !== colors;
    const rebuild = whole || settled - d.based >= 32;
    const based = rebuild ? settled : d.based;
    restoreTrail(s, this.layer, base, rebuild, whole, d?.marks ?? [], (g) => trail(g, 0, based - 1));
    const marks = [];
    // The trail beyond the base, then the measured point and the live point on the curve.
    if (t.n > 1) {
      const from = Math.max(0, based - 2);
      trail(ctx, from, t.n - 1);
      marks.push(around(from, t.n - 1));
    }
    ctx.strokeStyle = c["accent-2"];
    ctx.lineWidth = 2;
    if (showMeasured) {
      const x = xOf(o.rNow);
      const y = yOf(o.measured);
      ctx.beginPath();
      ctx.arc(x, y, 6, 0, 2 * Math.PI);
      ctx.stroke();
      marks.push({ x: x - 8, y: y - 8, w: 16, h: 16 });
    }
    if (showTheory) {
      const x = xOf(o.rNow);
      const y = yOf(o.theory);
      ctx.fillStyle = c.ok;
      ctx.beginPath();
      ctx.arc(x, y, 4, 0, 2 * Math.PI);
      ctx.fill();
      marks.push({ x: x - 6, y: y - 6, w: 12, h: 12 });
    }
    this.drawn = { frame, based, marks, colors };
  }

  /** The legend's entries laid out in rows that fit width `w`: [text, colour key, x][] per row. */
  legendRows(size, w) {
    const entries =
      this.kind === "transmissibility"
        ? [
            ["TR = F_T / F_0 (theory)", "ok"],
            ["F_T / (m_c e ω_n²) = r² TR", "accent"],
            ["measured", "accent-2"],
          ]
        : [
            ["phase lag φ (theory)", "ok"],
            ["measured", "accent-2"],
          ];
    if (this.compare) {
      // Its name says how it differs; where that is wider than the plot, just "pinned" or "compare".
      const full = this.compare.label;
      entries.push([18 + labelWidth(null, full, size) + size * 3.6 <= w - 8 ? full : full.split(":")[0], "compare"]);
    }
    /** @type {[string, string, number][][]} */
    const rows = [[]];
    let x = size * 3.6;
    for (const [text, color] of entries) {
      const width = 18 + labelWidth(null, text, size) + size * 1.2;
      if (x + width > w - 4 && rows[rows.length - 1].length) {
        rows.push([]);
        x = size * 3.6;
      }
      rows[rows.length - 1].push([text, color, x]);
      x += width;
    }
    return rows;
  }

  drawStatic(g, c, size, pad, pw, ph, xOf, yOf, rows) {
    const tr = this.kind === "transmissibility";
    const font = { size };
    // Isolation region (TR < 1 for every damping beyond r = √2).
    if (tr && this.rMax > Math.SQRT2) {
      g.fillStyle = c.ok;
      g.globalAlpha = 0.1;
      const x0 = xOf(Math.max(Math.SQRT2, this.rMin));
      g.fillRect(x0, pad.t, pad.l + pw - x0, ph);
      g.globalAlpha = 1;
    }
    g.strokeStyle = c.grid;
    g.lineWidth = 1;
    g.strokeRect(pad.l, pad.t, pw, ph);
    // r ticks.
    g.fillStyle = c.muted;
    for (const r of ticks(this.rMin, this.rMax, 6)) {
      const x = xOf(r);
      g.beginPath();
      g.moveTo(x, pad.t);
      g.lineTo(x, pad.t + ph);
      g.stroke();
      drawLabel(g, tickLabel(r), x, pad.t + ph + size * 1.1, { ...font, align: "center" });
    }
    drawLabel(g, "frequency ratio r = θ̇ / ω_n", pad.l + pw / 2, pad.t + ph + size * 2.3, { ...font, align: "center" });
    // Value ticks: decades for TR, 0–180° by 45° for φ.
    const values = tr ? [] : [0, 45, 90, 135, 180];
    if (tr) for (let v = LO; v <= this.top * 1.0001; v *= 10) values.push(v);
    for (const v of values) {
      const y = yOf(v);
      g.strokeStyle = (tr && v === 1) || (!tr && v === 90) ? c.muted : c.grid;
      g.setLineDash((tr && v === 1) || (!tr && v === 90) ? [5, 4] : []);
      g.beginPath();
      g.moveTo(pad.l, y);
      g.lineTo(pad.l + pw, y);
      g.stroke();
      g.fillStyle = c.muted;
      drawLabel(g, tr ? tickLabel(v) : `${v}°`, pad.l - 4, y + size * 0.35, { ...font, align: "right" });
    }
    g.setLineDash([]);
    // Its name over the grid lines, which would cross it.
    if (tr && this.rMax > Math.SQRT2) {
      g.fillStyle = c.ok;
      drawLabel(g, "isolation: r > √2", pad.l + pw - 4, pad.t + size * 1.1, { ...font, align: "right" });
    }
    if (!tr && this.rMax > 1) {
      g.strokeStyle = c.muted;
      g.setLineDash([2, 3]);
      g.beginPath();
      g.moveTo(xOf(1), pad.t);
      g.lineTo(xOf(1), pad.t + ph);
      g.stroke();
      g.setLineDash([]);
    }
    // Curves.
    const curve = (vals, color, dash, width = 2) => {
      g.strokeStyle = color;
      g.lineWidth = width;
      g.setLineDash(dash);
      g.beginPath();
      let on = false;
      for (let i = 0; i < this.r.length; i++) {
        const v = vals[i];
        if (!Number.isFinite(v)) {
          on = false;
          continue;
        }
        const x = xOf(this.r[i]);
        const y = Math.max(pad.t, Math.min(pad.t + ph, yOf(v)));
        if (on) g.lineTo(x, y);
        else g.moveTo(x, y);
        on = true;
      }
      g.stroke();
      g.setLineDash([]);
    };
    g.save();
    g.beginPath();
    g.rect(pad.l, pad.t, pw, ph);
    g.clip();
    if (tr) curve(this.b, c.accent, [6, 4]);
    curve(this.a, c.ok, []);
    // Over the run's curve, as on the response, so that it is not lost under it where the two meet.
    if (this.compare) curve(this.compare.v, c.compare, [], 1.5);
    g.restore();
    // Legend, above the plot, then the axis caption.
    rows.forEach((row, i) => {
      for (const [text, color, x] of row) {
        g.fillStyle = c[color];
        g.fillRect(x, size * (0.9 + 1.5 * i), 14, 3);
        g.fillStyle = c.fg;
        drawLabel(g, text, x + 18, size * (1.3 + 1.5 * i), { size });
      }
    });
    g.fillStyle = c.muted;
    drawLabel(g, tr ? "force ratio (log scale)" : "φ (°)", pad.l, pad.t - size * 0.4, { ...font });
  }

  /**
   * For the read-off cursor (cursor.js): the plot area and maps draw() uses
   * on surface `s` (the same layout, from the same size and legend rows),
   * CSS px, or null while the surface has no size.
   * @param {import("../draw/canvas.js").Surface} s
   */
  cursorMap(s) {
    const { width: w, height: h } = s;
    if (!(w > 0 && h > 0)) return null;
    const size = textSize(w);
    const rows = this.legendRows(size, w).length;
    const p = { x: size * 3.6, y: size * (1.5 * rows + 1.8), w: 0, h: 0 };
    p.w = Math.max(10, w - p.x - size * 0.8);
    p.h = Math.max(10, h - p.y - size * 2.6);
    const span = this.rMax - this.rMin;
    const decades = Math.log10(this.top) - Math.log10(LO);
    const Y =
      this.kind === "transmissibility"
        ? (v) => p.y + p.h * (1 - (Math.log10(Math.max(v, LO)) - Math.log10(LO)) / decades)
        : (v) => p.y + p.h * (1 - v / 180);
    return { p, X: (r) => p.x + ((r - this.rMin) / span) * p.w, Y, rAt: (x) => this.rMin + ((x - p.x) / p.w) * span };
  }
}

/**
 * A panel of one of the views against r (src/panels/index.js has the
 * interface), on the response plot's r axis; transmissibility.js and
 * phase.js are the two.
 * @param {"transmissibility" | "phase"} kind @param {string} label the canvas's name
 * @param {{theory: (f: import("./index.js").Frame) => number, measured: (f: import("./index.js").Frame) => number, trail: (r: number, x: number, host: any) => number, say: (plot: RatioPlot) => string}} read
 *   the value now in theory and measured, a trail point's value from a measured amplitude x (m) at r, and the plot in words
 * @param {any} host the element @param {HTMLElement} box @param {string} id
 */
export function makeRatio(kind, label, read, host, box, id) {
  const [canvas, words] = canvasDom(id, kind, label);
  box.append(canvas, words);
  const surface = host.surfaceFor(canvas);
  const plot = new RatioPlot(kind);
  const o = { rNow: 0, theory: NaN, measured: NaN };
  return {
    name: kind,
    surface,
    plot,
    /** @param {import("./index.js").Frame} f */
    draw(f) {
      o.rNow = f.rNow;
      o.theory = read.theory(f);
      o.measured = read.measured(f);
      plot.draw(surface, f.colors, o);
    },
    setCurve(host) {
      const r = host.panels.response.plot;
      plot.setCurve(host.sim, host.derived.naturalFrequency, r.rMin, r.rMax);
    },
    setCompare(host) {
      const cmp = host.comparison;
      if (host.derived) plot.setCompare(cmp?.sim ? () => cmp.sim : null, host.derived.naturalFrequency, host.compareLabel);
    },
    trail: (r, x, replace, host) => plot.addTrail(r, read.trail(r, x, host), replace),
    reset: () => plot.clearTrail(),
    describe: () => setText(words, read.say(plot)),
  };
}
