// The read-off cursor: a crosshair on a plot with the exact values under it.
//
//   strip chart        t and Δy, or t and F_floor (and the glued-down model's
//                      force, and a comparison's value, beside it), of the
//                      recorded sample nearest the cursor, in the row (pane) it is in;
//   frequency response r, θ̇ = r ω_n, and the theory's X(r) and φ(r) there
//                      (steadyAmplitudeAt, phaseAt at ω = r ω_n), and a
//                      comparison's X;
//   transmissibility   r, TR(r) and r² TR(r) (transmissibilityAt);
//   phase lag          r and φ(r).
//
// Mouse and pen: hovering shows it, leaving hides it (so does printing). Touch: a tap (or a
// drag along the plot; the canvas lets vertical drags scroll the page) shows
// it, and it stays until the plot loses focus. Keys, on the focused plot:
// arrows move it (Shift, Page Up/Down: steps ten times longer; Home/End: the
// ends, on the chart the left edge and the newest sample; Up/Down on the chart: the other row), each move said in the widget's
// one live region; Escape hides it. On the response plot a click, a second
// tap on the cursor, or Enter sets the drum speed to r ω_n through the
// element's own setParam path (checked, in the number boxes, the CSV's log
// and said), as if typed.
//
// The crosshair is HTML laid over the canvas (a few absolutely placed
// boxes, pointer-events none), not drawn into it: the plots repaint only
// what changed (the chart scrolls its pixels), and a crosshair on the
// canvas would be smeared by that or would force full repaints. Hidden, it
// costs the frame nothing; shown, a few style writes. On the chart the
// cursor keeps its place in the window (the same pixel, as the pointer
// does) while the run plays, so the values are those scrolling under it.

import { h, rich } from "../dom.js";
import { fmt } from "../numbers.js";

const DEG = 180 / Math.PI;
const NAV = /^(Arrow(Left|Right|Up|Down)|Home|End|Page(Up|Down))$/;

const clamp = (v, lo, hi) => Math.min(hi, Math.max(lo, v));

/** A round step near span / n: 1, 2 or 5 × 10^k. */
function niceStep(span, n) {
  const raw = span / n;
  const mag = 10 ** Math.floor(Math.log10(raw));
  return [1, 2, 5, 10].map((m) => m * mag).find((s) => s >= raw * 0.999) ?? 10 * mag;
}

/** r with three decimals (finer than a pixel), as shown and as set. */
const roundR = (r) => Math.round(r * 1000) / 1000;

/** @typedef {{x: number, y: number, w: number, h: number}} Rect */
/**
 * What a reader gives for one position: where the crosshair goes (CSS px),
 * the label's lines of [term, value] pairs, and the words to say.
 * @typedef {{x: number, y: number, area: Rect, row: Rect, lines: [string, string][][], speech: string}} Reading
 */

