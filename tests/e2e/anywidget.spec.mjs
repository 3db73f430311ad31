// Issue 8: the anywidget front-end module (www/src/platform/anywidget.js) in a
// stand-in host that implements the anywidget front-end contract
// (model.get/set/on/off/save_changes/send, el, render's cleanup) with
// nothing else, and imports the module from a blob: URL, as JupyterLab
// (string _esm) and MyST do. The module is bundled in memory with the same
// configuration as dist/anywidget.mjs (scripts/anywidget-bundle.mjs).
import { test, expect, tick } from "./support.mjs";
import { anywidgetBundle } from "../../scripts/anywidget-bundle.mjs";

// The page's clock is Playwright's: the module sends the chart's samples on a
// timer of its own (once a second), so `tick` fires that timer and the
// frames together, without waiting for them.
test.use({ pageClock: true });

/** @type {string} */
let esm;
test.beforeAll(async () => {
  esm = await anywidgetBundle();
});

// A page of this origin with nothing on it but the host.
const HOST_PAGE = `<!doctype html><html><head><meta charset="utf-8"><title>stand-in anywidget host</title></head>
<body><main id="out"></main></body></html>`;

/**
 * Opens the host page, imports the module from a blob: URL and renders one
 * view for `state`. `saveThrows` makes save_changes throw, as MyST's does.
 * In the page: window.host = { model, cleanup, keysSeen, pointersSeen }.
 */
async function open(page, state, { saveThrows = false, off = "works" } = {}) {
  const errors = [];
  page.on("pageerror", (e) => errors.push(String(e)));
  page.on("console", (m) => m.type() === "error" && errors.push(m.text()));
  await page.route("**/anywidget-host.html", (route) => route.fulfill({ contentType: "text/html", body: HOST_PAGE }));
  await page.goto("/anywidget-host.html");
  await page.evaluate(
    async ({ esm, state, saveThrows, off }) => {
      class Model {
        constructor(initial) {
          this.state = { ...initial };
          /** @type {Map<string, Set<Function>>} */
          this.listeners = new Map();
          this.saves = 0;
          this.saved = [];
          this.pending = new Set();
        }
        get(k) {
          return this.state[k];
        }
        set(k, v) {
          const old = this.state[k];
          this.state[k] = v;
          this.pending.add(k);
          if (old !== v) for (const cb of this.listeners.get(`change:${k}`) ?? []) cb();
        }
        on(name, cb) {
          if (!this.listeners.has(name)) this.listeners.set(name, new Set());
          this.listeners.get(name).add(cb);
        }
        off(name, cb) {
          if (off === "throws") throw new Error("MystAnyModel.off not implemented yet");
          this.listeners.get(name)?.delete(cb);
        }
        save_changes() {
          if (saveThrows) throw new Error("MystAnyModel.save_changes not implemented yet");
          this.saves++;
          this.saved.push([...this.pending]);
          this.pending.clear();
        }
        send() {}
        /** What a kernel would do: set from the host side (fires change events). */
        hostSet(values) {
          for (const [k, v] of Object.entries(values)) this.set(k, v);
          this.pending.clear();
        }
        /** A custom message from the kernel. */
        message(content) {
          for (const cb of this.listeners.get("msg:custom") ?? []) cb(content, []);
        }
        listenerCount() {
          let n = 0;
          for (const s of this.listeners.values()) n += s.size;
          return n;
        }
      }
      const url = URL.createObjectURL(new Blob([esm], { type: "text/javascript" }));
      const mod = await import(url);
      const model = new Model(state);
      if (off === "absent") Object.defineProperty(model, "off", { value: undefined });
      const el = document.createElement("div");
      document.getElementById("out").appendChild(el);
      const host = { model, el, keysSeen: [], pointersSeen: [], url };
      // What JupyterLab does with keys and presses that reach the document.
      for (const t of ["keydown", "keypress", "keyup"]) document.addEventListener(t, (e) => host.keysSeen.push(`${t}:${e.key}`));
      for (const t of ["pointerdown", "mousedown", "wheel"]) document.addEventListener(t, (e) => host.pointersSeen.push(t));
      host.cleanup = await mod.default.render({ model, el });
      window.host = host;
    },
    { esm, state, saveThrows, off },
  );
  await page.waitForFunction(() => {
    const w = document.querySelector("washing-machine-sim");
    return w?.sim && Number.isFinite(w.firstFrameAt);
  });
  return errors;
}

