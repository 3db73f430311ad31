// What the built wasm (www/pkg) holds, as issue 18 left it: no panic path
// (src/wasm.rs says why: a panic's source location would be in its data, and
// with it std's panic machinery and Rust's string formatting), and at most
// 30 KB gzipped. `node benches/wasm-size.mjs` lists it function by function.
import { test } from "node:test";
import assert from "node:assert/strict";
import { readFileSync } from "node:fs";
import { gzipSync } from "node:zlib";

const wasm = readFileSync(new URL("../../www/pkg/washing_machine_sim_bg.wasm", import.meta.url));

/** The bytes of the data section's segments, as text. */
function dataText() {
  let at = 8;
  const leb = () => {
    let r = 0, shift = 0, b;
    do {
      b = wasm[at++];
      r += (b & 0x7f) * 2 ** shift;
      shift += 7;
    } while (b & 0x80);
    return r;
  };
  while (at < wasm.length) {
    const id = wasm[at++];
    const size = leb();
    if (id === 11) return wasm.subarray(at, at + size).toString("latin1");
    at += size;
  }
  return "";
}

test("the wasm has no panic path: no source location, no panic message in its data", () => {
  const data = dataText();
  assert.ok(data.length > 0, "a data section");
  for (const sign of [".rs", "/rustc/", "panicked", "index out of bounds", "capacity overflow", "unwrap()", "already borrowed"]) {
    assert.ok(!data.includes(sign), `the data holds "${sign}": some code can panic again (see src/wasm.rs)`);
  }
});

test("the wasm is at most 30 KB gzipped", () => {
  const gzipped = gzipSync(wasm, { level: 9 }).length;
  assert.ok(gzipped <= 30000, `${gzipped} bytes gzipped (${wasm.length} raw)`);
});
