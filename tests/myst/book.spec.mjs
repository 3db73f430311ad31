// Issue 8: the Jupyter Book 2 example (examples/jupyter-book) as MyST built
// it: its site content (the AST of index.md) has three anywidget nodes whose
// module MyST copied under a hashed name, and the module at that URL renders
// each figure through a stand-in of MyST's renderer: the directive's JSON
// body as the model, `el` inside a shadow root, save_changes throwing as
// MyST's does ("not implemented yet"). MyST's HTML theme itself cannot be
// fetched here, so the page around the figures is this test's.
import { test, expect } from "@playwright/test";
import { readFileSync, readdirSync } from "node:fs";
import { serve } from "../../scripts/serve.mjs";

const SITE = new URL("../../examples/jupyter-book/_build/site/", import.meta.url);

/** Every anywidget node of a page's AST. */
function widgets(node, out = []) {
  if (Array.isArray(node)) node.forEach((n) => widgets(n, out));
  else if (node && typeof node === "object") {
    if (node.type === "anywidget") out.push(node);
    Object.values(node).forEach((n) => widgets(n, out));
  }
  return out;
}

/** @type {import("node:http").Server} */
let server;
let base = "";
test.beforeAll(async () => {
  server = await serve(new URL("public/", SITE).pathname, 0);
  base = `http://127.0.0.1:${/** @type {any} */ (server.address()).port}`;
});
test.afterAll(() => server?.close());

test("the book page's AST holds three anywidget figures, the module copied under a hashed name", () => {
  const nodes = widgets(JSON.parse(readFileSync(new URL("content/index.json", SITE), "utf8")).mdast);
  expect(nodes.map((n) => n.model.preset)).toEqual(["spinup", "resonance", "hop"]);
  expect(nodes[1].model).toMatchObject({ damping: 200, clothesMass: 1.5, autoplay: false });
  for (const n of nodes) expect(n.esm).toMatch(/^\/anywidget-[0-9a-f]{32}\.mjs$/);
  const copied = readdirSync(new URL("public/", SITE)).filter((f) => /^anywidget-.*\.mjs$/.test(f));
  expect(copied).toHaveLength(1);
  expect(readFileSync(new URL(`public/${copied[0]}`, SITE))).toEqual(readFileSync(new URL("../../dist/anywidget.mjs", import.meta.url)));
});

test("each figure renders from the hashed module through a MyST-like host, with the directive's settings", async ({ page }) => {
  const nodes = widgets(JSON.parse(readFileSync(new URL("content/index.json", SITE), "utf8")).mdast);
  const errors = [];
  page.on("pageerror", (e) => errors.push(String(e)));
  page.on("console", (m) => m.type() === "error" && errors.push(m.text()));
  await page.route(`${base}/book.html`, (r) =>
    r.fulfill({ contentType: "text/html", body: '<!doctype html><html><head><meta charset="utf-8"><title>book</title></head><body><article></article></body></html>' }),
  );
  await page.goto(`${base}/book.html`);
  await page.evaluate(async (nodes) => {
    class MystAnyModel {
      constructor(state) {
        this.state = { ...state };
        this.listeners = new Map();
      }
      get(k) {
        return this.state[k];
      }
      set(k, v) {
        this.state[k] = v;
        for (const cb of this.listeners.get(`change:${k}`) ?? []) cb();
      }
      on(name, cb) {
        if (!this.listeners.has(name)) this.listeners.set(name, new Set());
        this.listeners.get(name).add(cb);
      }
      off(name, cb) {
        this.listeners.get(name)?.delete(cb);
      }
      save_changes() {
        throw new Error("MystAnyModel.save_changes not implemented yet");
      }
    }
    const article = document.querySelector("article");
    for (const node of nodes) {
      const mod = await import(node.esm); // the hashed file name, as the theme loads it
      const figure = article.appendChild(document.createElement("div"));
      figure.className = "myst-anywidget";
      const el = document.createElement("div");
      figure.attachShadow({ mode: "open" }).appendChild(el);
      await mod.default.render({ model: new MystAnyModel(node.model), el });
    }
  }, nodes);
  await page.waitForFunction(() => {
    const all = [...document.querySelectorAll(".myst-anywidget")].map((f) => f.shadowRoot.querySelector("washing-machine-sim"));
    return all.length === 3 && all.every((w) => w?.sim && Number.isFinite(w.firstFrameAt));
  });
  const state = () =>
    page.evaluate(() =>
      [...document.querySelectorAll(".myst-anywidget")].map((f) => {
        const w = /** @type {any} */ (f.shadowRoot.querySelector("washing-machine-sim"));
        const hidden = (p) => w.shadowRoot.querySelector(`[data-panel="${p}"]`).hidden;
        return { preset: w.preset, time: w.sim.time, playing: w.playing, damping: w.params().damping, clothes: w.params().clothesMass, controls: !hidden("controls"), response: !hidden("response") };
      }),
    );
  const s0 = await state();
  expect(s0.map((s) => s.preset)).toEqual(["spinup", "resonance", "hop"]);
  expect(s0.map((s) => s.playing)).toEqual([true, false, false]);
  expect(s0[1]).toMatchObject({ damping: 200, clothes: 1.5, controls: true });
  expect(s0[0]).toMatchObject({ controls: false, response: true });
  expect(s0[2]).toMatchObject({ controls: true, response: false });
  await page.waitForTimeout(700);
  const s1 = await state();
  expect(s1[0].time).toBeGreaterThan(s0[0].time); // the spin-up animates
  // A reader's change works with no kernel behind it (save_changes throws, caught).
  const box = page.locator('.myst-anywidget >> nth=1 >> washing-machine-sim input[id$="-damping-n"]');
  await box.click();
  await box.press("Control+a");
  await page.keyboard.type("450");
  await page.keyboard.press("Enter");
  await expect.poll(async () => (await state())[1].damping).toBe(450);
  await page.locator(".myst-anywidget").first().screenshot({ path: "screenshots/myst/book-spinup.png" });
  expect(errors).toEqual([]);
});
