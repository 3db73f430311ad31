// The canvases: backing stores that match their boxes, the label renderer
// (subscripts, the dot of θ̇), where labels sit (boxes the panels record as
// they draw them), the strip chart's scrolling by copy against a full
// repaint, fixed axes, the ghost and the static sag. Screenshots of what was
// checked go to screenshots/canvas/ (ignored by git).
import { test, expect, ready, frames } from "./support.mjs";
import { mkdirSync } from "node:fs";

const SHOTS = "screenshots/canvas"; // ignored by git; test-results/ is emptied by each run
mkdirSync(SHOTS, { recursive: true });


/** Every canvas's backing size against its CSS box × devicePixelRatio. */
const sizes = (page) =>
  page.evaluate(() =>
    [...document.querySelectorAll("washing-machine-sim")].flatMap((el) =>
      [...el.shadowRoot.querySelectorAll("canvas")]
        .filter((c) => c.getBoundingClientRect().width > 0)
        .map((c) => {
          const r = c.getBoundingClientRect();
          return { w: c.width, h: c.height, bw: r.width * devicePixelRatio, bh: r.height * devicePixelRatio };
        }),
    ),
  );

/** Pauses at a fixed moment of a preset: reset, then `span` s of 60 Hz frames, drawn as the loop would. */
async function still(page, span) {
  await page.evaluate(async (span) => {
    const el = document.querySelector("washing-machine-sim");
    el.pause();
    el.reset();
    for (let t = 0; t < span; t += 1 / 60) {
      el.advance(1 / 60);
      el.draw();
    }
    await new Promise(requestAnimationFrame);
    el.draw();
  }, span);
}

const overlap = (a, b) => a.x < b.x + b.w && b.x < a.x + a.w && a.y < b.y + b.h && b.y < a.y + a.h;

test.describe("HiDPI", () => {
  test.use({ deviceScaleFactor: 2 });
  test("each canvas's backing store is its box × devicePixelRatio, after load and after a width change, with no ResizeObserver error", async ({ page }) => {
    const errors = [];
    page.on("pageerror", (e) => errors.push(e.message));
    await page.goto("/textbook.html");
    await ready(page);
    await frames(page, 3);
    for (const width of [1280, 700, 390]) {
      await page.setViewportSize({ width, height: 900 });
      await frames(page, 4);
      const all = await sizes(page);
      expect(all.length).toBeGreaterThan(3);
      for (const s of all) {
        expect(Math.abs(s.w - s.bw), `width ${width}: ${JSON.stringify(s)}`).toBeLessThanOrEqual(1);
        expect(Math.abs(s.h - s.bh), `width ${width}: ${JSON.stringify(s)}`).toBeLessThanOrEqual(1);
      }
    }
    expect(errors).toEqual([]);
  });

  test("the backing store is resized in an animation frame, never inside the ResizeObserver callback", async ({ page }) => {
    await page.goto("/index.html?preset=spin");
    await ready(page);
    // A size change seen by an observer registered after the widget's: the widget's
    // callback has run by then, and must not have touched the canvas yet.
    const r = await page.evaluate(async () => {
      const el = document.querySelector("washing-machine-sim");
      const canvas = el.shadowRoot.querySelector(".chart canvas");
      const before = canvas.width;
      let inCallback = -1;
      const ro = new ResizeObserver(() => (inCallback = canvas.width));
      ro.observe(canvas);
      await new Promise(requestAnimationFrame);
      el.style.display = "block";
      el.style.width = "520px";
      for (let i = 0; i < 3; i++) await new Promise(requestAnimationFrame); // the observer's callback, then the frame that resizes
      ro.disconnect();
      return { before, inCallback, after: canvas.width, box: canvas.getBoundingClientRect().width * devicePixelRatio };
    });
    expect(r.after).not.toBe(r.before);
    expect(Math.abs(r.after - r.box)).toBeLessThanOrEqual(1);
    expect(r.inCallback).toBe(r.before);
  });
});

