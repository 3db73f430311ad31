// What feet that leave the floor (floorContact: "unilateral") cost in wasm,
// through the package in Node: the hop preset as the widget drives it (one
// advanceSampled call per 1/60 s frame plus the getters a frame reads), the
// switches per second handled in a chattering machine, and the longest
// accepted call on that machine. Medians of 9 runs. Build www/pkg first
// (scripts/build-wasm.sh), then: node scripts/bench-floor.mjs
import { readFileSync } from "node:fs";
import { initSync, Simulation } from "../www/pkg/washing_machine_sim.js";

initSync({ module: readFileSync(new URL("../www/pkg/washing_machine_sim_bg.wasm", import.meta.url)) });

const median = (v) => v.sort((a, b) => a - b)[v.length >> 1];
const hop = { clothesMass: 4, eccentricity: 0.25, drumSpeed: (1400 * 2 * Math.PI) / 60 };

/** ms of script per 1/60 s frame over 10 s of the hop preset, and its switches. */
function hopFrame(floorContact) {
  const start = new Simulation(hop).steadyStart();
  const sim = new Simulation({ ...hop, ...start, floorContact });
  let index = 0;
  let sink = 0;
  const t0 = performance.now();
  for (let frame = 0; frame < 600; frame++) {
    const until = sim.time + 1 / 60;
    index += sim.advanceSampled(until, 0.004, index);
    sink += sim.displacement + sim.floorForce + sim.clearance + sim.hopCount + (sim.inContact ? 1 : 0);
  }
  const ms = (performance.now() - t0) / 600;
  const hops = sim.hopCount;
  sim.free();
  if (!Number.isFinite(sink)) throw new Error("non-finite state");
  return [ms, hops];
}

/** A light, stiff, undamped machine dropped a tenth of its sag: it bounces every 0.63 ms. */
const chatter = () => {
  const p = { stiffness: 1e9, washerMass: 5, drumMass: 4.5, damping: 0, drumSpeed: 0, eccentricity: 0, floorContact: "unilateral" };
  const sag = ((5 + 4.5 + 0.5) * 9.81) / 1e9;
  return new Simulation({ ...p, initialDisplacement: 1.1 * sag });
};

/** Switches per second of wall time, in 0.1 s steps (about 320 switches each). */
function switchesPerSecond() {
  const sim = chatter();
  const t0 = performance.now();
  for (let i = 0; i < 100; i++) sim.step(0.1);
  const seconds = (performance.now() - t0) / 1000;
  const hops = sim.hopCount;
  sim.free();
  return (2 * hops) / seconds; // a touchdown and a lift-off per hop
}

/** ms for the longest accepted call (maxStep) on the chattering machine. */
function longCall() {
  const sim = chatter();
  const t0 = performance.now();
  sim.step(sim.maxStep);
  const ms = performance.now() - t0;
  const hops = sim.hopCount;
  sim.free();
  return [ms, 2 * hops];
}

/** ns per work unit: the fixed floor's longest call on the same stiff machine (2e5 units). */
function unitNs() {
  const sim = new Simulation({ stiffness: 1e9, washerMass: 5, drumMass: 4.5, damping: 0, drumSpeed: 0, eccentricity: 0 });
  const dt = sim.maxStep;
  const t0 = performance.now();
  sim.step(dt);
  const ms = performance.now() - t0;
  sim.free();
  return (ms * 1e6) / 2e5;
}

/** ns per unilateral substep: the same machine resting on the floor (no switches), 1e4 substeps per s. */
function substepNs() {
  const sim = new Simulation({ stiffness: 1e9, washerMass: 5, drumMass: 4.5, damping: 0, drumSpeed: 0, eccentricity: 0, floorContact: "unilateral" });
  const t0 = performance.now();
  for (let i = 0; i < 4; i++) sim.step(0.5);
  const ms = performance.now() - t0;
  sim.free();
  return (ms * 1e6) / 2e4;
}

hopFrame("unilateral");
const rows = [];
for (const mode of ["fixed", "unilateral"]) {
  const runs = Array.from({ length: 9 }, () => hopFrame(mode));
  rows.push([mode, median(runs.map((r) => r[0])), runs[0][1]]);
}
console.log(`wasm in Node ${process.version}; medians of 9 runs`);
for (const [mode, ms, hops] of rows) {
  console.log(`hop preset, floorContact ${mode.padEnd(10)}: ${(ms * 1000).toFixed(1).padStart(7)} µs script per 1/60 s frame (advanceSampled + 5 getters), ${hops} hops in 10 s`);
}
const unit = median(Array.from({ length: 9 }, unitNs));
const substep = median(Array.from({ length: 9 }, substepNs));
console.log(`work unit (fixed floor's longest call / 2e5): ${unit.toFixed(1)} ns; unilateral substep: ${substep.toFixed(1)} ns`);
const rates = Array.from({ length: 9 }, switchesPerSecond);
const rate = median(rates);
console.log(`chattering machine: ${Math.round(rate)} switches per second of wall time, ` +
  `${((1e9 / rate - (1e3 / 316) * substep) / unit).toFixed(1)} units per switch beyond its substeps`);
const calls = Array.from({ length: 9 }, longCall);
console.log(`longest accepted call there (maxStep = 0.5 s, ${calls[0][1]} switches): ${median(calls.map((c) => c[0])).toFixed(1)} ms`);
