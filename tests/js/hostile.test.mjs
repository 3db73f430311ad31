// The JS API against a hostile caller: arguments that run code (getters,
// Proxy traps, revoked Proxies), calls on freed or forged objects, calls back
// into an object from inside its own setParams, and non-numbers for every
// numeric argument. Each must throw an Error naming what was wrong and leave
// the object bit-identical and usable; none may leak wasm stack or externref
// table slots. Then a short seeded run of scripts/fuzz-bindings.mjs.
import { test } from "node:test";
import assert from "node:assert/strict";
import { Simulation } from "../../www/pkg/washing_machine_sim.js";
import { externrefSlots, fuzz, GETTERS, snapshot } from "../../scripts/fuzz-bindings.mjs";

const revokedProxy = () => {
  const { proxy, revoke } = Proxy.revocable({}, {});
  revoke();
  return proxy;
};

/** Asserts `fn` throws an Error whose message matches, and `sim` is unchanged. */
function refuses(sim, fn, pattern) {
  const before = snapshot(sim);
  assert.throws(fn, (e) => e instanceof Error && pattern.test(e.message), `expected an Error matching ${pattern}`);
  assert.equal(snapshot(sim), before, `${pattern}: the simulation changed`);
}

/**
 * The object still works: it steps exactly like a twin built from `params`
 * and brought to the same time (by `history`, if not by one step).
 */
function stillWorks(sim, params, history = (/** @type {Simulation} */ twin) => twin.step(sim.time)) {
  if (sim.time === 0) sim.step(1e-3);
  const twin = new Simulation(params);
  history(twin);
  sim.step(0.25);
  twin.step(0.25);
  assert.equal(snapshot(sim), snapshot(twin));
  twin.free();
}

const HOSTILE_PARAMS = [
  ["an ownKeys trap that throws", () => new Proxy({ damping: 1 }, { ownKeys() { throw new Error("no keys"); } }), /^params: listing its keys threw Error: no keys$/],
  ["a getOwnPropertyDescriptor trap that throws", () => new Proxy({ damping: 1 }, { getOwnPropertyDescriptor() { throw new Error("no"); } }), /^params\["damping"\]: reading its property descriptor threw Error: no$/],
  ["an ownKeys trap that lists a key twice", () => new Proxy({ damping: 1 }, { ownKeys: () => ["damping", "damping"] }), /^params: listing its keys threw TypeError: .*duplicate/],
  ["a get trap that throws", () => new Proxy({ damping: 1 }, { get() { throw new RangeError("trap"); } }), /^params\["damping"\]: reading its value threw RangeError: trap$/],
  ["a revoked Proxy", revokedProxy, /^params must be an object of parameter values, got a revoked Proxy$/],
  ["a revoked Proxy as a value", () => ({ damping: revokedProxy() }), /^damping must be a number ≥ 0 and ≤ 1e8 N·s\/m, got a revoked Proxy$/],
  ["a getter that throws 42", () => ({ get stiffness() { throw 42; } }), /^params\["stiffness"\]: reading its value threw 42$/],
  ["a getter that throws an unprintable value", () => ({ get damping() { throw { toString() { throw new Error("x"); } }; } }), /^params\["damping"\]: reading its value threw a value that cannot be converted to text$/],
  ["a getter that throws a Symbol", () => ({ get damping() { throw Symbol("s"); } }), /^params\["damping"\]: reading its value threw Symbol\(s\)$/],
];

test("hostile params objects throw an Error naming the key, and change nothing", () => {
  const sim = new Simulation({ spinUpTime: 3 });
  sim.step(0.4);
  for (const [what, make, pattern] of HOSTILE_PARAMS) {
    refuses(sim, () => sim.setParams(make()), pattern);
    assert.throws(() => new Simulation(make()), (e) => e instanceof Error && pattern.test(e.message), `constructor with ${what}`);
  }
  stillWorks(sim, { spinUpTime: 3 });
  sim.free(); // free() works: the borrow was released every time
});

