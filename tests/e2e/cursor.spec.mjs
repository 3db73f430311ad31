// Issue 11, item 6: the read-off cursor on the plots (www/src/tools/cursor.js).
// Where the pointer is, in r or t, is found from the tick labels the plots
// drew (their boxes), and every value is checked against the simulation's
// own numbers (steadyAmplitudeAt, phaseAt, transmissibilityAt, the recorded
// samples), never against the cursor's own mapping; the crosshair's dot must
// sit on the curve's or the trace's drawn pixels.
import { test, expect, advance, frames, ready as readyAll } from "./support.mjs";
import { wakeTools } from "./tools.mjs";

const URL = "/index.html?preset=resonance&panels=scene+chart+response+transmissibility+phase+controls";

async function ready(page) {
  await readyAll(page);
  await wakeTools(page);
}

/** Console errors and page errors, checked at the end of each test. */
function watchErrors(page) {
  const errors = [];
  page.on("console", (m) => m.type() === "error" && errors.push(m.text()));
  page.on("pageerror", (e) => errors.push(String(e)));
  return errors;
}

const widget = (page) => page.locator("washing-machine-sim");

/** Plays for `ms` then pauses, so the chart holds samples. */
async function run(page, ms) {
  await widget(page).evaluate((el) => el.play());
  await advance(page, ms);
  await widget(page).evaluate((el) => el.pause());
}

/**
 * The crosshair of `panel` as drawn: shown or not, the vertical line's x and
 * the dot's centre (CSS px on the canvas), and the label's lines.
 */
function crosshair(page, panel) {
  return widget(page).evaluate((el, panel) => {
    const canvas = el.shadowRoot.querySelector(`.${panel} canvas`);
    const box = el.shadowRoot.querySelector(`.${panel} .cursor-wrap > div[aria-hidden]`);
    // No overlay yet: the cursor's module comes on the plot's first use (tools/index.js).
    if (!box) return { shown: false, x: NaN, dot: null, lines: [], text: "" };
    const c = canvas.getBoundingClientRect();
    const [v, , dot, label] = box.children;
    // The label's words as seen (the spoken-only "θ dot" of θ̇ left out).
    const seen = /** @type {HTMLElement} */ (label.cloneNode(true));
    for (const e of seen.querySelectorAll(".sr")) e.remove();
    const lines = [...seen.children].map((d) => d.textContent);
    const rv = v.getBoundingClientRect();
    const rd = dot.getBoundingClientRect();
    return {
      shown: !box.hidden,
      x: rv.left + rv.width / 2 - c.left,
      dot: dot.hidden ? null : { x: rd.left + rd.width / 2 - c.left, y: rd.top + rd.height / 2 - c.top },
      lines,
      text: lines.join("\n"),
    };
  }, panel);
}

/** Where on the page a point (CSS px on the canvas of `panel`) is. */
async function at(page, panel, x, y) {
  const canvas = widget(page).locator(`.${panel} canvas`);
  await canvas.scrollIntoViewIfNeeded();
  const b = await canvas.boundingBox();
  return { x: b.x + x, y: b.y + y };
}

/** The value axis from two drawn tick labels: x (CSS px) → value, from the centres of the outermost ones. */
function axisFrom(boxes) {
  const ticks = boxes.filter((b) => /^-?\d+(\.\d+)?$/.test(b.text)).sort((a, b) => a.x - b.x);
  const a = ticks[0];
  const b = ticks[ticks.length - 1];
  const xa = a.x + a.w / 2;
  const xb = b.x + b.w / 2;
  return { valueAt: (x) => Number(a.text) + ((x - xa) * (Number(b.text) - Number(a.text))) / (xb - xa), xOf: (v) => xa + ((v - Number(a.text)) * (xb - xa)) / (Number(b.text) - Number(a.text)), perPixel: (Number(b.text) - Number(a.text)) / (xb - xa) };
}

/** The r-axis tick labels of the response plot (the lowest row of numeric labels). */
const responseTicks = (page) =>
  widget(page).evaluate((el) => {
    const nums = el.panels.response.plot.boxes.filter((b) => /^-?\d+(\.\d+)?$/.test(b.text));
    const bottom = Math.max(...nums.map((b) => Math.round(b.y)));
    return nums.filter((b) => Math.round(b.y) === bottom);
  });

