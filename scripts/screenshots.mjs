// Screenshots of the standalone and textbook pages at desktop and phone widths,
// light and dark: `node scripts/screenshots.mjs [dir-to-serve] [out-dir]`.
import { chromium } from "@playwright/test";
import { mkdir } from "node:fs/promises";
import { serve } from "./serve.mjs";
import { launchOptions } from "./browser.mjs";

const [dir = "www", out = "screenshots"] = process.argv.slice(2);
await mkdir(out, { recursive: true });
const server = await serve(dir, 0);
const base = `http://127.0.0.1:${server.address().port}`;
const browser = await chromium.launch(launchOptions());
const shots = [
  ["standalone-desktop", "/index.html?preset=spinup", { width: 1280, height: 1100 }, "light"],
  ["standalone-phone", "/index.html?preset=resonance", { width: 390, height: 1800 }, "light"],
  ["standalone-dark", "/index.html?preset=hop", { width: 1280, height: 1100 }, "dark"],
  ["textbook-desktop", "/textbook.html", { width: 1280, height: 2600 }, "light"],
  ["textbook-phone", "/textbook.html", { width: 390, height: 3600 }, "light"],
];
for (const [name, path, viewport, colorScheme] of shots) {
  const page = await browser.newPage({ viewport, colorScheme, deviceScaleFactor: name.includes("phone") ? 2 : 1 });
  const errors = [];
  page.on("console", (m) => (m.type() === "error" || m.type() === "warning") && errors.push(m.text()));
  page.on("pageerror", (e) => errors.push(String(e)));
  await page.goto(base + path);
  await page.waitForTimeout(name.startsWith("standalone-desktop") ? 9000 : 3500);
  await page.screenshot({ path: `${out}/${name}.png`, fullPage: true });
  console.log(`${out}/${name}.png${errors.length ? "  console: " + errors.join(" | ") : ""}`);
  await page.close();
}
await browser.close();
server.close();
