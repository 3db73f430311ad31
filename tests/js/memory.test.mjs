// wasm memory stays flat while widgets come and go: the wasm build's
// allocator (src/heap.rs) reuses freed blocks size by size, so creating,
// using and freeing Simulations over and over must not grow the memory,
// whatever order they are freed in and whatever their calls refused.
import { test } from "node:test";
import assert from "node:assert/strict";
import { readFileSync } from "node:fs";
import { initSync, Simulation } from "../../www/pkg/washing_machine_sim.js";

const { memory } = initSync({ module: readFileSync(new URL("../../www/pkg/washing_machine_sim_bg.wasm", import.meta.url)) });
const bytes = () => memory.buffer.byteLength;

/** One widget's life: built, configured, run, copied, refused, freed. */
function life(i) {
  const sim = new Simulation({ drumSpeed: 20 + (i % 150), spinUpTime: i % 3, floorContact: i % 4 ? "fixed" : "unilateral" });
  sim.advanceSampled(0.05, 5 / 1200, 0);
  sim.energyRecord();
  sim.setParams({ damping: 100 + i, stiffness: 1e5 + i });
  const twin = sim.copy();
  twin.step(0.01);
  for (const bad of [() => sim.setParams({ stifness: 1, [`k${i}`.repeat(1 + (i % 40))]: 2 }), () => sim.setParams({ damping: "x".repeat(i % 300) }), () => sim.step(-1), () => new Simulation({ washerMass: -i })]) {
    assert.throws(bad);
  }
  sim.params();
  sim.derived();
  sim.steadyStart();
  return [sim, twin];
}

test("2000 widgets created, used and freed leave wasm memory flat", () => {
  for (let i = 0; i < 50; i++) for (const s of life(i)) s.free(); // the first blocks of each size
  const before = bytes();
  for (let i = 0; i < 2000; i++) for (const s of life(i)) s.free();
  assert.equal(bytes(), before, "wasm memory grew");
});

test("freed in any order, batches of widgets reuse the same memory", () => {
  let seed = 5;
  const random = () => ((seed = (seed * 1103515245 + 12345) % 2 ** 31) / 2 ** 31);
  const batch = () => {
    const live = [];
    for (let i = 0; i < 40; i++) live.push(...life(i));
    while (live.length) live.splice(Math.floor(random() * live.length), 1)[0].free();
  };
  batch();
  batch();
  const before = bytes();
  for (let round = 0; round < 40; round++) batch();
  assert.equal(bytes(), before, "wasm memory grew");
});

test("a getter that makes wasm memory grow while setParams reads its object loses nothing", () => {
  // readParams hands its numbers to wasm through a view made after the
  // reading (takeParams), so a memory that grew meanwhile is no matter.
  const sim = new Simulation();
  const made = [];
  const grow = () => {
    const before = bytes();
    while (bytes() === before) made.push(new Simulation());
  };
  sim.setParams({ stiffness: 2e5, get damping() { grow(); return 5; }, drumSpeed: 33 });
  assert.deepEqual([sim.params().stiffness, sim.params().damping, sim.params().drumSpeed], [2e5, 5, 33]);
  const other = new Simulation({ get washerMass() { grow(); return 40; }, gravity: 3 });
  assert.deepEqual([other.params().washerMass, other.params().gravity], [40, 3]);
  for (const s of [sim, other, ...made]) s.free();
});
