// Issue 6, the pages and the element: no link or attribute can run script,
// stop another widget, restart a run by changing the view, or turn a typo
// into a number. Every test also fails on any dialog or uncaught page error.
import { test, expect, advance, frames } from "./support.mjs";

/** Records every dialog (dismissed at once) and uncaught error on the page. */
function watch(page) {
  const seen = { dialogs: [], errors: [] };
  page.on("dialog", (d) => {
    seen.dialogs.push(`${d.type()}: ${d.message()}`);
    d.dismiss().catch(() => {});
  });
  page.on("pageerror", (e) => seen.errors.push(String(e)));
  return seen;
}
const clean = (seen) => expect({ dialogs: seen.dialogs, errors: seen.errors }).toEqual({ dialogs: [], errors: [] });

/** Waits until every widget on the page has drawn its first frame; an uncaught error fails at once. */
async function ready(page, seen) {
  const isReady = () =>
    page.evaluate(() => {
      const all = [...document.querySelectorAll("washing-machine-sim")];
      return all.length > 0 && all.every((el) => el.sim && Number.isFinite(el.firstFrameAt));
    });
  await expect.poll(async () => (seen.errors.length ? `uncaught: ${seen.errors[0]}` : await isReady()), { timeout: 60_000 }).toBe(true);
}
const widget = (page, i = 0) => page.locator("washing-machine-sim").nth(i);
const simTime = (w) => w.evaluate((el) => el.sim.time);
const times = (page) => page.$$eval("washing-machine-sim", (all) => all.map((el) => el.sim.time));

/** Waits until each widget's simulated time has moved on from `before`. */
async function allAdvance(page, before = null) {
  const t0 = before ?? (await times(page));
  await expect.poll(async () => (await times(page)).every((t, i) => t > t0[i]), { timeout: 60_000 }).toBe(true);
}

/**
 * A page of small widgets (one row of scenes, all on screen), served from the
 * test's own origin so it loads the built module like any textbook page.
 */
async function fixture(page, seen, widgets) {
  const html = `<!doctype html><meta charset="utf-8"><title>fixture</title>
<style>body { margin: 0; display: grid; grid-template-columns: repeat(3, 1fr); gap: 6px; }
washing-machine-sim { height: 290px; }</style>
${widgets.map((a) => `<washing-machine-sim panels="scene" autoplay ${a}></washing-machine-sim>`).join("\n")}
<script type="module" src="/washing-machine-sim.js"></script>`;
  await page.route("**/fixture.html", (route) => route.fulfill({ contentType: "text/html", body: html }));
  await page.goto("/fixture.html");
  await ready(page, seen);
}

