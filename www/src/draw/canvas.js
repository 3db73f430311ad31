// Canvas plumbing shared by the three views: HiDPI backing stores that follow
// the element's CSS size, offscreen layers redrawn only when what they show
// changes, the theme's colours, and "nice" axis ticks.

/**
 * A canvas whose backing store tracks its CSS size × devicePixelRatio.
 *
 * The ResizeObserver callback only reads the new size (in device pixels where
 * the engine reports them, else CSS px × devicePixelRatio); the backing store
 * is resized and redrawn in the next animation frame. Resizing inside the
 * callback would land in the same frame as a container-query layout switch
 * and could leave the canvas sized for the old box (WebKit then also reports
 * "ResizeObserver loop completed with undelivered notifications").
 */
export class Surface {
  /** @param {HTMLCanvasElement} canvas @param {() => void} onResize */
  constructor(canvas, onResize) {
    this.canvas = canvas;
    this.ctx = /** @type {CanvasRenderingContext2D} */ (canvas.getContext("2d"));
    this.width = 0; // CSS px
    this.height = 0;
    this.scale = 1; // device px per CSS px (x; y is the same within rounding)
    this.scaleY = 1;
    /** The box the observer last reported: CSS and device px. */
    this.box = /** @type {{w: number, h: number, bw: number, bh: number} | null} */ (null);
    this.raf = 0;
    /** The scene's feet as last drawn (scene.js), CSS px. @type {{floorY: number, footY: number, xs: number[], half: number} | null} */
    this.feet = null;
    this.onResize = onResize;
    /**
     * Counts the times this canvas's pixels may have been lost: its backing
     * store resized (which clears it, as hiding the widget with
     * `display: none` and showing it again does, 1×1 and back), given back
     * blank (a lost 2D context, restored: `contextrestored`, in Chromium
     * under memory pressure), or the element re-attached. Every layer drawn
     * for it is keyed on it (`Layer.stale`), so the next draw after any of
     * these repaints the whole picture, not just what moved: no panel can
     * keep a partial repaint over pixels that are gone.
     */
    this.generation = 0;
    canvas.addEventListener("contextrestored", () => this.invalidate());
    this.observer = new ResizeObserver((entries) => {
      this.box = measure(entries[entries.length - 1]);
      if (!this.raf) this.raf = requestAnimationFrame(() => this.applyBox());
    });
  }
  /**
   * Starts following the canvas's size; returns its present box for `fit`.
   * Several surfaces are measured first and fitted after, so that resizing
   * one backing store does not make the next measurement lay the page out again.
   */
  start() {
    ratioWatchers.add(this);
    if (!ratioQuery) watchRatio();
    // Observing the device-pixel box also reports a change of devicePixelRatio (zoom, another screen).
    try {
      this.observer.observe(this.canvas, { box: "device-pixel-content-box" });
    } catch {
      this.observer.observe(this.canvas);
    }
    return this.layoutBox();
  }
  /** The canvas's box as laid out now: CSS px, and device px (the ratio capped at 3). */
  layoutBox() {
    const dpr = Math.min(window.devicePixelRatio || 1, 3);
    const w = this.canvas.clientWidth;
    const h = this.canvas.clientHeight;
    return { w, h, bw: Math.round(w * dpr), bh: Math.round(h * dpr) };
  }
  stop() {
    ratioWatchers.delete(this);
    this.observer.disconnect();
    if (this.raf) cancelAnimationFrame(this.raf);
    this.raf = 0;
  }
  /** The pixels may be gone: the next draw paints everything, and one is asked for now. */
  invalidate() {
    this.generation++;
    this.reset();
    this.onResize();
  }
  applyBox() {
    this.raf = 0;
    if (this.fit(this.box)) this.onResize();
  }
  /**
   * Resizes the backing store to `box` (or, without one, to the layout's
   * present size); true if it changed.
   */
  fit(box = null) {
    box ??= this.layoutBox();
    const bw = Math.max(1, box.bw);
    const bh = Math.max(1, box.bh);
    if (bw === this.canvas.width && bh === this.canvas.height && box.w === this.width && box.h === this.height) return false;
    this.canvas.width = bw;
    this.canvas.height = bh;
    this.width = box.w;
    this.height = box.h;
    this.scale = bw / Math.max(box.w, 1e-9);
    this.scaleY = bh / Math.max(box.h, 1e-9);
    this.generation++; // setting the size cleared the canvas
    this.reset();
    return true;
  }
  /** The CSS-px transform. */
  reset() {
    this.ctx.setTransform(this.scale, 0, 0, this.scaleY, 0, 0);
  }
  /** Clears to transparent in CSS-pixel coordinates. */
  clear() {
    this.ctx.clearRect(0, 0, this.width, this.height);
  }
}

