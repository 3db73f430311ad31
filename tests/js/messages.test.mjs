// The messages src/read-params.js words for the wasm (issue 18 moved them out
// of Rust), for the refusals a test cannot provoke through the API (a step
// that would outgrow 1e150 needs a state already at the edge; running out of
// work on floor switches needs a contrived machine): each expected string is
// what the Rust facade's `Display` wrote for the same error (src/model.rs,
// src/simulation.rs). The codes and numbers are those src/wasm.rs passes.
// tests/js/golden.test.mjs covers every refusal the API can reach.
import { test } from "node:test";
import assert from "node:assert/strict";
import { describe, fail } from "../../src/read-params.js";

const RETURNED = Symbol.for("washing-machine-sim.returned-error");
const CASES = [
  [7, [0, 1, 1.0000010000000001e150, 3.5e152], "dt = 1 was refused: the motion would grow beyond what the simulation can represent (its amplitude √(Δy² + (Δẏ/ω_n)²) would reach 1.0000010000000001e+150 m and its peak speed 3.5e+152 m/s, and both must stay ≤ 1e150); nothing changed. Add damping, or reset()"],
  [7, [1, 12.5, 2e150, 1e-3], "until = 12.5 was refused: the motion would grow beyond what the simulation can represent (its amplitude √(Δy² + (Δẏ/ω_n)²) would reach 2e+150 m and its peak speed 0.001 m/s, and both must stay ≤ 1e150); nothing changed. Add damping, or reset()"],
  [8, [0, 0.1, 12345], "dt = 0.1 was refused: the machine switched between standing on the floor and flying 12345 times before this call used up the work one call may do (2e5 units); nothing changed. Take shorter steps"],
  [8, [1, 3.25, 7], "until = 3.25 was refused: the machine switched between standing on the floor and flying 7 times before this call used up the work one call may do (2e5 units); nothing changed. Take shorter steps"],
  [6, [1, 3, 2.5, 0.5, 9.9e4, 1], "until = 3 is out of range: with these parameters it must be ≤ 2.5 (at most 0.5 s past the current time). The motion's fastest rate (natural frequency + damping/total mass + drum speed) is 99000 rad/s, and one call spends at most a tenth of its 2e5 units of work on substeps of about a radian each (the rest is kept for the machine's switches between standing and flying), so that no call runs long; take several shorter steps"],
  [5, [3, -1], "firstIndex = -1 is out of range: it must be a number ≥ 0"],
  [2, [6e149, 2.5e153, 5, 1e9, 6, 0, 13, -3.5], "changing stiffness to 1000000000, damping to 0, initialVelocity to -3.5 was refused: with the machine moving as it does now, the motion would grow beyond what the simulation can represent (its amplitude √(Δy² + (Δẏ/ω_n)²) would be 6e+149 m and its peak speed 2.5e+153 m/s, and both must stay ≤ 1e150); nothing changed. Change less at once, add damping, or reset() first"],
  [1, [1e6, 5e5, 4e5, 1e4], "these parameters move faster than the simulation supports: natural frequency √(stiffness/total mass) = 500000 rad/s, damping/total mass = 400000 1/s and drumSpeed = 10000 rad/s add up to 1000000, which must be ≤ 1e5; lower stiffness, damping or drumSpeed, or raise the masses"],
  [0, [9, -1e300], "freeLength = -1e+300 is out of range: it must be ≥ -1e3 and ≤ 1e3 m"],
  [4, [12, -4e9, 40, 4e9], "no usable steady start: at drumSpeed = 40 the steady amplitude is 4000000000 m, and starting on it needs initialDisplacement = -4000000000, which is out of range (it must be ≥ -1e3 and ≤ 1e3 m). The drum is too close to undamped resonance; add damping or move drumSpeed away from the natural frequency"],
];

test("fail() words each error code as the Rust facade did", () => {
  for (const [code, numbers, want] of CASES) {
    const e = fail(code, new Float64Array(numbers), undefined);
    assert.ok(e instanceof Error && e[RETURNED] === true, `code ${code}: a marked Error`);
    assert.equal(e.message, want);
  }
});

test("fail() and describe() never throw, whatever they are given", () => {
  const { proxy, revoke } = Proxy.revocable({}, {});
  revoke();
  for (const v of [proxy, Symbol("s"), 1n, "\uD800", { toString() { throw new Error("x"); } }]) assert.equal(typeof describe(v), "string");
  for (const code of [-1, 99, 0.5, NaN]) assert.ok(fail(code, new Float64Array([1, 2]), proxy) instanceof Error);
  assert.ok(fail(0, new Float64Array([99, 1]), undefined) instanceof Error); // an index out of the table
});
