// Issue 11, item 8: compare two designs. A second machine, fixed by
// `compare-*` attributes or pinned with "Pin this run", runs beside the
// student's on the same sample grid; the chart draws its Δy and floor force
// and the response plot its X(r) in the same axes, in the comparison colour.
// Every expected value is computed here from an independent Simulation.
import { test, expect, advance, frames } from "./support.mjs";
import { wakeTools } from "./tools.mjs";

async function host(page, attrs) {
  const html = `<!doctype html><html lang="en"><meta charset="utf-8"><title>compare</title><main><washing-machine-sim autoplay ${attrs}></washing-machine-sim></main><script type="module" src="/washing-machine-sim.js"></script>`;
  await page.route("**/compare-host.html", (route) => route.fulfill({ contentType: "text/html", body: html }));
  await page.goto("/compare-host.html");
  await page.waitForFunction(() => {
    const el = document.querySelector("washing-machine-sim");
    return el?.sim && Number.isFinite(el.firstFrameAt);
  });
  await wakeTools(page);
}
const widget = (page) => page.locator("washing-machine-sim");

/** Pixels near the comparison colour in a panel's canvas (the chart's unless named). */
function comparePixels(page, panel = "chart") {
  return page.evaluate((panel) => {
    const el = document.querySelector("washing-machine-sim");
    const cv = el.shadowRoot.querySelector(`.${panel} canvas`);
    const want = getComputedStyle(el).getPropertyValue("--wms-compare").trim();
    const probe = document.createElement("canvas").getContext("2d");
    probe.fillStyle = want;
    probe.fillRect(0, 0, 1, 1);
    const [r0, g0, b0] = probe.getImageData(0, 0, 1, 1).data;
    const { data } = cv.getContext("2d").getImageData(0, 0, cv.width, cv.height);
    let n = 0;
    for (let i = 0; i < data.length; i += 4) if (data[i + 3] > 200 && Math.abs(data[i] - r0) + Math.abs(data[i + 1] - g0) + Math.abs(data[i + 2] - b0) < 40) n++;
    return n;
  }, panel);
}

test("compare-damping: the second machine's trace is an independent run with c = 1600, sample for sample, and its X(r) is drawn", async ({ page }) => {
  await host(page, 'preset="resonance" compare-damping="1600"');
  await advance(page, 1500);
  const out = await page.evaluate(() => {
    const el = document.querySelector("washing-machine-sim");
    el.pause();
    // The same machine, rebuilt independently: a copy of the run with c = 1600, back at t = 0
    // (the built page has no separate module to import a Simulation from).
    const ref = el.sim.copy();
    ref.setParams({ damping: 1600 });
    ref.reset();
    const s = el.samples;
    let worst = 0;
    let biggest = 0;
    let n = 0;
    for (let k = 0; k < s.length; k++) {
      const i = s.at(k);
      const t = s.data.t[i];
      if (t > ref.time) ref.step(t - ref.time);
      if (Math.abs(ref.time - t) > 1e-12) continue;
      worst = Math.max(worst, Math.abs(s.data.cmpDy[i] - ref.displacement), Math.abs(s.data.cmpFloor[i] - ref.floorForce) * 1e-5);
      biggest = Math.max(biggest, Math.abs(ref.displacement));
      n++;
    }
    const wn = el.derived.naturalFrequency;
    const c = el.panels.response.plot.compare;
    let curve = 0;
    for (let j = 1; j < c.r.length; j += 37) curve = Math.max(curve, Math.abs(c.x[j] - ref.steadyAmplitudeAt(c.r[j] * wn)) / ref.steadyAmplitudeAt(c.r[j] * wn));
    ref.free();
    return { worst, biggest, n, samples: s.length, curve, label: el.compareLabel, legend: el.panels.chart.plot.compareShown, mainDamping: el.params().damping };
  });
  expect(out.n).toBeGreaterThan(50);
  expect(out.n).toBe(out.samples);
  expect(out.worst).toBeLessThan(1e-9 * out.biggest + 1e-15);
  expect(out.curve).toBeLessThan(1e-12);
  expect(out.mainDamping).toBe(800);
  expect(out.label).toBe("compare: c = 1600 N·s/m");
  expect(out.legend).toBe(out.label);
  expect(await comparePixels(page)).toBeGreaterThan(200);
  await expect(widget(page).locator('[data-out="compare"]')).toContainText("c = 1600 N·s/m");
  await expect(widget(page).locator('[data-act="pin"]')).toHaveText("Remove the comparison");
});

