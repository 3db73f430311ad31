// The frequency response: steady amplitude X against the frequency ratio r for
// the current machine, with X m_T / (m_c e) on the right axis (the notebook's
// dimensionless form, which tends to 1 far above resonance). The curve comes
// from the simulation (steadyAmplitudeAt), the live point and the trace of the
// measured amplitude from the motion.

import { ticks, tickLabel } from "./canvas.js";

export class ResponsePlot {
  constructor() {
    /** @type {Float64Array} */ this.r = new Float64Array(0);
    /** @type {Float64Array} */ this.x = new Float64Array(0);
    this.rMax = 3.5;
    this.unit = 1; // m_c e / m_T, m
    this.trail = { r: new Float64Array(1200), x: new Float64Array(1200), n: 0 };
    // Axes, grid and curve change only with the parameters, the size or the
    // theme, so they are drawn once into this layer and copied each frame.
    this.layer = document.createElement("canvas");
    this.layerKey = "";
    this.lastFrame = "";
    this.version = 0;
  }

  /** @param {(omega: number) => number} amplitudeAt @param {number} wn @param {number} rMax @param {number} unit */
  setCurve(amplitudeAt, wn, rMax, unit, points = 240) {
    this.rMax = rMax;
    this.unit = unit;
    this.r = new Float64Array(points + 1);
    this.x = new Float64Array(points + 1);
    for (let i = 0; i <= points; i++) {
      const r = (i / points) * rMax;
      this.r[i] = r;
      this.x[i] = amplitudeAt(r * wn);
    }
    this.version++;
  }

