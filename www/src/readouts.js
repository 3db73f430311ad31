// The widget's numbers as text: ω_n, ζ, θ̇, r, m_T, F_0, X (theory and
// measured), φ, F_floor now, its steady amplitude F_T and the weight, the static sag
// m_T g / k and y_eq, in the readout list and the compact bar's summary.
// Every value goes through numbers.js, so none prints with 17 digits, and
// X = ∞ at undamped resonance reads as growth in proportion to t, at its rate.
//
// "hops!" is a stable flag (HopFlag), not the sign of F_floor at the instant
// of a refresh, which flickered once a cycle: it is on while the steady
// floor-force amplitude at the drum speed now exceeds the weight, or while the
// floor force went below zero within the last two drum periods (a transient),
// and it goes off only after neither has held for OFF_DELAY of wall time.

import { fmt, amplitude, mm, whole } from "./numbers.js";
import { RPM } from "./fields.js";
import { setText } from "./dom.js";
import { PACE_OK } from "./loop.js";

const OFF_DELAY = 1000; // ms

export class HopFlag {
  constructor() {
    this.on = false;
    this.lastSeen = -Infinity;
  }
  reset() {
    this.on = false;
    this.lastSeen = -Infinity;
  }
  /**
   * @param {number} floorAmplitude steady F_T at the drum speed now, N
   * @param {number} weight m_T g, N
   * @param {number} minFloor the least floor force over the last two drum periods, N
   * @param {number} now wall clock, ms
   */
  update(floorAmplitude, weight, minFloor, now) {
    // An infinite steady amplitude (undamped resonance) has not happened yet: the growing motion's own floor force decides.
    if ((Number.isFinite(floorAmplitude) && floorAmplitude > weight) || minFloor < 0) this.lastSeen = now;
    this.on = now - this.lastSeen < OFF_DELAY;
    return this.on;
  }
}

/** The least floor force in the buffer over the last `span` s of simulated time. @param {import("./panels/chart.js").SampleBuffer} buf */
export function minFloorOver(buf, span) {
  if (!buf.length) return Infinity;
  const last = buf.data.t[buf.at(buf.length - 1)];
  let min = Infinity;
  for (let k = buf.firstAfter(last - span); k < buf.length; k++) min = Math.min(min, buf.data.floor[buf.at(k)]);
  return min;
}

/** The steady floor-force amplitude X √(k² + (c θ̇)²) at drum speed `w`, N. */
export function floorAmplitudeAt(sim, p, w) {
  const x = sim.steadyAmplitudeAt(w);
  return x === 0 ? 0 : x * Math.hypot(p.stiffness, p.damping * w);
}

/**
 * Writes the readouts into the widget's `[data-out]` elements (each by its
 * text node's data, so nothing is replaced).
 * @param {(sel: string) => HTMLElement} $ the widget's query function
 * @param {{drumSpeedNow: number, floorForce: number, inContact: boolean, clearance: number, hopCount: number, lastImpactSpeed: number, steadyAmplitudeAt(w: number): number, phaseAt(w: number): number}} sim
 * @param {{naturalFrequency: number, dampingRatio: number, totalMass: number, forcingAmplitude: number, frequencyRatio: number, equilibrium: number, liftOffSpeed: number}} d derived values
 * @param {Record<string, any>} p parameters (numbers, and the word floorContact)
 * @param {number} measured the amplitude measured from the motion, m (NaN if none yet)
 * @param {boolean} hop whether the machine hops (HopFlag)
 * @param {{phase: number, decrement: {decrement: number, peaks: number}}} [motion] measured from the motion (measure.js): the phase lag, rad, and the free vibration's decrement
 */
