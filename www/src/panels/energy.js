// The energy panel: where the energy of the vertical motion comes from and
// where it goes, the way the course notebook books it (T, U and the
// dashpot's R), with the numbers the Rust core keeps (src/energy.rs; JS only
// draws):
//
//   E_v = ½ m_T Δẏ² + ½ k Δy²             energy of the vertical motion, J
//   W   = ∫ m_c e (θ̇² sin θ − θ̈ cos θ) Δẏ dt   work the motor's unbalance does on it, J
//   D   = ∫ c Δẏ² dt                        energy the dashpot turns into heat, J
//   E_v(t) − E_v(0) = W − D + (jumps made by parameter changes)
//
// E_v(0) is read at each reset here, from the state, so the balance shown is
// a check between two independent things: the energy of the state now, and
// the integrals the integrator accumulated on the way. Over whole cycles at
// steady state the motor's power and the dashpot's match, both ½ c ω² X²:
// the panel shows their means over the whole drum periods that fit in the
// last ~4 s. That window starts between two frames; W and D there come from
// the cubic Hermite through the frames on either side, with the powers as
// slopes (error ~ (θ̇ h)⁴/384 for a frame of h s).
//
// One crossing per frame: `energyRecord()` fills nine numbers in wasm memory.
//
// The bars follow every frame; the numbers are written on the readouts'
// shared clock while the run plays (src/loop.js: every 250 ms, in every
// widget's same frame), and at once when it stands still, starts again or is
// painted whole (so a repaint shows the numbers of the state it shows). Sixty new strings a second cannot be read,
// and each costs a text rendering (about 0.15 ms a string in Firefox and
// WebKit): with every panel shown they were most of the widget's frame.

import { stampLabel, textSize, labelWidth, TextSlot } from "../draw/label.js";
import { Layer, restoreRect } from "../draw/canvas.js";
import { fmt } from "../numbers.js";
import { canvasDom, setText } from "../dom.js";

const FIELDS = 9; // [T, U, E_v, W, D, parameterWork, P_motor, P_damping, rotor]
const HISTORY = 512; // frame ends kept for the mean powers (8.5 s at 60 frames/s)
const STRIDE = 5; // t, W, D, P_motor, P_damping
const SPAN = 4; // s: the mean powers' window, in whole drum periods

/** Joules (or watts) with 4 significant digits. */
const j = (v, unit = "J") => `${fmt(v, 4)} ${unit}`;

export class EnergyPanel {
  constructor() {
    this.e0 = NaN;
    this.hist = new Float64Array(STRIDE * HISTORY);
    this.n = 0;
    this.slots = Array.from({ length: 12 }, () => new TextSlot());
    /** The lines of words under the bars as last laid out: [text, baseline y, colour], CSS px. @type {[string, number, string][]} */
    this.lines = [];
    /** The words that stay, and the rectangles the last frame drew over them (CSS px). */
    this.layer = new Layer();
    /** @type {{x: number, y: number, w: number, h: number}[]} */
    this.rects = []; // the bars the last frame drew
    /** Each text slot's words as drawn, and where (CSS px; null: nothing). @type {({text: string, again: boolean, x: number, y: number, w: number, h: number} | null)[]} */
    this.texts = Array.from({ length: 12 }, () => null);
    this.drawnT = NaN; // the simulated time of the last draw
    /** The numbers last drawn, for the description and tests. */
    this.last = { W: NaN, D: NaN, dE: NaN, jumps: NaN, residual: NaN, pIn: NaN, pOut: NaN, span: 0, T: NaN, U: NaN, rotor: NaN };
  }

  /** A new run: E_v(0) from its first record, and no history. */
  reset() {
    this.e0 = NaN;
    this.n = 0;
  }

  /** The record now. @param {WebAssembly.Memory} memory @param {{energyRecord(): number}} sim */
  read(memory, sim) {
    return new Float64Array(memory.buffer, sim.energyRecord(), FIELDS);
  }