  clearTrail() {
    this.trail.n = 0;
    this.lastFrame = "";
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
   * @param {import("./canvas.js").Surface} s
   * @param {Record<string, string>} c
   * @param {{rNow: number, xNow: number, rTarget: number, measured: number}} o
   */
  draw(s, c, o) {
    const { ctx, width: w, height: h } = s;
    const layer = this.layer;
    const key = `${s.canvas.width}x${s.canvas.height}:${w}:${this.version}:${c.fg}`;
    if (key !== this.layerKey) {
      this.layerKey = key;
      layer.width = s.canvas.width;
      layer.height = s.canvas.height;
      const lctx = /** @type {CanvasRenderingContext2D} */ (layer.getContext("2d"));
      lctx.setTransform(layer.width / Math.max(w, 1), 0, 0, layer.height / Math.max(h, 1), 0, 0);
      this.geometry = this.drawStatic(lctx, w, h, c);
      this.lastFrame = "";
    }
    // Skip the redraw when nothing would move by half a pixel (steady running).
    const { X: gx, Y: gy } = this.geometry;
    const q = (v) => (Number.isFinite(v) ? Math.round(v * 2) : -1);
    const frame = `${q(gx(o.rNow))},${q(gy(o.xNow))},${q(gy(o.measured))},${q(gx(o.rTarget))},${this.trail.n},${key}`;
    if (frame === this.lastFrame) return;
    this.lastFrame = frame;
    s.clear();
    ctx.drawImage(layer, 0, 0, w, h);
    const { X, Y, p, yMax } = this.geometry;
    ctx.save();
    ctx.beginPath();
    ctx.rect(p.x, p.y, p.w, p.h);
    ctx.clip();
    const t = this.trail;
    if (t.n > 1) {
      ctx.strokeStyle = c.accent;
      ctx.lineWidth = 1.5;
      ctx.beginPath();
      ctx.moveTo(X(t.r[0]), Y(t.x[0]));
      for (let i = 1; i < t.n; i++) ctx.lineTo(X(t.r[i]), Y(t.x[i]));
      ctx.stroke();
    }
    if (Math.abs(o.rTarget - o.rNow) > 1e-6) {
      ctx.strokeStyle = c.muted;
      ctx.beginPath();
      ctx.arc(X(o.rTarget), p.y + p.h - 4, 4, 0, 2 * Math.PI);
      ctx.stroke();
    }
    ctx.fillStyle = c.ok;
    ctx.strokeStyle = c.bg;
    ctx.lineWidth = 2;
    ctx.beginPath();
    ctx.arc(X(o.rNow), Y(Number.isFinite(o.xNow) ? o.xNow : yMax * 2), 5.5, 0, 2 * Math.PI);
    ctx.fill();
    ctx.stroke();
    // The measured amplitude as a ring on top, so it shows even where it
    // coincides with the theory point (the steady state).
    if (Number.isFinite(o.measured)) {
      ctx.strokeStyle = c.accent;
      ctx.lineWidth = 2.5;
      ctx.beginPath();
      ctx.arc(X(o.rNow), Y(o.measured), 8, 0, 2 * Math.PI);
      ctx.stroke();
    }
    ctx.restore();
  }

  /** Axes, grid, the theory curve and the legend; returns the mapping. */
  drawStatic(ctx, w, h, c) {
    ctx.clearRect(0, 0, w, h);
    const p = { x: 52, y: 22, w: w - 52 - 44, h: h - 22 - 30 };
    let peak = 0;
    for (const v of this.x) if (Number.isFinite(v)) peak = Math.max(peak, v);
    const cap = 25 * this.unit;
    const yMax = Math.max(Math.min(peak, cap) * 1.1, this.unit * 1.5, 1e-9);
    const X = (r) => p.x + (r / this.rMax) * p.w;
    const Y = (v) => p.y + p.h - (Math.min(v, yMax * 1.02) / yMax) * p.h;

    ctx.font = "11px system-ui, sans-serif";
    ctx.lineWidth = 1;
    ctx.strokeStyle = c.grid;
    ctx.fillStyle = c.muted;
    ctx.textAlign = "right";
    for (const v of ticks(0, yMax * 1000, 4)) {
      const y = Y(v / 1000);
      hline(ctx, p, y);
      ctx.fillText(tickLabel(v), p.x - 4, y + 4);
    }
    ctx.textAlign = "left";
    for (const v of ticks(0, yMax / this.unit, 4)) ctx.fillText(tickLabel(v), p.x + p.w + 4, Y(v * this.unit) + 4);
    ctx.textAlign = "center";
    ctx.beginPath();
    for (const v of ticks(0, this.rMax, 6)) {
      const x = X(v);
      ctx.moveTo(x, p.y);
      ctx.lineTo(x, p.y + p.h);
      ctx.fillText(tickLabel(v), x, p.y + p.h + 12);
    }
    ctx.stroke();
    ctx.fillText("frequency ratio r = θ̇ / ω_n", p.x + p.w / 2, h - 3);
    ctx.strokeStyle = c.muted;
    ctx.strokeRect(p.x, p.y, p.w, p.h);
    ctx.save();
    ctx.translate(11, p.y + p.h / 2);
    ctx.rotate(-Math.PI / 2);
    ctx.fillText("X (mm)", 0, 0);
    ctx.restore();
    ctx.save();
    ctx.translate(w - 6, p.y + p.h / 2);
    ctx.rotate(Math.PI / 2);
    ctx.fillText("X m_T / (m_c e)", 0, 0);
    ctx.restore();

    ctx.save();
    ctx.beginPath();
    ctx.rect(p.x, p.y, p.w, p.h);
    ctx.clip();
    // r = 1 and the high-speed asymptote X = m_c e / m_T.
    ctx.setLineDash([4, 4]);
    ctx.strokeStyle = c.muted;
    ctx.beginPath();
    ctx.moveTo(X(1), p.y);
    ctx.lineTo(X(1), p.y + p.h);
    ctx.moveTo(p.x, Y(this.unit));
    ctx.lineTo(p.x + p.w, Y(this.unit));
    ctx.stroke();
    ctx.setLineDash([]);
    ctx.strokeStyle = c.ok;
    ctx.lineWidth = 2;
    ctx.beginPath();
    for (let i = 0; i < this.r.length; i++) {
      const y = Y(Number.isFinite(this.x[i]) ? this.x[i] : yMax * 2);
      if (i === 0) ctx.moveTo(X(this.r[i]), y);
      else ctx.lineTo(X(this.r[i]), y);
    }
    ctx.stroke();
    ctx.restore();

    // Legend above the plot, where no trace can cover it.
    ctx.textAlign = "right";
    let lx = p.x + p.w;
    for (const [text, color] of [["○ target speed", c.muted], ["◯ measured", c.accent], ["● theory X(r)", c.ok]]) {
      ctx.fillStyle = color;
      ctx.fillText(text, lx, p.y - 7);
      lx -= ctx.measureText(text).width + 12;
    }
    ctx.textAlign = "left";
    return { X, Y, p, yMax };
  }
}

function hline(ctx, p, y) {
  ctx.beginPath();
  ctx.moveTo(p.x, y);
  ctx.lineTo(p.x + p.w, y);
  ctx.stroke();
}
