// The widget's one live region, and the events of a run worth saying aloud.
//
// Announcer: every message goes through one polite region. What the run does
// by itself is said at most once every GAP ms, a message still waiting being
// replaced by a newer one (which describes what is on screen); the reply to a
// student's own change is said at once (a dragged slider's each step replaces
// the last, and a polite region reads the newest when the reader is free).
//
// RunWatch: from the readouts' refresh (four times a second, not per frame),
// what a student would want to hear without looking: the drum speed crossing
// ω_n while it ramps, the peak of the measured amplitude during a spin-up
// (once it has fallen below PEAK_DROP of its largest value past resonance),
// and each onset of hopping (the stable flag of readouts.js).

import { fmt, mm } from "./numbers.js";

const GAP = 1500; // ms between messages
const PEAK_DROP = 0.8;

export class Announcer {
  /** @param {HTMLElement} region */
  constructor(region) {
    this.region = region;
    this.last = -Infinity;
    this.timer = 0;
    this.waiting = "";
  }

  /**
   * Says `text` as soon as the rate allows (replacing any message still
   * waiting); `now`: at once, for the reply to a student's own action.
   * @param {string} text
   */
  say(text, now = false) {
    this.waiting = text;
    const wait = this.last + GAP - performance.now();
    if (now || wait <= 0) this.flush();
    else if (!this.timer) this.timer = window.setTimeout(() => this.flush(), wait);
  }

  flush() {
    clearTimeout(this.timer);
    this.timer = 0;
    if (!this.waiting) return;
    // The same text twice is not re-read by every screen reader: a no-break space tells them apart.
    const text = this.waiting === this.region.textContent ? `${this.waiting}\u00a0` : this.waiting;
    this.region.textContent = text;
    this.waiting = "";
    this.last = performance.now();
  }

  stop() {
    clearTimeout(this.timer);
    this.timer = 0;
  }
}

export class RunWatch {
  constructor() {
    this.reset();
  }

  reset() {
    this.r = NaN;
    this.peak = 0;
    this.peakR = NaN;
    this.peakSaid = false;
    this.crossed = false;
    this.hopping = false;
  }

  /**
   * One refresh: returns the sentences to say (usually none).
   * @param {{speed: number, target: number, wn: number, measured: number, hopping: boolean, floorAmplitude: number, weight: number}} s
   */
  update({ speed, target, wn, measured, hopping, floorAmplitude, weight }) {
    const out = [];
    const r = speed / wn;
    const ramping = Math.abs(speed - target) > 1e-9 * Math.max(1, target);
    if (ramping && Number.isFinite(this.r) && (this.r < 1) !== (r < 1)) {
      this.crossed = true;
      this.peak = 0;
      this.peakSaid = false;
      out.push(`Crossing resonance: drum speed ${fmt(speed)} rad/s passes ω n = ${fmt(wn)} rad/s; amplitude now ${mm(measured)}.`);
    }
    if (this.crossed && !this.peakSaid && Number.isFinite(measured)) {
      if (measured > this.peak) {
        this.peak = measured;
        this.peakR = r;
      } else if (measured < PEAK_DROP * this.peak) {
        this.peakSaid = true;
        out.push(`Peak amplitude ${mm(this.peak)} at r = ${fmt(this.peakR)}; now ${mm(measured)}.`);
      }
    }
    if (hopping && !this.hopping) {
      out.push(
        `The machine hops: the floor force swings below zero (floor-force amplitude ${fmt(floorAmplitude)} N, weight ${fmt(weight)} N), so the feet would leave the floor and the model’s no-lift-off assumption fails.`,
      );
    }
    this.hopping = hopping;
    this.r = r;
    return out;
  }
}
