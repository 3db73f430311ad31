// The chart's samples: evenly spaced in simulated time, taken by the
// simulation itself. Per frame one `advanceSampled` call advances to the
// frame's end, stopping exactly at each sample time on a grid anchored at
// t = 0, and leaves the records [t, Δy, F_floor, forcing, θ̇, X(θ̇)] in wasm
// memory, read here through a Float64Array view made anew each time (memory
// may have grown). While the drum speed changes, the amplitude measured from
// the motion is traced over the response curve.
//
// The measured amplitude is the instantaneous one, read from the state at
// the end of each frame and plotted at the drum speed θ̇ of that same
// instant. Near the drum's frequency the motion is Δy = Re W, W = Z e^{iθ},
// with Z a slowly changing complex amplitude (the forced motion, and near
// resonance also the free motion at ω_n, whose frequency is then close to
// θ̇: they add into one Z that swells and fades as they beat). Then
// Ẇ = (λ + iθ̇) W with λ = d(ln Z)/dt = a + ib (a: relative growth rate, b:
// drift of the phase), so from Δy = Re W and Δẏ = a Re W − (θ̇ + b) Im W,
//   |Z| = √(Δy² + ((Δẏ − a Δy)/(θ̇ + b))²).
// With λ = 0 this is √(Δy² + (Δẏ/θ̇)²), exact for a steady sinusoid at θ̇;
// while the amplitude grows (a spin-up: a/θ̇ is 0.06 at r = 0.5) it would
// ripple by ±a/2θ̇ at twice the drum frequency, so λ is measured from the
// motion: the change of ln Z̃ over the last half period, Z̃ the estimate with
// λ = 0, over which that ripple comes back to the same phase and cancels.
// No window is looked back over for the amplitude itself, so nothing lags:
// the largest |Δy| of the last periods, plotted at the speed mid-window (as
// before), put each point too far left while the amplitude grew, above the
// theory curve before resonance.

import { SampleBuffer } from "./panels/chart.js";
import { RunRecord } from "./record.js";
import { PeakTracker, phaseLag } from "./measure.js";
import { NUMERIC_PARAM_KEYS } from "./attributes.js";

const RECORD = 6; // t, Δy, F_floor, forcing, θ̇, X(θ̇): see Simulation.advanceSampled
const CHART_WALL_SECONDS = 5; // the chart shows about this much wall-clock history
const FASTEST_DRUM = 180; // rad/s, the drum-speed slider's end
const MEASURED_FROM = 0.25; // r below which no amplitude is measured: see amplitudeNow
const SAMPLES_PER_WINDOW = 1200; // at most, for the default window (5 wall-clock seconds)
const MOST_SAMPLES = 6000; // at most, for a longer fixed window (the `window` attribute)
/** The `window` attribute's range, s of simulated time. */
export const WINDOW = { min: 0.005, max: 60 };
const SHADOW = 4096; // a shadow machine's samples kept by index (more than a frame's samples)
const HISTORY = 512; // frame-end states kept for the growth rate (half a period at 60 frames/s down to θ̇ ≈ 0.4 rad/s)

export class Sampling {
  constructor() {
    this.samples = new SampleBuffer(MOST_SAMPLES + 1200); // a window and some frames more
    /** Every sample since the last reset, for the CSV (see csv.js). */
    this.record = new RunRecord();
    /**
     * With feet that may leave the floor: the same run with the feet glued
     * down (floorContact "fixed"), stepped alongside on the same sample grid
     * so the chart can show the floor force the notebook's model would give.
     * The element owns its machine (creates it at a reset, keeps its parameters).
     */
    this.glued = new Shadow();
    /** The machine compared against (see compare.js), stepped the same way. */
    this.compare = new Shadow();
    /** The peaks of Δy, for the logarithmic decrement (see measure.js). */
    this.peaks = new PeakTracker();
    /** A window fixed by the page, s of simulated time, or null (5 wall-clock seconds' worth). */
    this.fixedWindow = /** @type {number | null} */ (null);
    this.step = 0.005; // s of simulated time between samples
    this.window = CHART_WALL_SECONDS; // s of simulated time the chart shows
    this.index = 0; // the next sample is at index · step
    this.timeScale = 1;
    this.lastTrail = -Infinity;
    // Frame-end estimates Z̃ (t, Re, Im) for the growth rate λ: see above.
    this.history = new Float64Array(3 * HISTORY);
    this.historyN = 0;
    // The state at the end of the last advance (or measurement), read once.
    this.end = { t: 0, w: 0, y: 0, v: 0, theta: 0 };
  }

