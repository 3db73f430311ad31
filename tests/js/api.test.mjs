// The JS API exactly as a page sees it: the generated bindings in www/pkg,
// loaded in Node. Names, getters, errors, and one accuracy check against a
// closed form written in JS. Run by `npm test` after the wasm build.
import { test } from "node:test";
import assert from "node:assert/strict";
import { readFileSync } from "node:fs";
import { initSync, Simulation } from "../../www/pkg/washing_machine_sim.js";
import { constantSpeedDisplacement } from "./closed-form.mjs";

const wasm = initSync({ module: readFileSync(new URL("../../www/pkg/washing_machine_sim_bg.wasm", import.meta.url)) });

const PARAM_KEYS = [
  "washerMass", "drumMass", "clothesMass", "drumInertia", "eccentricity", "stiffness", "damping",
  "drumSpeed", "gravity", "freeLength", "spinUpTime", "runDownTime", "initialDisplacement", "initialVelocity", "floorContact",
];
const DERIVED_KEYS = [
  "totalMass", "equilibrium", "naturalFrequency", "dampingRatio", "frequencyRatio",
  "forcingAmplitude", "steadyAmplitude", "phase", "floorForceAmplitude", "liftOffSpeed", "dampedFrequency", "logDecrement",
];
const ENERGY_GETTERS = ["kineticEnergy", "potentialEnergy", "vibrationEnergy", "motorWork", "dampingLoss", "parameterWork", "motorPower", "dampingPower"];
const GETTERS = [
  "time", "displacement", "velocity", "position", "drumAngle", "drumSpeedNow", "floorForce", "forcing",
  "clearance", "hopCount", "lastImpactSpeed",
];

test("the class has the documented methods and read-only getters", () => {
  const sim = new Simulation();
  for (const m of ["step", "reset", "setParams", "params", "derived"]) assert.equal(typeof sim[m], "function", m);
  for (const g of GETTERS) {
    const desc = Object.getOwnPropertyDescriptor(Simulation.prototype, g);
    assert.ok(desc?.get, `${g} is a getter`);
    assert.equal(typeof sim[g], "number", g);
  }
  const inContact = Object.getOwnPropertyDescriptor(Simulation.prototype, "inContact");
  assert.ok(inContact?.get && !inContact.set, "inContact is a read-only getter");
  assert.equal(sim.inContact, true);
  assert.deepEqual(Object.keys(sim.params()), PARAM_KEYS);
  assert.equal(sim.params().floorContact, "fixed");
  assert.deepEqual(Object.keys(sim.derived()), DERIVED_KEYS);
  sim.free();
});

test("the TypeScript declarations list the floor API", () => {
  const dts = readFileSync(new URL("../../www/pkg/washing_machine_sim.d.ts", import.meta.url), "utf8");
  for (const g of ["clearance", "hopCount", "lastImpactSpeed"]) assert.match(dts, new RegExp(`readonly ${g}: number;`), g);
  assert.match(dts, /readonly inContact: boolean;/);
});

test("floorContact: unilateral feet leave the floor; bad values are refused and change nothing", () => {
  const hop = { clothesMass: 4, eccentricity: 0.25, drumSpeed: (1400 * 2 * Math.PI) / 60 };
  const fixed = new Simulation(hop);
  fixed.setParams(fixed.steadyStart());
  fixed.reset();
  const sim = new Simulation({ ...hop, ...fixed.steadyStart(), floorContact: "unilateral" });
  assert.equal(sim.params().floorContact, "unilateral");
  let lowestFixed = Infinity, highest = 0, flying = 0;
  for (let i = 0; i < 120; i++) {
    sim.step(1 / 120);
    fixed.step(1 / 120);
    lowestFixed = Math.min(lowestFixed, fixed.floorForce);
    assert.ok(sim.floorForce >= 0, `R = ${sim.floorForce}`);
    assert.ok(sim.clearance >= 0);
    if (!sim.inContact) flying++;
    highest = Math.max(highest, sim.clearance);
  }
  assert.ok(lowestFixed < 0, "the fixed floor pulls");
  assert.ok(flying > 20 && highest > 0.005, `${flying} frames in flight, highest ${highest} m`);
  assert.ok(sim.hopCount >= 10 && Number.isInteger(sim.hopCount), `${sim.hopCount} hops`);
  assert.ok(sim.lastImpactSpeed > 1 && sim.lastImpactSpeed < 5, `${sim.lastImpactSpeed} m/s`);
  const d = sim.derived();
  assert.ok(d.liftOffSpeed > 0 && d.liftOffSpeed < hop.drumSpeed, `liftOffSpeed ${d.liftOffSpeed}`);
  assert.equal(new Simulation({ eccentricity: 0 }).derived().liftOffSpeed, Infinity);
  const state = () => [sim.time, sim.displacement, sim.velocity, sim.hopCount, sim.clearance, JSON.stringify(sim.params())];
  const before = state();
  for (const [value, got] of [["glued", 'the string "glued"'], [1, "the number 1"], [null, "null"], [true, "the boolean true"], [{}, "an object"]]) {
    const message = `floorContact must be "fixed" or "unilateral", got ${got}`;
    assert.throws(() => sim.setParams({ damping: 5, floorContact: value }), (e) => e instanceof Error && e.message === message, message);
    assert.throws(() => new Simulation({ floorContact: value }), (e) => e.message === message);
    assert.deepEqual(state(), before);
  }
  sim.setParams({ floorContact: "fixed" });
  assert.equal(sim.params().floorContact, "fixed");
  assert.equal(sim.clearance, 0);
  for (const s of [sim, fixed]) s.free();
});