const simTime = (page) => page.evaluate(() => document.querySelector("washing-machine-sim").sim.time);

test("renders from a blob: URL and animates; the model's traits configure it", async ({ page }) => {
  const errors = await open(page, { preset: "resonance", damping: 150, panels: "scene chart controls", theme: "dark", autoplay: true });
  expect(await page.evaluate(() => window.host.url.startsWith("blob:"))).toBe(true);
  const first = await page.evaluate(() => {
    const w = document.querySelector("washing-machine-sim");
    return { damping: w.params().damping, preset: w.preset, response: w.shadowRoot.querySelector('[data-panel="response"]').hidden, theme: w.theme };
  });
  expect(first).toEqual({ damping: 150, preset: "resonance", response: true, theme: "dark" });
  const pixels = () =>
    page.evaluate(() => {
      const c = document.querySelector("washing-machine-sim").shadowRoot.querySelector(".scene canvas");
      const d = c.getContext("2d").getImageData(0, 0, c.width, c.height).data;
      let h = 0;
      for (let i = 0; i < d.length; i += 7) h = (h * 31 + d[i]) >>> 0;
      return h;
    });
  const t0 = await simTime(page);
  const p0 = await pixels();
  await tick(page, 600);
  expect(await simTime(page)).toBeGreaterThan(t0);
  expect(await pixels()).not.toBe(p0);
  // The widget wrote its state back: full params and derived values.
  const back = await page.evaluate(() => ({ params: window.host.model.get("params"), derived: window.host.model.get("derived"), error: window.host.model.get("error") }));
  expect(back.params.damping).toBe(150);
  expect(back.derived.naturalFrequency).toBeGreaterThan(0);
  expect(back.error).toBe("");
  expect(errors).toEqual([]);
});

test("a host change applies mid-run through setParams, without a restart; a refusal carries the simulation's message", async ({ page }) => {
  await open(page, { preset: "spin", autoplay: true });
  await tick(page, 400);
  const before = await simTime(page);
  expect(before).toBeGreaterThan(0);
  await page.evaluate(() => window.host.model.hostSet({ damping: 200, clothesMass: 1.5 }));
  const after = await page.evaluate(() => {
    const w = document.querySelector("washing-machine-sim");
    return { time: w.sim.time, damping: w.params().damping, clothes: w.params().clothesMass, error: window.host.model.get("error") };
  });
  expect(after.damping).toBe(200);
  expect(after.clothes).toBe(1.5);
  expect(after.time).toBeGreaterThanOrEqual(before); // not back at t = 0
  expect(after.error).toBe("");
  // null means the preset's value again.
  await page.evaluate(() => window.host.model.hostSet({ damping: null }));
  const presetDamping = await page.evaluate(() => document.querySelector("washing-machine-sim").params().damping);
  expect(presetDamping).not.toBe(200);
  // A refused value: nothing changes, the model's error is the simulation's own words.
  await page.evaluate(() => window.host.model.hostSet({ stiffness: -1 }));
  const refused = await page.evaluate(() => ({ error: window.host.model.get("error"), k: document.querySelector("washing-machine-sim").params().stiffness, model: window.host.model.get("stiffness") }));
  expect(refused.error).toBe("stiffness = -1 is out of range: it must be ≥ 1e-3 and ≤ 1e9 N/m");
  expect(refused.k).toBeGreaterThan(0);
  expect(refused.model).toBe(null); // the model goes back to what the widget runs: the preset's value
  // A new preset restarts the run; the model's overrides (clothesMass) stay on top of it.
  // Paused first, so that the restart reads as t = 0 however long the page takes (the new
  // preset's faster clock overtook the old run's time on a loaded machine).
  const paused = await page.evaluate(() => {
    const w = document.querySelector("washing-machine-sim");
    w.pause();
    return w.sim.time;
  });
  expect(paused).toBeGreaterThan(0);
  await page.evaluate(() => window.host.model.hostSet({ stiffness: null, preset: "hop" }));
  await page.waitForFunction(() => window.host.model.get("params")?.eccentricity === 0.25);
  const hop = await page.evaluate(() => {
    const w = document.querySelector("washing-machine-sim");
    return { preset: w.preset, clothes: w.params().clothesMass, time: w.sim.time };
  });
  expect(hop.preset).toBe("hop");
  expect(hop.clothes).toBe(1.5);
  expect(hop.time).toBe(0);
});