  /** Reads the simulation's state once into `this.end`. */
  read(sim) {
    const e = this.end;
    e.t = sim.time;
    e.w = sim.drumSpeedNow;
    e.y = sim.displacement;
    e.v = sim.velocity;
    e.theta = sim.drumAngle;
    return e;
  }

  /**
   * A new grid for time scale `s` (simulated s per wall s) from simulated
   * time `now`; the chart's samples are cleared (the run's record goes on).
   */
  setTimeScale(s, now) {
    // About 24 samples per cycle of the fastest drum the sliders reach, at
    // most 1200 per window of 5 wall-clock seconds; slow motion needs far
    // fewer. A longer fixed window keeps that density, up to 6000 samples.
    const span = this.fixedWindow ?? CHART_WALL_SECONDS * s;
    const most = Math.min(MOST_SAMPLES, SAMPLES_PER_WINDOW * Math.max(1, span / (CHART_WALL_SECONDS * s)));
    const n = Math.round(Math.min(most, Math.max(300, (24 * span * FASTEST_DRUM) / (2 * Math.PI))));
    const step = span / n;
    if (!(step > 0 && Number.isFinite(now / step))) throw new Error(`time scale ${s} gives no usable sample interval`);
    this.timeScale = s;
    this.window = span;
    this.step = step;
    this.index = Math.ceil(now / step);
    this.glued.index = this.compare.index = this.index;
    this.samples.clear();
  }

  /**
   * Fixes the chart's window to `w` s of simulated time (null: back to 5
   * wall-clock seconds' worth at the time scale), from simulated time `now`.
   * @param {number | null} w
   */
  setWindow(w, now) {
    const was = this.fixedWindow;
    this.fixedWindow = w;
    try {
      this.setTimeScale(this.timeScale, now);
    } catch (err) {
      this.fixedWindow = was;
      throw err;
    }
  }

  /** The comparison is gone: its samples too, so the chart shows none of it. */
  forgetCompare() {
    this.compare.drop();
    this.samples.data.cmpDy.fill(NaN);
    this.samples.data.cmpFloor.fill(NaN);
  }

  /** A new run (a reset): the trace, the growth history and the run's record start afresh. */
  clearTrail() {
    this.record.restart();
    this.peaks.clear();
    this.lastTrail = -Infinity;
    this.historyN = 0;
  }

  /**
   * Advances `sim` by `span` simulated seconds, recording every sample on the
   * way; returns the drum angle turned, rad.
   * @param {import("../pkg/washing_machine_sim.js").Simulation} sim
   * @param {WebAssembly.Memory} memory the wasm instance's memory
   * @param {number} span
   * @param {{drumSpeed: number, naturalFrequency: number, addTrail: (r: number, x: number, replace: boolean) => void} | null} trail
   */
  advance(sim, memory, span, trail) {
    const until = sim.time + span;
    const theta0 = sim.drumAngle;
    this.glued.advance(memory, until, this.step);
    this.compare.advance(memory, until, this.step);
    const most = reach(sim, span);
    for (let calls = 0; calls < 64; calls++) {
      const n = sim.advanceSampled(Math.min(until, sim.time + most), this.step, this.index);
      if (n) this.consume(sim, memory, n);
      this.index += n;
      if (sim.time >= until) break;
    }
    const end = this.read(sim);
    this.remember(end);
    if (trail) this.traceNow(end, trail);
    return end.theta - theta0;
  }

  consume(sim, memory, n) {
    const rec = new Float64Array(memory.buffer, sim.sampleRecords(), n * RECORD);
    for (let o = 0, idx = this.index; o < rec.length; o += RECORD, idx++) {
      const j = this.compare.slot(idx);
      const cd = j < 0 ? NaN : this.compare.dy[j];
      const cf = j < 0 ? NaN : this.compare.floor[j];
      this.samples.push(rec[o], rec[o + 1], rec[o + 2], rec[o + 3], rec[o + 4], rec[o + 5], this.glued.floorAt(idx), cd, cf);
      this.record.push(rec[o], rec[o + 1], rec[o + 2], rec[o + 3], rec[o + 4], rec[o + 5], cd, cf);
      this.peaks.push(rec[o], rec[o + 1]);
    }
  }

