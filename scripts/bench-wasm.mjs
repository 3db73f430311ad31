// The same benchmark as benches/throughput.rs, through the wasm package in
// Node: one JS→wasm `step` call per 60 Hz frame, as the page makes them.
// Accuracy: constant-speed cases against the closed form in tests/js; the
// spin-up case against the exact integrator itself (which the native bench and
// tests check against the Duhamel reference to ~1e-12).
//
//   node scripts/bench-wasm.mjs [pkg-dir]
//
// pkg-dir (default www/pkg) lets two builds be compared back to back, e.g. a
// copy of an earlier www/pkg. The last table is the widget's own frame: one
// advanceSampled call per 60 Hz frame at the chart's sample interval, plus
// the energy panel's energyRecord read where the build has it.
import { readFileSync } from "node:fs";
import { pathToFileURL } from "node:url";
import { constantSpeedDisplacement } from "../tests/js/closed-form.mjs";

const pkg = process.argv[2] ? pathToFileURL(`${process.argv[2].replace(/[/]$/, "")}/`) : new URL("../www/pkg/", import.meta.url);
const { initSync, Simulation, Rk4Baseline } = await import(new URL("washing_machine_sim.js", pkg).href);
const { memory } = initSync({ module: readFileSync(new URL("washing_machine_sim_bg.wasm", pkg)) });

const DT = 1 / 60;
const SPAN = 12;
const FRAMES = Math.round(SPAN / DT);
const REPEATS = 200;

const base = new Simulation().params();
const wn = new Simulation().derived().naturalFrequency;
const cases = [
  ["1000 rpm, r = 2.7", base],
  ["resonance, r = 1", { ...base, drumSpeed: wn }],
  ["far above, r = 3", { ...base, drumSpeed: 3 * wn }],
  ["spin-up 0 to 1000 rpm in 8 s", { ...base, spinUpTime: 8 }],
];

const median = (v) => v.sort((a, b) => a - b)[v.length >> 1];
function trajectory(Kind, p) {
  const sim = new Kind(p);
  const out = new Float64Array(FRAMES);
  for (let i = 0; i < FRAMES; i++) {
    sim.step(DT);
    out[i] = sim.displacement;
  }
  sim.free();
  return out;
}
function throughput(Kind, p) {
  trajectory(Kind, p);
  const runs = [];
  for (let r = 0; r < 9; r++) {
    const start = performance.now();
    for (let i = 0; i < REPEATS; i++) trajectory(Kind, p);
    runs.push((REPEATS * SPAN) / ((performance.now() - start) / 1000));
  }
  return median(runs);
}
const relErr = (got, want) => {
  let worst = 0, peak = 0;
  for (let i = 0; i < got.length; i++) {
    worst = Math.max(worst, Math.abs(got[i] - want[i]));
    peak = Math.max(peak, Math.abs(want[i]));
  }
  return worst / peak;
};

console.log(`wasm in Node ${process.version}, 60 Hz steps, one step() call per frame; throughput = simulated s per wall s (median of 9)`);
console.log(`${"case".padEnd(30)} ${"exact".padStart(10)} ${"RK4".padStart(10)} ${"ratio".padStart(7)} ${"exact err".padStart(10)} ${"RK4 err".padStart(10)}`);
for (const [name, p] of cases) {
  const exact = trajectory(Simulation, p);
  const rk4 = trajectory(Rk4Baseline, p);
  const want = p.spinUpTime > 0 ? exact : Float64Array.from({ length: FRAMES }, (_, i) => constantSpeedDisplacement(p, (i + 1) * DT));
  const exactErr = p.spinUpTime > 0 ? "(ref)" : relErr(exact, want).toExponential(1);
  const [a, b] = [throughput(Simulation, p), throughput(Rk4Baseline, p)];
  console.log(
    `${name.padEnd(30)} ${a.toExponential(3).padStart(10)} ${b.toExponential(3).padStart(10)} ${(a / b).toFixed(2).padStart(7)} ${exactErr.padStart(10)} ${relErr(rk4, want).toExponential(1).padStart(10)}`,
  );
}

// The widget's frame: advanceSampled to the frame's end at the chart's
// interval (5 s window, 1200 samples), reading the records, and the energy
// record where there is one. µs per frame, median of 9 runs of 12 s.
const INTERVAL = 5 / 1200;
function widgetFrames(p) {
  const sim = new Simulation(p);
  const energy = typeof sim.energyRecord === "function";
  let index = 0, sink = 0;
  for (let i = 0; i < FRAMES; i++) {
    const until = (i + 1) * DT;
    const n = sim.advanceSampled(until, INTERVAL, index);
    index += n;
    sink += new Float64Array(memory.buffer, sim.sampleRecords(), 6 * n)[1] ?? 0;
    if (energy) sink += new Float64Array(memory.buffer, sim.energyRecord(), 9)[4];
  }
  sim.free();
  return sink;
}
const withEnergy = typeof Simulation.prototype.energyRecord === "function";
console.log(`\nwidget frame (advanceSampled every 1/60 s, samples every ${INTERVAL.toFixed(5)} s${withEnergy ? ", + energyRecord" : ""}): µs per frame, median of 9`);
for (const [name, p] of cases) {
  widgetFrames(p);
  const runs = [];
  for (let r = 0; r < 9; r++) {
    const start = performance.now();
    for (let i = 0; i < 20; i++) widgetFrames(p);
    runs.push(((performance.now() - start) * 1000) / (20 * FRAMES));
  }
  console.log(`${name.padEnd(30)} ${median(runs).toFixed(2).padStart(8)} µs`);
}
