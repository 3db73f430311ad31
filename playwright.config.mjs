// Browser tests of the built pages (dist/), in the system's headless Chromium.
import { defineConfig } from "@playwright/test";
import { launchOptions } from "./scripts/browser.mjs";

const PORT = Number(process.env.WMS_TEST_PORT ?? 4173);
// WMS_DIST serves another build (e.g. an older one, to see a new test fail on it).
const DIST = process.env.WMS_DIST ?? "dist";

export default defineConfig({
  testDir: "tests/e2e",
  workers: 2,
  retries: 0,
  reporter: [["list"], ["./tests/timing-reporter.mjs"]],
  timeout: 30_000,
  use: { baseURL: `http://127.0.0.1:${PORT}`, launchOptions: launchOptions(), viewport: { width: 1280, height: 900 } },
  webServer: { command: `node scripts/serve.mjs ${DIST} ${PORT}`, url: `http://127.0.0.1:${PORT}/index.html`, reuseExistingServer: false },
});