test("without a comparison nothing is drawn in its colour; a bad compare attribute names itself, the value and the range", async ({ page }) => {
  await host(page, 'preset="resonance"');
  await advance(page, 800);
  expect(await comparePixels(page)).toBe(0);
  const w = widget(page);
  await w.evaluate((el) => el.setAttribute("compare-damping", "-5"));
  // The comparison's module comes with the first compare attribute: its verdict once it is here.
  await page.waitForFunction(() => document.querySelector("washing-machine-sim").comparison, null, { timeout: 60_000 });
  const problem = await w.evaluate((el) => ({ text: el.shadowRoot.querySelector("[data-problems]").textContent, on: !!el.comparison.sim }));
  expect(problem.on).toBe(false);
  expect(problem.text).toContain("compare-damping");
  expect(problem.text).toContain("-5");
  expect(problem.text).toMatch(/≥ 0|0 to|range/);
  await expect(w.locator('[data-act="pin"]')).toHaveText("Pin this run"); // nothing to remove
  // Said as the author wrote it, not as JS prints the number.
  await w.evaluate((el) => el.setAttribute("compare-damping", "1e99"));
  const huge = await w.evaluate((el) => el.shadowRoot.querySelector("[data-problems]").textContent);
  expect(huge).toContain('Damping c: "1e99" is out of range');
  // A value that is not a number at all: no comparison either (not "the same design").
  await w.evaluate((el) => el.setAttribute("compare-damping", "lots"));
  const lots = await w.evaluate((el) => ({ text: el.shadowRoot.querySelector("[data-problems]").textContent, on: !!el.comparison.sim, label: el.compareLabel }));
  expect(lots).toEqual({ text: expect.stringContaining('Damping c: "lots" is not a number; it must be ≥ 0 and ≤ 1e8 N·s/m (attribute compare-damping)'), on: false, label: "" });
  // Fixed: the comparison starts mid-run from the run's own state.
  await w.evaluate((el) => el.setAttribute("compare-damping", "200"));
  const s = await w.evaluate((el) => ({ on: !!el.comparison.sim, t: el.comparison.sim.time, tMain: el.sim.time, problems: el.shadowRoot.querySelector("[data-problems]").textContent }));
  expect(s.on).toBe(true);
  expect(s.t).toBe(s.tMain);
  expect(s.problems).not.toContain("compare-damping");
});

test("Pin this run: the pinned copy starts in the run's state, keeps its design while the student changes c, follows the drum, and goes on Remove", async ({ page }) => {
  await host(page, 'preset="resonance"');
  await advance(page, 600);
  const w = widget(page);
  const pin = w.locator('[data-act="pin"]');
  await expect(pin).toHaveText("Pin this run");
  await w.evaluate((el) => el.pause()); // the pinned copy's start compared with the run, both standing still
  await pin.click();
  // Pinned once the comparison's module is here (it comes with the first pin).
  await expect(pin).toHaveText("Remove the comparison");
  const at = await w.evaluate((el) => ({ t: el.sim.time, tc: el.comparison.sim.time, y: el.sim.displacement, yc: el.comparison.sim.displacement, label: el.compareLabel }));
  expect(at.tc).toBe(at.t);
  expect(at.yc).toBe(at.y);
  expect(at.label).toBe("pinned: the same design");
  await w.evaluate((el) => el.play());
  // The student's change: damping 800 → 3000 through the number box.
  const box = w.locator('.field[data-key="damping"] .num input');
  await box.fill("3000");
  await box.press("Enter");
  // And a new drum speed: the pinned machine follows it (an operating parameter).
  await w.evaluate((el) => el.setParams({ drumSpeed: 30 }));
  await advance(page, 1000);
  const after = await w.evaluate((el) => ({ c: el.params().damping, cc: el.comparison.sim.params().damping, w: el.comparison.sim.params().drumSpeed, label: el.compareLabel, y: el.sim.displacement, yc: el.comparison.sim.displacement, said: el.shadowRoot.querySelector("[aria-live]").textContent }));
  expect(after.c).toBe(3000);
  expect(after.cc).toBe(800);
  expect(after.w).toBe(30);
  expect(after.label).toBe("pinned: c = 800 N·s/m");
  expect(after.yc).not.toBe(after.y);
  // Reset: both from t = 0, the pin kept.
  await w.locator('.transport [data-act="reset"]').click();
  const reset = await w.evaluate((el) => ({ t: el.comparison.sim?.time, tMain: el.sim.time, cc: el.comparison.sim?.params().damping, y0: el.samples.data.cmpDy[el.samples.at(0)], t0: el.samples.data.t[el.samples.at(0)] }));
  expect(reset.t).toBe(reset.tMain);
  expect(reset.t).toBeLessThan(0.5);
  expect(reset.cc).toBe(800);
  expect([reset.t0, reset.y0]).toEqual([0, 0]); // the chart starts again at t = 0, the pinned machine with it
  await pin.click();
  await expect(pin).toHaveText("Pin this run");
  const gone = await w.evaluate((el) => ({ sim: el.comparison.sim, curve: el.panels.response.plot.compare, caption: el.shadowRoot.querySelector('[data-out="compare"]').hidden }));
  expect(gone).toEqual({ sim: null, curve: null, caption: true });
  await advance(page, 1200); // a window's worth of new samples without it
  expect(await comparePixels(page)).toBe(0);
});