export function writeReadouts($, sim, d, p, measured, hop, motion = { phase: NaN, decrement: { decrement: NaN, peaks: 0 } }) {
  const speed = sim.drumSpeedNow;
  const r = fmt(speed / d.naturalFrequency);
  const x = amplitude(sim.steadyAmplitudeAt(speed), growthRate(d, speed));
  const xm = mm(measured);
  const ff = sim.floorForce;
  const weight = d.totalMass * p.gravity;
  const ft = floorAmplitudeAt(sim, p, speed);
  const out = (k, v) => setText($(`[data-out="${k}"]`), v);
  out("wn", `${fmt(d.naturalFrequency)} rad/s · ${whole(d.naturalFrequency * RPM)} rpm`);
  out("zeta", fmt(d.dampingRatio));
  out("speed", `${fmt(speed)} rad/s · ${whole(speed * RPM)} rpm`);
  out("r", r);
  out("mt", `${fmt(d.totalMass)} kg`);
  out("f0", `${whole(p.clothesMass * p.eccentricity * speed * speed)} N`);
  out("x", x);
  out("xm", xm);
  out("phase", `${whole((sim.phaseAt(speed) * 180) / Math.PI)}°`);
  out("floor", `${whole(ff)} N${hop ? " — hops!" : ""}`);
  out("ft", `${whole(ft)} N`);
  out("phasem", Number.isFinite(motion.phase) ? `${whole((motion.phase * 180) / Math.PI)}°` : "—");
  // The decrement belongs to a free vibration: shown while the drum is at rest.
  const free = !(speed > 0);
  $('[data-readout="delta"]').hidden = !free;
  if (free) {
    const z = d.dampingRatio;
    const theory = z < 1 ? fmt((2 * Math.PI * z) / Math.sqrt(1 - z * z), 4) : "∞ (ζ ≥ 1)";
    const m = motion.decrement;
    // Measured from the peaks, then the closed form 2πζ/√(1 − ζ²).
    out("delta", `${Number.isFinite(m.decrement) ? fmt(m.decrement, 4) : "—"} (theory ${theory})`);
  }
  out("weight", `${whole(weight)} N`);
  out("sag", mm(weight / p.stiffness));
  out("yeq", mm(d.equilibrium));
  out("liftoff", Number.isFinite(d.liftOffSpeed) ? `${fmt(d.liftOffSpeed)} rad/s · ${whole(d.liftOffSpeed * RPM)} rpm` : "never (no unbalance)");
  // Only a machine whose feet may leave the floor has a flight to report.
  const mayFly = p.floorContact === "unilateral";
  $('[data-readout="flight"]').hidden = !mayFly;
  if (mayFly) {
    const where = sim.inContact ? "on the floor" : `in the air, ${mm(sim.clearance)} above it`;
    const hops = sim.hopCount === 1 ? "1 hop" : `${whole(sim.hopCount)} hops`;
    out("flight", `${where} · ${hops}${sim.hopCount ? `, landing at ${fmt(sim.lastImpactSpeed)} m/s` : ""}`);
  }
  $('[data-out="floor"]').classList.toggle("hop", hop);
  const summary = $('[data-out="summary"]');
  const sum = (k, v) => setText($(`[data-sum="${k}"]`), v);
  sum("r", r);
  sum("x", x);
  sum("xm", xm);
  sum("floor", `${whole(ff)} N${hop ? " (hops!)" : ""}`);
  summary.classList.toggle("hop", hop);
  return { ft, weight };
}

/**
 * Says, beside the transport buttons, when the page draws too few frames for
 * the simulation to keep real time (see loop.js). Not announced: it would
 * take the live region from what the motion does, and it is there to read.
 * @param {(sel: string) => Element[]} all the widget's elements matching a selector
 * @param {{ratio: number, fps: number}} p the loop's pace
 * @param {boolean} playing
 */
export function writePace(all, p, playing) {
  const slow = playing && p.ratio < PACE_OK;
  for (const el of all('[data-out="pace"]')) {
    /** @type {HTMLElement} */ (el).hidden = !slow;
    if (slow) setText(el, `Slower than real time: ${whole(p.ratio * 100)} % (this browser draws ${p.fps.toFixed(p.fps < 10 ? 1 : 0)} frames/s)`);
  }
}

/**
 * How fast the amplitude grows at undamped resonance, m/s: the forced motion
 * at θ̇ = ω_n is Δy = (F0 / (2 m_T ω_n)) t sin(ω_n t − π/2) (plus the free
 * motion from the initial state, which stays bounded), F0 = m_c e θ̇².
 * @param {{naturalFrequency: number, totalMass: number, forcingAmplitude: number, frequencyRatio: number}} d
 * @param {number} speed the drum speed now, rad/s
 */
export function growthRate(d, speed) {
  const target = d.frequencyRatio * d.naturalFrequency; // the speed d.forcingAmplitude is at
  const f0 = target > 0 ? d.forcingAmplitude * (speed / target) ** 2 : 0;
  return f0 / (2 * d.totalMass * d.naturalFrequency);
}
