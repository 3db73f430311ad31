// Browser tests of the built pages (dist/), in the system's headless Chromium.
import { defineConfig } from "@playwright/test";
import { launchOptions } from "./scripts/browser.mjs";

const PORT = Number(process.env.WMS_TEST_PORT ?? 4173);

export default defineConfig({
  testDir: "tests/e2e",
  workers: 2,
  retries: 0,
  reporter: [["list"]],
  timeout: 30_000,
  use: { baseURL: `http://127.0.0.1:${PORT}`, launchOptions: launchOptions(), viewport: { width: 1280, height: 900 } },
  webServer: { command: `node scripts/serve.mjs dist ${PORT}`, url: `http://127.0.0.1:${PORT}/index.html`, reuseExistingServer: false },
});