test("labels: a drawn dot over θ, lowered subscripts, at least 12 px", async ({ page }) => {
  // The label module itself, from the sources (dist/ has it only bundled).
  await page.route("**/src/draw/label.js", (route) => route.fulfill({ path: "www/src/draw/label.js", contentType: "text/javascript" }));
  await page.goto("/index.html");
  await ready(page);
  const r = await page.evaluate(async () => {
    const { drawLabel, plainText } = await import("/src/draw/label.js");
    /** Rows (top, bottom) holding ink in a rendering of `text`, baseline at y = 40. */
    const ink = (text) => {
      const c = document.createElement("canvas");
      c.width = 120;
      c.height = 60;
      const g = c.getContext("2d");
      g.fillStyle = "#000";
      drawLabel(g, text, 10, 40, { size: 24 });
      const d = g.getImageData(0, 0, c.width, c.height).data;
      let top = 99;
      let bottom = -1;
      for (let y = 0; y < c.height; y++) for (let x = 0; x < c.width; x++) if (d[(y * c.width + x) * 4 + 3] > 100) ((top = Math.min(top, y)), (bottom = Math.max(bottom, y)));
      return { top, bottom };
    };
    return { dotted: ink("θ\u0307"), plain: ink("θ"), sub: ink("m_T"), flat: ink("mT"), text: plainText("r = θ̇ / ω_n") };
  });
  // The dot: ink well above the plain θ's top, whatever the font does with U+0307.
  expect(r.plain.top - r.dotted.top).toBeGreaterThanOrEqual(4);
  // The subscript: its ink goes below the baseline-sitting "T" of "mT".
  expect(r.sub.bottom - r.flat.bottom).toBeGreaterThanOrEqual(3);
  expect(r.text).toBe("r = θ̇ / ωn");
  // Every label on every panel: drawn at 12 CSS px or more (box height is 1.2 × size), no literal underscore shown.
  const boxes = await page.evaluate(() => {
    const el = document.querySelector("washing-machine-sim");
    return [...el.panels.chart.plot.boxes, ...el.panels.chart.plot.frameBoxes, ...el.panels.response.plot.boxes, ...el.sceneBoxes].filter((b) => !b.text.startsWith("swatch:"));
  });
  expect(boxes.length).toBeGreaterThan(20);
  // (A rotated title's box is taller than wide: its width is then the text's height.)
  for (const b of boxes) expect(b.h > b.w * 2 ? b.w : b.h, b.text).toBeGreaterThanOrEqual(12 * 1.2 - 0.01);
  expect(boxes.map((b) => b.text)).toContain("frequency ratio r = θ̇ / ω_n");
});

for (const width of [1280, 390, 320]) {
  test(`label geometry at ${width} px: right-axis title inside the canvas, "t (s)" clear of the ticks, legend on the canvas, Δy off the equilibrium line`, async ({ page }) => {
    await page.setViewportSize({ width, height: 1000 });
    await page.goto("/index.html?preset=hop");
    await ready(page);
    await still(page, 2);
    const g = await page.evaluate(() => {
      const el = document.querySelector("washing-machine-sim");
      const size = (s) => ({ w: s.width, h: s.height });
      return {
        chart: { ...size(el.panels.chart.surface), boxes: [...el.panels.chart.plot.boxes, ...el.panels.chart.plot.frameBoxes] },
        response: { ...size(el.panels.response.surface), boxes: el.panels.response.plot.boxes },
        scene: { ...size(el.panels.scene.surface), boxes: el.sceneBoxes },
      };
    });
    for (const [name, p] of Object.entries(g)) {
      for (const b of p.boxes) {
        expect(b.x, `${name} ${b.text}`).toBeGreaterThanOrEqual(-0.5);
        expect(b.x + b.w, `${name} ${b.text}`).toBeLessThanOrEqual(p.w + 0.5);
        expect(b.y, `${name} ${b.text}`).toBeGreaterThanOrEqual(-0.5);
        expect(b.y + b.h, `${name} ${b.text}`).toBeLessThanOrEqual(p.h + 1);
      }
    }
    expect(g.response.boxes.map((b) => b.text)).toContain("X m_T / (m_c e)");
    // No two chart labels overlap (ticks, titles, legends).
    const cb = g.chart.boxes;
    for (let i = 0; i < cb.length; i++) for (let j = i + 1; j < cb.length; j++) expect(overlap(cb[i], cb[j]), `${cb[i].text} / ${cb[j].text}`).toBe(false);
    // Nor in the response plot's legend and axes.
    const rb = g.response.boxes.filter((b) => !b.text.startsWith("swatch:"));
    for (let i = 0; i < rb.length; i++) for (let j = i + 1; j < rb.length; j++) expect(overlap(rb[i], rb[j]), `${rb[i].text} / ${rb[j].text}`).toBe(false);
    // The Δy label is not struck through by the dashed equilibrium line (at 77 % of the scene's height).
    const dy = g.scene.boxes.find((b) => b.text === "Δy");
    const eqY = g.scene.h * 0.77;
    expect(dy.y > eqY || dy.y + dy.h < eqY, JSON.stringify(dy)).toBe(true);
    await page.locator("washing-machine-sim").screenshot({ path: `${SHOTS}/hop-${width}.png` });
  });
}

