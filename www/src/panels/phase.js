// The phase panel: the lag φ(r) = atan2(2ζr, 1 − r²) of the motion behind
// the forcing, 0 to 180°, 90° at r = 1 for every ζ (the plot is
// ratio-plot.js). Loaded on demand (src/panels/index.js).
//
// Measured: the lag read from one state of the motion (measure.js, through
// the sampling's phaseNow), while the amplitude can be measured.

import { makeRatio } from "./ratio-plot.js";
import { fmt, whole } from "../numbers.js";

const DEG = 180 / Math.PI;

/** @param {any} host @param {HTMLElement} box @param {string} id */
export const make = (host, box, id) =>
  makeRatio(
    "phase",
    "Phase lag of the motion behind the forcing against frequency ratio",
    {
      theory: (f) => f.sim.phaseAt(f.speed) * DEG,
      measured: (f) => (Number.isFinite(f.measured) ? host.sampling.phaseNow() * DEG : NaN),
      trail: () => host.sampling.phaseNow() * DEG,
      say: (plot) => {
        const { r, theory, measured } = plot.now;
        return (
          `Phase lag φ of the motion behind the forcing against the frequency ratio r from ${fmt(plot.rMin)} to ${fmt(plot.rMax)}: 0° well below resonance, 90° at r = 1, towards 180° above. ` +
          (Number.isFinite(r) ? `Now r = ${fmt(r)}, where φ is ${whole(theory)}°${Number.isFinite(measured) ? ` and ${whole(measured)}° measured from the motion` : ""}.` : "")
        );
      },
    },
    host,
    box,
    id,
  );