/** The strip chart: a position is a fraction u of the pane's width and a row. */
class ChartReader {
  constructor(el) {
    this.el = el;
    this.panel = "chart";
  }
  surface() {
    return this.el.panels.chart.surface;
  }
  map() {
    const { el } = this;
    return el.panels.chart.plot.cursorMap(el.panels.chart.surface, el.sampling.window, el.derived.totalMass * el.current.gravity);
  }
  /** Anywhere above or below the panes counts (a finger need not hit them); beside them does not. */
  fromPointer(m, x, y) {
    const { pane1: a, pane2: b } = m;
    if (x < a.x - 4 || x > a.x + a.w + 4) return null;
    return { u: clamp((x - a.x) / a.w, 0, 1), row: y > (a.y + a.h + b.y) / 2 ? "floor" : "dy" };
  }
  /** The latest sample, in the displacement row. */
  start(m) {
    const buf = this.el.samples;
    const t = buf.length ? buf.data.t[buf.at(buf.length - 1)] : 0;
    return { u: clamp((m.xOfT(t) - m.pane1.x) / m.pane1.w, 0, 1), row: "dy" };
  }
  move(m, pos, key, big) {
    if (key === "ArrowUp" || key === "ArrowDown") return { ...pos, row: key === "ArrowUp" ? "dy" : "floor" };
    const step = big ? 0.1 : 0.01;
    // End: the newest sample (the time axis runs on past it until its next jump), Home: the left edge.
    const u = key === "Home" ? 0 : key === "End" ? this.start(m).u : pos.u + (/Left|PageDown/.test(key) ? -step : step);
    return { ...pos, u: clamp(u, 0, 1) };
  }
  /** The chart's values change with every sample: never the same reading twice. @param {any} _pos */
  key(_pos) {
    return "";
  }
  /** Nothing to set from the chart. @param {any} _pos */
  activate(_pos) {
    return false;
  }
  /** @returns {Reading} */
  read(m, pos) {
    const buf = this.el.samples;
    const d = buf.data;
    const a = m.pane1;
    const area = { x: a.x, y: a.y, w: a.w, h: m.pane2.y + m.pane2.h - a.y };
    const row = pos.row === "dy" ? a : m.pane2;
    const want = m.tOfX(a.x + pos.u * a.w);
    // The recorded sample nearest that time, if one is near (none yet right of the newest).
    let i = -1;
    if (buf.length) {
      const k = buf.firstAfter(want);
      const j = k >= buf.length || (k > 0 && want - d.t[buf.at(k - 1)] < d.t[buf.at(k)] - want) ? k - 1 : k;
      i = buf.at(j);
      if (Math.abs(d.t[i] - want) > 1.5 * Math.max(m.colDt, this.el.sampling.step)) i = -1;
    }
    if (i < 0) {
      const x = a.x + pos.u * a.w;
      const t = `${want.toFixed(3)} s`;
      return { x, y: NaN, area, row, lines: [[["t", t]], [["", "not recorded yet"]]], speech: `t = ${t}: not recorded yet.` };
    }
    const t = `${d.t[i].toFixed(3)} s`;
    // The machine compared against (see compare.js), at the same sample, where there is one.
    const other = (v, unit, scale = 1) => (Number.isFinite(v) ? `${fmt(v * scale, 4)} ${unit}` : "");
    if (pos.row === "dy") {
      const dy = `${fmt(d.dy[i] * 1000, 4)} mm`;
      const cmp = other(d.cmpDy[i], "mm", 1000);
      /** @type {[string, string][][]} */
      const lines = [[["t", t]], [["Δy", dy]]];
      if (cmp) lines.push([["compare", cmp]]);
      return { x: m.xOfT(d.t[i]), y: m.yDy(d.dy[i]), area, row, lines, speech: `t = ${t}, Δy = ${dy}${cmp ? `, comparison ${cmp}` : ""}.` };
    }
    const f = `${fmt(d.floor[i], 4)} N`;
    const glued = other(d.glued[i], "N");
    const cmp = other(d.cmpFloor[i], "N");
    /** @type {[string, string][][]} */
    const lines = [[["t", t]], [["F_floor", f]]];
    if (glued) lines.push([["glued down", glued]]);
    if (cmp) lines.push([["compare", cmp]]);
    return { x: m.xOfT(d.t[i]), y: m.yF(d.floor[i]), area, row, lines, speech: `t = ${t}, floor force ${f}${glued ? `, glued-down model ${glued}` : ""}${cmp ? `, comparison ${cmp}` : ""}.` };
  }
}