/** A number in a label line "term = value unit". */
const num = (text, term) => {
  const m = text.match(new RegExp(`${term} = (-?[\\d.]+)`));
  if (!m) throw new Error(`no "${term} = …" in ${JSON.stringify(text)}`);
  return Number(m[1]);
};

/** Whether the canvas of `panel` has a pixel near colour `key` within `r` device px of (x, y) CSS px (`rx` across). */
const inkNear = (page, panel, key, x, y, r = 3, rx = r) =>
  widget(page).evaluate(
    (el, { panel, key, x, y, r, rx }) => {
      const canvas = el.shadowRoot.querySelector(`.${panel} canvas`);
      const k = canvas.width / canvas.clientWidth;
      const hex = el.colors[key].replace("#", "");
      const want = [0, 2, 4].map((i) => parseInt(hex.slice(i, i + 2), 16));
      const d = canvas.getContext("2d").getImageData(Math.floor(x * k) - rx, Math.round(y * k) - r, 2 * rx + 1, 2 * r + 1).data;
      for (let i = 0; i < d.length; i += 4) {
        if (d[i + 3] > 200 && want.every((v, j) => Math.abs(d[i + j] - v) < 40)) return true;
      }
      return false;
    },
    { panel, key, x, y, r, rx },
  );

test.describe("the read-off cursor", () => {
  test.beforeEach(async ({ page }) => {
    await page.goto(URL);
    await ready(page);
    await widget(page).evaluate((el) => el.pause());
  });

  test("hover on the response plot: r from the pointer, X and φ from the simulation at r ω_n, the dot on the curve", async ({ page }) => {
    const errors = watchErrors(page);
    const axis = axisFrom(await responseTicks(page));
    const geo = await widget(page).evaluate((el) => el.panels.response.plot.cursorMap().p);
    for (const f of [0.2, 0.48, 0.8]) {
      const x = geo.x + f * geo.w;
      const p = await at(page, "response", x, geo.y + geo.h / 2);
      await page.mouse.move(p.x, p.y);
      const ch = await crosshair(page, "response");
      expect(ch.shown).toBe(true);
      expect(Math.abs(ch.x - x)).toBeLessThanOrEqual(1); // the line is under the pointer
      const r = num(ch.text, "r");
      expect(Math.abs(r - axis.valueAt(x))).toBeLessThanOrEqual(1.5 * axis.perPixel);
      const want = await widget(page).evaluate((el, r) => {
        const w = r * el.derived.naturalFrequency;
        return { X: el.sim.steadyAmplitudeAt(w) * 1000, phi: (el.sim.phaseAt(w) * 180) / Math.PI, w };
      }, r);
      expect(num(ch.text, "X")).toBe(Number(want.X.toPrecision(4)));
      expect(num(ch.text, "φ")).toBe(Number(want.phi.toPrecision(4)));
      expect(num(ch.text, "θ")).toBe(Number(want.w.toPrecision(4)));
      expect(await inkNear(page, "response", "ok", ch.dot.x, ch.dot.y)).toBe(true);
    }
    // Leaving the plot hides it.
    await page.mouse.move(1, 1);
    expect((await crosshair(page, "response")).shown).toBe(false);
    // So does printing (a still has no pointer over it), with the pointer still there.
    const p = await at(page, "response", geo.x + 0.5 * geo.w, geo.y + geo.h / 2);
    await page.mouse.move(p.x, p.y);
    expect((await crosshair(page, "response")).shown).toBe(true);
    await page.emulateMedia({ media: "print" });
    await expect.poll(async () => (await crosshair(page, "response")).shown).toBe(false);
    await page.emulateMedia({ media: "screen" });
    expect(errors).toEqual([]);
  });

  test("hover on the transmissibility and phase plots reads TR and φ from the simulation", async ({ page }) => {
    const errors = watchErrors(page);
    for (const [panel, key] of [["transmissibility", "TR"], ["phase", "φ"]]) {
      await widget(page).locator(`.${panel}`).scrollIntoViewIfNeeded();
      const s = await widget(page).evaluate((el, panel) => {
        const q = panel === "phase" ? el.panels.phase?.plot : el.panels.transmissibility?.plot;
        return { p: q.cursorMap(panel === "phase" ? el.panels.phase.surface : el.panels.transmissibility.surface).p, lo: q.rMin, hi: q.rMax };
      }, panel);
      const x = s.p.x + 0.63 * s.p.w;
      const p = await at(page, panel, x, s.p.y + s.p.h / 2);
      await page.mouse.move(p.x, p.y);
      const ch = await crosshair(page, panel);
      expect(ch.shown).toBe(true);
      const r = num(ch.text, "r");
      // r by the plot's own extent: its frame runs from rMin to rMax.
      expect(Math.abs(r - (s.lo + 0.63 * (s.hi - s.lo)))).toBeLessThanOrEqual(1.5 * ((s.hi - s.lo) / s.p.w));
      const want = await widget(page).evaluate(
        (el, [r, panel]) => {
          const w = r * el.derived.naturalFrequency;
          return panel === "phase" ? (el.sim.phaseAt(w) * 180) / Math.PI : el.sim.transmissibilityAt(w);
        },
        [r, panel],
      );
      expect(num(ch.text, key)).toBe(Number(want.toPrecision(4)));
      if (panel === "transmissibility") expect(num(ch.text, "r² TR")).toBe(Number((r * r * want).toPrecision(4)));
      expect(await inkNear(page, panel, "ok", ch.dot.x, ch.dot.y)).toBe(true);
    }
    expect(errors).toEqual([]);
  });

  test("hover on the chart reads the recorded sample under the pointer, in the row under it", async ({ page }) => {
    const errors = watchErrors(page);
    await run(page, 1200);
    const boxes = await widget(page).evaluate((el) => el.panels.chart.plot.frameBoxes);
    const time = axisFrom(boxes);
    const panes = await widget(page).evaluate((el) => ({ a: el.panels.chart.plot.geom.pane1, b: el.panels.chart.plot.geom.pane2, newest: el.samples.data.t[el.samples.at(el.samples.length - 1)] }));
    // A place with samples: halfway to the newest one.
    const x = time.xOf(panes.newest / 2);
    for (const [row, y, term, channel] of [
      ["dy", panes.a.y + panes.a.h * 0.3, "Δy", "dy"],
      ["floor", panes.b.y + panes.b.h * 0.7, "F", "floor"],
    ]) {
      const p = await at(page, "chart", x, y);
      await page.mouse.move(p.x, p.y);
      const ch = await crosshair(page, "chart");
      expect(ch.shown, row).toBe(true);
      const t = num(ch.text, "t");
      expect(Math.abs(t - time.valueAt(x))).toBeLessThanOrEqual(2 * time.perPixel + 0.005);
      // The recorded sample at that t, from the buffer.
      const sample = await widget(page).evaluate(
        (el, { t, channel }) => {
          const b = el.samples;
          for (let k = 0; k < b.length; k++) {
            const i = b.at(k);
            if (Math.abs(b.data.t[i] - t) < 5e-4) return b.data[channel][i];
          }
          return null;
        },
        { t, channel },
      );
      expect(sample).not.toBeNull();
      const value = channel === "dy" ? sample * 1000 : sample;
      const shown = term === "Δy" ? num(ch.text, "Δy") : Number(ch.lines.find((l) => l.startsWith("Ffloor")).match(/= (-?[\d.]+)/)[1]);
      expect(shown).toBe(Number(value.toPrecision(4)));
      expect(Math.abs(ch.x - x)).toBeLessThanOrEqual(1.5);
      // On the trace: in the dot's own pixel column, within 2 device px.
      expect(await inkNear(page, "chart", row === "dy" ? "accent" : "fg", ch.dot.x, ch.dot.y, 2, 0), row).toBe(true);
    }
    expect(errors).toEqual([]);
  });

  test("the crosshair changes the pixels under it, and leaves none behind", async ({ page }) => {
    const errors = watchErrors(page);
    const panel = widget(page).locator(".response");
    await page.mouse.move(1, 1);
    const before = await panel.screenshot();
    const geo = await widget(page).evaluate((el) => el.panels.response.plot.cursorMap().p);
    const p = await at(page, "response", geo.x + geo.w * 0.7, geo.y + geo.h * 0.5);
    await page.mouse.move(p.x, p.y);
    const on = await panel.screenshot();
    expect(on.equals(before)).toBe(false);
    await page.mouse.move(1, 1);
    const after = await panel.screenshot();
    expect(after.equals(before)).toBe(true);
    expect(errors).toEqual([]);
  });

  test("keys: arrows move it and the live region says it; Shift, Home, End; Up/Down change the chart's row; Escape hides", async ({ page }) => {
    const errors = watchErrors(page);
    const w = widget(page);
    const live = w.locator("[data-live]");
    const canvas = w.locator(".response canvas");
    await canvas.focus();
    expect((await crosshair(page, "response")).shown).toBe(false); // focus alone shows nothing
    // The first key shows it at the operating point.
    await page.keyboard.press("ArrowRight");
    const r0 = await w.evaluate((el) => el.sim.drumSpeedNow / el.derived.naturalFrequency);
    let ch = await crosshair(page, "response");
    expect(ch.shown).toBe(true);
    expect(num(ch.text, "r")).toBe(Number(r0.toFixed(3)));
    await expect(live).toContainText(`r = ${r0.toFixed(3)}`);
    // Then each arrow moves it by a round step of r (1/100 of the axis, rounded), Shift ten times as far.
    const { lo, hi } = await w.evaluate((el) => ({ lo: el.panels.response.plot.rMin, hi: el.panels.response.plot.rMax }));
    await page.keyboard.press("ArrowRight");
    const r1 = num((await crosshair(page, "response")).text, "r");
    expect(r1).toBeGreaterThan(r0);
    expect(r1 - r0).toBeLessThanOrEqual((hi - lo) / 100 * 2.01);
    await page.keyboard.press("ArrowRight");
    const r2 = num((await crosshair(page, "response")).text, "r");
    const step = Number((r2 - r1).toFixed(6));
    expect(step).toBeGreaterThan(0);
    // Shift: steps ten times longer, on their own grid (from r2, the next multiple of 10 steps below).
    await page.keyboard.press("Shift+ArrowLeft");
    const r3 = num((await crosshair(page, "response")).text, "r");
    expect(r3).toBeCloseTo((Math.ceil(r2 / (10 * step) - 1e-6) - 1) * 10 * step, 6);
    ch = await crosshair(page, "response");
    const X = await w.evaluate((el, r) => el.sim.steadyAmplitudeAt(r * el.derived.naturalFrequency) * 1000, r3);
    await expect(live).toContainText(`r = ${r3.toFixed(3)}`);
    await expect(live).toContainText(`X = ${Number(X.toPrecision(4))} mm`);
    await page.keyboard.press("Home");
    expect(num((await crosshair(page, "response")).text, "r")).toBe(lo);
    await page.keyboard.press("End");
    expect(num((await crosshair(page, "response")).text, "r")).toBe(hi);
    await expect(live).toContainText(`r = ${hi.toFixed(3)}`);
    await page.keyboard.press("Escape");
    expect((await crosshair(page, "response")).shown).toBe(false);
    await expect(live).toContainText("hidden");

    // The chart: Down moves to the floor-force row, and says so.
    await run(page, 800);
    await w.locator(".chart canvas").focus();
    await page.keyboard.press("End");
    ch = await crosshair(page, "chart");
    expect(ch.shown).toBe(true);
    expect(ch.text).toContain("Δy");
    // End reads the newest sample, wherever the standing time axis has it (not its right edge, ahead of the data).
    const newest = await w.evaluate((el) => el.samples.data.t[el.samples.at(el.samples.length - 1)]);
    expect(Math.abs(num(ch.text, "t") - newest)).toBeLessThan(0.05);
    await expect(live).toContainText("Δy = ");
    await page.keyboard.press("ArrowDown");
    ch = await crosshair(page, "chart");
    expect(ch.text).toContain("floor");
    await expect(live).toContainText("floor force");
    const tEnd = num(ch.text, "t");
    await page.keyboard.press("Shift+ArrowLeft");
    expect(num((await crosshair(page, "chart")).text, "t")).toBeLessThan(tEnd);
    // Tabbing away hides a keyboard cursor.
    await page.keyboard.press("Tab");
    expect((await crosshair(page, "chart")).shown).toBe(false);
    expect(errors).toEqual([]);
  });

  test("a click on the response plot sets the drum speed there, through the drum-speed box's path", async ({ page }) => {
    const errors = watchErrors(page);
    const w = widget(page);
    const axis = axisFrom(await responseTicks(page));
    const geo = await w.evaluate((el) => el.panels.response.plot.cursorMap().p);
    await w.evaluate((el) => {
      el.changes = [];
      el.addEventListener("wms-change", (e) => el.changes.push(e.detail));
    });
    const x = geo.x + geo.w * 0.61;
    const p = await at(page, "response", x, geo.y + geo.h * 0.4);
    await page.mouse.click(p.x, p.y);
    const got = await w.evaluate((el) => ({
      speed: el.params().drumSpeed,
      wn: el.derived.naturalFrequency,
      rpm: el.shadowRoot.querySelector('[id$="-rpm"]').value,
      box: el.shadowRoot.querySelector('[id$="-drumSpeed-n"]').value,
      logged: el.sampling.record.changes.at(-1)?.[1].drumSpeed,
      changes: el.changes,
    }));
    const r = got.speed / got.wn;
    expect(Math.abs(r - axis.valueAt(x))).toBeLessThanOrEqual(1.5 * axis.perPixel);
    expect(got.rpm).toBe(String(Math.round((got.speed * 60) / (2 * Math.PI))));
    expect(Number(got.box)).toBeCloseTo(got.speed, 2);
    expect(got.logged).toBe(got.speed);
    expect(got.changes.at(-1).params.drumSpeed).toBe(got.speed);
    await expect(w.locator("[data-live]")).toContainText(/Drum speed.*r = /);
    // The readout under the cursor is at the r now set.
    expect(num((await crosshair(page, "response")).text, "r")).toBeCloseTo(r, 9);

    // Enter on the focused plot sets it at the cursor's r.
    await w.locator(".response canvas").focus();
    await page.keyboard.press("Home");
    await page.keyboard.press("Shift+ArrowRight");
    const rk = num((await crosshair(page, "response")).text, "r");
    await page.keyboard.press("Enter");
    expect(await w.evaluate((el) => el.params().drumSpeed / el.derived.naturalFrequency)).toBeCloseTo(rk, 9);
    // After a change of k (a new ω_n and curve) End and Enter set r_max ω_n for the new ω_n.
    await w.evaluate((el) => el.setParams({ stiffness: 4e5 }));
    await page.keyboard.press("End");
    const hi = await w.evaluate((el) => el.panels.response.plot.rMax); // (the axis then grows past the speed set)
    await page.keyboard.press("Enter");
    expect(await w.evaluate((el) => el.params().drumSpeed / el.derived.naturalFrequency)).toBeCloseTo(hi, 9);
    expect(errors).toEqual([]);
  });

  test("while the run plays the chart's cursor keeps its pixel and its values follow", async ({ page }) => {
    const errors = watchErrors(page);
    const w = widget(page);
    // Past one full window first (until then the window does not scroll).
    await w.evaluate((el) => {
      const until = el.sampling.window * 1.2;
      while (el.sim.time < until) el.advance(el.sampling.window / 50);
      el.draw();
    });
    const panes = await w.evaluate((el) => el.panels.chart.plot.geom.pane1);
    const x = panes.x + panes.w * 0.3;
    const p = await at(page, "chart", x, panes.y + panes.h / 2);
    await page.mouse.move(p.x, p.y);
    const a = await crosshair(page, "chart");
    await w.evaluate((el) => el.play());
    await advance(page, 2500);
    const b = await crosshair(page, "chart");
    await w.evaluate((el) => el.pause());
    expect(b.shown).toBe(true);
    expect(Math.abs(b.x - a.x)).toBeLessThanOrEqual(1.5);
    expect(num(b.text, "t")).toBeGreaterThan(num(a.text, "t"));
    expect(errors).toEqual([]);
  });

  test("resize and theme: the cursor keeps its r and follows the plot; its colours are the theme's", async ({ page }) => {
    const errors = watchErrors(page);
    const w = widget(page);
    await w.locator(".response canvas").focus();
    await page.keyboard.press("Home");
    for (let i = 0; i < 5; i++) await page.keyboard.press("Shift+ArrowRight");
    const r = num((await crosshair(page, "response")).text, "r");
    await page.setViewportSize({ width: 390, height: 900 });
    await frames(page, 3);
    await expect.poll(async () => {
      const axis = axisFrom(await responseTicks(page));
      return Math.abs((await crosshair(page, "response")).x - axis.xOf(r));
    }).toBeLessThanOrEqual(1);
    const colors = async () =>
      w.evaluate((el) => {
        const label = el.shadowRoot.querySelector(".response .cursor-wrap > div[aria-hidden]").children[3];
        const probe = document.createElement("div");
        probe.style.color = el.colors.fg;
        document.body.append(probe);
        const want = getComputedStyle(probe).color;
        probe.remove();
        return { got: getComputedStyle(label).color, want };
      });
    let c = await colors();
    expect(c.got).toBe(c.want);
    const light = c.got;
    await w.evaluate((el) => el.setAttribute("theme", "dark"));
    await page.keyboard.press("ArrowRight"); // still focused; redraws too
    c = await colors();
    expect(c.got).toBe(c.want);
    expect(c.got).not.toBe(light);
    expect(errors).toEqual([]);
  });
});