  /** Keeps the frame-end estimate Z̃ = (Δy − iΔẏ/θ̇) e^{−iθ}; a jump back in time (reset) forgets the rest. */
  remember({ t, w, y: u, v: dv, theta }) {
    const h = this.history;
    const last = ((this.historyN - 1) % HISTORY) * 3;
    if (this.historyN && !(t > h[last])) this.historyN = t === h[last] ? this.historyN - 1 : 0;
    if (!(w > 0)) return;
    const v = -dv / w;
    const c = Math.cos(theta);
    const s = Math.sin(theta);
    const o = (this.historyN % HISTORY) * 3;
    h[o] = t;
    h[o + 1] = u * c + v * s;
    h[o + 2] = v * c - u * s;
    this.historyN++;
  }

  /** λ = d(ln Z)/dt over about the last half period, [a, b] in 1/s; [0, 0] until there is one. */
  growth(w) {
    const n = Math.min(this.historyN, HISTORY);
    if (!(w > 0) || n < 2) return [0, 0];
    const h = this.history;
    const now = ((this.historyN - 1) % HISTORY) * 3;
    const want = h[now] - Math.PI / w;
    let best = -1;
    for (let k = 1; k < n; k++) {
      const o = ((this.historyN - 1 - k + HISTORY) % HISTORY) * 3;
      if (best < 0 || Math.abs(h[o] - want) < Math.abs(h[best] - want)) best = o;
      if (h[o] < want) break;
    }
    const dt = h[now] - h[best];
    // Too short a span, or the run has not lasted half a period yet: no estimate.
    if (!(dt > 0.75 * (Math.PI / w))) return [0, 0];
    const m0 = Math.hypot(h[best + 1], h[best + 2]);
    const m1 = Math.hypot(h[now + 1], h[now + 2]);
    if (!(m0 > 0 && m1 > 0)) return [0, 0];
    // arg(Z1/Z0), in (−π, π]
    const turn = Math.atan2(h[now + 2] * h[best + 1] - h[now + 1] * h[best + 2], h[now + 1] * h[best + 1] + h[now + 2] * h[best + 2]);
    return [Math.log(m1 / m0) / dt, turn / dt];
  }

  /**
   * The measured amplitude now, m (see the top of this file); NaN below
   * r = θ̇/ω_n = 1/4. There a free motion at ω_n left from the start would
   * count ω_n/θ̇ times too much in Δẏ/θ̇ (a spin-up's first jerk, some
   * microns, read as millimetres near r = 0), while the forced amplitude is
   * under 7 % of m_c e/m_T.
   * @param {number} wn the natural frequency ω_n, rad/s
   */
  amplitudeNow(sim, wn) {
    return this.amplitudeOf(this.read(sim), wn);
  }

  /** The phase lag of Δy behind the forcing measured from the state at the end of the last advance, rad (see measure.js). */
  phaseNow() {
    const { y, v, theta, w } = this.end;
    return phaseLag(y, v, theta, w);
  }

  /** `amplitudeNow` of a state already read. */
  amplitudeOf({ w, y, v }, wn) {
    if (!(w >= MEASURED_FROM * wn && w > 0)) return NaN;
    const [a, b] = this.growth(w);
    const wb = w + b > 0.5 * w ? w + b : w; // a phase drift beyond half of θ̇ is not this motion's: ignore it
    return Math.hypot(y, (v - a * y) / wb);
  }

  /**
   * While the drum speed changes, the measured amplitude now, at r = θ̇/ω_n
   * now. A new point starts at most every 1/100 of the chart window of
   * simulated time; in between the latest point moves with the motion, so it
   * is always the ring drawn at the present speed.
   */
  traceNow(end, trail) {
    const { t, w: speed } = end;
    if (!(Math.abs(speed - trail.drumSpeed) > 1e-9)) return;
    const x = this.amplitudeOf(end, trail.naturalFrequency);
    if (!Number.isFinite(x)) return;
    const fresh = t - this.lastTrail >= this.window / 100;
    if (fresh) this.lastTrail = t;
    trail.addTrail(speed / trail.naturalFrequency, x, !fresh);
  }
}

