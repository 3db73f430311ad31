// The chart's samples: evenly spaced in simulated time, taken by the
// simulation itself. Per frame one `advanceSampled` call advances to the
// frame's end, stopping exactly at each sample time on a grid anchored at
// t = 0, and leaves the records [t, Δy, F_floor, forcing, θ̇, X(θ̇)] in wasm
// memory, read here through a Float64Array view made anew each time (memory
// may have grown). While the drum speed changes, the amplitude measured from
// the motion is traced over the response curve.

import { SampleBuffer } from "./chart.js";

const RECORD = 6; // t, Δy, F_floor, forcing, θ̇, X(θ̇): see Simulation.advanceSampled
const CHART_WALL_SECONDS = 5; // the chart shows about this much wall-clock history
const FASTEST_DRUM = 180; // rad/s, the drum-speed slider's end

export class Sampling {
  constructor() {
    this.samples = new SampleBuffer();
    this.step = 0.005; // s of simulated time between samples
    this.window = CHART_WALL_SECONDS; // s of simulated time the chart shows
    this.index = 0; // the next sample is at index · step
    this.timeScale = 1;
    this.lastTrail = -Infinity;
  }

  /** A new grid for time scale `s` (simulated s per wall s) from simulated time `now`; the samples are cleared. */
  setTimeScale(s, now) {
    // About 24 samples per cycle of the fastest drum the sliders reach, at
    // most 1200 per window; slow motion needs far fewer.
    const n = Math.round(Math.min(1200, Math.max(300, (24 * CHART_WALL_SECONDS * s * FASTEST_DRUM) / (2 * Math.PI))));
    const step = (CHART_WALL_SECONDS * s) / n;
    if (!(step > 0 && Number.isFinite(now / step))) throw new Error(`time scale ${s} gives no usable sample interval`);
    this.timeScale = s;
    this.window = CHART_WALL_SECONDS * s;
    this.step = step;
    this.index = Math.ceil(now / step);
    this.samples.clear();
  }

  clearTrail() {
    this.lastTrail = -Infinity;
  }

  /**
   * Advances `sim` by `span` simulated seconds, recording every sample on the
   * way; returns the drum angle turned, rad.
   * @param {import("../pkg/washing_machine_sim.js").Simulation} sim
   * @param {WebAssembly.Memory} memory the wasm instance's memory
   * @param {number} span
   * @param {{drumSpeed: number, naturalFrequency: number, addTrail: (r: number, x: number) => void} | null} trail
   */
  advance(sim, memory, span, trail) {
    const until = sim.time + span;
    const theta0 = sim.drumAngle;
    for (let calls = 0; calls < 64; calls++) {
      const n = sim.advanceSampled(until, this.step, this.index);
      if (n) this.consume(sim, memory, n, trail);
      this.index += n;
      if (sim.time >= until) break;
    }
    return sim.drumAngle - theta0;
  }

  consume(sim, memory, n, trail) {
    const rec = new Float64Array(memory.buffer, sim.sampleRecords(), n * RECORD);
    for (let o = 0; o < rec.length; o += RECORD) {
      const t = rec[o];
      const speed = rec[o + 4];
      this.samples.push(t, rec[o + 1], rec[o + 2], rec[o + 3], speed, rec[o + 5]);
      if (trail && Math.abs(speed - trail.drumSpeed) > 1e-9 && t - this.lastTrail >= this.window / 100) {
        this.lastTrail = t;
        // The amplitude measured over the last few periods belongs to the
        // speed at the middle of that window, not at its end.
        const mid = this.samples.speedAt(t - this.measureSpan(speed) / 2);
        trail.addTrail(mid / trail.naturalFrequency, this.measuredAmplitude(speed, t));
      }
    }
  }

  /** The window the measured amplitude looks back over: three forcing periods (or 0.3 s), s. */
  measureSpan(speed) {
    return Math.min(Math.max(speed > 0 ? (3 * 2 * Math.PI) / speed : 0.3, 0.3 * this.timeScale), this.window);
  }

  /** Half the peak-to-peak Δy over the measuring span before `now`; NaN until there is one. */
  measuredAmplitude(speed, now) {
    const span = this.measureSpan(speed);
    if (now < span * 0.99) return NaN;
    return this.samples.amplitudeSince(now - span);
  }
}