test("touch: a tap shows the values; a second tap on the cursor sets the drum speed", async ({ browser }) => {
  const context = await browser.newContext({ hasTouch: true, isMobile: true, viewport: { width: 390, height: 844 }, deviceScaleFactor: 3 });
  const page = await context.newPage();
  const errors = watchErrors(page);
  await page.goto(URL);
  await ready(page);
  const w = widget(page);
  await w.locator(".response").scrollIntoViewIfNeeded();
  const geo = await w.evaluate((el) => el.panels.response.plot.cursorMap().p);
  const before = await w.evaluate((el) => el.params().drumSpeed);
  const p = await at(page, "response", geo.x + geo.w * 0.3, geo.y + geo.h * 0.5);
  await page.touchscreen.tap(p.x, p.y);
  const ch = await crosshair(page, "response");
  expect(ch.shown).toBe(true);
  const r = num(ch.text, "r");
  const X = await w.evaluate((el, r) => el.sim.steadyAmplitudeAt(r * el.derived.naturalFrequency) * 1000, r);
  expect(num(ch.text, "X")).toBe(Number(X.toPrecision(4)));
  expect(await w.evaluate((el) => el.params().drumSpeed)).toBe(before); // one tap only reads
  await page.touchscreen.tap(p.x, p.y);
  const after = await w.evaluate((el) => el.params().drumSpeed / el.derived.naturalFrequency);
  expect(after).toBeCloseTo(r, 9);
  // The chart too.
  await w.evaluate((el) => el.play());
  await advance(page, 800);
  await w.evaluate((el) => el.pause());
  await w.locator(".chart").scrollIntoViewIfNeeded();
  const pane = await w.evaluate((el) => el.panels.chart.plot.geom.pane1);
  const q = await at(page, "chart", pane.x + pane.w * 0.05, pane.y + pane.h / 2);
  await page.touchscreen.tap(q.x, q.y);
  const cc = await crosshair(page, "chart");
  expect(cc.shown).toBe(true);
  expect(cc.text).toMatch(/t = [\d.]+ s/);
  expect(cc.text).toMatch(/Δy = -?[\d.]+ mm/);
  expect(errors).toEqual([]);
  await context.close();
});

