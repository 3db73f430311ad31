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
// says it expects some.
import { readdir } from "node:fs/promises";
import { fileURLToPath, pathToFileURL } from "node:url";
import { parseArgs } from "node:util";
import { engines, startSession, stopAll, toolchainEnv } from "./drivers.mjs";
import { start } from "./server.mjs";
import { Page } from "./page.mjs";
import { tests } from "./harness.mjs";

const { values: opt } = parseArgs({ options: { engines: { type: "string" }, grep: { type: "string" }, dist: { type: "string", default: process.env.WMS_DIST ?? "dist" } } });
const PORT = Number(process.env.WMS_ENGINE_PORT ?? 4183);
const HERE = fileURLToPath(new URL(".", import.meta.url));

for (const f of (await readdir(HERE)).filter((f) => f.endsWith(".test.mjs")).sort()) await import(pathToFileURL(HERE + f).href);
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
try {
  for (const engine of list) {
    const t0 = Date.now();
    let session = null;
    let page = null;
    const open = async () => {
      session = await startSession(engine, console.log);
      page = new Page(session.driver, server.url, engine);
      await page.listen();
      const caps = await session.driver.getCapabilities();
      console.log(`\n${engine.name} ${caps.get("browserVersion")} (${engine.bidi ? "WebDriver BiDi" : "classic WebDriver"})`);
    };
    for (const t of chosen) {
      const s0 = Date.now();
      try {
        if (!session) await open();
        await page.reset();
        await Promise.race([t.fn(page), timeout(t.timeout, "the test")]);
        if (!t.expectErrors) {
          const errors = await page.errors();
          if (errors.length) throw new Error(`page errors:\n    ${errors.join("\n    ")}`);
        }
        passed++;
        console.log(`  ✓ ${t.name} (${((Date.now() - s0) / 1000).toFixed(1)} s)`);
      } catch (e) {
        failed.push(`${engine.name} › ${t.name}`);
        console.log(`  ✗ ${t.name} (${((Date.now() - s0) / 1000).toFixed(1)} s)\n    ${String(e.stack ?? e).split("\n").slice(0, 6).join("\n    ")}`);
        // A session that no longer answers is replaced for the next test.
        if (session && !(await Promise.race([session.driver.getTitle().then(() => true, () => false), new Promise((ok) => setTimeout(() => ok(false), 5000))]))) {
          await session.stop();
          session = null;
        }
      }
    }
    if (session) await session.stop();
    timing.push(`${engine.name} ${((Date.now() - t0) / 1000).toFixed(0)} s`);
  }
} finally {
  await stopAll();
  await server.close();
}
console.log(`\nengines: ${timing.join(", ")}`);
if (failed.length) console.log(`failed:\n  ${failed.join("\n  ")}`);
console.log(`${passed} passed, ${failed.length} failed`);
process.exit(failed.length ? 1 : 0);
