// The widget's numbers as text: ω_n, ζ, θ̇, r, X (theory and measured), φ
// and F_floor, in the readout list and the compact bar's summary. Every value
// goes through numbers.js, so none prints with 17 digits, and X = ∞ at
// undamped resonance reads as growth in proportion to t, at its rate.

import { fmt, amplitude, mm, whole } from "./numbers.js";
import { RPM } from "./fields.js";

/**
 * Writes the readouts into the widget's `[data-out]` elements; returns
 * whether the floor force is negative (the machine would hop).
 * @param {(sel: string) => HTMLElement} $ the widget's query function
 * @param {{drumSpeedNow: number, floorForce: number, steadyAmplitudeAt(w: number): number, phaseAt(w: number): number}} sim
 * @param {{naturalFrequency: number, dampingRatio: number, totalMass: number, forcingAmplitude: number, frequencyRatio: number}} d derived values
 * @param {number} measured the amplitude measured from the motion, m (NaN if none yet)
 */
export function writeReadouts($, sim, d, measured) {
  const speed = sim.drumSpeedNow;
  const r = fmt(speed / d.naturalFrequency);
  const x = amplitude(sim.steadyAmplitudeAt(speed), growthRate(d, speed));
  const xm = mm(measured);
  const ff = sim.floorForce;
  const hop = ff < 0;
  const out = (k, v) => ($(`[data-out="${k}"]`).textContent = v);
  out("wn", `${fmt(d.naturalFrequency)} rad/s · ${whole(d.naturalFrequency * RPM)} rpm`);
  out("zeta", fmt(d.dampingRatio));
  out("speed", `${fmt(speed)} rad/s · ${whole(speed * RPM)} rpm`);
  out("r", r);
  out("x", x);
  out("xm", xm);
  out("phase", `${whole((sim.phaseAt(speed) * 180) / Math.PI)}°`);
  const floor = $('[data-out="floor"]');
  floor.textContent = `${whole(ff)} N${hop ? " — hops!" : ""}`;
  floor.classList.toggle("hop", hop);
  const summary = $('[data-out="summary"]');
  summary.textContent = `r = ${r} · X = ${x} · measured ${xm} · F_floor ${whole(ff)} N${hop ? " (hops!)" : ""}`;
  summary.classList.toggle("hop", hop);
  return hop;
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