test("step at 60 Hz follows the closed form to 1e-9 of the amplitude", () => {
  const p = { ...new Simulation().params(), drumSpeed: 50, initialDisplacement: 0.003 };
  const sim = new Simulation(p);
  let worst = 0;
  let peak = 0;
  for (let i = 0; i < 720; i++) {
    sim.step(1 / 60);
    const want = constantSpeedDisplacement(p, sim.time);
    worst = Math.max(worst, Math.abs(sim.displacement - want));
    peak = Math.max(peak, Math.abs(want));
  }
  assert.ok(worst / peak < 1e-9, `relative error ${worst / peak}`);
  const d = sim.derived();
  assert.equal(d.frequencyRatio, 50 / d.naturalFrequency);
  assert.ok(Math.abs(sim.position - (d.equilibrium + sim.displacement)) <= 1e-15, "position = y_eq + Δy");
  sim.free();
});

test("bad input throws an Error naming key, value and range, and changes nothing", () => {
  const sim = new Simulation({ spinUpTime: 4 });
  sim.step(0.5);
  const state = () => [...GETTERS.map((g) => sim[g]), JSON.stringify(sim.params())];
  const before = state();
  const expectThrow = (fn, pattern) => {
    assert.throws(fn, (e) => e instanceof Error && pattern.test(e.message), String(pattern));
    assert.deepEqual(state(), before);
  };
  expectThrow(() => sim.setParams({ stifness: 2e5 }), /unknown parameter "stifness" \(did you mean "stiffness"\?\)/);
  expectThrow(() => sim.setParams({ damping: 10, stiffness: -1 }), /^stiffness = -1 is out of range: it must be ≥ 1e-3 and ≤ 1e9 N\/m$/);
  expectThrow(() => sim.setParams({ clothesMass: "heavy" }), /clothesMass must be a number .* got the string "heavy"/);
  expectThrow(() => sim.setParams({ eccentricity: NaN }), /eccentricity = NaN is out of range/);
  expectThrow(() => sim.setParams(42), /params must be an object/);
  expectThrow(() => sim.step(0), /dt = 0 is out of range/);
  expectThrow(() => sim.step(-Infinity), /dt = -Infinity is out of range/);
  expectThrow(() => sim.step("1"), /dt must be a number/);
  assert.throws(() => new Simulation({ washerMass: 0 }), /washerMass = 0 is out of range: it must be > 0 and ≤ 1e4 kg/);
  sim.free();
});

test("extensions for the widget: forcing, steadyAmplitudeAt, phaseAt", () => {
  const sim = new Simulation({ drumSpeed: 30 });
  const d = sim.derived();
  assert.equal(sim.steadyAmplitudeAt(30), d.steadyAmplitude);
  assert.equal(sim.phaseAt(30), d.phase);
  assert.throws(() => sim.steadyAmplitudeAt(-1), /^Error: omega = -1 is out of range: it must be ≥ 0 and finite/);
  assert.throws(() => sim.phaseAt(NaN), /omega = NaN is out of range/);
  sim.step(0.3);
  const p = sim.params();
  // At constant speed the forcing is m_c e ω² sin ωt.
  const want = p.clothesMass * p.eccentricity * 30 * 30 * Math.sin(sim.drumAngle);
  assert.ok(Math.abs(sim.forcing - want) <= 1e-12 * Math.abs(p.clothesMass * p.eccentricity * 900));
  assert.equal(sim.drumAngle, 30 * sim.time);
  sim.free();
});

