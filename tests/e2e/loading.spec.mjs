// Issue 18, panels loaded on demand: the optional panels' modules
// (dist/src/panels/: equation.js, energy.js, transmissibility.js and phase.js, the last two sharing ratio-plot.js) are fetched only by
// a page whose figures show them, once per page however many do, and a
// panel added at run time arrives and draws.
import { test, expect, advance, frames } from "./support.mjs";

const ready = (page) =>
  page.waitForFunction(() => {
    const all = [...document.querySelectorAll("washing-machine-sim")];
    return all.length > 0 && all.every((el) => el.sim && Number.isFinite(el.firstFrameAt));
  });
/** Requests for the optional modules, by file name. */
function modules(page) {
  const seen = /** @type {string[]} */ ([]);
  page.on("request", (r) => {
    const m = new URL(r.url()).pathname.match(/\/src\/panels\/([\w-]+\.js)$/);
    if (m) seen.push(m[1]);
  });
  return seen;
}

test("a default figure fetches none of the optional panels' modules", async ({ page }) => {
  const seen = modules(page);
  await page.goto("/embed.html?preset=spinup");
  await ready(page);
  expect(seen).toEqual([]);
});

test("the textbook page's figures fetch each optional module once, and every optional panel they show is made", async ({ page }) => {
  const seen = modules(page);
  await page.goto("/textbook.html");
  await ready(page);
  expect(seen.sort()).toEqual(["energy.js", "equation.js", "phase.js", "ratio-plot.js", "transmissibility.js"]);
  const missing = await page.evaluate(() =>
    [...document.querySelectorAll("washing-machine-sim")].flatMap((el, i) =>
      ["equation", "energy", "transmissibility", "phase"]
        .filter((p) => (el.getAttribute("panels") ?? "").split(/[\s,]+/).includes(p))
        .filter((p) => !(p === "equation" ? el.panels.equation?.plot : p === "energy" ? el.panels.energy?.plot : p === "transmissibility" ? el.panels.transmissibility?.plot : el.panels.phase?.plot))
        .map((p) => `figure ${i}: ${p}`),
    ),
  );
  expect(missing).toEqual([]);
});

test("a panel added at run time is loaded, given the present curve and drawn", async ({ page }) => {
  const seen = modules(page);
  await page.goto("/embed.html?preset=resonance");
  await ready(page);
  await page.evaluate(() => document.querySelector("washing-machine-sim").setAttribute("panels", "scene chart transmissibility"));
  await page.waitForFunction(() => !!document.querySelector("washing-machine-sim").panels.transmissibility);
  await page.evaluate(() => new Promise((ok) => requestAnimationFrame(() => requestAnimationFrame(ok))));
  const r = await page.evaluate(() => {
    const el = document.querySelector("washing-machine-sim");
    const c = el.panels.transmissibility.surface.canvas;
    const d = c.getContext("2d").getImageData(0, 0, c.width, c.height).data;
    let ink = 0;
    for (let i = 3; i < d.length; i += 4) if (d[i] > 0) ink++;
    return { ink: ink / (c.width * c.height), curve: el.panels.transmissibility?.plot.rMax > 0, halted: el.halted };
  });
  expect(seen.sort()).toEqual(["ratio-plot.js", "transmissibility.js"]);
  expect(r.halted).toBe("");
  expect(r.curve).toBe(true);
  expect(r.ink).toBeGreaterThan(0.05);
});