  /**
   * Books the record at time `t` (every frame) and draws the panel.
   * @param {import("../draw/canvas.js").Surface} s @param {Record<string, string>} c colours
   * @param {Float64Array} r the energy record @param {{t: number, speed: number, theory: number, newText: boolean}} o the drum speed now, rad/s; theory: ½ c ω² X², W;
   *   newText: a readout tick (numbers may change while time runs on)
   */
  draw(s, c, r, o) {
    const [T, U, ev, W, D, jumps, pm, pd, rotor] = r;
    if (Number.isNaN(this.e0) && o.t === 0) this.e0 = ev;
    if (Number.isNaN(this.e0)) this.e0 = ev - (W - D + jumps); // joined mid-run: from the books
    const h = this.hist;
    const last = ((this.n - 1 + HISTORY) % HISTORY) * STRIDE;
    if (!this.n || o.t > h[last]) {
      const k = (this.n % HISTORY) * STRIDE;
      h.set([o.t, W, D, pm, pd], k);
      this.n++;
    }
    const [span, w0, d0] = this.window(o.t, o.speed);
    const dE = ev - this.e0;
    const L = (this.last = {
      W,
      D,
      dE,
      jumps,
      residual: dE - (W - D + jumps),
      pIn: span > 0 ? (W - w0) / span : NaN,
      pOut: span > 0 ? (D - d0) / span : NaN,
      span,
      T,
      U,
      rotor,
    });

    const { ctx, width: w, height: hh } = s;
    if (!(w > 0 && hh > 0)) return;
    const size = textSize(w);
    const books = !Number.isNaN(W);
    /** @type {[string, number, string][]} */
    const rows = [
      ["motor work W", W, c.accent],
      ["dashpot loss D", D, c.warn],
      ["stored E_v − E_v(0)", dE, c.ok],
    ];
    const labelW = Math.min(w * 0.36, size * 11);
    const rowH = Math.max(size * 1.7, Math.min(hh * 0.16, size * 2.4));
    // The words that stay (row names, or why there are no books) are drawn
    // once into a layer; each frame only the rectangles the bars and numbers
    // covered are restored from it, and those are drawn again.
    const layer = this.layer;
    const k = s.scale;
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    const fresh = layer.stale(s, `${size}:${c.fg}:${c.muted}:${books}:${rowH}:${c.accent}:${c.warn}:${c.ok}`);
    // New numbers: on the readout clock while time runs on, at once when it does not (paused, a step, a reset).
    const still = !(o.t > this.drawnT); // no time passed since the last draw: paused, or a reset
    this.drawnT = o.t;
    const newText = fresh || still || o.newText;
    const restore = (r) => restoreRect(s, layer.canvas, r);
    if (fresh) {
      const g = layer.ctx;
      if (!books) {
        stampLabel(g, "No energy bookkeeping while the feet may leave the floor:", 8, size * 1.6, k, { size, color: c.muted });
        stampLabel(g, "untick “Feet may leave the floor” to see it.", 8, size * 3.1, k, { size, color: c.muted });
      } else rows.forEach(([label], i) => stampLabel(g, label, 8, rowH * (i + 0.6) + size * 0.35, k, { size, color: c.fg }));
      ctx.clearRect(0, 0, s.canvas.width, s.canvas.height);
      ctx.drawImage(layer.canvas, 0, 0);
      this.texts.fill(null);
    } else {
      for (const r of this.rects) restore(r);
      // Words that will change go. Words a restored bar reached into (a long number, such as
      // 6.5 × 10⁻⁶ J) are drawn again, the same words until the next new numbers.
      const hit = (t) => this.rects.some((r) => r.x < t.x + t.w && t.x < r.x + r.w && r.y < t.y + t.h && t.y < r.y + r.h);
      this.texts.forEach((t, i) => {
        if (!t) return;
        if (newText) {
          restore(t);
          this.texts[i] = null;
        } else if (hit(t)) {
          restore(t);
          t.again = true;
        }
      });
    }
    s.reset();
    /** @type {{x: number, y: number, w: number, h: number}[]} */
    const rects = (this.rects = []);
    if (!books) return;
    // Text slot i: drawn when there are new numbers, drawn again (the same words) where a
    // bar was restored over it, else left as it is.
    const put = (i, text, x, y, align = "left", color = c.fg) => {
      const t = this.texts[i];
      if (t && !t.again) return;
      const words = t ? t.text : text;
      this.slots[i].draw(ctx, words, x, y, k, { size, align, color });
      this.texts[i] = { text: words, again: false, ...this.slots[i].drawn };
    };
    const valueW = size * 6.5;
    const x0 = 8 + labelW;
    const len = Math.max(20, w - x0 - valueW - 8);
    const scale = Math.max(Math.abs(W), Math.abs(D), Math.abs(dE), 1e-300);
    rows.forEach(([, v, color], i) => {
      const y = rowH * (i + 0.6);
      const bar = { x: x0, y: y - size * 0.45, w: Math.max((Math.abs(v) / scale) * len, 1), h: size * 0.9 };
      if (v < 0 && bar.w > 3) {
        // A loss of stored energy: the bar's outline only, so it does not read as a gain as large.
        ctx.strokeStyle = color;
        ctx.lineWidth = 1.5;
        ctx.strokeRect(bar.x + 0.75, bar.y + 0.75, bar.w - 1.5, bar.h - 1.5);
      } else {
        ctx.fillStyle = color;
        ctx.fillRect(bar.x, bar.y, bar.w, bar.h);
      }
      rects.push(bar);
      put(i, j(v), x0 + len + valueW, y + size * 0.35, "right");
    });
    // The lines of words under the bars, laid out when there are new numbers:
    // one that does not fit the width is cut in two where `cut` says, the
    // second part indented (a phone's column). Slots 3 on, one per line.
    if (newText) {
      const balance = Math.abs(L.residual) <= 1e-9 * Math.max(scale, 1e-12);
      /** @type {[string, string, string][]} text, where to cut it, colour */
      const said = [[`E_v − E_v(0) − (W − D${jumps ? " + changes" : ""}) = ${fmt(L.residual, 2)} J${balance ? ": the books balance" : ""}`, ": ", balance ? c.muted : c.warn]];
      if (span > 0) said.push([`mean power over the last ${fmt(Math.round((span * o.speed) / (2 * Math.PI)))} cycles: motor ${j(L.pIn, "W")}, dashpot ${j(L.pOut, "W")}`, ": ", c.fg]);
      else if (!(o.speed > 0)) said.push(["the drum stands still: the motor puts in nothing", "", c.fg]);
      if (Number.isFinite(o.theory) && o.speed > 0) said.push([`steady state, theory: both ½ c ω² X² = ${j(o.theory, "W")}`, ": ", c.muted]);
      said.push([`T = ${j(T)}, U = ${j(U)} (T includes the drum's ${j(rotor)})`, " (", c.muted]);
      // Measured with the digits as 0, so a new number seldom asks for a new measurement.
      const fits = (t) => labelWidth(null, t.replace(/[0-9]/g, "0"), size) <= w - 16;
      this.lines = [];
      let y = rowH * 3.6;
      for (const [text, cut, color] of said) {
        const at = cut ? text.indexOf(cut) : -1;
        // ": " ends the first part; " (" starts the second.
        const opens = cut.startsWith(" ");
        const parts = fits(text) || at < 0 ? [text] : [opens ? text.slice(0, at) : text.slice(0, at + cut.trimEnd().length), `\u2003${text.slice(at + (opens ? 1 : cut.length))}`];
        for (const part of parts) {
          if (y < hh && this.lines.length + 3 < this.slots.length) this.lines.push([part, y, color]);
          y += size * 1.5;
        }
      }
    }
    this.lines.forEach(([text, y, color], i) => put(3 + i, text, 8, y, "left", color));
  }