test("the legend names what is drawn, and the response's markers are not clipped at the top", async ({ page }) => {
  await page.goto("/index.html?preset=spinup");
  await ready(page);
  await still(page, 6.5); // just past resonance: the ring near the top of the scale
  const r = await page.evaluate(() => {
    const el = document.querySelector("washing-machine-sim");
    const { p, Y, yMax } = el.panels.response.plot.geometry;
    return { texts: el.panels.response.plot.boxes.map((b) => b.text), top: p.y, ringTop: Y(Math.min(el.measured(), yMax * 1.02)) - 8 };
  });
  for (const t of ["theory X(r)", "now, theory", "measured (trace and now)", "target speed", "X → m_c e / m_T as r → ∞"]) expect(r.texts).toContain(t);
  expect(r.ringTop).toBeGreaterThanOrEqual(0);
  await page.locator("washing-machine-sim").screenshot({ path: `${SHOTS}/spinup-6.5s.png` });
});

test("the strip chart scrolled by copying, and the response plot painted where it changed, look like full repaints; a paused chart draws nothing", async ({ page }) => {
  for (const theme of ["light", "dark"]) {
    await page.goto(`/index.html?preset=spinup&theme=${theme}`);
    await ready(page);
    await still(page, 7);
    const r = await page.evaluate(() => {
      const el = document.querySelector("washing-machine-sim");
      const c = el.panels.chart.surface.canvas;
      const grab = () => c.getContext("2d").getImageData(0, 0, c.width, c.height).data;
      const stats = { ...el.panels.chart.plot.stats };
      const scrolled = grab();
      el.panels.chart.plot.plotKey = "";
      el.panels.chart.plot.frameKey = "";
      el.draw();
      const repainted = grab();
      let differ = 0;
      const perColumn = new Map();
      for (let i = 0; i < scrolled.length; i += 4) {
        const d = Math.max(...[0, 1, 2, 3].map((k) => Math.abs(scrolled[i + k] - repainted[i + k])));
        if (d > 48) {
          differ++;
          const x = (i / 4) % c.width;
          perColumn.set(x, (perColumn.get(x) ?? 0) + 1);
        }
      }
      const worstColumn = Math.max(0, ...perColumn.values());
      const skippedBefore = el.panels.chart.plot.stats.skipped;
      el.draw();
      const skipped = el.panels.chart.plot.stats.skipped - skippedBefore;
      // The response plot, painted where its markers and trail moved, against all of it painted.
      const rc = el.panels.response.surface.canvas;
      const rgrab = () => rc.getContext("2d").getImageData(0, 0, rc.width, rc.height).data;
      const partial = rgrab();
      el.panels.response.plot.drawn = null;
      el.panels.response.plot.lastFrame = "";
      el.draw();
      const whole = rgrab();
      let rdiffer = 0;
      // (Strokes drawn again over their own edges darken those a little: only a difference
      // of more than half the range, such as a marker left behind, counts.)
      for (let i = 0; i < whole.length; i += 4) if (Math.max(...[0, 1, 2, 3].map((k) => Math.abs(partial[i + k] - whole[i + k]))) > 128) rdiffer++;
      return { stats, differ, worstColumn, pixels: scrolled.length / 4, skipped, rdiffer };
    });
    expect(r.stats.partial, "frames drawn by scrolling").toBeGreaterThan(100);
    // Within anti-aliasing: a few scattered edge pixels (long and short paths are rasterized
    // a little differently), never a column painted from stale data (hundreds of pixels).
    expect(r.differ / r.pixels, `${theme}: ${r.differ} of ${r.pixels} pixels differ`).toBeLessThan(0.005);
    expect(r.worstColumn, `${theme}: most differing pixels in one column`).toBeLessThan(16);
    expect(r.skipped).toBe(1);
    expect(r.rdiffer, `${theme}: response pixels that differ`).toBeLessThan(30);
  }
});