test("the first hover and the first keys, before the cursor's module is here, are kept and handed over; the page does not scroll meanwhile", async ({ page }) => {
  const errors = watchErrors(page);
  // A slow network: cursor.js arrives well after the pointer and the keys.
  await page.route("**/src/tools/cursor.js", async (route) => {
    await new Promise((ok) => setTimeout(ok, 600));
    await route.continue();
  });
  await page.goto(URL);
  await page.waitForFunction(() => {
    const el = document.querySelector("washing-machine-sim");
    return el?.sim && Number.isFinite(el.firstFrameAt);
  });
  await widget(page).evaluate((el) => el.pause());
  expect(await widget(page).evaluate((el) => el.cursors)).toBeNull();
  // Before the module: the plot is focusable and says its keys.
  const response = widget(page).locator(".response canvas");
  await expect(response).toHaveAttribute("tabindex", "0");
  await expect(response).toHaveAccessibleDescription(/Arrow keys move a read-off cursor/);
  // A hover: shown once the module has come, where the pointer is.
  const b = await response.boundingBox();
  await response.scrollIntoViewIfNeeded();
  const box = await response.boundingBox();
  await page.mouse.move(box.x + box.width * 0.5, box.y + box.height * 0.5);
  await expect.poll(async () => (await crosshair(page, "response")).shown, { timeout: 60_000 }).toBe(true);
  expect(b.width).toBeGreaterThan(0);
  // Keys on a plot whose cursor has not come yet: the chart's, focused, End then Left.
  const chart = widget(page).locator(".chart canvas");
  await page.unroute("**/src/tools/cursor.js");
  const y0 = await page.evaluate(() => scrollY);
  await chart.focus();
  await page.keyboard.press("End");
  await page.keyboard.press("ArrowLeft");
  await expect.poll(async () => (await crosshair(page, "chart")).shown, { timeout: 60_000 }).toBe(true);
  expect(await page.evaluate(() => scrollY)).toBe(y0);
  expect(errors).toEqual([]);
});