test("a widget taken out of the page while a panel's module loads makes the panel when it is put back", async ({ page }) => {
  await page.route("**/src/panels/*.js", async (route) => {
    await new Promise((ok) => setTimeout(ok, 800)); // a slow network: the module arrives while the widget is out
    await route.continue();
  });
  await page.goto("/embed.html?preset=resonance");
  await ready(page);
  const arrived = Promise.all(["transmissibility", "ratio-plot", "energy", "equation"].map((n) => page.waitForResponse(`**/src/panels/${n}.js`)));
  const busy = await page.evaluate(() => {
    const el = document.querySelector("washing-machine-sim");
    const parent = el.parentElement;
    el.setAttribute("panels", "scene chart energy transmissibility equation controls");
    // While a module is on its way its panel says so.
    const busy = [...el.shadowRoot.querySelectorAll('[aria-busy="true"]')].map((b) => b.getAttribute("data-panel")).sort();
    el.remove();
    window.__put = () => parent.append(el);
    return busy;
  });
  expect(busy).toEqual(["energy", "equation", "transmissibility"]);
  await arrived;
  // The modules evaluated while the widget is out (the same module instances the element imports).
  await page.evaluate(() => Promise.all(["transmissibility", "ratio-plot", "energy", "equation"].map((n) => import(`/src/panels/${n}.js`))));
  expect(await page.evaluate(() => document.querySelector("washing-machine-sim") === null)).toBe(true);
  await page.evaluate(() => window.__put());
  await page.waitForFunction(() => {
    const el = document.querySelector("washing-machine-sim");
    return el.panels.transmissibility?.plot && el.panels.energy?.plot && el.panels.equation?.plot;
  });
  // None says it is loading any more.
  expect(await page.evaluate(() => document.querySelector("washing-machine-sim").shadowRoot.querySelectorAll('[aria-busy="true"]').length)).toBe(0);
  expect(await page.evaluate(() => document.querySelector("washing-machine-sim").halted)).toBe("");
});

test("a panel module that cannot be loaded leaves the widget running without it, and says so in the console only", async ({ page }) => {
  const warnings = [];
  const errors = [];
  page.on("console", (m) => m.type() === "warning" && warnings.push(m.text()));
  page.on("pageerror", (e) => errors.push(e.message));
  await page.route("**/src/panels/*.js", (route) => route.abort());
  await page.goto("/embed.html?preset=resonance&panels=scene+chart+energy");
  await ready(page);
  // The panel stops saying it is loading once the load has failed.
  await page.waitForFunction(() => document.querySelector("washing-machine-sim").shadowRoot.querySelectorAll('[aria-busy="true"]').length === 0);
  const r = await page.evaluate(() => {
    const el = document.querySelector("washing-machine-sim");
    return { halted: el.halted, energy: el.panels.energy ?? null, failed: !!el.shadowRoot.querySelector(".failed") };
  });
  expect(r).toEqual({ halted: "", energy: null, failed: false });
  expect(warnings.some((w) => w.includes("a panel could not be loaded"))).toBe(true);
  expect(errors).toEqual([]);
});

/** Holds back the module at `glob` by `ms` (a slow network). */
const slow = (page, glob, ms) =>
  page.route(glob, async (route) => {
    await new Promise((ok) => setTimeout(ok, ms));
    await route.continue();
  });

test("Pin pins the design as it was when pressed, though the comparison's module comes later", async ({ page }) => {
  await slow(page, "**/src/tools/compare.js", 800);
  await page.goto("/embed.html?preset=resonance");
  await ready(page);
  const c0 = await page.evaluate(() => {
    const el = document.querySelector("washing-machine-sim");
    el.shadowRoot.querySelector('[data-act="pin"]').click();
    const c = el.params().damping;
    el.setParams({ damping: c * 2 }); // the student's next change, before the module is here
    return c;
  });
  await page.waitForFunction(() => document.querySelector("washing-machine-sim").comparison?.sim, null, { timeout: 60_000 });
  const r = await page.evaluate(() => {
    const el = document.querySelector("washing-machine-sim");
    return { pinned: el.comparison.sim.params().damping, run: el.params().damping, label: el.compareLabel };
  });
  expect(r.pinned).toBe(c0);
  expect(r.run).toBe(2 * c0);
  expect(r.label).toContain("pinned: c = ");
});