/**
 * Surfaces that follow devicePixelRatio. Where an engine does not report a
 * new ratio through the device-pixel box (WebKit has no such box), a media
 * query on the present ratio does: every surface is then measured again in
 * the next frame. Not tested: Chromium's emulated ratio (CDP) fires neither.
 * @type {Set<Surface>}
 */
const ratioWatchers = new Set();
/** @type {MediaQueryList | null} */
let ratioQuery = null;
function watchRatio() {
  ratioQuery?.removeEventListener("change", onRatio);
  ratioQuery = matchMedia(`(resolution: ${window.devicePixelRatio || 1}dppx)`);
  ratioQuery.addEventListener("change", onRatio);
}
function onRatio() {
  watchRatio();
  for (const s of ratioWatchers) {
    s.box = s.layoutBox();
    if (!s.raf) s.raf = requestAnimationFrame(() => s.applyBox());
  }
}

/** A ResizeObserver entry's content box, CSS px, and device px (the ratio capped at 3). */
function measure(e) {
  const css = e.contentBoxSize?.[0];
  const w = css ? css.inlineSize : e.contentRect.width;
  const h = css ? css.blockSize : e.contentRect.height;
  const dev = e.devicePixelContentBoxSize?.[0];
  const dpr = Math.min(window.devicePixelRatio || 1, 3);
  // The device-pixel size settles how CSS px × ratio rounds; where it
  // disagrees by more than that (an emulated ratio), CSS px × ratio wins.
  const near = (d, v) => d !== undefined && Math.abs(d - v) <= 1;
  const bw = near(dev?.inlineSize, w * dpr) ? dev.inlineSize : Math.round(w * dpr);
  const bh = near(dev?.blockSize, h * dpr) ? dev.blockSize : Math.round(h * dpr);
  return { w, h, bw, bh };
}

/**
 * Rectangle `r` (CSS px) as whole device pixels of surface `s`, a pixel more
 * on each side (for anti-aliased edges), clipped to the backing store; null
 * if nothing is left.
 * @param {Surface} s @param {{x: number, y: number, w: number, h: number}} r
 */
export function deviceRect(s, r) {
  const x0 = Math.max(0, Math.floor(r.x * s.scale) - 1);
  const y0 = Math.max(0, Math.floor(r.y * s.scaleY) - 1);
  const x1 = Math.min(s.canvas.width, Math.ceil((r.x + r.w) * s.scale) + 1);
  const y1 = Math.min(s.canvas.height, Math.ceil((r.y + r.h) * s.scaleY) + 1);
  return x1 > x0 && y1 > y0 ? { x0, y0, x1, y1 } : null;
}

/**
 * Puts back rectangle `r` (CSS px) of surface `s` from `from`, a canvas of
 * the same size (a static layer): cleared, then copied. Expects the identity
 * transform on the surface.
 * @param {Surface} s @param {HTMLCanvasElement} from @param {{x: number, y: number, w: number, h: number}} r
 */
export function restoreRect(s, from, r) {
  const d = deviceRect(s, r);
  if (!d) return;
  const w = d.x1 - d.x0;
  const h = d.y1 - d.y0;
  s.ctx.clearRect(d.x0, d.y0, w, h);
  s.ctx.drawImage(from, d.x0, d.y0, w, h, d.x0, d.y0, w, h);
}