test("a getter cannot call back into the object whose setParams is reading it", () => {
  const sim = new Simulation();
  sim.step(0.1);
  for (const call of [(s) => s.step(1), (s) => s.free(), (s) => s.time, (s) => s.setParams({ damping: 1 }), (s) => s.reset()]) {
    refuses(sim, () => sim.setParams({ get damping() { call(sim); return 5; } }), /reading its value threw Error: Simulation\.\w+ was called from inside this Simulation's own setParams/);
  }
  // Other objects may be used from the getter; the change then applies.
  const other = new Simulation();
  sim.setParams({ get damping() { other.step(0.5); return other.time * 100; } });
  assert.equal(sim.params().damping, 50);
  stillWorks(sim, {}, (twin) => {
    twin.step(0.1);
    twin.setParams({ damping: 50 });
  });
  sim.free();
  other.free();
});

test("non-numbers for every numeric argument throw naming the argument", () => {
  const sim = new Simulation();
  sim.step(0.2);
  const bad = [["0x10", 'the string "0x10"'], [null, "null"], [[], "an array"], [new Date(0), "an object"], [10n, "a BigInt"], [Symbol("s"), "a Symbol"], [revokedProxy(), "a revoked Proxy"], [undefined, "undefined"]];
  for (const [v, said] of bad) {
    const got = new RegExp(`got ${said.replace(/[()[\]]/g, "\\$&")}$`);
    refuses(sim, () => sim.step(v), new RegExp(`^dt must be a number .*${got.source}`));
    refuses(sim, () => sim.advanceSampled(v, 0.01, 0), new RegExp(`^until must be a number .*${got.source}`));
    refuses(sim, () => sim.advanceSampled(sim.time + 0.1, v, 0), new RegExp(`^interval must be a number .*${got.source}`));
    refuses(sim, () => sim.advanceSampled(sim.time + 0.1, 0.01, v), new RegExp(`^firstIndex must be a number .*${got.source}`));
    refuses(sim, () => sim.steadyAmplitudeAt(v), new RegExp(`^omega must be a number .*${got.source}`));
    refuses(sim, () => sim.phaseAt(v), new RegExp(`^omega must be a number .*${got.source}`));
  }
  for (const w of [-1, NaN, Infinity, -Infinity]) refuses(sim, () => sim.steadyAmplitudeAt(w), /^omega = .* is out of range: it must be ≥ 0 and finite/);
  // Every finite ω ≥ 0 has a finite amplitude and phase (the curve tends to m_c e / m_T).
  const p = sim.params();
  const ratio = (p.clothesMass * p.eccentricity) / (p.washerMass + p.drumMass + p.clothesMass);
  for (const w of [0, 5e-324, 1, 1e10, 1e154, 1e200, Number.MAX_VALUE]) {
    const x = sim.steadyAmplitudeAt(w);
    const phi = sim.phaseAt(w);
    assert.ok(Number.isFinite(x) && x >= 0 && Number.isFinite(phi), `ω = ${w}: X = ${x}, φ = ${phi}`);
    if (w >= 1e10) assert.ok(Math.abs(x / ratio - 1) < 1e-12, `ω = ${w}: X = ${x}, want → ${ratio}`);
  }
  stillWorks(sim, {});
  sim.free();
});

test("the externref table does not grow across 1e5 hostile calls", () => {
  const sim = new Simulation();
  const throwing = { get damping() { throw 42; } };
  const trap = new Proxy({}, { ownKeys() { throw new Error("x"); } });
  const revoked = revokedProxy();
  const round = (i) => {
    for (const f of [() => sim.setParams(throwing), () => sim.setParams(trap), () => sim.setParams({ damping: revoked }), () => sim.step(revoked), () => sim.setParams(i % 2 ? revoked : "x")]) {
      try {
        f();
      } catch {
        // refused, as it should be
      }
    }
  };
  for (let i = 0; i < 1000; i++) round(i); // settle whatever the first calls allocate
  const before = externrefSlots();
  for (let i = 0; i < 20000; i++) round(i);
  assert.equal(externrefSlots(), before, "externref table slots");
  stillWorks(sim, {});
  sim.free();
});

// 1e5 calls, each one checked, and the table counted across them: a call on
// a freed object that still entered wasm, or kept a slot, shows at once. (It
// made 1e6 calls and counted nothing; the count is the stronger check, at a
// tenth of the 7.5 s.)
test("calls on a freed object throw before entering wasm, 1e5 times over, leave no externref slot, and hurt no one", () => {
  const healthy = new Simulation({ spinUpTime: 2 });
  healthy.step(0.5);
  const dead = new Simulation();
  dead.free();
  const calls = [
    ...GETTERS.map((g) => () => dead[g]),
    () => dead.step(0.1), () => dead.advanceSampled(1, 0.01, 0), () => dead.setParams({}), () => dead.params(),
    () => dead.derived(), () => dead.reset(), () => dead.steadyStart(), () => dead.steadyAmplitudeAt(1),
    () => dead.phaseAt(1), () => dead.sampleRecords(), () => dead.free(),
  ];
  for (const c of calls) assert.throws(c, /^Error: this Simulation has been freed$/);
  const slots = externrefSlots();
  let refused = 0;
  for (let i = 0; i < 1e5; i++) {
    try {
      calls[i % calls.length]();
    } catch (e) {
      if (/** @type {Error} */ (e).message === "this Simulation has been freed") refused++;
    }
  }
  assert.equal(refused, 1e5);
  assert.equal(externrefSlots(), slots, "externref table slots");
  stillWorks(healthy, { spinUpTime: 2 });
  healthy.free();
});

test("forged and foreign receivers are refused", () => {
  const a = new Simulation();
  const b = new Simulation();
  a.step(0.1);
  const before = snapshot(a);
  assert.throws(() => Simulation.prototype.step.call({}, 0.1), /Simulation\.step called on something that is not a Simulation/);
  assert.throws(() => Object.getOwnPropertyDescriptor(Simulation.prototype, "time").get.call(Object.create(Simulation.prototype)), /not a Simulation/);
  b.__wbg_ptr = a.__wbg_ptr; // b now claims a's memory
  assert.throws(() => b.step(0.1), /internal pointer was tampered with/);
  assert.equal(snapshot(a), before);
  assert.ok(a instanceof Simulation);
  a.free();
});

test("a short seeded fuzz of every hostile class keeps every promise", () => {
  for (const seed of [1, 2, 3]) {
    const r = fuzz({ calls: 15000, seed });
    assert.ok(r.threw > 1000 && r.threw < r.calls, `seed ${seed}: ${r.threw} of ${r.calls} refused`);
    assert.equal(r.tableAfter, r.tableBefore, `seed ${seed}: externref table grew`);
  }
});

test("constructors nested inside getters are refused beyond 16 levels, before wasm's stack overflows", () => {
  // A thousand levels used to overflow wasm's shadow stack into its memory.
  let deepest = 0;
  let refusal = "";
  const nest = (n, level = 1) => (n === 0 ? { damping: 1 } : {
    get damping() {
      deepest = Math.max(deepest, level);
      try {
        new Simulation(nest(n - 1, level + 1)).free();
      } catch (e) {
        if (!refusal && /refused/.test(e.message)) refusal = e.message;
        throw e;
      }
      return 1;
    },
  });
  assert.doesNotThrow(() => new Simulation(nest(10)).free());
  assert.throws(() => new Simulation(nest(1000)), (e) => e instanceof Error && e.message.startsWith('params["damping"]: reading its value threw'));
  assert.equal(deepest, 16, "getter levels reached");
  assert.equal(refusal, "new Simulation refused: constructors and setParams nested more than 16 deep inside one another's getters");
  const sim = new Simulation();
  assert.throws(() => sim.setParams({ get damping() { return new Simulation(nest(1000)).time; } }), /reading its value threw/);
  stillWorks(sim, {});
  sim.free();
});

test("a page that exhausts the JS stack gets clear Errors, never a corrupted instance", async () => {
  // Its own runaway recursion calls the API at every depth, so some call hits
  // the stack limit inside wasm. Run apart: by design that stops the module.
  const { spawnSync } = await import("node:child_process");
  const script = `
    import { readFileSync } from "node:fs";
    import { initSync, Simulation } from ${JSON.stringify(new URL("../../www/pkg/washing_machine_sim.js", import.meta.url).href)};
    initSync({ module: readFileSync(new URL("../../www/pkg/washing_machine_sim_bg.wasm", ${JSON.stringify(import.meta.url)})) });
    const sim = new Simulation();
    const seen = new Set();
    // The engine's own "Maximum call stack size exceeded", thrown as a call
    // begins and before it reaches wasm, is a clear error too.
    const note = (e) => seen.add(e instanceof RangeError && /call stack/.test(e.message) ? "engine: stack exhausted"
      : e instanceof Error && e.constructor === Error ? e.message.replace(/ \\(.*$/, "").slice(0, 60) : "NOT A PLAIN Error: " + e);
    function f(d) {
      try { sim.setParams({ damping: 100 + (d % 7) }); sim.step(0.001); new Simulation({ damping: 3 }).free(); sim.time; } catch (e) { note(e); }
      try { f(d + 1); } catch {}
    }
    for (let i = 0; i < 5; i++) f(0);
    try { new Simulation().step(0.1); seen.add("still running"); } catch (e) { note(e); }
    console.log(JSON.stringify([...seen]));`;
  const r = spawnSync(process.execPath, ["--input-type=module", "-e", script], { encoding: "utf8", timeout: 60000 });
  assert.equal(r.status, 0, r.stderr);
  const seen = JSON.parse(r.stdout);
  for (const s of seen) assert.ok(!s.startsWith("NOT A PLAIN Error"), s);
  assert.ok(seen.every((s) => s === "still running" || s === "engine: stack exhausted" || s.startsWith("washing-machine-sim stopped: ")), JSON.stringify(seen));
});

test("setters a page put on Object.prototype neither run nor break params(), derived() or steadyStart()", () => {
  const sim = new Simulation({ drumSpeed: 60 });
  const keys = [...Object.keys(sim.params()), ...Object.keys(sim.derived()), "initialDisplacement", "initialVelocity"];
  const ran = [];
  for (const k of keys) Object.defineProperty(Object.prototype, k, { set() { ran.push(k); throw new Error(`setter ${k}`); }, configurable: true });
  try {
    const p = sim.params();
    const d = sim.derived();
    const start = sim.steadyStart();
    assert.equal(p.drumSpeed, 60);
    assert.equal(d.totalMass, 65.5);
    assert.ok(Number.isFinite(start.initialVelocity));
  } finally {
    for (const k of keys) delete Object.prototype[k];
  }
  assert.deepEqual(ran, []);
  stillWorks(sim, { drumSpeed: 60 });
  sim.free();
});
