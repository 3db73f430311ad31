// What the widget measures from the motion (www/src/measure.js, through
// www/src/sampling.js as the element drives it), against the closed forms:
// the logarithmic decrement of a free vibration, and the phase lag of the
// steady motion behind the forcing.
import { test } from "node:test";
import assert from "node:assert/strict";
import { readFileSync } from "node:fs";
import { initSync, Simulation } from "../../www/pkg/washing_machine_sim.js";
import { Sampling } from "../../www/src/sampling.js";

const { memory } = initSync({ module: readFileSync(new URL("../../www/pkg/washing_machine_sim_bg.wasm", import.meta.url)) });

/** Runs `sim` for `seconds` in 60 frames/s steps, as the element does at time scale `scale`. */
function play(sim, seconds, scale = 1) {
  const s = new Sampling();
  s.setTimeScale(scale, 0);
  s.clearTrail();
  s.advance(sim, memory, 0, null);
  for (let t = 0; t < seconds; t += scale / 60) s.advance(sim, memory, scale / 60, null);
  return s;
}

for (const damping of [40, 200, 800, 2000]) {
  test(`free vibration, c = ${damping} N·s/m: the decrement from the peaks is 2πζ/√(1 − ζ²)`, () => {
    const sim = new Simulation({ drumSpeed: 0, damping, initialDisplacement: 0.01 });
    const d = sim.derived();
    const z = d.dampingRatio;
    const theory = (2 * Math.PI * z) / Math.sqrt(1 - z * z);
    const period = (2 * Math.PI) / (d.naturalFrequency * Math.sqrt(1 - z * z));
    // Long enough for several peaks, short enough that they stay far above rounding.
    const s = play(sim, Math.min(3, 8 * period + 40 / (theory / period) / 100));
    const m = s.peaks.decrement();
    assert.ok(m.peaks >= 3, `${m.peaks} peaks`);
    assert.ok(Math.abs(m.decrement / theory - 1) < 1e-4, `δ = ${m.decrement}, theory ${theory}`);
    assert.ok(Math.abs(m.period / period - 1) < 1e-4, `T_d = ${m.period}, theory ${period}`);
    sim.free();
  });
}

for (const r of [0.5, 1, 2]) {
  test(`steady motion at r = ${r}: the phase lag measured from the motion is φ(r)`, () => {
    const probe = new Simulation();
    const wn = probe.derived().naturalFrequency;
    probe.free();
    const sim = new Simulation({ drumSpeed: r * wn });
    sim.setParams(sim.steadyStart());
    sim.reset(); // the initial conditions apply from t = 0
    const s = play(sim, 1.37);
    const phi = sim.phaseAt(r * wn);
    assert.ok(Math.abs(s.phaseNow() - phi) < 1e-9, `measured ${s.phaseNow()}, theory ${phi}`);
    sim.free();
  });
}

test("a machine at rest at equilibrium has no measured phase", async () => {
  const { phaseLag } = await import("../../www/src/measure.js");
  assert.ok(Number.isNaN(phaseLag(0, 0, 1.2, 40)));
  assert.ok(Number.isFinite(phaseLag(1e-9, 0, 1.2, 40)));
});
