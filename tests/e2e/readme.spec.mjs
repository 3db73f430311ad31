// The README's "Embedding" section, run as written: each snippet is read
// from README.md and served as a host page (the module and pages from dist/
// under the paths the snippets use), so the documentation cannot drift from
// what works.
import { test, expect, ready } from "./support.mjs";
import { readFileSync } from "node:fs";
import { resolve, extname } from "node:path";
import { pathToFileURL } from "node:url";
import { STRICT_CSP } from "../../scripts/serve.mjs";

const DIST = resolve(process.env.WMS_DIST ?? "dist");
const README = readFileSync("README.md", "utf8");
const EMBEDDING = README.slice(README.indexOf("\n## Embedding\n"), README.indexOf("\n## ", README.indexOf("\n## Embedding\n") + 5));

/** The code blocks (```lang … ```) of the subsection whose heading starts with `heading`. */
function blocks(heading, lang = "html") {
  const start = EMBEDDING.indexOf(`\n### ${heading}`);
  if (start < 0) throw new Error(`README has no "### ${heading}" under "## Embedding"`);
  const end = EMBEDDING.indexOf("\n### ", start + 5);
  const text = EMBEDDING.slice(start, end < 0 ? undefined : end);
  return [...text.matchAll(/^(`{3,})(\S*)\n([^]*?)\n\1$/gm)].filter((m) => m[2] === lang).map((m) => m[3]);
}

const TYPES = { ".js": "text/javascript", ".wasm": "application/wasm", ".html": "text/html", ".css": "text/css", ".svg": "image/svg+xml" };
/** Serves dist/ at every URL under `prefix` (a glob-free URL prefix). */
async function mountDist(page, prefix) {
  await page.route(`${prefix}**`, (route) => {
    const rest = new URL(route.request().url()).pathname.slice(new URL(prefix).pathname.length);
    const file = resolve(DIST, rest);
    if (!file.startsWith(DIST)) return route.fulfill({ status: 404 });
    return route.fulfill({ path: file, contentType: TYPES[extname(file)] ?? "application/octet-stream" }).catch(() => route.fulfill({ status: 404 }));
  });
}
/** Serves `html` as the page at `url` (with extra headers) and opens it. */
async function open(page, url, html, headers = {}) {
  await page.route(url, (route) => route.fulfill({ contentType: "text/html", body: `<!doctype html><meta charset="utf-8"><title>host</title>\n${html}`, headers }));
  await page.goto(url);
}
/**
 * Resolves once `frame` has handled every message posted to it so far: it
 * posts itself one and waits for it (messages to a window arrive in order).
 * @param {import("@playwright/test").Frame} frame
 */
function drained(frame) {
  return frame.evaluate(
    () =>
      new Promise((ok) => {
        const probe = `drained-${Math.random()}`;
        addEventListener("message", function seen(e) {
          if (e.data !== probe) return;
          removeEventListener("message", seen);
          ok(undefined);
        });
        postMessage(probe, "*");
      }),
  );
}
/** The page's (first) iframe's Frame, once it is attached. */
async function innerFrame(page) {
  const frame = await (await page.waitForSelector("iframe")).contentFrame();
  if (!frame) throw new Error("the iframe has no frame");
  return frame;
}
const simTime = (frame) => frame.$eval("washing-machine-sim", (el) => el.sim.time);

test.describe("README, Embedding", () => {
  test("Plain HTML: the figure runs, also under the strict CSP, and its fallback shows without wasm", async ({ page, baseURL }) => {
    const [snippet] = blocks("Plain HTML");
    await mountDist(page, `${baseURL}/book/wms/`);
    const violations = [];
    await page.exposeFunction("__violation", (v) => violations.push(v));
    await page.addInitScript(() => document.addEventListener("securitypolicyviolation", (e) => /** @type {any} */ (window).__violation(e.violatedDirective)));
    await open(page, `${baseURL}/book/ch9.html`, snippet, { "content-security-policy": STRICT_CSP });
    await ready(page);
    await expect.poll(() => simTime(page)).toBeGreaterThan(0);
    await expect(page.locator("washing-machine-sim img")).toBeHidden();
    expect(violations).toEqual([]);
    await page.unrouteAll();
    await mountDist(page, `${baseURL}/book/wms/`);
    await page.route("**/*.wasm", (route) => route.abort()); // the later route is asked first
    await open(page, `${baseURL}/book/ch9-nowasm.html`, snippet);
    await expect(page.locator("washing-machine-sim .error")).toContainText("could not start");
    await expect(page.locator("washing-machine-sim img")).toBeVisible();
    await expect(page.getByText("a still: the live figure needs")).toBeVisible();
  });

  test("Strict Content Security Policy: the header quoted is the one the test server sends", () => {
    const [header] = blocks("Strict Content Security Policy", "text");
    expect(header).toBe(`Content-Security-Policy: ${STRICT_CSP}`);
  });

  test("An LMS iframe: the resize snippet sizes a cross-origin frame to its content", async ({ page, baseURL }) => {
    const [resizing] = blocks("An LMS iframe");
    await mountDist(page, "https://example.edu/wms/");
    await open(page, `${baseURL}/lms/page.html`, resizing);
    const frame = await innerFrame(page);
    await ready(frame);
    await expect
      .poll(async () => {
        const outer = await page.locator("iframe").evaluate((f) => f.getBoundingClientRect().height);
        const inner = await frame.evaluate(() => Math.ceil(document.documentElement.getBoundingClientRect().height));
        return outer === inner && outer !== 862;
      })
      .toBe(true);
    expect(await frame.evaluate(() => [innerWidth - document.documentElement.clientWidth, document.documentElement.scrollHeight - innerHeight])).toEqual([0, 0]);
  });

  // Issue 20, item 6: a cross-origin parent steers embed.html and listens;
  // a message from any other window, or from an origin not allowed, is ignored.
  test("Steering a frame: a cross-origin parent sends commands and hears replies, state and errors; other windows are not heard", async ({ page, baseURL }) => {
    await mountDist(page, "https://example.edu/wms/");
    const HOST = `<iframe id="fig" src="https://example.edu/wms/embed.html?preset=below&panels=scene+chart" style="width: 700px; height: 600px; border: 0"></iframe>
<iframe id="other" srcdoc="<p>another frame</p>" style="width: 10px; height: 10px"></iframe>
<script>
  window.heard = [];
  addEventListener("message", (e) => { if (e.source === document.getElementById("fig").contentWindow && e.data?.type !== "washing-machine-sim:resize") heard.push(e.data); });
  window.send = (command, value, id = Math.random()) => document.getElementById("fig").contentWindow.postMessage({ type: "washing-machine-sim:command", id, command, value }, "https://example.edu");
</script>`;
    await open(page, `${baseURL}/lms/steer.html`, HOST);
    const frame = await innerFrame(page);
    await ready(frame);
    // Until the parent speaks, the frame says nothing but its height.
    await frame.locator("washing-machine-sim").evaluate((el) => el.setParams({ damping: 250 }));
    await drained(frame);
    await page.evaluate(() => new Promise((ok) => setTimeout(ok, 50)));
    expect(await page.evaluate(() => window.heard)).toEqual([]);
    const replies = () => page.evaluate(() => window.heard.filter((m) => m.type === "washing-machine-sim:reply"));
    const reply = async (id) => {
      await expect.poll(async () => (await replies()).some((r) => r.id === id), { message: `the reply to ${id}` }).toBe(true);
      return (await replies()).find((r) => r.id === id);
    };
    await page.evaluate(() => send("pause", undefined, "p"));
    expect(await reply("p")).toMatchObject({ ok: true, state: { preset: "below", playing: false } });
    await page.evaluate(() => send("setParams", { damping: 321 }, "s"));
    expect((await reply("s")).state.params.damping).toBe(321);
    expect(await frame.locator("washing-machine-sim").evaluate((el) => el.params().damping)).toBe(321);
    await page.evaluate(() => send("setParams", { dampling: 1 }, "bad"));
    expect(await reply("bad")).toMatchObject({ ok: false, error: expect.stringContaining('did you mean "damping"') });
    await page.evaluate(() => send("preset", "resonance", "r"));
    expect((await reply("r")).state.preset).toBe("resonance");
    await page.evaluate(() => send("theme", "dark", "t"));
    await reply("t");
    await expect.poll(() => frame.locator("washing-machine-sim").evaluate((el) => el.theme)).toBe("dark");
    await page.evaluate(() => send("play", undefined, "go"));
    expect((await reply("go")).state.playing).toBe(true);
    await page.evaluate(() => send("fly", undefined, "x"));
    expect(await reply("x")).toMatchObject({ ok: false, error: expect.stringContaining("unknown command") });
    await page.evaluate(() => send("getState", undefined, "g"));
    expect((await reply("g")).state).toMatchObject({ preset: "resonance", playing: true });
    // State on its own while it plays, and the widget's own errors.
    await expect.poll(async () => (await page.evaluate(() => window.heard.filter((m) => m.type === "washing-machine-sim:state").length)), { message: "state reports" }).toBeGreaterThan(3);
    await frame.locator("washing-machine-sim").evaluate((el) => el.setAttribute("stiffness", "-3"));
    await expect.poll(() => page.evaluate(() => window.heard.filter((m) => m.type === "washing-machine-sim:error").map((m) => m.message)), { message: "the error report" }).toEqual([expect.stringContaining("stiffness")]);
    // Another window (a sibling frame) is not heard: no reply, nothing changes.
    await page.evaluate(() => {
      const other = document.getElementById("other").contentWindow;
      other.eval(`parent.frames[0].postMessage({ type: "washing-machine-sim:command", id: "sibling", command: "pause" }, "*")`);
    });
    await drained(frame);
    expect((await replies()).some((r) => r.id === "sibling")).toBe(false);
    expect(await frame.locator("washing-machine-sim").evaluate((el) => el.playing)).toBe(true);
    // With ?origin=, only that origin is heard.
    await page.evaluate(() => {
      document.getElementById("fig").src = "https://example.edu/wms/embed.html?preset=below&origin=https://lms.example.invalid";
      window.heard = [];
    });
    const limited = await innerFrame(page);
    await expect.poll(() => limited.evaluate(() => !!document.querySelector("washing-machine-sim")?.sim).catch(() => false)).toBe(true);
    await ready(limited);
    expect(await limited.locator("washing-machine-sim").evaluate((el) => el.playing)).toBe(false); // below, without autoplay
    await page.evaluate(() => send("play", undefined, "not-allowed"));
    await drained(limited);
    expect((await replies()).some((r) => r.id === "not-allowed")).toBe(false);
    expect(await limited.locator("washing-machine-sim").evaluate((el) => el.playing)).toBe(false);
  });

  test("An LMS iframe: the height table is what embed.html posts, and the fixed-height snippet fits", async ({ page, baseURL }) => {
    const [, fixed] = blocks("An LMS iframe");
    const start = EMBEDDING.indexOf("| panels |");
    const table = EMBEDDING.slice(start, EMBEDDING.indexOf("\n\n", start)).split("\n");
    const widths = table[0].split("|").slice(2, -1).map((c) => parseInt(c, 10));
    const rows = new Map(table.slice(2).map((l) => l.split("|").slice(1, -1).map((c) => c.trim())).map(([name, ...hs]) => [name, hs.map(Number)]));
    await mountDist(page, "https://example.edu/wms/");
    for (const [name, panels] of [["all (default)", ""], ["scene chart", "scene chart"], ["chart response", "chart response"]]) {
      for (const [i, width] of widths.entries()) {
        const q = panels ? `?panels=${encodeURIComponent(panels)}` : "";
        await page.unroute(`${baseURL}/lms/table.html`);
        await open(
          page,
          `${baseURL}/lms/table.html`,
          `<body style="margin:0"><iframe style="width:${width}px;height:100px;border:0" src="https://example.edu/wms/embed.html${q}"></iframe>
<script>addEventListener("message", (e) => { window.last = e.data.height; document.querySelector("iframe").style.height = e.data.height + "px"; });</script>`,
        );
        // Settled on the table's value (the first posts come from a 100 px frame with a scrollbar).
        await expect
          .poll(() => page.evaluate(() => [window.last, Math.round(document.querySelector("iframe").getBoundingClientRect().height)]), { message: `${name} at ${width} px` })
          .toEqual([rows.get(name)[i], rows.get(name)[i]]);
      }
    }
    // The fixed-height snippet (scene chart, 889 px, the 480 px column's height) fits at each width.
    expect(fixed).toContain('height="889"');
    for (const width of widths) {
      await page.setViewportSize({ width: width + 16, height: 1000 }); // 8 px body margin each side
      await page.unroute(`${baseURL}/lms/fixed.html`);
      await open(page, `${baseURL}/lms/fixed.html`, fixed);
      const frame = await innerFrame(page);
      await ready(frame);
      expect(await frame.evaluate(() => document.documentElement.scrollHeight - innerHeight), `at ${width} px`).toBeLessThanOrEqual(0);
    }
  });

  test("A sandboxed iframe: the single file runs with origin null, and its CSV button downloads", async ({ page, baseURL }) => {
    const [snippet] = blocks("A sandboxed iframe");
    await mountDist(page, `${baseURL}/book/wms/`);
    await open(page, `${baseURL}/book/sandboxed.html`, snippet);
    const frame = await innerFrame(page);
    await ready(frame);
    expect(await frame.evaluate(() => origin)).toBe("null");
    await expect.poll(() => simTime(frame)).toBeGreaterThan(0);
    // Issue 20, item 6: a frame sandboxed without allow-downloads drops the
    // download without a word. The snippet's own sandbox, with the controls
    // shown (they hold the CSV buttons), must let it through.
    await open(page, `${baseURL}/book/sandboxed-controls.html`, snippet.replace("panels=scene+chart", "panels=scene+chart+controls"));
    const withControls = await innerFrame(page);
    await ready(withControls);
    const download = page.waitForEvent("download", { timeout: 20_000 });
    await withControls.locator('washing-machine-sim [data-act="csv"]').click();
    expect((await download).suggestedFilename()).toMatch(/\.csv$/);
  });

  test("Opened from file://: the single file runs; the multi-file page says to open it", async ({ page }) => {
    const [url] = blocks("Opened from file://", "text");
    await page.goto(url.replace("file:///path/to/wms/", pathToFileURL(DIST).href + "/"));
    await ready(page);
    await expect.poll(() => simTime(page)).toBeGreaterThan(0);
    await page.goto(pathToFileURL(resolve(DIST, "embed.html")).href);
    await expect(page.getByText("open washing-machine-sim.html instead")).toBeVisible();
  });

  test("Jupyter Book 1 and Sphinx: the raw HTML block runs from a page one folder down", async ({ page, baseURL }) => {
    const [md] = blocks("Jupyter Book 1", "md");
    const html = /```\{raw\} html\n([^]*?)\n```/.exec(md)[1];
    expect(blocks("Jupyter Book 1", "yaml")[0]).toContain('html_extra_path: ["extra"]');
    await mountDist(page, `${baseURL}/_build/html/wms/`);
    await open(page, `${baseURL}/_build/html/chapter/resonance.html`, html);
    await ready(page);
  });

  test("Theme and colours: the documented properties set the palette", async ({ page, baseURL }) => {
    const [css] = blocks("Theme and colours", "css");
    await mountDist(page, `${baseURL}/book/wms/`);
    await open(page, `${baseURL}/book/palette.html`, `<style>${css}</style><washing-machine-sim preset="resonance"></washing-machine-sim>
<script type="module" src="wms/washing-machine-sim.js"></script>`);
    await ready(page);
    const documented = Object.fromEntries([...css.matchAll(/--wms-([\w-]+):\s*(#[0-9a-f]+)/g)].map((m) => [m[1], m[2]]));
    const used = await page.locator("washing-machine-sim").evaluate((el) => el.colors);
    // Every colour the canvases use is documented, and takes the host's value.
    for (const [k, v] of Object.entries(used)) expect(documented[k], `--wms-${k}`).toBe(v);
  });
});