test.describe("1. URL state can never run script", () => {
  const hostile = [
    ["?style=content-visibility:auto&oncontentvisibilityautostatechange=alert(document.domain)", ["style", "oncontentvisibilityautostatechange"]],
    ["?onmouseover=alert(1)&ONCLICK=alert(2)", ["onmouseover", "ONCLICK"]],
    ["?a%20b=1&__proto__=x&constructor=y", ["a b", "__proto__", "constructor"]],
  ];
  for (const [query, keys] of hostile) {
    test(`${query} is reported and not applied`, async ({ page }) => {
      const seen = watch(page);
      await page.goto(`/index.html${query}`);
      await ready(page, seen);
      const w = widget(page);
      await w.hover();
      await w.click({ position: { x: 20, y: 20 } });
      await frames(page, 8);
      clean(seen);
      const notice = page.locator("#url-problems");
      await expect(notice).toBeVisible();
      for (const k of keys) await expect(notice).toContainText(`"${k}"`);
      const applied = await w.evaluate((el) => el.getAttributeNames());
      expect(applied.filter((n) => n.startsWith("on") || n === "style" || n.includes(" "))).toEqual([]);
      await expect.poll(() => simTime(w)).toBeGreaterThan(0); // the widget loaded and runs
      clean(seen);
    });
  }

  test("a long or spoofing list of unknown keys stays one short, plain sentence", async ({ page }) => {
    const seen = watch(page);
    const keys = ["k1", "k2", "k3", "\u202Eevil", "x".repeat(300), "k6", "k7"];
    await page.goto(`/index.html?${keys.map((k) => `${encodeURIComponent(k)}=1`).join("&")}`);
    await ready(page, seen);
    const text = await page.locator("#url-problems").textContent();
    expect(text).toContain('"evil"');
    expect(text).not.toContain("\u202E");
    expect(text).toContain(`"${"x".repeat(39)}…"`);
    expect(text).toMatch(/and 2 more\.$/);
    const box = await page.locator("#url-problems").boundingBox();
    expect(box.width).toBeLessThanOrEqual(1280);
    clean(seen);
  });

  test("a shared link still sets the preset, parameters and view", async ({ page }) => {
    const seen = watch(page);
    await page.goto("/index.html?preset=above&damping=321&timeScale=0.1&magnification=30");
    await ready(page, seen);
    const w = widget(page);
    expect(await w.evaluate((el) => [el.preset, el.sim.params().damping, el.timeScale, el.magnification])).toEqual(["above", 321, 0.1, 30]);
    await expect(page.locator("#url-problems")).toBeHidden();
    await expect(w.locator(".error")).toBeHidden();
    clean(seen);
  });

  test("a bad value for a known key is reported by the widget, as its attribute would be", async ({ page }) => {
    const seen = watch(page);
    await page.goto("/index.html?preset=<img src=x onerror=alert(1)>&timeScale=1e-322&magnification=0x10");
    await ready(page, seen);
    const error = widget(page).locator(".error");
    await expect(error).toContainText('unknown preset "<img src=x onerror=alert(1)>"');
    await expect(error).toContainText('time-scale="1e-322" must be from 0.001 to 1');
    await expect(error).toContainText('magnification="0x10" is not a number');
    expect(await widget(page).evaluate((el) => el.shadowRoot.querySelectorAll("img").length)).toBe(0);
    clean(seen);
  });
});

test("2. names are looked up as own properties only", async ({ page }) => {
  const seen = watch(page);
  const names = ["constructor", "__proto__", "toString", "valueOf", "hasOwnProperty"];
  await fixture(page, seen, names.map((n) => `preset="${n}"`));
  for (const [i, n] of names.entries()) {
    await expect(widget(page, i).locator(".error")).toContainText(`unknown preset "${n}"`);
    expect(await widget(page, i).evaluate((el) => el.preset)).toBe("resonance");
  }
  await allAdvance(page);
  // The same through the URL, and as slider and panel names.
  await page.goto("/index.html?preset=__proto__&panels=scene controls constructor&sliders=toString damping");
  await ready(page, seen);
  const error = widget(page).locator(".error");
  await expect(error).toContainText('unknown preset "__proto__"');
  await expect(error).toContainText('panels: unknown "constructor"');
  await expect(error).toContainText('sliders: unknown "toString"');
  await expect(widget(page).locator('.field[data-key="damping"]')).toBeVisible();
  clean(seen);
});