test("a widget taken out while its comparison's module loads has the comparison when it is put back", async ({ page }) => {
  await slow(page, "**/src/tools/compare.js", 800);
  await page.goto("/embed.html?preset=resonance");
  await ready(page);
  await page.evaluate(() => {
    const el = document.querySelector("washing-machine-sim");
    const parent = el.parentElement;
    el.setAttribute("compare-damping", "200");
    el.remove();
    window.__put = () => parent.append(el);
  });
  await page.waitForResponse("**/src/tools/compare.js");
  await frames(page, 2); // the module is evaluated while the widget is out
  await page.evaluate(() => window.__put());
  await page.waitForFunction(() => document.querySelector("washing-machine-sim").comparison?.sim, null, { timeout: 60_000 });
  expect(await page.evaluate(() => document.querySelector("washing-machine-sim").comparison.sim.params().damping)).toBe(200);
});

test("a comparison whose module comes while the page prints starts with the live run, after printing", async ({ page }) => {
  await slow(page, "**/src/tools/compare.js", 1000);
  await page.goto("/embed.html?preset=resonance&autoplay");
  await ready(page);
  await page.evaluate(() => document.querySelector("washing-machine-sim").setAttribute("compare-damping", "200"));
  await page.emulateMedia({ media: "print" });
  await page.waitForResponse("**/src/tools/compare.js");
  await frames(page, 4); // the module is evaluated, while printing
  expect(await page.evaluate(() => document.querySelector("washing-machine-sim").comparison)).toBeNull(); // it waits for the live run
  await page.emulateMedia({ media: "screen" });
  await page.waitForFunction(() => document.querySelector("washing-machine-sim").comparison?.sim, null, { timeout: 60_000 });
  // Stepped with the live run, from its state: both at the same simulated time, sample for sample.
  await advance(page, 500);
  const r = await page.evaluate(() => {
    const el = document.querySelector("washing-machine-sim");
    el.pause();
    return { shared: el.comparison.shadow === el.sampling.compare, t: el.sim.time, tc: el.comparison.sim.time, compared: el.sampling.record.compared };
  });
  expect(r).toEqual({ shared: true, t: r.tc, tc: r.tc, compared: true });
});

test("a CSV whose module cannot be loaded is said in the widget; nothing escapes to the page", async ({ page }) => {
  const errors = [];
  page.on("pageerror", (e) => errors.push(e.message));
  await page.route("**/src/tools/csv.js", (route) => route.abort());
  await page.goto("/index.html?preset=resonance");
  await ready(page);
  await page.locator("washing-machine-sim").locator('[data-act="csv"]').click();
  await expect(page.locator("washing-machine-sim").locator("[data-live]")).toContainText("The CSV could not be prepared");
  expect(errors).toEqual([]);
});

test("a comparison whose module cannot be loaded says so in the widget, and the run goes on", async ({ page }) => {
  await page.route("**/src/tools/compare.js", (route) => route.abort());
  await page.goto("/embed.html?preset=resonance&autoplay");
  await ready(page);
  await page.locator("washing-machine-sim").locator('[data-act="pin"]').first().click();
  await expect(page.locator("washing-machine-sim").locator("[data-problems]")).toContainText("the comparison could not be loaded");
  expect(await page.evaluate(() => document.querySelector("washing-machine-sim").halted)).toBe("");
});

test("while the wasm is on its way a figure is laid out with its own panels, at about the height it will have", async ({ page }) => {
  await slow(page, "**/pkg/washing_machine_sim_bg.wasm", 1200);
  await page.goto("/embed.html?panels=scene+chart&preset=resonance");
  await page.waitForFunction(() => document.querySelector("washing-machine-sim")?.shadowRoot?.querySelector(".wms"));
  const before = await page.evaluate(() => {
    const el = document.querySelector("washing-machine-sim");
    return { started: !!el.sim, height: el.getBoundingClientRect().height, shown: [...el.shadowRoot.querySelectorAll("[data-panel]")].filter((p) => !p.hidden).map((p) => p.getAttribute("data-panel")) };
  });
  await ready(page);
  const after = await page.evaluate(() => document.querySelector("washing-machine-sim").getBoundingClientRect().height);
  expect(before.started).toBe(false);
  expect(before.shown.sort()).toEqual(["chart", "mini", "scene"]);
  expect(Math.abs(before.height - after) / after).toBeLessThan(0.1);
});
