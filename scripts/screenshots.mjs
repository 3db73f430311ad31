// Screenshots of the standalone and textbook pages at desktop and phone widths,
// light and dark, what a bad link or attribute looks like, and the widget
// embedded as textbooks embed it (an iframe with the resize snippet, the
// single file in a sandbox, hostile and right-to-left hosts, a host's own
// dark marker, print, fallback content):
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
// Host pages, served on the same origin by route (not files in dist/).
const widget = (attrs) => `<washing-machine-sim ${attrs}><p>Fallback: a static figure would be here.</p></washing-machine-sim>`;
const hostPage = (htmlAttrs, css, body) => `<!doctype html><html lang="en" ${htmlAttrs}><meta charset="utf-8"><meta name="viewport" content="width=device-width">
<title>host</title><style>body { max-width: 760px; margin: 0 auto; padding: 12px; font: 17px/1.6 Georgia, serif; } ${css}</style>
<h2>9.4 Resonance</h2><p>Host text before the figure.</p>${body}<p>Host text after the figure.</p><script type="module" src="/washing-machine-sim.js"></script>`;
const RESIZE = `<script>addEventListener("message", (e) => { if (e.data?.type !== "washing-machine-sim:resize") return;
  for (const f of document.querySelectorAll("iframe")) if (f.contentWindow === e.source) f.style.height = e.data.height + "px"; });</script>`;
const HOSTS = {
  "/host-iframe.html": hostPage("", "iframe { width: 100%; border: 0; display: block; }", `<iframe src="/embed.html?preset=spinup&panels=chart+response&autoplay" title="Spin-up"></iframe>${RESIZE}`),
  "/host-sandbox.html": hostPage("", "iframe { width: 100%; height: 760px; border: 1px solid #ccc; }", `<iframe sandbox="allow-scripts" src="/washing-machine-sim.html?preset=hop&panels=scene+chart&autoplay" title="Hop"></iframe>`),
  "/host-hostile.html": hostPage(
    "",
    "* { box-sizing: content-box; margin: 10px; font-size: 24px; line-height: 2 } body { letter-spacing: .1em; text-transform: uppercase; text-align: center; white-space: pre-line; } canvas { width: 100% !important; height: auto !important; } [hidden] { display: block !important; }",
    widget('preset="resonance"'),
  ),
  "/host-rtl.html": hostPage('dir="rtl" lang="ar"', "", widget('preset="spinup" autoplay')),
  "/host-dark-marker.html": hostPage('data-theme="dark"', "html[data-theme=dark] body { background: #121212; color: #ddd; }", widget('preset="beats" panels="scene chart controls" sliders="damping drumSpeed"')),
  "/host-fallback.html": hostPage("", "", widget('preset="spinup"')),
};
const shots = [
  ["standalone-desktop", "/index.html?preset=spinup", { width: 1280, height: 1100 }, "light"],
  ["standalone-phone", "/index.html?preset=resonance", { width: 390, height: 1800 }, "light"],
  ["standalone-dark", "/index.html?preset=hop", { width: 1280, height: 1100 }, "dark"],
  ["textbook-desktop", "/textbook.html", { width: 1280, height: 2600 }, "light"],
  ["textbook-phone", "/textbook.html", { width: 390, height: 3600 }, "light"],
  ["bad-link-desktop", BAD_LINK, { width: 1280, height: 1100 }, "light"],
  ["bad-link-phone", BAD_LINK, { width: 390, height: 1800 }, "light"],
  ["bad-link-dark", BAD_LINK, { width: 1280, height: 1100 }, "dark"],
  ["embed-iframe-desktop", "/host-iframe.html", { width: 1000, height: 900 }, "light"],
  ["embed-iframe-phone", "/host-iframe.html", { width: 390, height: 900 }, "light"],
  ["embed-iframe-dark", "/host-iframe.html", { width: 1000, height: 900 }, "dark"],
  ["single-sandbox", "/host-sandbox.html", { width: 1000, height: 900 }, "light"],
  ["host-hostile", "/host-hostile.html", { width: 1000, height: 900 }, "light"],
  ["host-rtl", "/host-rtl.html", { width: 1000, height: 900 }, "light"],
  ["host-rtl-phone", "/host-rtl.html", { width: 390, height: 900 }, "light"],
  ["host-dark-marker-on-light-os", "/host-dark-marker.html", { width: 1000, height: 900 }, "light"],
  ["print-textbook-dark-os", "/textbook.html", { width: 800, height: 2600 }, "dark", "print"],
  ["print-standalone", "/index.html?preset=spinup", { width: 800, height: 1400 }, "light", "print"],
  ["fallback-no-wasm", "/host-fallback.html", { width: 800, height: 600 }, "light", "screen", "no-wasm"],
];
for (const [name, path, viewport, colorScheme, media = "screen", block = ""] of shots.filter(([n]) => n.includes(only))) {
  const page = await browser.newPage({ viewport, colorScheme, deviceScaleFactor: name.includes("phone") ? 2 : 1 });
  for (const [hostPath, html] of Object.entries(HOSTS)) await page.route(`**${hostPath}`, (r) => r.fulfill({ contentType: "text/html", body: html }));
  if (block === "no-wasm") await page.route("**/*.wasm", (r) => r.abort());
  const errors = [];
  page.on("console", (m) => (m.type() === "error" || m.type() === "warning") && errors.push(m.text()));
  page.on("pageerror", (e) => errors.push(String(e)));
  await page.goto(base + path);
  await page.waitForTimeout(name.startsWith("standalone-desktop") ? 9000 : 3500);
  if (media === "print") {
    await page.emulateMedia({ media: "print", colorScheme });
    await page.waitForTimeout(500);
  }
  await page.screenshot({ path: `${out}/${name}.png`, fullPage: true });
  console.log(`${out}/${name}.png${errors.length ? "  console: " + errors.join(" | ") : ""}`);
  await page.close();
}
await browser.close();
server.close();
