// What the wasm holds, function by function: section sizes, the largest
// function bodies, and totals per kind (wasm-bindgen shims, maths, allocator,
// core::fmt, ...). It needs a build that kept its name section:
//
//   bash scripts/build-wasm.sh --names target/pkg-names
//   node benches/wasm-size.mjs target/pkg-names/washing_machine_sim_bg.wasm [top]
//
// (The web build drops the names; its total and gzip -9 size are what
// scripts/build-wasm.sh prints. A name section adds nothing else: the code
// and data are the same bytes.)
import { readFileSync } from "node:fs";
import { gzipSync } from "node:zlib";

const args = process.argv.slice(2).filter((a) => !a.startsWith("--"));
const file = args[0] ?? "target/pkg-names/washing_machine_sim_bg.wasm";
const top = Number(args[1] ?? 15);
const bytes = readFileSync(file);

let at = 8;
const leb = () => {
  let result = 0, shift = 0, b;
  do {
    b = bytes[at++];
    result += (b & 0x7f) * 2 ** shift;
    shift += 7;
  } while (b & 0x80);
  return result;
};
const name = () => {
  const n = leb();
  const s = bytes.subarray(at, at + n).toString("utf8");
  at += n;
  return s;
};
const limits = () => {
  const flags = leb();
  leb();
  if (flags & 1) leb();
};

const SECTION = ["custom", "type", "import", "function", "table", "memory", "global", "export", "start", "element", "code", "data", "data count", "tag"];
const sections = [];
const bodies = []; // [size including its length prefix, index among defined functions]
const names = new Map();
let importedFunctions = 0;
while (at < bytes.length) {
  const id = bytes[at++];
  const size = leb();
  const start = at;
  let label = SECTION[id] ?? `section ${id}`;
  if (id === 0) {
    label = `custom "${name()}"`;
    if (label === 'custom "name"') {
      while (at < start + size) {
        const sub = bytes[at++];
        const len = leb();
        const end = at + len;
        if (sub === 1) for (let n = leb(); n > 0; n--) names.set(leb(), name());
        at = end;
      }
    }
  } else if (id === 2) {
    for (let n = leb(); n > 0; n--) {
      name();
      name();
      const kind = bytes[at++];
      if (kind === 0) {
        leb();
        importedFunctions++;
      } else if (kind === 1) {
        at++;
        limits();
      } else if (kind === 2) limits();
      else if (kind === 3) at += 2;
      else leb();
    }
  } else if (id === 10) {
    for (let n = leb(), i = 0; i < n; i++) {
      const before = at;
      const len = leb();
      at += len;
      bodies.push([at - before, i]);
    }
  }
  sections.push([label, size + 1 + (size < 128 ? 1 : size < 16384 ? 2 : size < 2097152 ? 3 : 4)]);
  at = start + size;
}

// In this order: the first pattern a name matches gives its kind.
const KINDS = [
  ["wasm-bindgen: the exports' shims", /shim$|^(simulation|rk4baseline)_|^__wbg_/],
  ["wasm-bindgen and js-sys runtime", /^__wbindgen|wasm_bindgen|^__externref|js_sys|WasmAbi|WasmRefCell|WasmRet/],
  ["maths (libm: sin, cos, exp, atan2, hypot, ...)", /compiler_builtins.*math|^(hypot|fmax|fmin|exp|atan2?|sin|cos|round|fmod)$|washing_machine_sim::trig::/],
  ["the allocator", /dlmalloc|__rdl_|__rust_(alloc|dealloc|realloc)|alloc_impl|handle_alloc_error|alloc_error_hook|washing_machine_sim::heap::/],
  ["core::fmt and panicking", /fmt|panic|expect_failed|unwrap_failed|Payload|Any>::type_id/],
  ["error messages and codes built in Rust", /washing_machine_sim::(wasm::(describe|js_num|param_err|step_err|steady_err|err|number_arg|omega_arg|clip|js_err|step_length)|model::(nearest_key|edit_distance))|to_ascii_lowercase|String>::push|Chars/],
];
const kinds = new Map(KINDS.map(([k]) => [k, 0]));
kinds.set("other (the physics and the exports' bodies)", 0);
let code = 0;
for (const [size, i] of bodies) {
  code += size;
  const fn = names.get(importedFunctions + i) ?? `#${importedFunctions + i}`;
  const kind = KINDS.find(([, re]) => re.test(fn))?.[0] ?? "other (the physics and the exports' bodies)";
  kinds.set(kind, kinds.get(kind) + size);
}

const kb = (n) => `${(n / 1000).toFixed(1).padStart(6)} KB`;
console.log(`${file}: ${bytes.length} bytes (${kb(bytes.length).trim()}), gzip ${gzipSync(bytes, { level: 9 }).length} bytes (zlib level 9)`);
console.log(`\nsections:`);
for (const [label, size] of sections) console.log(`  ${label.padEnd(28)} ${String(size).padStart(7)}`);
console.log(`\n${bodies.length} functions, ${code} bytes of code${names.size ? "" : " (no name section: names unknown)"}; by kind:`);
for (const [kind, size] of kinds) console.log(`  ${kind.padEnd(48)} ${String(size).padStart(7)}`);
console.log(`\nlargest ${top} function bodies (bytes, name):`);
for (const [size, i] of [...bodies].sort((a, b) => b[0] - a[0]).slice(0, top)) {
  const fn = names.get(importedFunctions + i) ?? `#${importedFunctions + i}`;
  console.log(`  ${String(size).padStart(6)}  ${fn.length > 110 ? `${fn.slice(0, 107)}...` : fn}`);
}
if (process.argv.includes("--all")) {
  console.log(`\nall function bodies:`);
  for (const [size, i] of [...bodies].sort((a, b) => b[0] - a[0])) console.log(`  ${String(size).padStart(6)}  ${names.get(importedFunctions + i) ?? i}`);
}
