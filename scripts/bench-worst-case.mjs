// The costliest calls the JS API accepts, timed in wasm under Node: each case
// pushes the combined rate ω_n + c/m_T + ω to its limit (1e5 rad/s) and takes
// the longest step accepted there (`sim.maxStep`). The API promises every
// accepted call returns within 50 ms on a 2-core machine; this measures it.
// Median of 9 runs on fresh objects (and the slowest of the 9), ms.
//
//   npm run build && node scripts/bench-worst-case.mjs
//
// The same cases natively: `cargo bench --bench worst_case`.
import { readFileSync } from "node:fs";
import { initSync, Simulation } from "../www/pkg/washing_machine_sim.js";

initSync({ module: readFileSync(new URL("../www/pkg/washing_machine_sim_bg.wasm", import.meta.url)) });

const stiff = { stiffness: 1e9, washerMass: 0.1, drumMass: 0.02, clothesMass: 0.004, damping: 0 };
const damped = { damping: 8.8e7, washerMass: 1000, drumMass: 55, clothesMass: 1, stiffness: 1e9 };

function fastestDrum(p) {
  const d = new Simulation(p).derived();
  const room = 1e5 - d.naturalFrequency - p.damping / d.totalMass;
  return Math.min(Math.max(room * (1 - 1e-12), 0), 1e4);
}

const cases = [];
for (const [name, base] of [["stiff, light", stiff], ["heavy, damped", damped]]) {
  const p = { ...base, drumSpeed: fastestDrum(base) };
  cases.push([`${name}, constant speed`, { ...p, spinUpTime: 0 }]);
  cases.push([`${name}, spin-up`, { ...p, spinUpTime: 1e4 }]);
  cases.push([`${name}, 1 ms spin-up then constant`, { ...p, spinUpTime: 1e-3 }]);
}

function time(params, call) {
  const v = [];
  for (let i = 0; i < 9; i++) {
    const sim = new Simulation(params);
    const t0 = performance.now();
    call(sim);
    v.push(performance.now() - t0);
    sim.free();
  }
  v.sort((a, b) => a - b);
  return [v[4], v[8]];
}

const fmt = ([med, max]) => `${med.toFixed(1)} (${max.toFixed(1)})`;
console.log("wasm in Node, ms per call: median of 9 (slowest of 9)");
let worst = 0;
for (const [name, params] of cases) {
  const probe = new Simulation(params);
  const dt = probe.maxStep;
  probe.free();
  const step = time(params, (s) => s.step(dt));
  // 200 samples over the longest span: within one call's 256 records.
  const sampled = time(params, (s) => s.advanceSampled(dt, dt / 200, 0));
  const setParams = time(params, (s) => s.setParams({ damping: params.damping + 1, stiffness: params.stiffness * (1 - 1e-9) }));
  worst = Math.max(worst, step[0], sampled[0], setParams[0]);
  console.log(`${name}: maxStep ${dt.toPrecision(3)} s; step ${fmt(step)}, advanceSampled ${fmt(sampled)}, setParams ${fmt(setParams)}`);
}
console.log(`worst median ${worst.toFixed(1)} ms (promise: ≤ 50 ms)`);
