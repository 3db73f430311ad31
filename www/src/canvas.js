// Canvas plumbing shared by the three views: HiDPI backing stores that follow
// the element's CSS size, the theme's colours, and "nice" axis ticks.

/** A canvas whose backing store tracks its CSS size × devicePixelRatio. */
export class Surface {
  /** @param {HTMLCanvasElement} canvas @param {() => void} onResize */
  constructor(canvas, onResize) {
    this.canvas = canvas;
    this.ctx = /** @type {CanvasRenderingContext2D} */ (canvas.getContext("2d"));
    this.width = 0;
    this.height = 0;
    this.observer = new ResizeObserver(() => this.fit() && onResize());
  }
  start() {
    this.observer.observe(this.canvas);
    this.fit();
  }
  stop() {
    this.observer.disconnect();
  }
  /** Resizes the backing store if needed; true if it changed. */
  fit() {
    const dpr = Math.min(window.devicePixelRatio || 1, 3);
    const w = this.canvas.clientWidth;
    const h = this.canvas.clientHeight;
    const bw = Math.max(1, Math.round(w * dpr));
    const bh = Math.max(1, Math.round(h * dpr));
    if (bw === this.canvas.width && bh === this.canvas.height && w === this.width) return false;
    this.canvas.width = bw;
    this.canvas.height = bh;
    this.width = w;
    this.height = h;
    this.ctx.setTransform(bw / Math.max(w, 1), 0, 0, bh / Math.max(h, 1), 0, 0);
    return true;
  }
  /** Clears to transparent in CSS-pixel coordinates. */
  clear() {
    this.ctx.clearRect(0, 0, this.width, this.height);
  }
}

const COLOR_KEYS = ["fg", "muted", "grid", "accent", "accent-2", "ok", "warn", "machine", "machine-edge", "drum", "clothes", "panel", "bg"];

/** The theme's colours, read from the host's CSS custom properties. */
export function readColors(host) {
  const style = getComputedStyle(host);
  /** @type {Record<string, string>} */
  const c = {};
  for (const k of COLOR_KEYS) c[k] = style.getPropertyValue(`--wms-${k}`).trim() || "#888";
  return c;
}

/** About `count` round tick values covering [lo, hi]. */
export function ticks(lo, hi, count = 5) {
  const span = hi - lo;
  if (!(span > 0) || !Number.isFinite(span)) return [lo];
  const raw = span / count;
  const mag = 10 ** Math.floor(Math.log10(raw));
  const step = [1, 2, 2.5, 5, 10].map((m) => m * mag).find((s) => s >= raw) ?? 10 * mag;
  const out = [];
  // At most 4·count ticks, even where the step is lost in rounding next to a huge lo.
  for (let v = Math.ceil(lo / step) * step; v <= hi + step * 1e-9 && out.length < 4 * count; v += step) out.push(Math.abs(v) < step * 1e-9 ? 0 : v);
  return out;
}

/** A tick label without float noise: 0.30000000000000004 → "0.3". */
export function tickLabel(v) {
  return String(Number(v.toPrecision(6)));
}
