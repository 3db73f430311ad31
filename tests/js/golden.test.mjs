// Golden values of the JS API: the exact message of every kind of refusal
// (key, value and range in the words and number formatting users see), and
// the exact bits of what the simulation computes in a few hundred calls
// (getters, records, derived quantities, response curves), against
// tests/js/golden.json. Written when the messages were still formatted in
// Rust (issue 18: they moved to src/read-params.js and the wasm lost
// core::fmt), so that every message stays byte-identical and no simulated
// number changes without anyone noticing.
//
//   node tests/js/golden.test.mjs --write [pkg-dir]   rewrite golden.json
//
// The long runs (drum angles past 2^20 π/2 = 1.6e6 rad, where the drum's
// sin and cos no longer come from libm's Payne–Hanek reduction but from
// src/trig.rs) are compared to 1e-12 of their scale rather than bit for bit.
import { test } from "node:test";
import assert from "node:assert/strict";
import { readFileSync, writeFileSync } from "node:fs";
import { pathToFileURL } from "node:url";

const write = process.argv.includes("--write");
const dir = process.argv.find((a, i) => i > 1 && !a.startsWith("--") && !a.endsWith(".mjs"));
const pkg = dir ? pathToFileURL(`${dir.replace(/[/]$/, "")}/`) : new URL("../../www/pkg/", import.meta.url);
const { initSync, Simulation } = await import(new URL("washing_machine_sim.js", pkg).href);
const { memory } = initSync({ module: readFileSync(new URL("washing_machine_sim_bg.wasm", pkg)) });
const GOLDEN = new URL("golden.json", import.meta.url);