/**
 * How far one call may step `sim`, s: its `maxStep` (10 s for every ordinary
 * machine, down to about 0.33 s for the fastest ones) when a frame is long (a
 * slow engine, see loop.js), unlimited for an ordinary frame, which is far
 * shorter than any maxStep (no crossing to ask).
 */
function reach(sim, span) {
  // A hair under maxStep: time + maxStep − time can come out an ulp over it, and be refused.
  return span > 0.1 ? sim.maxStep * (1 - 1e-9) : Infinity;
}

/**
 * A second machine stepped alongside the run on the same sample grid (the
 * glued-down model, the comparison): its Δy and floor force kept by sample
 * index for the chart's channels. A refusal to step drops it; the run itself
 * is untouched.
 */
export class Shadow {
  constructor() {
    /** @type {import("../pkg/washing_machine_sim.js").Simulation | null} */
    this.sim = null;
    this.index = 0; // its next sample index
    this.at = new Float64Array(SHADOW).fill(-1); // the sample index each slot holds
    this.dy = new Float64Array(SHADOW);
    this.floor = new Float64Array(SHADOW);
  }

  /** Steps the machine to `until` on the grid of `step` s, keeping its samples. @param {WebAssembly.Memory} memory */
  advance(memory, until, step) {
    const g = this.sim;
    if (!g) return;
    try {
      const most = reach(g, until - g.time);
      for (let calls = 0; calls < 64; calls++) {
        const n = g.advanceSampled(Math.min(until, g.time + most), step, this.index);
        const rec = new Float64Array(memory.buffer, g.sampleRecords(), n * RECORD);
        for (let k = 0; k < n; k++) {
          const j = (this.index + k) % SHADOW;
          this.at[j] = this.index + k;
          this.dy[j] = rec[k * RECORD + 1];
          this.floor[j] = rec[k * RECORD + 2];
        }
        this.index += n;
        if (g.time >= until) break;
      }
    } catch {
      this.drop();
    }
  }

  /** The slot holding sample `idx`, or -1. */
  slot(idx) {
    const j = idx % SHADOW;
    return this.sim && this.at[j] === idx ? j : -1;
  }

  /** Its floor force at sample `idx`, N (NaN if it has none). */
  floorAt(idx) {
    const j = this.slot(idx);
    return j < 0 ? NaN : this.floor[j];
  }

  /** Frees the machine: no more samples. */
  drop() {
    this.sim?.free();
    this.sim = null;
  }
}

/**
 * With feet that may leave the floor, the same run with them glued down,
 * from t = 0 (the chart's dashed comparison); none otherwise.
 * @param {Sampling} sampling @param {any} sim @param {{from: number} | null} runDown
 * @param {new (p: Record<string, any>) => any} Simulation the wasm's class
 */
export function startGlued(sampling, sim, runDown, Simulation) {
  const glued = sampling.glued;
  glued.drop();
  const p = sim.params();
  if (p.floorContact !== "unilateral") return;
  const g = new Simulation({ ...p, floorContact: "fixed", ...(runDown ? { drumSpeed: runDown.from } : {}) });
  if (runDown) g.stopDrum();
  glued.sim = g;
}

/**
 * Keeps the glued-down copy's parameters those of the run `p` (it is dropped
 * when the feet are held down again, or if it refuses them).
 * @param {Sampling} sampling @param {Record<string, any>} p
 */
export function syncGlued(sampling, p) {
  const g = sampling.glued.sim;
  if (!g) return;
  if (p.floorContact !== "unilateral") {
    sampling.glued.drop();
    return;
  }
  const q = g.params();
  /** @type {Record<string, number>} */
  const changes = {};
  for (const k of NUMERIC_PARAM_KEYS) if (!Object.is(q[k], p[k])) changes[k] = p[k];
  try {
    if (Object.keys(changes).length) g.setParams(changes);
  } catch {
    sampling.glued.drop();
  }
}
