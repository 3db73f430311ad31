// Loading the wasm, once per page, for every widget: fetched beside the
// module (`pkg/washing_machine_sim_bg.wasm`, which the pages preload), or
// from bytes a build carries inline (the single file, the notebook module).

import init from "../../pkg/washing_machine_sim.js";

/** The instance's memory once loaded (typed-array views of the sample records read it). */
export const wasm = { memory: /** @type {WebAssembly.Memory | null} */ (null) };

/** @type {Promise<unknown> | null} */
let ready = null;
/** @type {Uint8Array | null} */
let bytes = null;

/**
 * For the single-file build (www/single.js): use these wasm bytes instead of
 * fetching `pkg/washing_machine_sim_bg.wasm`. Call it in the same task as
 * importing the element; loading waits for a microtask so it can.
 * @param {Uint8Array} b
 */
export function useWasmBytes(b) {
  bytes = b;
}

/**
 * Resolves when the wasm is instantiated (the first call starts it). `url`
 * gives the module's address, made by the element beside itself (a bundle
 * moves this file, not the element's `import.meta.url`); it is asked only
 * when no bytes were given.
 * @param {() => URL} url
 */
export const loadWasm = (url) =>
  (ready ??= Promise.resolve()
    .then(() => init({ module_or_path: bytes ?? url() }))
    .then((exports) => {
      wasm.memory = exports.memory;
    }));

const message = (err) => (err instanceof Error ? err.message : String(err));

/** What a widget says when the wasm cannot be loaded: a blocking policy names the directive to add. */
export function loadFailure(err) {
  const m = message(err);
  // Chromium and WebKit name the policy and the missing source; Firefox says
  // only "call to WebAssembly.instantiateStreaming() blocked by CSP".
  if (/Content Security Policy|\bCSP\b|wasm-eval|unsafe-eval/i.test(m)) {
    return "This simulation could not start: this page's Content Security Policy does not allow WebAssembly. Add 'wasm-unsafe-eval' to its script-src directive, e.g. script-src 'self' 'wasm-unsafe-eval'.";
  }
  return `This simulation could not start: WebAssembly failed to load (${m}). It needs a current browser with WebAssembly enabled.`;
}