test("the scene and the transmissibility and phase plots, repainted only where they moved, look like full repaints", async ({ page }) => {
  for (const theme of ["light", "dark"]) {
    await page.goto(`/index.html?preset=spinup&theme=${theme}&panels=scene+chart+response+transmissibility+phase+controls`);
    await ready(page);
    await still(page, 7);
    const r = await page.evaluate(() => {
      const el = document.querySelector("washing-machine-sim");
      const grab = (c) => c.getContext("2d").getImageData(0, 0, c.width, c.height).data;
      const differ = (a, b) => {
        let n = 0;
        // Strokes drawn again over their own edges darken those a little: only more than half the range counts.
        for (let i = 0; i < a.length; i += 4) if (Math.max(...[0, 1, 2, 3].map((k) => Math.abs(a[i + k] - b[i + k]))) > 128) n++;
        return n;
      };
      const canvases = [el.panels.scene.surface.canvas, el.panels.transmissibility.surface.canvas, el.panels.phase.surface.canvas];
      // A few more frames of the spin-up, each painted where it changed.
      for (let f = 0; f < 20; f++) {
        el.advance(1 / 60);
        el.draw();
      }
      const partial = canvases.map(grab);
      // The same state painted whole: the scene's static layer made again (a caption changed and
      // back), the ratio plots' curves set again (a new layer, nothing carried over).
      const m = el.magnification;
      el.magnification = m * 1.5;
      el.draw();
      el.magnification = m;
      el.setCurves();
      el.draw();
      const whole = canvases.map(grab);
      return partial.map((p, i) => ({ differ: differ(p, whole[i]), pixels: p.length / 4 }));
    });
    for (const [i, name] of ["scene", "transmissibility", "phase"].entries()) {
      expect(r[i].differ, `${theme} ${name}: ${r[i].differ} of ${r[i].pixels} pixels differ`).toBeLessThan(30);
    }
  }
});

test("steep traces keep their width", async ({ page }) => {
  await page.goto("/index.html?preset=hop");
  await ready(page);
  await still(page, 2);
  // Along the Δy pane's middle row the trace crosses zero at its steepest: each crossing is a run of trace-coloured pixels.
  const runs = await page.evaluate(() => {
    const el = document.querySelector("washing-machine-sim");
    const c = el.panels.chart.surface.canvas;
    const { dev1 } = el.panels.chart.plot.geom;
    const y = Math.round(dev1.y + dev1.h * 0.5) + 3;
    const row = c.getContext("2d").getImageData(dev1.x, y, dev1.w, 1).data;
    const accent = el.colors.accent;
    const rgb = [1, 3, 5].map((i) => parseInt(accent.slice(i, i + 2), 16));
    const out = [];
    let run = 0;
    for (let x = 0; x < dev1.w; x++) {
      const i = x * 4;
      const near = row[i + 3] > 128 && rgb.every((v, k) => Math.abs(row[i + k] - v) < 60);
      if (near) run++;
      else if (run) (out.push(run), (run = 0));
    }
    return out;
  });
  expect(runs.length).toBeGreaterThan(5);
  const sorted = [...runs].sort((a, b) => a - b);
  expect(sorted[sorted.length >> 1], JSON.stringify(runs)).toBeGreaterThanOrEqual(2);
});

