// Screenshots of the standalone and textbook pages at desktop and phone widths,
// light and dark, and what a bad link or attribute looks like:
// `node scripts/screenshots.mjs [dir-to-serve] [out-dir] [name-filter]`.
import { chromium } from "@playwright/test";
import { mkdir } from "node:fs/promises";
import { serve } from "./serve.mjs";
import { launchOptions } from "./browser.mjs";

const [dir = "www", out = "screenshots", only = ""] = process.argv.slice(2);
// A link with keys the widget does not have and values it refuses.
const BAD_LINK = "/index.html?onmouseover=alert(1)&style=color:red&a%20b=1&preset=constructor&damping=lots&timeScale=1e-322&magnification=0x10";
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
  ["bad-link-desktop", BAD_LINK, { width: 1280, height: 1100 }, "light"],
  ["bad-link-phone", BAD_LINK, { width: 390, height: 1800 }, "light"],
  ["bad-link-dark", BAD_LINK, { width: 1280, height: 1100 }, "dark"],
];
for (const [name, path, viewport, colorScheme] of shots.filter(([n]) => n.includes(only))) {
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
