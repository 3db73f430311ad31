// Canvas text with the notation a student reads: subscripts ("ω_n", "m_T",
// "F_{floor}": a smaller, lowered run) and the dot of a time derivative
// ("θ̇": a base letter followed by U+0307), which is drawn as a dot over the
// letter rather than left to the font, since WebKit drops the combining mark.
// Every panel writes its text through here, at a size that follows the
// panel's width (never below 12 CSS px). Text that stays the same from frame
// to frame can be stamped from a small bitmap cache instead of being shaped
// anew each time.

const FAMILY = "system-ui, sans-serif";
const SUB = 0.72; // subscript size, relative
const SUB_DROP = 0.24; // subscript baseline drop, relative to the size
const DOT = "\u0307";

/** The panel's text size, CSS px: 12 at 576 px and narrower, up to 15. @param {number} width */
export function textSize(width) {
  return Math.round(Math.max(12, Math.min(15, width / 48)) * 2) / 2;
}

/** A CSS font for canvas text. */
export function font(size, weight = "") {
  return `${weight} ${size}px ${FAMILY}`.trim();
}

/** @typedef {{text: string, sub: boolean, dot: boolean}} Run */
/** @type {Map<string, Run[]>} */
const parsed = new Map();

/**
 * Splits a label into runs: plain text, subscripts (`_x…` a run of letters
 * and digits, or `_{…}`), and single letters that carry a dot.
 * @param {string} text @returns {Run[]}
 */
export function parse(text) {
  let runs = parsed.get(text);
  if (runs) return runs;
  runs = [];
  let plain = "";
  const flush = () => {
    if (plain) runs.push({ text: plain, sub: false, dot: false });
    plain = "";
  };
  for (let i = 0; i < text.length; i++) {
    const ch = text[i];
    if (ch === "_" && i + 1 < text.length) {
      let j = i + 1;
      let sub = "";
      if (text[j] === "{") {
        const end = text.indexOf("}", j);
        sub = text.slice(j + 1, end < 0 ? text.length : end);
        j = end < 0 ? text.length : end + 1;
      } else {
        while (j < text.length && /[\p{L}\p{Nd}]/u.test(text[j])) sub += text[j++]; // not ² or ³: they go on the whole symbol
      }
      if (sub) {
        flush();
        runs.push({ text: sub, sub: true, dot: false });
        i = j - 1;
        continue;
      }
    }
    if (text[i + 1] === DOT) {
      flush();
      runs.push({ text: ch, sub: false, dot: true });
      i++;
      continue;
    }
    plain += ch;
  }
  flush();
  if (parsed.size > 500) parsed.clear();
  parsed.set(text, runs);
  return runs;
}

/** The text a screen reader or a test would read for a label: "ω_n" → "ωn". */
export function plainText(text) {
  return parse(text).map((r) => r.text + (r.dot ? DOT : "")).join("");
}

// Text is measured on a canvas outside the document, and widths are kept:
// setting `font` on a canvas in the page makes Chromium bring the page's
// style up to date first, which with several widgets writing readouts costs
// more than all the drawing (measured: 2.4 ms per widget and frame with 12).
/** A context for measuring text, made on first use (so the module loads where there is no DOM, e.g. Node's tests). @type {CanvasRenderingContext2D | null} */
let measuring = null;
const measurer = () => (measuring ??= /** @type {CanvasRenderingContext2D} */ (document.createElement("canvas").getContext("2d")));
/** @type {Map<string, number>} */
const widths = new Map();

/** Width of a label in CSS px at `size` CSS px (`_ctx` is unused: measuring happens off the page). */
export function labelWidth(_ctx, text, size, weight = "") {
  const key = `${weight}|${size}|${text}`;
  let w = widths.get(key);
  if (w !== undefined) return w;
  w = 0;
  for (const r of parse(text)) w += runWidth(r, size, weight);
  if (widths.size > 2000) widths.clear();
  widths.set(key, w);
  return w;
}

/** @type {Map<string, number>} */
const runWidths = new Map();

/** The advance of one run, CSS px, measured once (drawLabel needs no measuring of its own). @param {Run} r */
function runWidth(r, size, weight) {
  const key = `${weight}|${r.sub ? "_" : ""}${size}|${r.text}`;
  let w = runWidths.get(key);
  if (w !== undefined) return w;
  const m = measurer();
  m.font = font(r.sub ? size * SUB : size, weight);
  w = m.measureText(r.text).width;
  if (runWidths.size > 2000) runWidths.clear();
  runWidths.set(key, w);
  return w;
}

/**
 * Draws a label with the context's fillStyle; `y` is the baseline. Returns
 * its box {x, y, w, h} (top-left, in the context's units before any rotation).
 * @param {CanvasRenderingContext2D} ctx @param {string} text
 * @param {{size: number, align?: "left" | "right" | "center", weight?: string, width?: number}} o
 *   width: the label's width if the caller knows it already (TextSlot), CSS px
 */
export function drawLabel(ctx, text, x, y, o) {
  const { size, weight = "" } = o;
  const w = o.width ?? labelWidth(ctx, text, size, weight);
  let cx = o.align === "right" ? x - w : o.align === "center" ? x - w / 2 : x;
  const left = cx;
  const align = ctx.textAlign;
  ctx.textAlign = "left";
  let hasSub = false;
  const runs = parse(text);
  for (let i = 0; i < runs.length; i++) {
    const r = runs[i];
    const s = r.sub ? size * SUB : size;
    ctx.font = font(s, weight);
    const by = r.sub ? y + size * SUB_DROP : y;
    hasSub ||= r.sub;
    ctx.fillText(r.text, cx, by);
    if (r.dot) {
      // Centred over the letter's ink, a little above its top.
      const m = ctx.measureText(r.text);
      const inkLeft = cx - (m.actualBoundingBoxLeft || 0);
      const inkRight = cx + (m.actualBoundingBoxRight || m.width);
      const top = by - (m.actualBoundingBoxAscent || s * 0.72);
      ctx.beginPath();
      ctx.arc((inkLeft + inkRight) / 2, top - s * 0.17, Math.max(0.9, s * 0.075), 0, 2 * Math.PI);
      ctx.fill();
    }
    if (i < runs.length - 1) cx += runWidth(r, size, weight); // (the last run's advance is not needed)
  }
  ctx.textAlign = align;
  const top = y - size * 0.95;
  return { x: left, y: top, w, h: size * (hasSub ? 1.2 + SUB_DROP : 1.2) };
}