test.describe("3. one widget can never stop the others", () => {
  test('time-scale="1e-322" is refused in its widget; the others keep running', async ({ page }) => {
    const seen = watch(page);
    await fixture(page, seen, ['preset="spin"', 'preset="resonance" time-scale="1e-322"', 'preset="beats"', 'preset="hop"']);
    const bad = widget(page, 1);
    await allAdvance(page);
    await expect(bad.locator(".error")).toContainText('time-scale="1e-322" must be from 0.001 to 1');
    await bad.evaluate((el) => el.setAttribute("time-scale", "0.5"));
    await expect(bad.locator(".error")).toBeHidden();
    expect(await bad.evaluate((el) => el.timeScale)).toBe(0.5);
    await allAdvance(page);
    clean(seen);
  });

  test("a widget whose frame throws stops with a message; the others run; a fix recovers it", async ({ page }) => {
    const seen = watch(page);
    await fixture(page, seen, ['preset="spin"', 'preset="resonance"', 'preset="beats"']);
    const bad = widget(page, 1);
    await bad.evaluate((el) => {
      Object.defineProperty(el.sim, "advanceSampled", {
        configurable: true,
        value: () => {
          throw new Error("injected failure");
        },
      });
    });
    await frames(page, 4);
    const before = await times(page);
    await expect.poll(async () => {
      const now = await times(page);
      return [now[0] > before[0], now[2] > before[2]];
    }).toEqual([true, true]);
    clean(seen);
    await expect(bad.locator(".error")).toContainText("This widget stopped: injected failure");
    const stopped = await simTime(bad);
    await frames(page, 4);
    expect(await simTime(bad)).toBe(stopped);
    await expect(bad.locator('[data-act="play"]:visible')).toHaveText("Play");
    // Fixed, and any attribute change (here the view) sets it going again.
    await bad.evaluate((el) => {
      delete el.sim.advanceSampled;
      el.setAttribute("magnification", "7");
    });
    await expect(bad.locator(".error")).toBeHidden();
    await expect.poll(() => simTime(bad)).toBeGreaterThan(stopped);
    clean(seen);
  });
});

test("4. a view attribute does not restart the run; a parameter applies mid-run; a preset restarts", async ({ page }) => {
  const seen = watch(page);
  await page.goto("/index.html?preset=resonance");
  await ready(page, seen);
  const w = widget(page);
  await expect.poll(() => simTime(w)).toBeGreaterThan(0.2);
  for (const [name, value] of [["panels", "scene chart"], ["magnification", "50"], ["time-scale", "0.5"], ["sliders", "damping"], ["time-scale", "0.004"], ["panels", "scene chart response controls"]]) {
    const before = await w.evaluate((el) => ({ t: el.sim.time, theta: el.sim.drumAngle }));
    const after = await w.evaluate(
      (el, [n, v]) => {
        el.setAttribute(n, v);
        return { t: el.sim.time, theta: el.sim.drumAngle };
      },
      [name, value],
    );
    expect(after.t, `${name}="${value}" kept t`).toBeGreaterThanOrEqual(before.t);
    expect(after.theta).toBeGreaterThanOrEqual(before.theta);
  }
  expect(await w.evaluate((el) => [el.timeScale, el.magnification])).toEqual([0.004, 50]);
  await expect(w.locator(".error")).toBeHidden();
  // A parameter attribute: applied at once, the run goes on.
  const applied = await w.evaluate((el) => {
    const t = el.sim.time;
    el.setAttribute("damping", "300");
    return [el.sim.params().damping, el.sim.time - t];
  });
  expect(applied).toEqual([300, 0]);
  const t = await simTime(w);
  // Removing it restores the preset's value, still without a restart.
  const preset = await w.evaluate((el) => (el.removeAttribute("damping"), [el.sim.params().damping, el.sim.time]));
  expect(preset[0]).not.toBe(300);
  expect(preset[1]).toBeGreaterThanOrEqual(t);
  // A preset: a fresh run.
  await w.evaluate((el) => el.setAttribute("preset", "spin"));
  expect(await simTime(w)).toBeLessThan(0.05);
  clean(seen);
});

