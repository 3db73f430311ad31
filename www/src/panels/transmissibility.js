// The transmissibility panel: TR(r) = F_T / F0 and r² TR(r) on a log scale,
// with the isolation region beyond r = √2 (the plot is ratio-plot.js). Loaded
// on demand (src/panels/index.js).
//
// Measured: the transmitted amplitude X_measured √(k² + (cθ̇)²) over m_c e θ̇².

import { makeRatio, transmissibilityOf } from "./ratio-plot.js";

/** @param {any} host @param {HTMLElement} box @param {string} id */
export const make = (host, box, id) =>
  makeRatio(
    "transmissibility",
    "Transmissibility and transmitted force against frequency ratio",
    {
      theory: (f) => f.sim.transmissibilityAt(f.speed),
      measured: (f) => transmissibilityOf(f.p, f.measured, f.speed),
      trail: (r, x, host) => transmissibilityOf(host.current, x, r * host.derived.naturalFrequency),
    },
    host,
    box,
    id,
  );