/** The plots against r: a position is r. */
class RatioReader {
  /** @param {"response" | "transmissibility" | "phase"} kind */
  constructor(el, kind) {
    this.el = el;
    this.kind = kind;
    this.panel = kind;
  }
  plot() {
    return this.el.panels[this.kind]?.plot;
  }
  surface() {
    return this.el.panels[this.kind]?.surface;
  }
  map() {
    return this.kind === "response" ? this.plot().cursorMap() : this.plot().cursorMap(this.surface());
  }
  range() {
    const q = this.plot();
    return [q.rMin, q.rMax];
  }
  /** Only x matters: over the legend or the tick labels too, but not beside the plot. @param {number} _y */
  fromPointer(m, x, _y) {
    const p = m.p;
    if (x < p.x - 4 || x > p.x + p.w + 4) return null;
    const [lo, hi] = this.range();
    return { r: clamp(roundR(m.rAt(x)), lo, hi) };
  }
  /** The operating point: the drum speed now. */
  start() {
    const [lo, hi] = this.range();
    return { r: clamp(this.el.sim.drumSpeedNow / this.el.derived.naturalFrequency, lo, hi) };
  }
  /** What the reading depends on: r, the curve and the plot's size (the same key, the same reading). */
  key(pos) {
    const s = this.surface();
    return `${pos.r}|${this.plot().version}|${s.width}x${s.height}|${s.scale}`;
  }
  /** Steps on a grid of round values of r (from off the grid, to the next grid value). */
  move(m, pos, key, big) {
    const [lo, hi] = this.range();
    if (key === "Home" || key === "End") return { r: key === "Home" ? lo : hi };
    const step = niceStep(hi - lo, 100) * (big ? 10 : 1);
    const up = /Right|Up$|PageUp/.test(key);
    const n = pos.r / step;
    const r = (up ? Math.floor(n + 1e-6) + 1 : Math.ceil(n - 1e-6) - 1) * step;
    return { r: clamp(roundR(r), lo, hi) };
  }
  /** @returns {Reading} */
  read(m, pos) {
    const { sim, derived } = this.el;
    const r = pos.r;
    const w = r * derived.naturalFrequency;
    const p = m.p;
    const head = [
      ["r", r.toFixed(3)],
      ["θ̇", `${fmt(w, 4)} rad/s`],
    ];
    const say = `r = ${r.toFixed(3)}, drum speed ${fmt(w, 4)} rad/s`;
    const at = (v, lines, speech) => ({ x: m.X(r), y: clamp(m.Y(v), p.y, p.y + p.h), area: p, row: p, lines: [head, lines], speech: `${say}: ${speech}.` });
    if (this.kind === "response") {
      const x = sim.steadyAmplitudeAt(w);
      const X = `${fmt(x * 1000, 4)} mm`;
      const phi = `${fmt(sim.phaseAt(w) * DEG, 4)}°`;
      const g = this.el.comparison?.sim;
      const xc = g ? `${fmt(g.steadyAmplitudeAt(w) * 1000, 4)} mm` : "";
      /** @type {[string, string][]} */
      const values = [["X", X], ["φ", phi]];
      if (xc) values.push(["compare X", xc]);
      return at(Number.isFinite(x) ? x : m.yMax * 2, values, `steady amplitude X = ${X}, phase lag φ = ${phi}${xc ? `, comparison X = ${xc}` : ""}`);
    }
    const g = this.el.comparison?.sim;
    if (this.kind === "transmissibility") {
      const tr = sim.transmissibilityAt(w);
      const TR = fmt(tr, 4);
      const b = fmt(r * r * tr, 4);
      const tc = g ? fmt(g.transmissibilityAt(w), 4) : "";
      /** @type {[string, string][]} */
      const values = [["TR", TR], ["r² TR", b]];
      if (tc) values.push(["compare TR", tc]);
      return at(tr, values, `transmissibility TR = ${TR}, r² TR = ${b}${tc ? `, comparison TR = ${tc}` : ""}`);
    }
    const phi = sim.phaseAt(w) * DEG;
    const pc = g ? `${fmt(g.phaseAt(w) * DEG, 4)}°` : "";
    /** @type {[string, string][]} */
    const values = [["φ", `${fmt(phi, 4)}°`]];
    if (pc) values.push(["compare φ", pc]);
    return at(phi, values, `phase lag φ = ${fmt(phi, 4)}°${pc ? `, comparison φ = ${pc}` : ""}`);
  }
  /** Sets the drum speed at r, as the drum-speed box would. */
  activate(pos) {
    if (this.kind !== "response") return false;
    const el = this.el;
    const input = el.$(`#${el.id_}-drumSpeed-n`);
    el.setParam("drumSpeed", pos.r * el.derived.naturalFrequency, input, undefined, undefined, ` (r = ${pos.r.toFixed(3)} on the response plot)`);
    return true;
  }
}

/** The crosshair's boxes over one canvas, in the positioned box it sits in (tools/index.js cursorReady). */
class Overlay {
  /** @param {HTMLElement} wrap */
  constructor(wrap) {
    this.wrap = wrap;
    const box = (extra) => {
      const el = h("div");
      Object.assign(el.style, { position: "absolute", left: "0", top: "0", ...extra });
      return el;
    };
    // Its own layout root: a new label text lays out only the overlay, not the panel.
    this.root = box({ right: "0", bottom: "0", overflow: "hidden", pointerEvents: "none", contain: "strict" });
    this.root.setAttribute("aria-hidden", "true");
    this.root.hidden = true;
    this.v = box({ width: "1px" });
    this.hl = box({ height: "1px" });
    this.dot = box({ width: "9px", height: "9px", borderRadius: "50%", borderWidth: "2px", borderStyle: "solid", boxSizing: "border-box" });
    this.label = box({
      font: "12px/1.35 system-ui, sans-serif",
      fontVariantNumeric: "tabular-nums",
      width: "max-content",
      padding: "2px 6px",
      borderRadius: "4px",
      borderWidth: "1px",
      borderStyle: "solid",
    });
    this.root.append(this.v, this.hl, this.dot, this.label);
    wrap.append(this.root);
    this.shape = "";
    /** @type {Text[]} */ this.values = [];
    this.colors = null;
  }

  hide() {
    this.root.hidden = true;
  }