test("y-range, force-range and r-range fix the axes; bad values are reported in the attribute's words", async ({ page }) => {
  await page.goto("/index.html?preset=resonance");
  await ready(page);
  const el = page.locator("washing-machine-sim");
  await el.evaluate((e) => {
    e.setAttribute("y-range", "-2 2");
    e.setAttribute("force-range", "3000");
    e.setAttribute("r-range", "0 2");
  });
  await still(page, 3);
  const r = await el.evaluate((e) => ({ dy: e.panels.chart.plot.fixed.dy, force: e.panels.chart.plot.fixed.force, rMax: e.panels.response.plot.rMax, texts: e.panels.chart.plot.boxes.map((b) => b.text) }));
  expect(r.dy).toEqual([-2, 2]);
  expect(r.force).toEqual([-3000, 3000]);
  expect(r.rMax).toBe(2);
  expect(r.texts).toContain("Δy (mm, fixed)");
  expect(r.texts).toContain("▮ off scale");
  // The data (some 20 mm) exceed ±2 mm: marks along the pane's top edge, in the warning colour.
  const marks = await el.evaluate((e) => {
    const c = e.panels.chart.surface.canvas;
    const { in1 } = e.panels.chart.plot.geom;
    const row = c.getContext("2d").getImageData(in1.x, in1.y, in1.w, 1).data;
    const warn = [1, 3, 5].map((i) => parseInt(e.colors.warn.slice(i, i + 2), 16));
    let n = 0;
    for (let i = 0; i < row.length; i += 4) if (warn.every((v, k) => Math.abs(row[i + k] - v) < 30)) n++;
    return n;
  });
  expect(marks).toBeGreaterThan(20);
  await el.screenshot({ path: `${SHOTS}/fixed-axes.png` });
  await el.evaluate((e) => {
    e.setAttribute("y-range", "lots");
    e.setAttribute("r-range", "3 1");
  });
  const problems = el.locator("[data-problems]");
  await expect(problems).toContainText('y-range="lots"');
  await expect(problems).toContainText('r-range="3 1"');
  expect(await el.evaluate((e) => e.panels.chart.plot.fixed.dy)).toBeNull();
  await el.evaluate((e) => e.removeAttribute("y-range"));
  await expect(problems).not.toContainText("y-range");
});

test("ghost: after a change mid-run the previous run stays, faint, in the chart and the response plot, until reset", async ({ page }) => {
  await page.goto("/index.html?preset=spin");
  await ready(page);
  const el = page.locator("washing-machine-sim");
  await el.evaluate((e) => e.setAttribute("ghost", ""));
  await still(page, 0.15);
  await el.evaluate((e) => {
    e.setParams({ damping: 3000 });
    for (let k = 0; k < 30; k++) {
      e.advance(1 / 60);
      e.draw();
    }
  });
  const on = await el.evaluate((e) => ({ chart: !!e.panels.chart.plot.ghost, response: !!e.panels.response.plot.ghost, texts: [...e.panels.chart.plot.boxes, ...e.panels.response.plot.boxes].map((b) => b.text) }));
  expect(on.chart && on.response).toBe(true);
  expect(on.texts.filter((t) => t === "previous run").length).toBe(2);
  await el.screenshot({ path: `${SHOTS}/ghost.png` });
  await el.evaluate((e) => e.reset());
  expect(await el.evaluate((e) => [e.panels.chart.plot.ghost, e.panels.response.plot.ghost])).toEqual([null, null]);
  // Without the attribute, a change keeps nothing.
  await el.evaluate((e) => e.removeAttribute("ghost"));
  await still(page, 0.15);
  await el.evaluate((e) => e.setParams({ damping: 500 }));
  expect(await el.evaluate((e) => e.panels.chart.plot.ghost)).toBeNull();
});

test("the scene shows the static sag m_T g / k and y_eq, the free length drawn above the equilibrium line", async ({ page }) => {
  await page.goto("/index.html?preset=spin");
  await ready(page);
  await still(page, 0.5);
  const r = await page.evaluate(() => {
    const el = document.querySelector("washing-machine-sim");
    const p = el.sim.params();
    const d = el.sim.derived();
    return { sag: (d.totalMass * p.gravity) / p.stiffness, yEq: d.equilibrium, texts: el.sceneBoxes.map((b) => b.text), free: el.sceneBoxes.find((b) => b.text === "free length") };
  });
  const caption = r.texts.find((t) => t.startsWith("y_eq"));
  expect(caption).toBeDefined();
  expect(caption).toContain(`${Number((r.sag * 1000).toPrecision(2))} mm`);
  expect(caption).toContain(`${Number((r.yEq * 1000).toPrecision(4))} mm`);
  expect(r.free).toBeDefined();
  await page.locator("washing-machine-sim").screenshot({ path: `${SHOTS}/scene-sag.png` });
  // In a narrower scene (Fig. 9.7 of the textbook) the label is left out rather than cut off at the edge.
  await page.goto("/textbook.html");
  await ready(page);
  const boxes = await page.evaluate(() => document.querySelector("washing-machine-sim").sceneBoxes);
  for (const b of boxes) expect(b.x, b.text).toBeGreaterThanOrEqual(0);
});

