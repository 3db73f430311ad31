// Builds dist/washing-machine-sim.html, the self-contained single file: the
// embed page (www/embed.html) with its stylesheet, its script, the element
// and the wasm (base64, through esbuild's binary loader) all inline. Run by
// scripts/build.sh after the multi-file build: `node scripts/single-file.mjs`.
import { readFile, writeFile } from "node:fs/promises";
import { bundleInline } from "./bundle-inline.mjs";

const out = "dist/washing-machine-sim.html";
const js = await bundleInline("www/single.js");
const css = await readFile("www/embed.css", "utf8");
// An inline script ends at the first "</script"; esbuild escapes it in
// strings, and this checks nothing else produced one.
if (/<\/script/i.test(js) || /<\/style/i.test(css)) throw new Error("the bundle contains a closing tag; cannot inline it");

let html = await readFile("www/embed.html", "utf8");
const swap = (from, to) => {
  if (!html.includes(from)) throw new Error(`www/embed.html no longer contains ${from}`);
  html = html.replace(from, () => to);
};
// A data: icon keeps the browser from asking the server (or the disk) for one.
swap('<link rel="icon" href="favicon.svg" type="image/svg+xml">', '<link rel="icon" href="data:,">');
swap('<link rel="stylesheet" href="embed.css">', `<style>\n${css}</style>`);
// Everything is inline: nothing to preload (a preload would be a request).
html = html.replace(/<!-- The wasm and the element module[^>]*-->\n/, "").replace(/<link rel="(?:module)?preload"[^>]*>\n/g, "");
if (/preload/.test(html)) throw new Error("a preload link is left in the single file");
swap('<script type="module" src="embed.js"></script>', `<script type="module">${js}</script>`);
// The page's fallback tells a reader who opened embed.html from disk to open
// this file; this file's own fallback only says what it needs.
html = html.replace(/<p class="fallback">[^<]*<\/p>/, '<p class="fallback">This interactive figure needs JavaScript and WebAssembly.</p>');
swap("<!doctype html>\n", "<!doctype html>\n<!-- washing-machine-sim, self-contained: built by scripts/single-file.mjs from www/ (do not edit). -->\n");
await writeFile(out, html);
console.log(`${out}: ${Buffer.byteLength(html)} bytes`);
