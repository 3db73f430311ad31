// Browser tests of the built pages (dist/), in the system's headless Chromium.
import { defineConfig } from "@playwright/test";
import { launchOptions } from "./scripts/browser.mjs";

const PORT = Number(process.env.WMS_TEST_PORT ?? 4173);
// WMS_DIST serves another build (e.g. an older one, to see a new test fail on it).
const DIST = process.env.WMS_DIST ?? "dist";

export default defineConfig({
  testDir: "tests/e2e",
  // smoke.spec.mjs is `npm run test:quick`'s browser check (WMS_SMOKE=1); the
  // full suite checks each of those pages more closely and leaves it out.
  testIgnore: process.env.WMS_SMOKE ? [] : ["**/smoke.spec.mjs"],
  testMatch: process.env.WMS_SMOKE ? ["**/smoke.spec.mjs"] : ["**/*.spec.mjs"],
  workers: 2,
  retries: 0,
  reporter: [["list"], ["./tests/timing-reporter.mjs"]],
  // Generous: a timeout only bounds how long a failure takes to be reported,
  // and a loaded machine (one core busy elsewhere) must not fail a test.
  timeout: 90_000,
  expect: { timeout: 20_000 },
  // reuseContext: each worker keeps one browser context and one tab, which
  // Playwright resets between tests (storage, routes, init scripts, clock,
  // viewport and media emulation; the tab goes to about:blank), so a test
  // starts as on a new page; a test whose context options differ
  // (deviceScaleFactor, touch) gets a context of its own. The widget keeps no
  // storage. Measured (target/probe): a page load and start costs 1.0 CPU-s
  // in a kept context against 1.6 in a new one; the suite 239 s against 312.
  use: { reuseContext: true, baseURL: `http://127.0.0.1:${PORT}`, launchOptions: launchOptions(), viewport: { width: 1280, height: 900 }, navigationTimeout: 60_000, actionTimeout: 30_000 },
  webServer: { command: `node scripts/serve.mjs ${DIST} ${PORT}`, url: `http://127.0.0.1:${PORT}/index.html`, reuseExistingServer: false },
});