/**
 * A measured trail's repaint, shared by the response and the ratio plots.
 * Its final points (all but the last, which still moves) are stroked into
 * `base`, a copy of the static `layer`, when `rebuild` says so (32 more
 * final points, or `whole`). With `whole` (a new layer, new colours, a
 * cleared trail) the surface then shows all of the base; otherwise only the
 * rectangles `marks` (CSS px, what the last frame drew over the base) are
 * put back from it, so a new base costs the surface nothing. Leaves the
 * surface's CSS-px transform set.
 * @param {Surface} s @param {Layer} layer @param {Layer} base @param {boolean} rebuild @param {boolean} whole
 * @param {{x: number, y: number, w: number, h: number}[]} marks
 * @param {(g: CanvasRenderingContext2D) => void} strokeFinal strokes the final points, CSS px
 */
export function restoreTrail(s, layer, base, rebuild, whole, marks, strokeFinal) {
  const ctx = s.ctx;
  if (rebuild || whole) {
    base.key = "";
    base.stale(s, "base");
    base.ctx.setTransform(1, 0, 0, 1, 0, 0);
    base.ctx.drawImage(layer.canvas, 0, 0);
    base.ctx.setTransform(s.scale, 0, 0, s.scaleY, 0, 0);
    strokeFinal(base.ctx);
  }
  ctx.setTransform(1, 0, 0, 1, 0, 0);
  if (whole) {
    ctx.clearRect(0, 0, s.canvas.width, s.canvas.height);
    ctx.drawImage(base.canvas, 0, 0);
  } else {
    for (const r of marks) restoreRect(s, base.canvas, r); // whole device pixels around what was drawn
  }
  s.reset();
}

/**
 * The box (CSS px) around points [from, to] of a trail (`r`, `v`) as `X`, `Y`
 * place them, `pad` wider on every side (room for the line's width and joins).
 * @param {Float64Array} r @param {Float64Array} v @param {number} from @param {number} to
 * @param {(r: number) => number} X @param {(v: number) => number} Y @param {number} pad
 */
export function trailBox(r, v, from, to, X, Y, pad) {
  let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
  for (let i = Math.max(0, from); i <= to; i++) {
    const x = X(r[i]);
    const y = Y(v[i]);
    x0 = Math.min(x0, x);
    x1 = Math.max(x1, x);
    y0 = Math.min(y0, y);
    y1 = Math.max(y1, y);
  }
  return { x: x0 - pad, y: y0 - pad, w: x1 - x0 + 2 * pad, h: y1 - y0 + 2 * pad };
}

/**
 * An offscreen picture with a surface's backing size, redrawn only when its
 * key (what it depends on: size, theme, scales…) changes.
 */
export class Layer {
  constructor() {
    this.canvas = document.createElement("canvas");
    this.ctx = /** @type {CanvasRenderingContext2D} */ (this.canvas.getContext("2d"));
    this.key = "";
    // Given back blank (see Surface.generation): drawn again at the next use.
    this.canvas.addEventListener("contextrestored", () => (this.key = ""));
  }
  /**
   * True if the layer must be redrawn for surface `s` and `key`; it is then
   * cleared and set to the surface's CSS-px transform.
   * @param {Surface} s @param {string} key
   */
  stale(s, key) {
    const k = `${s.canvas.width}x${s.canvas.height}:${s.width}x${s.height}:${s.generation}:${key}`;
    if (k === this.key) return false;
    this.key = k;
    if (this.canvas.width !== s.canvas.width || this.canvas.height !== s.canvas.height) {
      this.canvas.width = s.canvas.width;
      this.canvas.height = s.canvas.height;
    }
    this.ctx.setTransform(1, 0, 0, 1, 0, 0);
    this.ctx.clearRect(0, 0, this.canvas.width, this.canvas.height);
    this.ctx.setTransform(s.scale, 0, 0, s.scaleY, 0, 0);
    return true;
  }
  /** Copies the layer onto the surface (whole backing store, pixel for pixel). @param {Surface} s */
  drawTo(s) {
    s.ctx.setTransform(1, 0, 0, 1, 0, 0);
    s.ctx.drawImage(this.canvas, 0, 0);
    s.reset();
  }
}

const COLOR_KEYS = ["fg", "muted", "grid", "accent", "accent-2", "ok", "warn", "compare", "machine", "machine-edge", "drum", "clothes", "panel", "bg"];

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
