// The single-file build's entry (scripts/single-file.mjs bundles it into
// dist/washing-machine-sim.html): the embed page's script, with the wasm's
// bytes inside the bundle instead of fetched, so the file makes no request at
// all and runs from file://, in <iframe sandbox="allow-scripts"> (origin
// null, where fetching the module and the wasm is blocked by CORS) and as one
// file uploaded to an LMS. The same sources as the multi-file build; only the
// wasm's route differs.
import wasm from "./pkg/washing_machine_sim_bg.wasm";
import { useWasmBytes } from "./washing-machine-sim.js";
import "./embed.js";

// esbuild's binary loader makes the .wasm import a Uint8Array (the type
// checker, reading pkg/'s .d.ts, thinks it is the module's exports).
useWasmBytes(/** @type {Uint8Array} */ (/** @type {unknown} */ (wasm)));