test("typing 100 into drum speed sets 100 rad/s, writes it back and saves; no key or press reaches the host", async ({ page }) => {
  await open(page, { preset: "spin", autoplay: false });
  expect(await page.evaluate(() => document.querySelector("[data-lm-suppress-shortcuts]") === window.host.el)).toBe(true);
  const box = page.locator('washing-machine-sim input[id$="-drumSpeed-n"]');
  await box.click();
  await box.press("Control+a");
  await page.keyboard.type("100");
  await page.keyboard.press("Enter");
  await expect.poll(() => page.evaluate(() => window.host.model.get("drumSpeed"))).toBe(100);
  const seen = await page.evaluate(() => ({
    widget: document.querySelector("washing-machine-sim").params().drumSpeed,
    keys: window.host.keysSeen,
    pointers: window.host.pointersSeen,
    saves: window.host.model.saves,
    saved: window.host.model.saved.flat(),
    derived: window.host.model.get("derived"),
  }));
  expect(seen.widget).toBe(100);
  expect(seen.keys).toEqual([]);
  expect(seen.pointers).toEqual([]);
  expect(seen.saves).toBeGreaterThan(0);
  expect(seen.saved).toContain("drumSpeed");
  expect(seen.derived.frequencyRatio).toBeCloseTo(100 / seen.derived.naturalFrequency, 12);
  // A slider moved with the arrow keys reaches the model too (and the host sees no key).
  const slider = page.locator('washing-machine-sim input[id$="-damping-r"]');
  await slider.focus();
  await page.keyboard.press("ArrowRight");
  await expect.poll(() => page.evaluate(() => window.host.model.get("damping"))).not.toBe(null);
  expect(await page.evaluate(() => window.host.keysSeen)).toEqual([]);
  // The wheel over the widget stays inside it too.
  await box.hover();
  await page.mouse.wheel(0, 40);
  expect(await page.evaluate(() => window.host.pointersSeen)).toEqual([]);
});

test("the chart's samples reach the model as bytes: five columns, t rising at even steps, SI units", async ({ page }) => {
  await open(page, { preset: "resonance", autoplay: true });
  await tick(page, 1300);
  await page.evaluate(() => window.host.model.message({ cmd: "pause" }));
  const s = await page.evaluate(() => {
    const dv = window.host.model.get("_samples");
    const a = new Float64Array(dv.buffer, dv.byteOffset, dv.byteLength / 8);
    const n = a.length / 5;
    const col = (j) => Array.from(a.subarray(j * n, (j + 1) * n));
    const w = document.querySelector("washing-machine-sim");
    return { bytes: dv.byteLength, n, t: col(0), dy: col(1), floor: col(2), speed: col(4), time: w.sim.time, playing: w.playing, mg: w.derived.totalMass * w.params().gravity, omega: w.params().drumSpeed };
  });
  expect(s.bytes % 40).toBe(0);
  expect(s.n).toBeGreaterThan(10);
  expect(s.playing).toBe(false);
  const dt = s.t[1] - s.t[0];
  for (let i = 1; i < s.n; i++) expect(Math.abs(s.t[i] - s.t[i - 1] - dt)).toBeLessThan(1e-9);
  expect(s.t[s.n - 1]).toBeLessThanOrEqual(s.time);
  expect(Math.max(...s.dy.map(Math.abs))).toBeLessThan(0.1); // metres: millimetres of motion
  const meanFloor = s.floor.reduce((a, b) => a + b, 0) / s.n;
  expect(Math.abs(meanFloor - s.mg) / s.mg).toBeLessThan(0.2); // newtons, about the weight m_T g
  expect(s.speed.every((v) => Math.abs(v - s.omega) < 1e-9)).toBe(true); // rad/s
  // reset and play from the kernel
  await page.evaluate(() => window.host.model.message({ cmd: "reset" }));
  expect(await simTime(page)).toBe(0);
});

