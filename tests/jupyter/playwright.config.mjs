// The headless JupyterLab test (scripts/test-jupyter.sh starts the server and
// passes its address in WMS_JUPYTER_URL; this config only drives Chromium).
import { defineConfig } from "@playwright/test";
import { launchOptions } from "../../scripts/browser.mjs";

export default defineConfig({
  testDir: ".",
  workers: 1,
  retries: 0,
  reporter: [["list"], ["../timing-reporter.mjs"]],
  timeout: 150_000,
  expect: { timeout: 30_000 },
  outputDir: "../../test-results/jupyter",
  use: {
    baseURL: process.env.WMS_JUPYTER_URL,
    launchOptions: launchOptions(),
    viewport: { width: 1280, height: 900 },
    actionTimeout: 30_000,
    navigationTimeout: 60_000,
  },
});
