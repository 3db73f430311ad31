// A seeded fuzz of the JS API as a hostile page would drive it: random calls
// on several Simulations with valid, out-of-range and hostile arguments
// (strings, BigInt, Symbol, Dates, revoked Proxies, Proxies whose traps throw,
// getters that throw or call back into the same object, freed and forged
// receivers). After every call it checks the facade's promises:
//
// - a call either returns or throws an `Error` with a message (never a bare
//   value, never a wasm trap);
// - a call that throws leaves the object bit-identical;
// - no getter ever returns NaN or ±∞;
// - at the end every live object still steps, and wasm memory's externref
//   table has not grown.
//
//   node scripts/fuzz-bindings.mjs [calls=1000000] [seed=1]
//
// `npm test` runs a short run through tests/js/hostile.test.mjs. Needs the
// built www/pkg (npm run build).

import { readFileSync } from "node:fs";
import { fileURLToPath } from "node:url";
import { initSync, Simulation } from "../www/pkg/washing_machine_sim.js";

const wasm = initSync({ module: readFileSync(new URL("../www/pkg/washing_machine_sim_bg.wasm", import.meta.url)) });

export const GETTERS = ["time", "displacement", "velocity", "position", "drumAngle", "drumSpeedNow", "floorForce", "forcing"];

/** Valid ranges of the parameters (README), for log-uniform valid values. */
const RANGES = {
  washerMass: [1e-3, 1e4], drumMass: [1e-3, 1e4], clothesMass: [1e-3, 1e3], drumInertia: [1e-3, 1e4],
  eccentricity: [1e-4, 10], stiffness: [1e-3, 1e9], damping: [1e-3, 1e8], drumSpeed: [1e-2, 1e4],
  gravity: [1e-2, 1e3], freeLength: [1e-3, 1e3], spinUpTime: [1e-3, 1e4],
  initialDisplacement: [1e-6, 1e3], initialVelocity: [1e-6, 1e4],
};
const KEYS = Object.keys(RANGES);