test("under a host whose save_changes throws (MyST), nothing escapes and it still runs", async ({ page }) => {
  const errors = await open(page, { preset: "spinup", autoplay: true }, { saveThrows: true });
  const box = page.locator('washing-machine-sim input[id$="-damping-n"]');
  await box.click();
  await box.press("Control+a");
  await page.keyboard.type("300");
  await page.keyboard.press("Enter");
  await tick(page, 1200);
  const s = await page.evaluate(() => ({
    damping: document.querySelector("washing-machine-sim").params().damping,
    model: window.host.model.get("damping"),
    samples: window.host.model.get("_samples"),
    time: document.querySelector("washing-machine-sim").sim.time,
  }));
  expect(s.damping).toBe(300);
  expect(s.model).toBe(300); // set locally; only saving is skipped
  expect(s.samples).toBeUndefined(); // no kernel: no samples sent
  expect(s.time).toBeGreaterThan(0.5);
  expect(errors).toEqual([]);
});

test("the cleanup removes the widget, frees the simulation and leaves no listener", async ({ page }) => {
  const errors = await open(page, { preset: "beats", autoplay: true });
  const sim = await page.evaluateHandle(() => document.querySelector("washing-machine-sim").sim);
  const left = await page.evaluate(() => {
    const w = document.querySelector("washing-machine-sim");
    const sim = w.sim;
    window.host.cleanup();
    let freed = false;
    try {
      sim.time; // a freed Simulation refuses every call
    } catch (e) {
      freed = /freed/.test(String(e));
    }
    return { inDom: !!document.querySelector("washing-machine-sim"), freed, listeners: window.host.model.listenerCount(), sim: w.sim };
  });
  expect(left).toEqual({ inDom: false, freed: true, listeners: 0, sim: null });
  await sim.dispose();
  // Host changes after the cleanup touch nothing.
  await page.evaluate(() => window.host.model.hostSet({ damping: 10 }));
  await tick(page, 1200);
  expect(errors).toEqual([]);
});

// Issue 20, item 5: MyST's model throws "off not implemented yet", and a
// host may have no `off` at all. The cleanup still removes the widget and
// frees its simulation, nothing escapes, and the handlers it could not
// detach do nothing afterwards.
for (const off of ["throws", "absent"]) {
  test(`the cleanup under a host whose model.off ${off === "throws" ? "throws (MyST)" : "is absent"} still removes and frees everything`, async ({ page }) => {
    const errors = await open(page, { preset: "beats", autoplay: true }, { off });
    const left = await page.evaluate(() => {
      const w = document.querySelector("washing-machine-sim");
      const sim = w.sim;
      let threw = "";
      try {
        window.host.cleanup();
      } catch (e) {
        threw = String(e);
      }
      let freed = false;
      try {
        sim.time;
      } catch (e) {
        freed = /freed/.test(String(e));
      }
      return { threw, inDom: !!document.querySelector("washing-machine-sim"), freed, sim: w.sim };
    });
    expect(left).toEqual({ threw: "", inDom: false, freed: true, sim: null });
    // The kernel goes on talking: a change and a command reach handlers still attached, which do nothing.
    await page.evaluate(() => {
      window.host.model.hostSet({ damping: 10, preset: "resonance", theme: "dark" });
      window.host.model.message({ cmd: "play" });
    });
    await tick(page, 1200);
    expect(await page.evaluate(() => document.querySelectorAll("washing-machine-sim").length)).toBe(0);
    expect(errors).toEqual([]);
  });
}
