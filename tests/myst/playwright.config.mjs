// The Jupyter Book 2 example's built site content in Chromium (run by
// scripts/test-myst.sh after it builds examples/jupyter-book/_build/site).
import { defineConfig } from "@playwright/test";
import { launchOptions } from "../../scripts/browser.mjs";

export default defineConfig({
  testDir: ".",
  workers: 1,
  retries: 0,
  reporter: [["list"], ["../timing-reporter.mjs"]],
  timeout: 60_000,
  outputDir: "../../test-results/myst",
  use: { launchOptions: launchOptions(), viewport: { width: 1280, height: 900 } },
});