/** mulberry32: a small seeded PRNG, uniform on [0, 1). */
export function rng(seed) {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** Everything observable about a Simulation, as exact bits. */
export function snapshot(sim) {
  const nums = GETTERS.map((g) => sim[g]);
  const p = sim.params();
  for (const k of KEYS) nums.push(p[k]);
  return new BigUint64Array(new Float64Array(nums).buffer).join(",");
}

export function externrefSlots() {
  return wasm.__wbindgen_externrefs.length;
}

/**
 * @param {{ calls?: number, seed?: number, sims?: number }} [options]
 * @returns {{ calls: number, threw: number, slowestMs: number, slowestCall: string, tableBefore: number, tableAfter: number }}
 */
export function fuzz({ calls = 20000, seed = 1, sims: count = 4 } = {}) {
  const random = rng(seed);
  const pick = (list) => list[Math.floor(random() * list.length)];
  const logUniform = ([lo, hi]) => lo * (hi / lo) ** random();
  const { proxy: revoked, revoke } = Proxy.revocable({}, {});
  revoke();
  /** @type {Simulation[]} */
  let sims = Array.from({ length: count }, () => new Simulation());
  const freed = [];
  let target = sims[0];

  // Hostile values for a number slot, some of them call back into `target`.
  const hostileNumbers = () => [
    NaN, Infinity, -Infinity, -1, 0, -0, 1e-322, 1e308, -1e308, 5e-324,
    "0x10", "1", "", " ", null, undefined, true, [], [1], {}, new Date(0), 10n, Symbol("s"),
    revoked, () => 1, new Number(3), { valueOf: () => 2 },
  ];
  const validNumber = (key) => (random() < 0.15 ? 0 : logUniform(RANGES[key])) * (random() < 0.1 && /initial/.test(key) ? -1 : 1);
  const hostileParams = () => {
    const key = pick(KEYS);
    return pick([
      () => ({ [key]: pick(hostileNumbers()) }),
      () => ({ get [key]() { throw 42; } }),
      () => ({ get [key]() { throw revoked; } }),
      () => ({ get [key]() { throw { toString() { throw new Error("nested"); } }; } }),
      () => ({ get [key]() { target.step(0.01); return 1; } }),
      () => ({ get [key]() { target.free(); return 1; } }),
      () => ({ get [key]() { target.setParams({ damping: 1 }); return 1; } }),
      () => ({ get [key]() { return target.time; } }),
      () => new Proxy({ [key]: 1 }, { ownKeys() { throw new Error("ownKeys trap"); } }),
      () => new Proxy({ [key]: 1 }, { getOwnPropertyDescriptor() { throw new Error("gOPD trap"); } }),
      () => new Proxy({ [key]: 1 }, { ownKeys: () => [key, key] }),
      () => new Proxy({ [key]: 1 }, { get() { throw new Error("get trap"); } }),
      () => revoked,
      () => [1, 2],
      () => "damping=1",
      () => 7,
      () => ({ [`${key}x`]: 1 }),
      () => ({ [Symbol("k")]: 1, [key]: validNumber(key) }),
      () => Object.defineProperty({}, key, { value: "hidden", enumerable: false }),
      () => ({ [key]: validNumber(key) }),
      () => Object.fromEntries(Array.from({ length: 1 + Math.floor(random() * 4) }, () => {
        const k = pick(KEYS);
        return [k, validNumber(k)];
      })),
    ])();
  };
  const number = () => (random() < 0.5 ? pick(hostileNumbers()) : random() * pick([0.001, 0.02, 0.1, 1, 10]));

  const ops = [
    ["step", (s) => s.step(number())],
    ["step(frame)", (s) => s.step(1 / 60)],
    ["advanceSampled", (s) => s.advanceSampled(random() < 0.7 ? s.time + random() * pick([0.02, 1, 10]) : number(), random() < 0.7 ? pick([1e-3, 5e-3, 0.1]) : number(), random() < 0.7 ? Math.floor(random() * 1e4) : number())],
    ["setParams", (s) => s.setParams(hostileParams())],
    ["steadyAmplitudeAt", (s) => s.steadyAmplitudeAt(random() < 0.5 ? logUniform([1e-3, 1e300]) : number())],
    ["phaseAt", (s) => s.phaseAt(random() < 0.5 ? logUniform([1e-3, 1e300]) : number())],
    ["params", (s) => s.params()],
    ["derived", (s) => s.derived()],
    ["steadyStart", (s) => s.steadyStart()],
    ["reset", (s) => s.reset()],
    ["sampleRecords", (s) => s.sampleRecords()],
  ];

  let threw = 0;
  let slowestMs = 0;
  let slowestCall = "";
  const tableBefore = externrefSlots();
  for (let i = 0; i < calls; i++) {
    const roll = random();
    if (roll < 0.01 && sims.length > 1) {
      // free one, keep it to poke at later
      const k = Math.floor(random() * sims.length);
      sims[k].free();
      freed.push(sims[k]);
      if (freed.length > 8) freed.shift();
      sims[k] = new Simulation(random() < 0.5 ? undefined : { [pick(KEYS)]: 1 });
      continue;
    }
    if (roll < 0.03 && freed.length) {
      const dead = pick(freed);
      const [name, op] = pick([...ops, ["free", (s) => s.free()], ["getter", (s) => s[pick(GETTERS)]]]);
      try {
        op(dead);
      } catch (e) {
        if (!(e instanceof Error) || !/has been freed/.test(e.message)) throw new Error(`call ${i}: ${name} on a freed object threw ${String(e)}`);
        continue;
      }
      throw new Error(`call ${i}: ${name} on a freed object did not throw`);
    }
    target = pick(sims);
    const [name, op] = pick(ops);
    const before = snapshot(target);
    const t0 = performance.now();
    let failed = null;
    try {
      op(target);
    } catch (e) {
      failed = e;
    }
    const ms = performance.now() - t0;
    if (ms > slowestMs) [slowestMs, slowestCall] = [ms, `${name} (call ${i})`];
    // The target may have been freed by a getter only if that call was refused.
    if (failed) {
      threw++;
      if (!(failed instanceof Error) || typeof failed.message !== "string" || failed.message === "") {
        throw new Error(`call ${i}: ${name} threw a non-Error: ${String(failed)}`);
      }
      const after = snapshot(target);
      if (after !== before) throw new Error(`call ${i}: ${name} threw "${failed.message}" but changed the simulation`);
    }
    for (const g of GETTERS) {
      const v = target[g];
      if (!Number.isFinite(v)) throw new Error(`call ${i}: after ${name}, ${g} = ${v}`);
    }
  }
  for (const s of sims) {
    s.step(1 / 60);
    for (const g of GETTERS) if (!Number.isFinite(s[g])) throw new Error(`at the end, ${g} = ${s[g]}`);
    s.free();
  }
  sims = [];
  return { calls, threw, slowestMs, slowestCall, tableBefore, tableAfter: externrefSlots() };
}

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  const calls = Number(process.argv[2] ?? 1e6);
  const seed = Number(process.argv[3] ?? 1);
  const t0 = performance.now();
  const r = fuzz({ calls, seed });
  console.log(
    `${r.calls} calls (seed ${seed}) in ${((performance.now() - t0) / 1000).toFixed(1)} s: ${r.threw} refused with an Error, ` +
      `all others accepted; slowest call ${r.slowestMs.toFixed(1)} ms (${r.slowestCall}); externref table ${r.tableBefore} → ${r.tableAfter} slots`,
  );
  if (r.tableAfter > r.tableBefore) process.exitCode = 1;
}