test("a bare compare attribute keeps the loaded design; Stop the drum stops both", async ({ page }) => {
  await host(page, 'preset="resonance" compare');
  const w = widget(page);
  await w.evaluate((el) => el.setParams({ stiffness: 60000 }));
  await w.locator('[data-act="stop"]').click();
  await advance(page, 500);
  const s = await w.evaluate((el) => ({ k: el.comparison.sim.params().stiffness, kMain: el.params().stiffness, target: el.comparison.sim.params().drumSpeed, label: el.compareLabel, w: el.comparison.sim.drumSpeedNow, wMain: el.sim.drumSpeedNow }));
  expect(s.k).toBe(100000);
  expect(s.kMain).toBe(60000);
  expect(s.target).toBe(0);
  expect(s.w).toBeCloseTo(s.wMain, 12);
  expect(s.label).toBe("compare: k = 100000 N/m");
});

test("the run's CSV gains the comparison's columns, the same values as the chart's samples", async ({ page }) => {
  await host(page, 'preset="resonance" compare-stiffness="4e4"');
  await advance(page, 800);
  const w = widget(page);
  await w.evaluate((el) => el.pause());
  const [download] = await Promise.all([page.waitForEvent("download"), w.locator('[data-act="csv"]').click()]);
  const text = await (await download.createReadStream()).toArray().then((c) => Buffer.concat(c).toString());
  expect(text).toMatch(/^# compare_dy_m, compare_floor_force_N: the machine compared against.*compare: k = 40000 N\/m$/m);
  expect(text).toMatch(/^# stiffness,40000,N\/m$/m); // among its parameters
  const rows = text.trim().split("\n").filter((l) => !l.startsWith("#"));
  expect(rows[0]).toBe("t_s,dy_m,floor_force_N,forcing_N,drum_speed_rad_s,steady_amplitude_m,compare_dy_m,compare_floor_force_N");
  const fromChart = await w.evaluate((el) => {
    const s = el.samples;
    const out = new Map();
    for (let k = 0; k < s.length; k++) out.set(s.data.t[s.at(k)], [s.data.cmpDy[s.at(k)], s.data.cmpFloor[s.at(k)]]);
    return [...out];
  });
  const byT = new Map(fromChart);
  let matched = 0;
  for (const row of rows.slice(1)) {
    const v = row.split(",").map(Number);
    const want = byT.get(v[0]);
    if (!want) continue;
    expect([v[6], v[7]]).toEqual(want);
    matched++;
  }
  expect(matched).toBeGreaterThan(50);
  // Removed, the columns it left still say where they came from.
  await w.evaluate((el) => el.removeAttribute("compare-stiffness"));
  const [again] = await Promise.all([page.waitForEvent("download"), w.locator('[data-act="csv"]').click()]);
  const later = await (await again.createReadStream()).toArray().then((c) => Buffer.concat(c).toString());
  expect(later).toMatch(/^# compare_dy_m, compare_floor_force_N: .*compare: k = 40000 N\/m$/m);
});

test("the read-off cursor reads the comparison too: its X on the response, its Δy on the chart", async ({ page }) => {
  await host(page, 'preset="resonance" compare-damping="1600"');
  await advance(page, 1200);
  const w = widget(page);
  await w.evaluate((el) => el.pause());
  const label = (panel) =>
    w.evaluate((el, panel) => {
      const box = el.shadowRoot.querySelector(`.${panel} .cursor-wrap > div[aria-hidden]`);
      const seen = box.children[3].cloneNode(true);
      for (const e of seen.querySelectorAll(".sr")) e.remove();
      return { shown: !box.hidden, text: [...seen.children].map((d) => d.textContent).join("\n") };
    }, panel);
  const hover = async (panel, fx, fy) => {
    const canvas = w.locator(`.${panel} canvas`);
    await canvas.scrollIntoViewIfNeeded();
    const b = await canvas.boundingBox();
    await page.mouse.move(b.x + fx * b.width, b.y + fy * b.height);
  };
  await hover("response", 0.5, 0.6);
  const resp = await label("response");
  expect(resp.shown).toBe(true);
  const r = Number(/r\s*=?\s*([\d.]+)/.exec(resp.text)?.[1]);
  const xc = Number(/compare X\s*=?\s*([\d.]+) mm/.exec(resp.text)?.[1]);
  const want = await w.evaluate((el, r) => el.comparison.sim.steadyAmplitudeAt(r * el.derived.naturalFrequency) * 1000, r);
  expect(Number(want.toPrecision(4))).toBe(xc);
  await hover("chart", 0.25, 0.3); // within what the run has recorded so far
  const chart = await label("chart");
  expect(chart.text).toMatch(/compare\s*=?\s*-?[\d.]+(e-?\d+)? mm/);
});

test("screen readers hear of the comparison in the chart's and the response's descriptions", async ({ page }) => {
  await host(page, 'preset="resonance" compare-damping="1600"');
  await advance(page, 1500);
  const words = await widget(page).evaluate((el) => {
    el.readouts(true);
    return {
      chart: el.shadowRoot.querySelector('[data-describe="chart"]').textContent,
      response: el.shadowRoot.querySelector('[data-describe="response"]').textContent,
      x: el.comparison.sim.steadyAmplitudeAt(el.sim.drumSpeedNow),
    };
  });
  expect(words.chart).toMatch(/The compare machine \(c = 1600 N·s\/m\) moves ±[\d.]+ mm, drawn thinner in violet\./);
  expect(words.response).toContain("the compare machine (c = 1600 N·s/m)'s X there is");
});

test("the transmissibility and phase plots draw the comparison's TR and φ over the same r axis, and the cursor reads them", async ({ page }) => {
  // Soft feet at r = 3 against feet ten times stiffer: the isolation preset's own contrast.
  await host(page, 'preset="isolation" panels="transmissibility phase controls" compare-stiffness="1000000"');
  const w = widget(page);
  const out = await w.evaluate((el) => {
    el.pause();
    const ref = el.sim.copy();
    ref.setParams({ stiffness: 1e6 });
    const wn = el.derived.naturalFrequency;
    // TR relative to itself; φ in degrees (it is 0 at r = 0).
    const worst = (plot, at, relative) => {
      const c = plot.compare;
      let e = 0;
      for (let j = 0; j < plot.r.length; j += 13) e = Math.max(e, Math.abs(c.v[j] - at(plot.r[j] * wn)) / (relative ? Math.abs(at(plot.r[j] * wn)) : 1));
      return e;
    };
    const tr = worst(el.panels.transmissibility?.plot, (x) => ref.transmissibilityAt(x), true);
    const phase = worst(el.panels.phase?.plot, (x) => (ref.phaseAt(x) * 180) / Math.PI, false);
    // At r = 3 of the soft machine the stiff one runs below its resonance: it passes on more than the unbalance force.
    const at3 = ref.transmissibilityAt(3 * wn);
    ref.free();
    return { tr, phase, at3, stiffness: el.params().stiffness, label: el.compareLabel, legend: el.panels.transmissibility?.plot.legendRows(14, 600).flat().map((e) => e[0]) };
  });
  expect(out.tr).toBeLessThan(1e-12);
  expect(out.phase).toBeLessThan(1e-10); // degrees
  expect(out.at3).toBeGreaterThan(1);
  expect(out.stiffness).toBeLessThan(1e6); // the student's machine keeps its soft feet
  expect(out.label).toBe("compare: k = 1 × 10⁶ N/m");
  expect(out.legend).toContain(out.label);
  expect(await comparePixels(page, "transmissibility")).toBeGreaterThan(150);
  expect(await comparePixels(page, "phase")).toBeGreaterThan(150);
  // The cursor on the transmissibility plot names the comparison's TR at its r.
  const canvas = w.locator(".transmissibility canvas");
  await canvas.focus();
  await page.keyboard.press("Home");
  const reading = await w.evaluate((el) => el.shadowRoot.querySelector(".transmissibility .cursor-wrap > div[aria-hidden]").textContent);
  expect(reading).toMatch(/compare TR\s*=?\s*[\d.]+/);
  // Removed: no curve and none of its colour left.
  // The TR axis's top decade covers every curve shown, and only those.
  const topOf = (withCompare) =>
    w.evaluate((el, withCompare) => {
      const q = el.panels.transmissibility?.plot;
      let peak = 1;
      for (let i = 0; i < q.r.length; i++) for (const v of [q.a[i], q.b[i], withCompare ? q.compare.v[i] : NaN]) if (Number.isFinite(v)) peak = Math.max(peak, v);
      return [q.top, 10 ** Math.ceil(Math.log10(Math.min(peak * 1.5, 1e4)))];
    }, withCompare);
  const [topWith, wantWith] = await topOf(true);
  expect(topWith).toBe(wantWith);
  await w.evaluate((el) => el.removeAttribute("compare-stiffness"));
  expect(await w.evaluate((el) => [el.panels.transmissibility?.plot.compare, el.panels.phase?.plot.compare])).toEqual([null, null]);
  const [topWithout, wantWithout] = await topOf(false);
  expect(topWithout).toBe(wantWithout);
  expect(topWithout).toBeLessThan(topWith); // the stiff feet's peak had raised it
  await frames(page, 3); // repainted without it
  expect(await comparePixels(page, "transmissibility")).toBe(0);
});