  /**
   * The window for the mean powers: the whole drum periods that fit in the
   * last SPAN s of history (or in what there is), ending now. Returns its
   * length and W, D at its start; [0, NaN, NaN] with the drum at rest or
   * less than a period kept.
   * @returns {[number, number, number]}
   */
  window(t, speed) {
    const held = Math.min(this.n, HISTORY);
    if (!(speed > 0) || held < 2) return [0, NaN, NaN];
    const h = this.hist;
    const at = (i) => ((this.n - held + i) % HISTORY) * STRIDE; // i = 0: the oldest held
    const period = (2 * Math.PI) / speed;
    const cycles = Math.floor(Math.min(SPAN, t - h[at(0)]) / period);
    if (cycles < 1) return [0, NaN, NaN];
    const start = t - cycles * period;
    // The frames a, b around the start, and the cubic Hermite between them.
    let b = held - 1;
    while (b > 0 && h[at(b - 1)] > start) b--;
    const ka = at(Math.max(0, b - 1));
    const kb = at(b);
    const dt = h[kb] - h[ka];
    if (!(dt > 0)) return [t - h[kb], h[kb + 1], h[kb + 2]];
    const u = (start - h[ka]) / dt;
    const herm = (y0, y1, m0, m1) => {
      const u2 = u * u;
      const u3 = u2 * u;
      return (2 * u3 - 3 * u2 + 1) * y0 + (u3 - 2 * u2 + u) * dt * m0 + (-2 * u3 + 3 * u2) * y1 + (u3 - u2) * dt * m1;
    };
    return [t - start, herm(h[ka + 1], h[kb + 1], h[ka + 3], h[kb + 3]), herm(h[ka + 2], h[kb + 2], h[ka + 4], h[kb + 4])];
  }

  /** The panel in words, for its canvas's description. */
  describe() {
    const L = this.last;
    if (Number.isNaN(L.W)) return "No energy bookkeeping while the feet may leave the floor.";
    const books = `Since the reset the motor did ${j(L.W)} of work on the vertical motion and the dashpot dissipated ${j(L.D)}; the stored energy changed by ${j(L.dE)}.`;
    // No whole drum period to average over (the drum at rest, or less than a turn so far): no mean powers to say.
    if (!(L.span > 0)) return books;
    return `${books} Over the last ${fmt(L.span, 3)} s of whole drum periods the motor put in ${j(L.pIn, "W")} on average and the dashpot took out ${j(L.pOut, "W")}.`;
  }
}

/**
 * The energy panel (src/panels/index.js has the interface). Loaded on demand.
 * @param {any} host the element @param {HTMLElement} box @param {string} id
 */
export function make(host, box, id) {
  const [canvas, words] = canvasDom(id, "energy", "Energy of the vertical motion: motor work, dashpot loss and the energy stored");
  box.append(canvas, words);
  const surface = host.surfaceFor(canvas);
  const plot = new EnergyPanel();
  const o = { t: 0, speed: 0, theory: 0, newText: true };
  return {
    name: "energy",
    surface,
    plot,
    /** @param {import("./index.js").Frame} f */
    draw(f) {
      const { sim, p, speed } = f;
      const x = f.xNow;
      o.t = sim.time;
      o.speed = speed;
      o.theory = 0.5 * p.damping * speed * speed * x * x; // the mean power at steady state, ½ c ω² X²
      o.newText = f.tick.readouts;
      plot.draw(surface, f.colors, plot.read(host.memory, sim), o);
    },
    reset: () => plot.reset(),
    describe: () => setText(words, plot.describe()),
  };
}