  /** @param {Reading} g @param {Record<string, string>} c @param {number} scale device px per CSS px */
  show(g, c, scale) {
    if (this.colors !== c) {
      this.colors = c;
      this.v.style.background = this.hl.style.background = c.fg;
      this.v.style.opacity = this.hl.style.opacity = "0.55";
      this.dot.style.borderColor = c.fg;
      Object.assign(this.label.style, { background: c.bg, color: c.fg, borderColor: c.muted });
    }
    // Lines on whole device pixels (crisp at any ratio).
    const snap = (v) => Math.round(v * scale) / scale;
    const { area, row } = g;
    const x = snap(g.x);
    set(this.v.style, "height", `${area.h}px`);
    set(this.v.style, "transform", `translate(${x}px, ${area.y}px)`);
    const hasY = Number.isFinite(g.y);
    this.hl.hidden = this.dot.hidden = !hasY;
    if (hasY) {
      const y = snap(g.y);
      set(this.hl.style, "width", `${row.w}px`);
      set(this.hl.style, "transform", `translate(${row.x}px, ${y}px)`);
      set(this.dot.style, "transform", `translate(${g.x - 4.5}px, ${g.y - 4.5}px)`);
    }
    // No wider than the plot: a line too long breaks between its values.
    set(this.label.style, "maxWidth", `${Math.max(80, area.w - 4)}px`);
    this.text(g.lines);
    // Beside the line, on the side with more room (kept inside the plot),
    // and in the half of its row away from the point (never over the value
    // it reads).
    const left = g.x > area.x + area.w / 2;
    const low = hasY && g.y < row.y + row.h / 2;
    const lx = left ? `max(${area.x + 2}px, calc(${x - 6}px - 100%))` : `min(${x + 6}px, calc(${area.x + area.w - 2}px - 100%))`;
    const ly = low ? `calc(${row.y + row.h - 3}px - 100%)` : `${row.y + 3}px`;
    set(this.label.style, "transform", `translate(${lx}, ${ly})`);
    this.root.hidden = false;
  }

  /** The label's lines; its nodes are rebuilt only when the terms change. */
  text(lines) {
    const shape = lines.map((l) => l.map((p) => p[0]).join("|")).join("/");
    if (shape !== this.shape) {
      this.shape = shape;
      this.values = [];
      this.label.replaceChildren(
        ...lines.map((l) =>
          h(
            "div",
            {},
            l.map(([term], k) => {
              const v = document.createTextNode("");
              this.values.push(v);
              // Each "term = value" stays on one line; the " · " between them may break.
              const pair = h("span", {}, term ? [...rich(term), " = "] : "", v);
              pair.style.whiteSpace = "nowrap";
              return [k ? " · " : "", pair];
            }),
          ),
        ),
      );
    }
    let n = 0;
    for (const l of lines) for (const [, value] of l) if (this.values[n++].data !== value) this.values[n - 1].data = value;
  }
}

/** Writes a style property only when it changes (no style work for a still cursor). */
function set(style, key, value) {
  if (style[key] !== value) style[key] = value;
}

/** One plot's cursor: its events, its position and its overlay. */
class PlotCursor {
  /** @param {any} el the element @param {ChartReader | RatioReader} reader */
  constructor(el, reader) {
    this.el = el;
    this.reader = reader;
    const canvas = reader.surface().canvas;
    this.canvas = canvas;
    this.overlay = new Overlay(/** @type {HTMLElement} */ (canvas.parentElement));
    /** How it was shown: "" (hidden), "pointer" (mouse or pen), "touch" or "key". */
    this.source = "";
    this.pos = null;
    this.lastX = NaN; // CSS px of the crosshair last shown (a second tap near it sets the speed)
    this.armed = false;
    this.touch = false;
    this.pressed = null;
    /** The last reading and what it depended on. @type {{key: string, colors: any, g: Reading} | null} */
    this.last = null;
    // Its listeners; the events of its first use, kept while this module
    // loaded, come through handle() too (tools/index.js onFirstUse).
    for (const type of ["pointermove", "pointerdown", "pointerleave", "click", "keydown", "blur"]) canvas.addEventListener(type, (e) => this.handle(e));
  }