test.describe("5. numbers are parsed as a user writes them", () => {
  const bad = ["0x10", "", "0b1", " 1 2", "Infinity", "1_000", "lots", "1e999", "1,5"];

  test("attributes accept decimal and scientific notation only", async ({ page }) => {
    const seen = watch(page);
    await fixture(page, seen, ['preset="resonance"']);
    const w = widget(page);
    const damping0 = await w.evaluate((el) => el.sim.params().damping);
    for (const raw of bad) {
      await w.evaluate((el, v) => el.setAttribute("damping", v), raw);
      await expect(w.locator(".error")).toContainText(`Damping c: "${raw}" is`);
      expect(await w.evaluate((el) => el.sim.params().damping), `damping="${raw}"`).toBe(damping0);
    }
    for (const [raw, v] of [["1e3", 1000], [" 2.5E2 ", 250], ["+40", 40], [".5", 0.5]]) {
      await w.evaluate((el, r) => el.setAttribute("damping", r), raw);
      expect(await w.evaluate((el) => el.sim.params().damping)).toBe(v);
      await expect(w.locator(".error")).toBeHidden();
    }
    await w.evaluate((el) => el.setAttribute("magnification", "0x10"));
    await expect(w.locator(".error")).toContainText('magnification="0x10" is not a number');
    await w.evaluate((el) => el.setAttribute("time-scale", ""));
    await expect(w.locator(".error")).toContainText('time-scale="" is empty');
    await w.evaluate((el) => el.setAttribute("stiffness", "-3"));
    await expect(w.locator(".error")).toContainText('Stiffness k: "-3" is out of range');
    clean(seen);
  });

  test("number boxes quote what was typed, with the label the student sees", async ({ page }) => {
    const seen = watch(page);
    await page.goto("/index.html?preset=resonance");
    await ready(page, seen);
    const w = widget(page);
    const box = w.locator('.field[data-key="damping"] .num input');
    const msg = w.locator('.field[data-key="damping"] .msg');
    const damping0 = await w.evaluate((el) => el.sim.params().damping);
    for (const raw of ["lots", "0x10", "1_000", "Infinity"]) {
      await box.fill(raw);
      await box.press("Enter");
      // What is wrong, and what the simulation accepts.
      await expect(msg).toHaveText(`Damping c (N·s/m): "${raw}" is not a number; it must be ≥ 0 and ≤ 1e8 N·s/m`);
      await expect(box).toHaveAttribute("aria-invalid", "true");
      expect(await w.evaluate((el) => el.sim.params().damping)).toBe(damping0);
    }
    await box.fill("");
    await box.press("Enter");
    await expect(msg).toHaveText('Damping c (N·s/m): "" is empty: type a number; it must be ≥ 0 and ≤ 1e8 N·s/m');
    await box.fill("1e999");
    await box.press("Enter");
    await expect(msg).toHaveText('Damping c (N·s/m): "1e999" is too large to be a number here; it must be ≥ 0 and ≤ 1e8 N·s/m');
    await box.fill("-5");
    await box.press("Enter");
    await expect(msg).toContainText('Damping c (N·s/m): "-5" is out of range');
    await box.fill("2.5e2");
    await box.press("Enter");
    await expect(msg).toHaveText("");
    expect(await w.evaluate((el) => el.sim.params().damping)).toBe(250);
    const rpm = w.locator('[aria-label="Drum speed (rpm)"]');
    await rpm.fill("fast");
    await rpm.press("Enter");
    await expect(w.locator('.field[data-key="drumSpeed"] .msg')).toHaveText('Drum speed (rpm): "fast" is not a number');
    clean(seen);
  });

  test("the time-scale menu gains no duplicate options however often the view is synced", async ({ page }) => {
    const seen = watch(page);
    await page.goto("/index.html?preset=resonance&timeScale=0.3");
    await ready(page, seen);
    const w = widget(page);
    for (let i = 0; i < 12; i++) {
      await w.evaluate((el, m) => {
        el.setAttribute("magnification", String(m));
        el.setAttribute("time-scale", m % 2 ? "0.3" : "0.07");
      }, 5 + i);
    }
    await w.evaluate((el) => el.setAttribute("preset", "spin")); // a menu value again
    await w.evaluate((el) => el.setAttribute("time-scale", "0.3"));
    const options = await w.locator('[data-act="timescale"] option').evaluateAll((os) => os.filter((o) => !o.hidden).map((o) => o.value));
    expect(options).toEqual(["1", "0.5", "0.25", "0.1", "0.05", "0.02", "0.3"]);
    expect(await w.locator('[data-act="timescale"]').inputValue()).toBe("0.3");
    clean(seen);
  });
});

