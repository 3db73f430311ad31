// The cross-engine suite's runner: every test in tests/engines/*.test.mjs,
// in each engine this machine has (Chromium through ChromeDriver, Firefox
// through geckodriver with BiDi, WebKitGTK through WebKitWebDriver under
// Xvfb), one session per engine, one description for all of them.
//
//   node tests/engines/run.mjs [--engines chromium,firefox,webkit] [--grep REGEXP] [--dist DIR]
//
// The browser and driver paths: WMS_CHROMIUM, WMS_CHROMEDRIVER, WMS_FIREFOX,
// WMS_GECKODRIVER, WMS_WEBKITDRIVER, WMS_XVFB_RUN where set, else where
// scripts/toolchain.sh finds them (CHROME_PATH, GECKODRIVER, … point it elsewhere).
// Ports: WMS_ENGINE_PORT for the pages (default 4183), the next four for the
// drivers. Every test fails on any page error (uncaught exception,
// unhandled rejection, console error or warning, failed load) unless it
// says it expects some. The engines run side by side (--jobs, or
// WMS_ENGINE_JOBS; 1 runs them one after another), each line prefixed with
// its engine's name.
import { writeFileSync } from "node:fs";
import { readdir } from "node:fs/promises";
import { fileURLToPath, pathToFileURL } from "node:url";
import { parseArgs } from "node:util";
import { engines, startSession, stopAll, toolchainEnv } from "./drivers.mjs";
import { start } from "./server.mjs";
import { Page } from "./page.mjs";
import { registering, tests } from "./harness.mjs";

const { values: opt } = parseArgs({
  options: {
    engines: { type: "string" }, grep: { type: "string" }, dist: { type: "string", default: process.env.WMS_DIST ?? "dist" },
    jobs: { type: "string", default: process.env.WMS_ENGINE_JOBS ?? "3" },
  },
});
const PORT = Number(process.env.WMS_ENGINE_PORT ?? 4183);
const HERE = fileURLToPath(new URL(".", import.meta.url));

for (const f of (await readdir(HERE)).filter((f) => f.endsWith(".test.mjs")).sort()) {
  registering.file = `tests/engines/${f}`;
  await import(pathToFileURL(HERE + f).href);
}
const chosen = tests.filter((t) => !opt.grep || new RegExp(opt.grep).test(t.name));
if (!chosen.length) {
  console.error(`no test matches ${opt.grep}`);
  process.exit(2);
}
const wanted = opt.engines?.split(",");
const list = engines(PORT + 1, toolchainEnv()).filter((e) => !wanted || wanted.includes(e.name));
if (!list.length) {
  console.error("no engine to run: set the browser and driver paths (see scripts/test-engines.sh)");
  process.exit(2);
}

const server = await start(opt.dist, PORT);
const timeout = (ms, what) => new Promise((_, fail) => setTimeout(() => fail(new Error(`${what} took longer than ${ms / 1000} s`)), ms).unref());
let passed = 0;
const failed = [];
const timing = [];
/** Seconds per test file, summed over engines. @type {Map<string, { seconds: number, tests: number }>} */
const files = new Map();

/** One engine's session through every chosen test; its lines carry its name (engines run side by side). */
async function runEngine(engine) {
  const t0 = Date.now();
  const log = (line) => console.log(line.replace(/^/gm, `[${engine.name}] `));
  let session = null;
  let page = null;
  const open = async () => {
    session = await startSession(engine, log);
    page = new Page(session.driver, server.url, engine);
    await page.listen();
    const caps = await session.driver.getCapabilities();
    log(`${engine.name} ${caps.get("browserVersion")} (${engine.bidi ? "WebDriver BiDi" : "classic WebDriver"})`);
  };
  for (const t of chosen) {
    const s0 = Date.now();
    try {
      if (!session) await Promise.race([open(), timeout(120_000, `starting ${engine.name}'s WebDriver session`)]);
      await page.reset();
      await Promise.race([t.fn(page), timeout(t.timeout, "the test")]);
      if (!t.expectErrors) {
        const errors = await page.errors();
        if (errors.length) throw new Error(`page errors:\n    ${errors.join("\n    ")}`);
      }
      passed++;
      log(`  ✓ ${t.name} (${((Date.now() - s0) / 1000).toFixed(1)} s)`);
    } catch (e) {
      failed.push(`${engine.name} › ${t.name}`);
      log(`  ✗ ${t.name} (${((Date.now() - s0) / 1000).toFixed(1)} s)\n    ${String(e.stack ?? e).split("\n").slice(0, 6).join("\n    ")}`);
      // A session that no longer answers is replaced for the next test.
      if (session && !(await Promise.race([session.driver.getTitle().then(() => true, () => false), new Promise((ok) => setTimeout(() => ok(false), 5000))]))) {
        await session.stop();
        session = null;
      }
    }
    const f = files.get(t.file) ?? { seconds: 0, tests: 0 };
    f.seconds += (Date.now() - s0) / 1000;
    f.tests++;
    files.set(t.file, f);
  }
  if (session) await session.stop();
  timing.push(`${engine.name} ${((Date.now() - t0) / 1000).toFixed(0)} s`);
}

// Engines side by side, at most --jobs at once (WMS_ENGINE_JOBS; 1 runs them one after another).
const jobs = Math.max(1, Number(opt.jobs) || 1);
const t0 = Date.now();
try {
  const queue = [...list];
  await Promise.all(Array.from({ length: Math.min(jobs, queue.length) }, async () => {
    for (let e; (e = queue.shift()); ) await runEngine(e);
  }));
} finally {
  await stopAll();
  await server.close();
}
const rows = [...files].sort((a, b) => b[1].seconds - a[1].seconds);
console.log(`\nengines: ${timing.join(", ")} (${((Date.now() - t0) / 1000).toFixed(0)} s wall, ${Math.min(jobs, list.length)} at once)`);
console.log(`time per test file (summed over engines):\n${rows.map(([f, { seconds, tests }]) => `  ${f.padEnd(36)} ${String(tests).padStart(4)} ${seconds.toFixed(1).padStart(7)} s`).join("\n")}`);
if (failed.length) console.log(`failed:\n  ${failed.join("\n  ")}`);
console.log(`${passed} passed, ${failed.length} failed`);
if (process.env.WMS_STAGE_REPORT) {
  const all = ["chromium", "firefox", "webkit"];
  const missing = all.filter((n) => !list.some((e) => e.name === n) && !(wanted && !wanted.includes(n)));
  writeFileSync(process.env.WMS_STAGE_REPORT, JSON.stringify({
    passed, failed: failed.length, skipped: missing.length * chosen.length,
    skips: missing.map((n) => `${n}: not on this machine`),
    files: rows.map(([f, { seconds, tests }]) => [f, tests, Number(seconds.toFixed(1))]),
  }));
}
process.exit(failed.length ? 1 : 0);