/** mulberry32, uniform on [0, 1). */
function rng(seed) {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

const KEYS = ["washerMass", "drumMass", "clothesMass", "drumInertia", "eccentricity", "stiffness", "damping", "drumSpeed", "gravity", "freeLength", "spinUpTime", "runDownTime", "initialDisplacement", "initialVelocity"];
const GETTERS = ["time", "displacement", "velocity", "position", "drumAngle", "drumSpeedNow", "floorForce", "forcing", "clearance", "hopCount", "lastImpactSpeed", "kineticEnergy", "potentialEnergy", "vibrationEnergy", "motorWork", "dampingLoss", "parameterWork", "motorPower", "dampingPower", "maxStep"];

const revoked = () => {
  const { proxy, revoke } = Proxy.revocable({}, {});
  revoke();
  return proxy;
};

/** The message of what `fn` throws (or a note that it did not). */
function thrown(fn) {
  try {
    fn();
  } catch (e) {
    return e instanceof Error ? `${e.constructor.name}: ${e.message}` : `non-Error ${String(e)}`;
  }
  return "(no error)";
}

/** Numbers of every kind JS formats differently. */
function numbers(random) {
  const list = [0, -0, 1, -1, 0.5, 1e-7, 1e-6, 9.99e-7, 1e21, 1e20, 123456789012345680000, 5e-324, 2.2250738585072014e-308, Number.MAX_VALUE, -Number.MAX_VALUE, NaN, Infinity, -Infinity, 0.1 + 0.2, 1 / 3, 2 ** 53, 2 ** 53 + 2, -1e-300, 1e300, 7e22, 1.5e-10];
  for (let i = 0; i < 40; i++) list.push((random() < 0.5 ? -1 : 1) * 10 ** (-320 + 628 * random()));
  return list;
}

/** Values that are not numbers, of every kind `describe` names. */
function nonNumbers() {
  const long = "x".repeat(79) + "yz";
  return ["", "12", "0x10", " ", long, "é".repeat(85), "😀".repeat(81), "a\uD800b", "\uDC00", "unilateral", "fixed", "Unilateral", null, undefined, true, false, [], [1, 2], {}, new Date(0), 10n, Symbol("s"), () => 1, new Number(3), new String("unilateral"), { valueOf: () => 2 }, revoked(), new Proxy([], {}), new Proxy({}, {})];
}

function messageCases() {
  const random = rng(18);
  const cases = [];
  // Each call is made at once, in order: the objects' states move on.
  const add = (label, fn) => cases.push([label, thrown(fn)]);
  const sim = new Simulation({ spinUpTime: 3 });
  sim.step(0.4);
  for (const make of [(p) => new Simulation(p), (p) => sim.setParams(p)]) {
    const who = make.toString().includes("new") ? "new" : "setParams";
    for (const [k, key] of KEYS.entries()) {
      const all = numbers(random);
      const some = key === "stiffness" ? all : all.slice((5 * k) % 60, ((5 * k) % 60) + 6);
      for (const v of some) add(`${who} ${key} = ${String(v)}`, () => make({ damping: 123, [key]: v }));
      for (const [i, v] of nonNumbers().entries()) {
        if (key === "stiffness" || i % 10 === k % 10) add(`${who} ${key} non-number ${i}`, () => make({ [key]: v, damping: 5 }));
      }
    }
    for (const [i, v] of nonNumbers().entries()) add(`${who} floorContact ${i}`, () => make({ damping: 5, floorContact: v }));
    for (const [i, v] of nonNumbers().entries()) if (v !== undefined && v !== null) add(`${who} params ${i}`, () => make(v));
    for (const v of [3, -0, NaN]) add(`${who} params ${v}`, () => make(v));
    const keys = ["stifness", "Stiffness", "STIFFNESS", "stiff", "dampng", "damp", "drumspeed", "drum_speed", "mass", "washermass", "x", "", "é", "😀", "a\uD800b", "\uDFFF", "eccentricty", "initialdisplacement", "initialVelocityy", "spinUp", "gravty", "freeLength2", "floorcontact", "floorContacts", "__proto__", "constructor", "k".repeat(200), "drumInertiaa", "runDowntime", "rundowntime", "spinuptime", "clothes", "ſtiffness", "\u212Aelvin"];
    for (const key of keys) add(`${who} unknown key ${JSON.stringify(key)}`, () => make(key === "__proto__" ? JSON.parse('{"__proto__": 1}') : { [key]: 1 }));
    add(`${who} key order: unknown first`, () => make({ nope: 1, damping: -1 }));
    add(`${who} key order: range first`, () => make({ damping: -1, nope: 1 }));
    add(`${who} key order: type then range`, () => make({ damping: "x", stiffness: -1 }));
    add(`${who} key order: floor then type`, () => make({ floorContact: 1, damping: "x" }));
    add(`${who} key order: range then floor`, () => make({ damping: -1, floorContact: "x" }));
    add(`${who} two out of range`, () => make({ stiffness: -1, damping: -1 }));
    for (const [w, d, c, k] of [[1e-6, 1e-6, 1e-6, 1e9], [0.001, 0.001, 0.001, 1e9], [1, 1, 1, 1e9], [1e4, 1e4, 1e3, 1e9]]) {
      add(`${who} too fast ${k}/${w}`, () => make({ washerMass: w, drumMass: d, clothesMass: c, stiffness: k, damping: 1e8, drumSpeed: 1e4 }));
    }
    add(`${who} too fast by damping`, () => make({ damping: 1e8, washerMass: 100 }));
    add(`${who} too fast by speed`, () => make({ drumSpeed: 1e4, stiffness: 1e9, washerMass: 0.1, drumMass: 0.1, clothesMass: 0.01 }));
  }
  // Changes refused because the motion would outgrow 1e150.
  for (const [name, asked] of [["one key", (k) => ({ stiffness: k })], ["several keys", (k) => ({ stiffness: k, damping: 0, gravity: 9.81 })]]) {
    const pump = new Simulation({ damping: 0 });
    let stiff = true;
    let message = "(never refused)";
    for (let i = 0; i < 400; i++) {
      const k = stiff ? 1e9 : 1e-3;
      const m = thrown(() => pump.setParams(asked(k)));
      if (m !== "(no error)") {
        message = m;
        break;
      }
      stiff = !stiff;
      let left = Math.PI / 2 / pump.derived().naturalFrequency;
      while (left > 0) {
        const dt = Math.min(left, pump.maxStep);
        pump.step(dt);
        left -= dt;
      }
    }
    add(`would overflow, ${name}`, () => {
      throw new Error(message.replace(/^Error: /, ""));
    });
    add(`would overflow, stopDrum`, () => pump.stopDrum());
    add(`would overflow, through a Proxy`, () => pump.setParams(new Proxy({}, { ownKeys: () => ["stiffness", "damping"], getOwnPropertyDescriptor: () => ({ value: 1, enumerable: true, configurable: true }), get: (_, k) => (k === "stiffness" ? (stiff ? 1e9 : 1e-3) : 0) })));
    pump.free();
  }
  // steadyStart.
  add("steadyStart at undamped resonance", () => new Simulation({ damping: 0, washerMass: 47, drumSpeed: 40 }).steadyStart());
  for (const r of [1 + 1e-6, 1 - 1e-6, 1 + 1e-9, 1 + 1e-4, 1 + 3e-5]) {
    add(`steadyStart near resonance r = ${r}`, () => new Simulation({ damping: 0, washerMass: 47, drumSpeed: 40 * r }).steadyStart());
  }
  add("steadyStart, a little damping", () => new Simulation({ damping: 1e-9, washerMass: 47, drumSpeed: 40 }).steadyStart());
  // step and advanceSampled.
  const calls = [
    ["step", (s, v) => s.step(v)],
    ["advanceSampled until", (s, v) => s.advanceSampled(v, 0.01, 0)],
    ["advanceSampled interval", (s, v) => s.advanceSampled(s.time + 0.1, v, 0)],
    ["advanceSampled firstIndex", (s, v) => s.advanceSampled(s.time + 0.1, 0.01, v)],
    ["steadyAmplitudeAt", (s, v) => s.steadyAmplitudeAt(v)],
    ["phaseAt", (s, v) => s.phaseAt(v)],
    ["transmissibilityAt", (s, v) => s.transmissibilityAt(v)],
    ["transmittedForceAt", (s, v) => s.transmittedForceAt(v)],
  ];
  for (const [c, [name, call]] of calls.entries()) {
    const all = numbers(random);
    for (const v of c < 2 ? all : all.filter((_, i) => i % 4 === c % 4)) add(`${name}(${String(v)})`, () => call(sim, v));
    for (const v of [10, 10.000000000000002, 11, 0.4 + 10, 0.4 + 10.000000000000002, -1e-9, 0.4 - 1e-9]) add(`${name}(${v}) near its limits`, () => call(sim, v));
    for (const [i, v] of nonNumbers().entries()) if (c < 2 || i % 4 === c % 4) add(`${name} non-number ${i}`, () => call(sim, v));
  }
  const fast = new Simulation({ stiffness: 1e9, washerMass: 0.1, drumMass: 0.02, clothesMass: 0.004, damping: 0, drumSpeed: 9000, spinUpTime: 1e4 });
  const fastConstant = new Simulation({ stiffness: 1e9, washerMass: 0.1, drumMass: 0.02, clothesMass: 0.004, damping: 0, drumSpeed: 9000 });
  const fastFloor = new Simulation({ stiffness: 1e9, washerMass: 0.1, drumMass: 0.02, clothesMass: 0.004, damping: 0, drumSpeed: 9000, floorContact: "unilateral" });
  for (const [which, s] of [["spin-up", fast], ["constant", fastConstant], ["unilateral", fastFloor]]) {
    for (const f of [1.01, 1.5, 2, 100]) {
      add(`too long ${which} step x${f}`, () => s.step(Math.min(s.maxStep * f, 10)));
      add(`too long ${which} until x${f}`, () => s.advanceSampled(s.time + Math.min(s.maxStep * f, 10), 0.01, 0));
    }
  }
  // A light, stiff, undamped machine dropped onto the floor bounces every
  // 0.6 ms: a long step runs out of work on its switches.
  const bouncing = { stiffness: 1e9, washerMass: 5, drumMass: 4.5, damping: 0, eccentricity: 0, floorContact: "unilateral" };
  const b = new Simulation({ ...bouncing, initialDisplacement: (1.1 * 9.5 * 9.81) / 1e9 });
  b.step(1e-3);
  add("too many switches, step", () => b.step(b.maxStep));
  add("too many switches, advanceSampled", () => b.advanceSampled(b.time + b.maxStep, 0.5, 0));
  return cases;
}

/** FNV-1a over the bits of the numbers, as hex. */
function hash(values) {
  const bytes = new Uint8Array(new Float64Array(values).buffer);
  let h = 0xcbf29ce484222325n;
  for (const b of bytes) h = BigInt.asUintN(64, (h ^ BigInt(b)) * 0x100000001b3n);
  return h.toString(16).padStart(16, "0");
}

const state = (s) => [...GETTERS.map((g) => Number(s[g])), Number(s.inContact)];
const paramsOf = (s) => {
  const p = s.params();
  return [...KEYS.map((k) => p[k]), p.floorContact === "unilateral" ? 1 : 0];
};
const derivedOf = (s) => Object.values(s.derived());

/** [label, values] of computed numbers; `scale`d runs compare to 1e-12 of scale. */
function numberCases() {
  const out = [];
  const random = rng(7);
  const presets = [
    ["default", {}],
    ["resonance", { drumSpeed: 39.1 }],
    ["undamped resonance", { damping: 0, washerMass: 47, drumSpeed: 40 }],
    ["spin-up", { spinUpTime: 8 }],
    ["hop unilateral", { clothesMass: 4, eccentricity: 0.25, drumSpeed: 146.6, floorContact: "unilateral" }],
    ["hop fixed", { clothesMass: 4, eccentricity: 0.25, drumSpeed: 146.6 }],
    ["free vibration", { drumSpeed: 0, initialDisplacement: 0.01 }],
    ["overdamped", { damping: 2e5, initialVelocity: 0.3 }],
    ["fast", { stiffness: 1e9, washerMass: 0.1, drumMass: 0.02, clothesMass: 0.004, damping: 0, drumSpeed: 9000, spinUpTime: 1e4 }],
  ];
  for (const [name, p] of presets) {
    const sim = new Simulation(p);
    const values = [...paramsOf(sim), ...derivedOf(sim)];
    for (let i = 0; i < 240; i++) {
      sim.step(Math.min(1 / 60, sim.maxStep));
      values.push(...state(sim));
    }
    out.push([`${name}: 240 frames`, values]);
    const chart = new Simulation(p);
    const rec = [];
    let index = 0;
    for (let i = 0; i < 120; i++) {
      const n = chart.advanceSampled(Math.min((i + 1) / 60, chart.time + chart.maxStep), 5 / 1200, index);
      index += n;
      rec.push(...new Float64Array(memory.buffer, chart.sampleRecords(), 6 * n), ...new Float64Array(memory.buffer, chart.energyRecord(), 9));
    }
    out.push([`${name}: advanceSampled`, rec]);
    const curve = [];
    for (let i = 0; i <= 200; i++) {
      const w = 10 ** (-3 + (8 * i) / 200);
      curve.push(sim.steadyAmplitudeAt(w), sim.phaseAt(w), sim.transmissibilityAt(w), sim.transmittedForceAt(w));
    }
    out.push([`${name}: response curves`, curve]);
    try {
      out.push([`${name}: steadyStart`, Object.values(sim.steadyStart())]);
    } catch {
      // none at undamped resonance
    }
    for (const s of [sim, chart]) s.free();
  }
  // Changes mid-run: speeds, ramps, stops, floors, resets, copies.
  for (let seed = 1; seed <= 12; seed++) {
    const r = rng(seed);
    const sim = new Simulation({ spinUpTime: r() * 4, drumSpeed: 20 + 150 * r() });
    const values = [];
    for (let i = 0; i < 150; i++) {
      const roll = r();
      if (roll < 0.08) sim.setParams({ drumSpeed: 200 * r(), spinUpTime: r() < 0.5 ? 0 : 3 * r() });
      else if (roll < 0.12) sim.setParams({ damping: 1500 * r(), stiffness: 2e4 + 3e5 * r() });
      else if (roll < 0.14) sim.stopDrum();
      else if (roll < 0.16) sim.setParams({ floorContact: r() < 0.5 ? "unilateral" : "fixed", clothesMass: 6 * r() });
      else if (roll < 0.17) sim.reset();
      else if (roll < 0.18) sim.setParams(sim.steadyStart());
      else if (roll < 0.2) {
        const twin = sim.copy();
        twin.step(0.3);
        values.push(...state(twin));
        twin.free();
      } else sim.step(Math.min(r() * 0.2 + 1e-4, sim.maxStep));
      values.push(...state(sim));
    }
    out.push([`random session ${seed}`, values]);
  }
  for (let i = 0; i < 60; i++) {
    const p = {};
    for (const k of KEYS.slice(0, 10)) if (random() < 0.5) p[k] = k === "freeLength" ? random() : 10 ** (-1 + 3 * random());
    try {
      const sim = new Simulation(p);
      out.push([`derived ${i}`, [...paramsOf(sim), ...derivedOf(sim)]]);
      sim.free();
    } catch {
      // out of the accepted ranges
    }
  }
  // Long runs: the drum angle passes 2^20 π/2.
  for (const [name, p, seconds] of [["long run at 1e4 rad/s", { drumSpeed: 1e4, washerMass: 500 }, 400], ["five hours at 1000 rpm", {}, 18000], ["long spin-up", { drumSpeed: 9000, spinUpTime: 300, washerMass: 900 }, 600]]) {
    const sim = new Simulation(p);
    const values = [];
    const stride = Math.ceil(seconds / sim.maxStep / 100);
    for (let call = 1; sim.time < seconds; call++) {
      sim.step(Math.min(sim.maxStep, 10));
      if (call % stride === 0) values.push(...state(sim).slice(0, 8));
    }
    out.push([`${name} (scaled)`, values]);
    sim.free();
  }
  return out;
}

function compute() {
  return {
    messages: messageCases(),
    numbers: numberCases().map(([label, values]) => (label.endsWith("(scaled)") ? [label, values] : [label, hash(values), values.length])),
  };
}

if (write) {
  writeFileSync(GOLDEN, `${JSON.stringify(compute(), null, 0).replace(/\],\[/g, "],\n[")}\n`);
  console.log(`wrote ${GOLDEN.pathname}`);
} else {
  const golden = JSON.parse(readFileSync(GOLDEN, "utf8"));
  const now = compute();
  test("every refusal's message is byte-identical to the golden one", () => {
    assert.equal(now.messages.length, golden.messages.length);
    for (let i = 0; i < now.messages.length; i++) assert.deepEqual(now.messages[i], golden.messages[i]);
  });
  test("every computed number is bit-identical to the golden one (long runs to 1e-12)", () => {
    assert.equal(now.numbers.length, golden.numbers.length);
    for (let i = 0; i < now.numbers.length; i++) {
      const [label, got] = now.numbers[i];
      const [, want] = golden.numbers[i];
      assert.equal(label, golden.numbers[i][0]);
      if (!label.endsWith("(scaled)")) {
        assert.deepEqual(now.numbers[i], golden.numbers[i], label);
        continue;
      }
      assert.equal(got.length, want.length, label);
      // Per getter (eight per record): within 1e-12 of that getter's largest magnitude.
      for (let g = 0; g < 8; g++) {
        let scale = 0;
        for (let j = g; j < want.length; j += 8) scale = Math.max(scale, Math.abs(want[j]));
        for (let j = g; j < want.length; j += 8) {
          assert.ok(Math.abs(got[j] - want[j]) <= 1e-12 * scale, `${label}, record ${(j / 8) | 0}, getter ${GETTERS[g]}: ${got[j]} vs ${want[j]}`);
        }
      }
    }
  });
}