test("undamped resonance: no crash, no 17-digit number, no infinite axis", async ({ page }) => {
  const seen = watch(page);
  await page.goto("/index.html?preset=resonance&damping=0");
  await ready(page, seen);
  const w = widget(page);
  await advance(page, 4500); // ×0.25: a little over 1 s of the run, in its own time
  expect(await simTime(w)).toBeGreaterThan(1);
  const text = await w.evaluate((el) => [...el.shadowRoot.querySelectorAll("[data-out], .msg, .error, [data-live]")].map((e) => e.textContent).join(" | "));
  expect(text).not.toMatch(/\d{7,}/);
  expect(text).not.toMatch(/NaN|Infinity|undefined/);
  const x = await w.locator('[data-out="x"]').textContent();
  expect(/^unbounded: grows ∝ t, [\d.]+ mm\/s$/.test(x) || /×\s10/.test(x) || / m$/.test(x), `X reads ${x}`).toBe(true);
  const scales = await w.evaluate((el) => [el.panels.chart.plot.dyScale.value, el.panels.chart.plot.forceScale.value, el.panels.response.plot.geometry.yMax]);
  for (const s of scales) expect(Number.isFinite(s)).toBe(true);
  await allAdvance(page);
  clean(seen);
});

test.describe("churn", () => {
  test("churn: 450 attribute changes at random on several widgets, three to a frame", async ({ page }) => {
    test.setTimeout(120_000);
    const seen = watch(page);
    await fixture(page, seen, ['preset="spin"', 'preset="resonance"', 'preset="beats" panels="scene chart"', 'preset="hop" panels="chart"', 'preset="spinup" panels="response"', 'preset="above" panels="scene controls"']);
    const report = await page.evaluate(async (count) => {
      // mulberry32, seeded: the same sequence of changes on every run.
      let seed = 0x5eed6;
      const random = () => {
        seed = (seed + 0x6d2b79f5) | 0;
        let t = Math.imul(seed ^ (seed >>> 15), 1 | seed);
        t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
        return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
      };
      const pick = (a) => a[Math.floor(random() * a.length)];
      const hostile = ["", " ", "0x10", "0b1", "1_000", "Infinity", "-Infinity", "NaN", "1e-322", "1e308", "-1", "1e999", "lots",
        "__proto__", "constructor", "toString", "<img src=x onerror=alert(1)>", "javascript:alert(1)", "9".repeat(400), "🙂", "1 2", "\u0000"];
      const valid = {
        preset: ["spin", "below", "resonance", "above", "spinup", "beats", "hop"],
        panels: ["scene", "scene chart", "chart response", "scene chart response controls", "controls", "response"],
        sliders: ["damping", "drumSpeed stiffness", "damping drumSpeed clothesMass"],
        "time-scale": ["1", "0.5", "0.1", "0.02", "0.001", "0.3"],
        magnification: ["1", "10", "100", "1000", "3.5"],
        damping: ["0", "1", "50", "200", "5000", "1e5"],
        drumspeed: ["0", "10", "39", "100", "180", "1e3"],
        "drum-speed": ["20", "60"],
        stiffness: ["1e-3", "1e3", "1e5", "1e9"],
        clothesmass: ["0", "0.5", "4", "100"],
        eccentricity: ["0", "0.1", "0.3", "2"],
        "spin-up-time": ["0", "1e-9", "2", "30"],
        initialdisplacement: ["0", "0.01", "-0.2"],
        gravity: ["0", "9.81", "100"],
        washermass: ["1", "50", "1000"],
        compare: ["", "compare"],
        "compare-damping": ["200", "1600", "0"],
        "compare-stiffness": ["4e4", "1e9"],
      };
      const names = Object.keys(valid);
      const all = [...document.querySelectorAll("washing-machine-sim")];
      let changes = 0;
      // A count of changes, not a duration: a loaded machine takes longer over the same ones.
      while (changes < count) {
        const el = pick(all);
        const name = pick(names);
        const r = random();
        if (r < 0.1) el.removeAttribute(name);
        else el.setAttribute(name, r < 0.45 ? pick(hostile) : pick(valid[name]));
        changes++;
        // The widgets draw a frame between every three changes, some of them a few.
        if (changes % 3 === 0) for (let f = random() < 0.2 ? 3 : 1; f > 0; f--) await new Promise((ok) => requestAnimationFrame(ok));
      }
      // Leave each widget on screen with a valid view, as an author would end up.
      for (const el of all) {
        el.setAttribute("panels", "scene");
        el.setAttribute("time-scale", "1");
      }
      return { changes, halted: all.map((el) => el.halted) };
    }, 450);
    expect(report.changes).toBe(450);
    await allAdvance(page);
    expect(await page.$$eval("washing-machine-sim", (all) => all.map((el) => el.playing))).toEqual(Array(6).fill(true));
    clean(seen);
  });
});

