// The suite's vocabulary: `test(name, fn, options)` registers a test that
// the runner runs in every engine with a `Page` (tests/engines/page.mjs).
/** @type {{ name: string, file: string, fn: (page: import("./page.mjs").Page) => Promise<void>, timeout: number, expectErrors: boolean }[]} */
export const tests = [];

/** The file whose tests are being registered (set by the runner as it imports each). */
export const registering = { file: "" };

/** @param {string} name @param {(page: import("./page.mjs").Page) => Promise<void>} fn */
export function test(name, fn, { timeout = 60_000, expectErrors = false } = {}) {
  tests.push({ name, file: registering.file, fn, timeout, expectErrors });
}

export const sleep = (ms) => new Promise((ok) => setTimeout(ok, ms));