/**
 * Pre-rendered labels: each (text, size, colour, scale) drawn once into a
 * small canvas and then copied, aligned to device pixels so it stays sharp.
 */
const stamps = new Map();

/**
 * Copies a cached rendering of the label to the context (whose transform is a
 * plain scale by `scale`, CSS px → device px). Same contract as drawLabel.
 * @param {CanvasRenderingContext2D} ctx @param {string} text @param {number} scale
 * @param {{size: number, align?: "left" | "right" | "center", weight?: string, color: string}} o
 */
export function stampLabel(ctx, text, x, y, scale, o) {
  const key = `${text}|${o.size}|${o.weight ?? ""}|${o.color}|${scale}`;
  let st = stamps.get(key);
  if (!st) {
    if (stamps.size > 400) stamps.clear();
    const c = document.createElement("canvas");
    const g = /** @type {CanvasRenderingContext2D} */ (c.getContext("2d"));
    c.addEventListener("contextrestored", () => stamps.delete(key)); // given back blank: drawn again when next asked for
    const w = labelWidth(g, text, o.size, o.weight);
    const pad = 2;
    const hCss = o.size * 1.6;
    c.width = Math.max(1, Math.ceil((w + 2 * pad) * scale));
    c.height = Math.max(1, Math.ceil(hCss * scale));
    g.scale(scale, scale);
    g.fillStyle = o.color;
    const base = o.size * 1.05;
    drawLabel(g, text, pad, base, { size: o.size, weight: o.weight });
    st = { c, w, pad, base };
    stamps.set(key, st);
  }
  const left = o.align === "right" ? x - st.w : o.align === "center" ? x - st.w / 2 : x;
  // Whole device pixels, so the copy is not resampled.
  const dx = Math.round((left - st.pad) * scale) / scale;
  const dy = Math.round((y - st.base) * scale) / scale;
  ctx.drawImage(st.c, dx, dy, st.c.width / scale, st.c.height / scale);
  return { x: left, y: y - o.size * 0.95, w: st.w, h: o.size * 1.2 };
}

/**
 * One place on a panel for text that changes (a clock, a flag): rendered
 * into its own small canvas off the page when the text changes, then copied.
 */
export class TextSlot {
  constructor() {
    this.canvas = document.createElement("canvas");
    this.ctx = /** @type {CanvasRenderingContext2D} */ (this.canvas.getContext("2d"));
    this.key = "";
    this.canvas.addEventListener("contextrestored", () => (this.key = "")); // given back blank: drawn again
    this.w = 0;
    this.pad = 2;
    this.base = 0;
    this.cw = 1; // device px of the small canvas that the text uses
    /** Where the last copy went on the target, CSS px (the text's part of the small canvas). */
    this.drawn = { x: 0, y: 0, w: 0, h: 0 };
  }
  /** Same contract as stampLabel. @param {CanvasRenderingContext2D} ctx @param {string} text @param {number} scale */
  draw(ctx, text, x, y, scale, o) {
    const key = `${text}|${o.size}|${o.weight ?? ""}|${o.color}|${scale}`;
    if (key !== this.key) {
      this.key = key;
      const g = this.ctx;
      // Measured with every digit as 0: a clock or a number that changes
      // each frame is then measured once per layout, not once per frame.
      // Exact for the tabular figures of ordinary UI fonts; with
      // proportional ones the slot keeps half an em spare, so nothing is
      // clipped, and centred text may sit a fraction of a pixel off.
      this.w = labelWidth(g, text.replace(/[0-9]/g, "0"), o.size, o.weight);
      const cw = Math.max(1, Math.ceil((this.w + o.size * 0.5 + 2 * this.pad) * scale));
      const ch = Math.max(1, Math.ceil(o.size * 1.6 * scale));
      this.cw = cw; // the text's part of the small canvas, which is kept as wide as the widest text so far
      if (this.canvas.width < cw || this.canvas.height !== ch) {
        this.canvas.width = Math.max(cw, Math.ceil(this.canvas.width * 1.25));
        this.canvas.height = ch;
      }
      g.setTransform(1, 0, 0, 1, 0, 0);
      g.clearRect(0, 0, this.canvas.width, this.canvas.height);
      g.setTransform(scale, 0, 0, scale, 0, 0);
      g.fillStyle = o.color;
      this.base = o.size * 1.05;
      drawLabel(g, text, this.pad, this.base, { size: o.size, weight: o.weight, width: this.w });
    }
    const left = o.align === "right" ? x - this.w : o.align === "center" ? x - this.w / 2 : x;
    const dx = Math.round((left - this.pad) * scale) / scale;
    const dy = Math.round((y - this.base) * scale) / scale;
    this.drawn = { x: dx, y: dy, w: this.cw / scale, h: this.canvas.height / scale };
    ctx.drawImage(this.canvas, 0, 0, this.cw, this.canvas.height, dx, dy, this.drawn.w, this.drawn.h);
    return { x: left, y: y - o.size * 0.95, w: this.w, h: o.size * 1.2 };
  }
}