test("steadyStart begins on the steady motion X sin(ωt − φ)", () => {
  const sim = new Simulation({ drumSpeed: 90 });
  sim.setParams(sim.steadyStart());
  sim.reset();
  const { steadyAmplitude: X, phase } = sim.derived();
  let worst = 0;
  for (let i = 0; i < 120; i++) {
    sim.step(1 / 60);
    worst = Math.max(worst, Math.abs(sim.displacement - X * Math.sin(90 * sim.time - phase)));
  }
  assert.ok(worst < 1e-9 * X, `off the steady motion by ${worst / X} of X`);
  const undamped = new Simulation({ damping: 0, washerMass: 47, drumSpeed: 40 });
  assert.throws(() => undamped.steadyStart(), /no steady motion exists at undamped resonance/);
  sim.free();
  undamped.free();
});

test("advanceSampled records evenly spaced samples through a view on wasm memory", () => {
  const sim = new Simulation({ spinUpTime: 2 });
  const interval = 0.005;
  let index = 0;
  const times = [];
  for (let frame = 0; frame < 120; frame++) {
    const until = sim.time + 1 / 60;
    const n = sim.advanceSampled(until, interval, index);
    const rec = new Float64Array(wasm.memory.buffer, sim.sampleRecords(), 6 * n);
    for (let k = 0; k < n; k++) {
      times.push(rec[6 * k]);
      assert.equal(rec[6 * k], (index + k) * interval);
    }
    index += n;
    assert.equal(sim.time, until);
  }
  let expected = 0;
  while (expected * interval <= sim.time) expected++;
  assert.equal(times.length, expected);
  // The last record of a frame is the state at that time: compare with a
  // simulation stepped straight there.
  const ref = new Simulation({ spinUpTime: 2 });
  ref.step(times.at(-1));
  const probe = new Simulation({ spinUpTime: 2 });
  const n = probe.advanceSampled(times.at(-1), times.at(-1), 1);
  const rec = new Float64Array(wasm.memory.buffer, probe.sampleRecords(), 6 * n);
  assert.equal(n, 1);
  assert.deepEqual([...rec], [ref.time, ref.displacement, ref.floorForce, ref.forcing, ref.drumSpeedNow, ref.steadyAmplitudeAt(ref.drumSpeedNow)]);
  assert.throws(() => sim.advanceSampled(sim.time + 1, 0, index), /interval = 0 is out of range: it must be a number > 0 s/);
  assert.throws(() => sim.advanceSampled(sim.time - 1, interval, index), /until = .* is out of range/);
  for (const s of [sim, ref, probe]) s.free();
});

test("reset replays the trajectory bit for bit", () => {
  const sim = new Simulation({ spinUpTime: 3, initialVelocity: 0.02 });
  const run = () => Array.from({ length: 200 }, (_, i) => (sim.step(0.003 + (i % 4) * 0.004), sim.displacement));
  const first = run();
  sim.reset();
  assert.equal(sim.time, 0);
  assert.deepEqual(run(), first);
  sim.free();
});

test("maxStep bounds the work of one call, and a longer call is refused", () => {
  assert.equal(new Simulation().maxStep, 10);
  // Stiff, light and fast: ω_n ≈ 9e4 rad/s, drum near the 1e5 limit, spinning up.
  const fast = new Simulation({ stiffness: 1e9, washerMass: 0.1, drumMass: 0.02, clothesMass: 0.004, damping: 0, drumSpeed: 9000, spinUpTime: 1e4 });
  const dt = fast.maxStep;
  assert.ok(dt > 0.1 && dt < 1, `maxStep ${dt}`);
  const before = [fast.time, fast.displacement, fast.velocity];
  assert.throws(() => fast.step(dt * 1.01), (e) => e instanceof Error && e.message.startsWith(`dt = ${dt * 1.01} is out of range: with these parameters it must be > 0 and ≤ ${dt} s`));
  assert.deepEqual([fast.time, fast.displacement, fast.velocity], before);
  fast.step(dt);
  assert.equal(fast.time, dt);
  assert.throws(() => fast.advanceSampled(fast.time + dt * 1.01, dt / 10, 0), /until = /);
  fast.free();
});