test("the energy panel: bars every frame, numbers at most four times a second while playing, and paused it is its full repaint", async ({ page }) => {
  await page.goto("/index.html?preset=spinup&panels=scene+energy");
  await ready(page);
  const r = await page.evaluate(async () => {
    const el = document.querySelector("washing-machine-sim");
    const texts = new Set();
    const bars = new Set();
    const t0 = performance.now();
    while (performance.now() - t0 < 1500) {
      await new Promise(requestAnimationFrame);
      texts.add(el.panels.energy?.plot.texts[0]?.text);
      bars.add(el.panels.energy?.plot.rects.map((b) => b.w.toFixed(2)).join());
    }
    const seconds = (performance.now() - t0) / 1000;
    el.pause();
    el.draw();
    const c = el.panels.energy.surface.canvas;
    const grab = () => c.getContext("2d").getImageData(0, 0, c.width, c.height).data;
    const partial = grab();
    el.panels.energy.plot.layer.key = ""; // a new layer: everything painted again
    el.draw();
    const whole = grab();
    let differ = 0;
    for (let i = 0; i < whole.length; i += 4) if (Math.max(...[0, 1, 2, 3].map((k) => Math.abs(partial[i + k] - whole[i + k]))) > 128) differ++;
    return { texts: texts.size, bars: bars.size, seconds, differ };
  });
  expect(r.bars, "distinct bar lengths").toBeGreaterThan(10);
  expect(r.texts, "distinct numbers").toBeGreaterThanOrEqual(2);
  expect(r.texts).toBeLessThanOrEqual(Math.ceil(r.seconds * 4) + 1);
  expect(r.differ, "pixels unlike a full repaint once paused").toBe(0);
});

test("a canvas the browser gives back blank (a lost 2D context, restored) is painted whole again, static parts too", async ({ page }) => {
  await page.goto("/index.html?preset=resonance&panels=scene+chart+response+controls+energy+transmissibility");
  await ready(page);
  await still(page, 1.5);
  await frames(page, 2);
  const out = await page.evaluate(async () => {
    const el = document.querySelector("washing-machine-sim");
    const result = {};
    for (const panel of ["scene", "chart", "response", "energy", "transmissibility"]) {
      const canvas = el.shadowRoot.querySelector(`.${panel} canvas`);
      const g = canvas.getContext("2d");
      const pixels = () => g.getImageData(0, 0, canvas.width, canvas.height).data;
      const before = pixels();
      // Pixels that differ by more than half a channel (a stroke drawn again over its own edge differs a little).
      const differ = (a) => {
        let n = 0;
        for (let i = 0; i < a.length; i += 4) if (Math.max(...[0, 1, 2, 3].map((k) => Math.abs(a[i + k] - before[i + k]))) > 128) n++;
        return n;
      };
      // What a restored context holds: nothing. Then the event the browser sends.
      g.save();
      g.setTransform(1, 0, 0, 1, 0, 0);
      g.clearRect(0, 0, canvas.width, canvas.height);
      g.restore();
      const blank = differ(pixels());
      canvas.dispatchEvent(new Event("contextrestored"));
      await new Promise(requestAnimationFrame);
      await new Promise(requestAnimationFrame);
      result[panel] = { blank, after: differ(pixels()), size: before.length / 4 };
    }
    return result;
  });
  for (const [panel, r] of Object.entries(out)) {
    expect(r.blank, `${panel}: the blank canvas differs`).toBeGreaterThan(0.01 * r.size);
    expect(r.after, `${panel}: pixels that differ after the repaint`).toBeLessThan(0.002 * r.size);
  }
});