  /** One event on the plot (nothing to read before the plot's module has loaded, or the run started). @param {Event} e */
  handle(e) {
    const el = this.el;
    // Nothing to read before the plot's module has loaded or the run started, nor on a print still.
    if (!el.sim || !el.derived || el.live || ("plot" in this.reader && !this.reader.plot())) return;
    el.guard(() => {
      const p = /** @type {PointerEvent} */ (e);
      if (e.type === "pointermove") this.pointer(p);
      else if (e.type === "pointerdown") {
        this.touch = p.pointerType === "touch";
        const x = this.css(p).x;
        this.armed = this.touch && this.source === "touch" && Math.abs(x - this.lastX) < 16;
        this.pointer(p);
        this.pressed = this.source ? this.pos : null;
      } else if (e.type === "pointerleave") {
        if (this.source === "pointer") this.hide();
      } else if (e.type === "click") {
        // What is set is what the crosshair showed when pressed (a click's own
        // coordinates are whole pixels, the pointer's are not).
        if (this.pressed && !(this.touch && !this.armed)) this.reader.activate(this.pressed);
        this.pressed = null;
      } else if (e.type === "keydown") this.key(/** @type {KeyboardEvent} */ (e));
      else if (e.type === "blur" && (this.source === "key" || this.source === "touch")) this.hide();
    });
  }

  /** A pointer event's place on the canvas, CSS px. */
  css(e) {
    const r = this.canvas.getBoundingClientRect();
    const s = this.reader.surface();
    return { x: ((e.clientX - r.left) * s.width) / (r.width || 1), y: ((e.clientY - r.top) * s.height) / (r.height || 1) };
  }

  pointer(e) {
    const m = this.reader.map();
    if (!m) return;
    const { x, y } = this.css(e);
    const pos = this.reader.fromPointer(m, x, y);
    if (!pos) {
      if (this.source !== "key") this.hide();
      return;
    }
    this.pos = pos;
    this.source = e.pointerType === "touch" ? "touch" : "pointer";
    this.update();
  }

  /** @param {KeyboardEvent} e */
  key(e) {
    const m = this.reader.map();
    if (!m) return;
    const k = e.key;
    if (k === "Escape") {
      if (!this.source) return;
      this.hide();
      this.el.announcer.say("Read-off cursor hidden.", true);
    } else if (NAV.test(k) || k === "Enter") {
      if (!this.source || !this.pos) this.pos = this.reader.start(m);
      else if (k === "Enter") {
        if (this.reader.activate(this.pos)) {
          e.preventDefault();
          this.source = "key";
          this.update();
          return; // setParam has said the change
        }
      } else this.pos = this.reader.move(m, this.pos, k, e.shiftKey);
      this.source = "key";
      const g = this.update();
      // A key's own reply is said at once; a held key's repeats at the region's rate, the newest winning.
      if (g) {
        if (e.repeat) this.el.announce(g.speech);
        else this.el.announcer.say(g.speech, true);
      }
    } else return;
    e.preventDefault();
  }

  hide() {
    this.source = "";
    this.overlay.hide();
  }

  /**
   * Redraws the crosshair at its position with the values now; returns the
   * reading. One that cannot have changed (same key, same colours, shown) is
   * not read again: a still cursor on the response costs a frame nothing.
   */
  update() {
    const el = this.el;
    const m = el.shown.includes(this.reader.panel) && this.pos ? this.reader.map() : null;
    if (!m) {
      this.overlay.hide();
      this.last = null;
      return null;
    }
    const key = this.reader.key(this.pos);
    if (key && this.last?.key === key && this.last.colors === el.colors && !this.overlay.root.hidden) return this.last.g;
    const g = this.reader.read(m, this.pos);
    this.lastX = g.x;
    this.overlay.show(g, el.colors, this.reader.surface().scale);
    this.last = { key, colors: el.colors, g };
    return g;
  }
}

/** The cursors of the chart, response, transmissibility and phase plots of element `el`, each made on its plot's first use (tools/index.js). */
export class Cursors {
  constructor(el) {
    this.el = el;
    /** @type {PlotCursor[]} */
    this.list = [];
    /** By panel name, for tests and the page. @type {Record<string, PlotCursor>} */
    this.byPanel = {};
  }
  /** A cursor for panel `name` (one of the plots), once its panel is made. @param {string} name */
  attach(name) {
    if (this.byPanel[name]) return this.byPanel[name];
    const c = new PlotCursor(this.el, name === "chart" ? new ChartReader(this.el) : new RatioReader(this.el, /** @type {any} */ (name)));
    this.list.push(c);
    this.byPanel[name] = c;
    return c;
  }
  /** Hides every cursor (before printing: a still has no pointer over it). */
  hide() {
    for (const c of this.list) c.hide();
  }
  /** After the element's draw: each shown cursor follows its plot (nothing to do for hidden ones). */
  draw() {
    for (const c of this.list) if (c.source) c.update();
  }
}