test("energy: getters, the record, a balanced steady cycle, and reset", () => {
  const sim = new Simulation({ drumSpeed: 80 });
  for (const g of ENERGY_GETTERS) {
    assert.ok(Object.getOwnPropertyDescriptor(Simulation.prototype, g)?.get, `${g} is a getter`);
    // At rest at equilibrium only the turning drum and lump hold energy.
    if (g !== "kineticEnergy") assert.equal(sim[g], 0, `${g} at rest`);
  }
  const p0 = sim.params();
  assert.equal(sim.kineticEnergy, 0.5 * (p0.drumInertia + p0.clothesMass * p0.eccentricity ** 2) * 80 * 80);
  sim.setParams(sim.steadyStart());
  sim.reset();
  const e0 = sim.vibrationEnergy;
  const period = (2 * Math.PI) / 80;
  for (let i = 0; i < 6; i++) sim.step(period / 6);
  const rec = new Float64Array(wasm.memory.buffer, sim.energyRecord(), 9);
  assert.deepEqual([...rec.slice(0, 8)], ENERGY_GETTERS.map((g) => sim[g]));
  const { damping: c, drumInertia, clothesMass, eccentricity } = sim.params();
  assert.equal(rec[8], 0.5 * (drumInertia + clothesMass * eccentricity ** 2) * 80 * 80);
  const X = sim.derived().steadyAmplitude;
  const cycle = Math.PI * c * 80 * X * X;
  assert.ok(Math.abs(sim.motorWork - cycle) <= 1e-9 * cycle, `W ${sim.motorWork} vs π c ω X² ${cycle}`);
  assert.ok(Math.abs(sim.dampingLoss - cycle) <= 1e-9 * cycle);
  assert.ok(Math.abs(sim.vibrationEnergy - e0 - (sim.motorWork - sim.dampingLoss)) <= 1e-12 * cycle);
  sim.reset();
  assert.deepEqual([sim.motorWork, sim.dampingLoss, sim.parameterWork], [0, 0, 0]);
  sim.free();
});

test("stopDrum runs the drum down over runDownTime; transmissibilityAt and transmittedForceAt", () => {
  const sim = new Simulation({ drumSpeed: 100, runDownTime: 4 });
  sim.step(0.5);
  sim.stopDrum();
  assert.equal(sim.params().drumSpeed, 0);
  assert.equal(sim.params().spinUpTime, 0);
  sim.step(1);
  assert.ok(Math.abs(sim.drumSpeedNow - 75) < 1e-12, `${sim.drumSpeedNow}`);
  sim.step(3.5);
  assert.equal(sim.drumSpeedNow, 0);
  assert.throws(() => sim.setParams({ runDownTime: -1 }), /^Error: runDownTime = -1 is out of range: it must be ≥ 0 and ≤ 1e4 s$/);
  const { naturalFrequency: wn, dampingRatio: z, logDecrement, dampedFrequency } = sim.derived();
  assert.ok(Math.abs(logDecrement - (2 * Math.PI * z) / Math.sqrt(1 - z * z)) < 1e-14);
  assert.ok(Math.abs(dampedFrequency - wn * Math.sqrt(1 - z * z)) < 1e-12);
  for (const r of [0, 0.5, 1, Math.SQRT2, 3]) {
    const want = Math.sqrt(1 + (2 * z * r) ** 2) / Math.sqrt((1 - r * r) ** 2 + (2 * z * r) ** 2);
    const tr = sim.transmissibilityAt(r * wn);
    assert.ok(Math.abs(tr - want) <= 1e-12 * want, `r = ${r}: ${tr} vs ${want}`);
    const f0 = 0.5 * 0.2 * (r * wn) ** 2;
    assert.ok(Math.abs(sim.transmittedForceAt(r * wn) - f0 * tr) <= 1e-12 * Math.max(f0 * tr, 1e-300));
  }
  for (const bad of [-1, NaN, Infinity]) {
    assert.throws(() => sim.transmissibilityAt(bad), /^Error: omega = .* is out of range: it must be ≥ 0 and finite \(rad\/s\)$/);
    assert.throws(() => sim.transmittedForceAt(bad), /omega = .* is out of range/);
  }
  assert.throws(() => sim.transmissibilityAt("3"), /omega must be a number/);
  sim.free();
});

test("copy(): a guarded, independent machine in the same state", () => {
  const sim = new Simulation({ drumSpeed: 50, spinUpTime: 4 });
  sim.step(1.1);
  const twin = sim.copy();
  assert.ok(twin instanceof Simulation);
  assert.deepEqual([twin.time, twin.displacement, twin.velocity, twin.drumAngle, twin.drumSpeedNow], [sim.time, sim.displacement, sim.velocity, sim.drumAngle, sim.drumSpeedNow]);
  assert.deepEqual(twin.params(), sim.params());
  twin.setParams({ damping: 1600 });
  twin.step(0.5);
  sim.step(0.5);
  assert.equal(twin.time, sim.time);
  assert.notEqual(twin.displacement, sim.displacement);
  // The copy is checked like any Simulation: freed, it refuses calls; the original goes on.
  twin.free();
  assert.throws(() => twin.time, /this Simulation has been freed/);
  assert.throws(() => twin.copy(), /this Simulation has been freed/);
  sim.step(0.1);
  const fromFreed = () => Simulation.prototype.copy.call({});
  assert.throws(fromFreed, /Simulation\.copy called on something that is not a Simulation/);
  sim.free();
});