test("6. the element's API holds against its own events and odd arguments", async ({ page }) => {
  const seen = watch(page);
  // Handlers of wms-ready have the last word over autoplay: pausing pauses, removing stops the loop.
  const html = `<!doctype html><meta charset="utf-8"><title>ready</title>
<script>
  window.readyAt = {};
  document.addEventListener("wms-ready", (e) => {
    const el = e.target;
    window.readyAt[el.id] = { playing: el.playing, damping: el.params().damping };
    if (el.id === "paused") el.pause();
    if (el.id === "gone") { window.gone = el; el.remove(); }
  });
</script>
<washing-machine-sim id="paused" preset="spin" panels="scene" autoplay></washing-machine-sim>
<washing-machine-sim id="gone" preset="spin" panels="scene" autoplay></washing-machine-sim>
<washing-machine-sim id="plain" preset="spin" panels="scene" autoplay></washing-machine-sim>
<script type="module">
  import "/washing-machine-sim.js";
  document.getElementById("plain").setParams({ damping: 321 }); // before the wasm: applied at the start
</script>`;
  await page.route("**/ready.html", (route) => route.fulfill({ contentType: "text/html", body: html }));
  await page.goto("/ready.html");
  await expect.poll(() => page.evaluate(() => Object.keys(window.readyAt).sort().join())).toBe("gone,paused,plain");
  await frames(page, 10);
  const after = await page.evaluate(() => {
    const p = document.getElementById("paused");
    return { ready: window.readyAt, paused: { playing: p.playing, t: p.sim.time }, gone: { connected: window.gone.isConnected, frames: window.gone.frameCount } };
  });
  // The event comes once the widget has started: with the parameters set before it, and already playing.
  expect(after.ready.plain).toEqual({ playing: true, damping: 321 });
  expect(after.paused).toEqual({ playing: false, t: 0 });
  await frames(page, 10);
  expect(await page.evaluate(() => window.gone.frameCount)).toBe(after.gone.frames); // no more frames
  expect(after.gone.connected).toBe(false);

  // setParams reads its argument once: a Proxy that answers differently the second time changes all or nothing.
  const w = page.locator("#plain");
  const once = await w.evaluate((el) => {
    let n = 0;
    const p = new Proxy({ damping: 300 }, { getOwnPropertyDescriptor(t, k) { if (++n > 1) throw new Error("trap"); return Reflect.getOwnPropertyDescriptor(t, k); } });
    let threw = "";
    try {
      el.setParams(p);
    } catch (err) {
      threw = err.message;
    }
    return { threw, sim: el.sim.params().damping, shown: el.current.damping, box: el.shadowRoot.querySelector(`#${el.id_}-damping-n`)?.value };
  });
  expect(once).toEqual({ threw: "", sim: 300, shown: 300, box: "300" });
  const always = await w.evaluate((el) => {
    const p = new Proxy({ damping: 200 }, { ownKeys() { throw new Error("no keys"); } });
    try {
      el.setParams(p);
      return "accepted";
    } catch (err) {
      return `${err.message} | ${el.sim.params().damping} | ${el.current.damping}`;
    }
  });
  expect(always).toBe("setParams: reading its argument threw no keys; nothing was changed | 300 | 300");
  clean(seen);
});
