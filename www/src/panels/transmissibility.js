// The transmissibility panel: TR(r) = F_T / F0 and r² TR(r) on a log scale,
// with the isolation region beyond r = √2 (the plot is ratio-plot.js). Loaded
// on demand (src/panels/index.js).
//
// Measured: the transmitted amplitude X_measured √(k² + (cθ̇)²) over m_c e θ̇².

import { makeRatio, transmissibilityOf } from "./ratio-plot.js";
import { fmt } from "../numbers.js";

/** @param {any} host @param {HTMLElement} box @param {string} id */
export const make = (host, box, id) =>
  makeRatio(
    "transmissibility",
    "Transmissibility and transmitted force against frequency ratio",
    {
      theory: (f) => f.sim.transmissibilityAt(f.speed),
      measured: (f) => transmissibilityOf(f.p, f.measured, f.speed),
      trail: (r, x, host) => transmissibilityOf(host.current, x, r * host.derived.naturalFrequency),
      say: (plot) => {
        const { r, theory, measured } = plot.now;
        return (
          `Transmissibility TR, the floor-force amplitude over the unbalance force, against the frequency ratio r from ${fmt(plot.rMin)} to ${fmt(plot.rMax)}, on a log scale; below 1 beyond r = √2, where the feet isolate the floor. ` +
          (Number.isFinite(r) ? `Now r = ${fmt(r)}, where TR is ${fmt(theory)}${Number.isFinite(measured) ? ` and ${fmt(measured)} measured from the motion` : ""}.` : "")
        );
      },
    },
    host,
    box,
    id,
  );
