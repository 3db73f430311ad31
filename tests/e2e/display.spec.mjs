// Issue 9: what a student sees must agree with the motion. The spin-up's
// measured trace against a reference envelope of the exact motion, and
// undamped resonance shown as growth in proportion to t.
import { test, expect, ready } from "./support.mjs";

const widget = (page, i = 0) => page.locator("washing-machine-sim").nth(i);

test("spin-up: the measured trace follows the envelope of the motion, and the ring is its latest point", async ({ page }) => {
  await page.goto("/index.html?preset=spinup");
  await ready(page);
  const w = widget(page);
  const out = await w.evaluate((el) => {
    el.pause();
    el.reset();
    const sim = el.sim;
    const p = sim.params();
    const wn = el.derived.naturalFrequency;
    const rEnd = 0.95;
    // The reference first: the same simulation, from t = 0, stepped on a
    // fine grid through its own API (Δt = 0.1 ms, about 180 steps per period
    // at r = 0.9), none of the widget's code involved. The envelope is drawn through the extrema of |Δy| of that motion (each
    // refined by a parabola through the three samples around it), and read
    // at the time the drum speed reaches r·ω_n (θ̇ = ω t / T_s).
    const ref = sim;
    const dt = 1e-4;
    const tEnd = (rEnd * wn * p.spinUpTime) / p.drumSpeed;
    const peaks = [];
    let y0 = ref.displacement;
    ref.step(dt);
    let y1 = ref.displacement;
    while (ref.time < tEnd) {
      ref.step(dt);
      const y2 = ref.displacement;
      if (Math.abs(y1) >= Math.abs(y0) && Math.abs(y1) > Math.abs(y2)) {
        const den = y0 - 2 * y1 + y2;
        const s = den !== 0 ? (0.5 * (y0 - y2)) / den : 0;
        peaks.push([ref.time - dt + s * dt, Math.abs(y1 - 0.25 * (y0 - y2) * s)]);
      }
      y0 = y1;
      y1 = y2;
    }
    el.reset(); // the same trajectory, bit for bit, now through the widget
    // The widget, driven frame by frame at 60 frames per second: its trace
    // and, in every frame, whether the ring is the trace's latest point.
    let ringOff = 0;
    let frames = 0;
    while (sim.drumSpeedNow / wn < rEnd) {
      el.frame(1 / 60);
      frames++;
      const t = el.panels.response.plot.trail;
      if (t.n === 0) continue;
      const rNow = sim.drumSpeedNow / wn;
      ringOff = Math.max(ringOff, Math.abs(t.x[t.n - 1] - el.measured()) / el.measured(), Math.abs(t.r[t.n - 1] - rNow));
    }
    const trail = el.panels.response.plot.trail;
    const tr = Array.from(trail.r.subarray(0, trail.n));
    const tx = Array.from(trail.x.subarray(0, trail.n));
    const envelopeAt = (t) => {
      const k = peaks.findIndex(([tp]) => tp >= t);
      const [ta, xa] = peaks[k - 1];
      const [tb, xb] = peaks[k];
      return xa + ((xb - xa) * (t - ta)) / (tb - ta);
    };
    const traceAt = (r) => {
      const k = tr.findIndex((v) => v >= r);
      return tx[k - 1] + ((tx[k] - tx[k - 1]) * (r - tr[k - 1])) / (tr[k] - tr[k - 1]);
    };
    const rows = [0.5, 0.7, 0.9].map((r) => ({
      r,
      trace: traceAt(r),
      reference: envelopeAt((r * wn * p.spinUpTime) / p.drumSpeed),
      steady: sim.steadyAmplitudeAt(r * wn),
    }));
    // Nowhere before r = 0.9 does the trace rise above the theory curve (the old
    // trace did from the start, and a reading near r = 0 spiked to millimetres).
    let above = 0;
    for (let k = 0; k < tr.length && tr[k] <= 0.9; k++) above = Math.max(above, tx[k] / sim.steadyAmplitudeAt(tr[k] * wn));
    return { rows, ringOff, frames, points: trail.n, above };
  });
  console.log(JSON.stringify(out.rows.map((o) => ({ r: o.r, trace_mm: +(o.trace * 1e3).toFixed(3), ref_mm: +(o.reference * 1e3).toFixed(3), X_mm: +(o.steady * 1e3).toFixed(3) }))));
  expect(out.points).toBeGreaterThan(20);
  for (const o of out.rows) {
    expect(Math.abs(o.trace - o.reference), `r = ${o.r}: trace ${o.trace * 1e3} mm, reference envelope ${o.reference * 1e3} mm, X ${o.steady * 1e3} mm`).toBeLessThan(0.02 * o.steady);
    // Before resonance the motion lags behind the theory curve, as textbook.html says.
    expect(o.trace).toBeLessThan(o.steady);
  }
  expect(out.ringOff).toBeLessThan(1e-9);
  expect(out.above).toBeLessThan(1);
});

test("undamped resonance: X reads as growth ∝ t at F0/(2 m_T ω_n), no envelope, the Δy axis follows the motion", async ({ page }) => {
  await page.goto("/index.html?preset=resonance&damping=0");
  await ready(page);
  const w = widget(page);
  // Drive it frame by frame (60 frames/s of wall time at the preset's ×0.25) to t = 1.5 s.
  const out = await w.evaluate((el) => {
    el.pause();
    el.reset();
    let lo = Infinity;
    let hi = -Infinity;
    while (el.sim.time < 1.5) el.frame(1 / 60);
    el.readouts(true);
    const t1 = el.sim.time;
    for (let k = el.samples.firstAfter(t1 - el.sampling.window); k < el.samples.length; k++) {
      const v = el.samples.data.dy[el.samples.at(k)];
      lo = Math.min(lo, v);
      hi = Math.max(hi, v);
    }
    const p = el.sim.params();
    const d = el.derived;
    const $ = (s) => el.shadowRoot.querySelector(s).textContent;
    return {
      steady: el.sim.steadyAmplitudeAt(el.sim.drumSpeedNow),
      x: $('[data-out="x"]'),
      summary: $('[data-out="summary"]'),
      rate: (p.clothesMass * p.eccentricity * d.naturalFrequency ** 2) / (2 * d.totalMass * d.naturalFrequency),
      envelope: el.overlays.envelope,
      envelopeShown: el.panels.chart.plot.envelopeShown,
      dyScale: el.panels.chart.plot.dyScale.value,
      motion: Math.max(hi, -lo),
      t: t1,
    };
  });
  expect(out.steady).toBe(Infinity);
  expect(out.x).toBe(`unbounded: grows ∝ t, ${(out.rate * 1000).toPrecision(3)} mm/s`);
  expect(out.rate * 1000).toBeGreaterThan(29);
  expect(out.rate * 1000).toBeLessThan(31);
  expect(out.summary).toContain("X = unbounded: grows ∝ t");
  // The envelope overlay is on, but there is no steady envelope to draw.
  expect(out.envelope).toBe(true);
  expect(out.envelopeShown).toBe(false);
  // Δy has grown about linearly to rate · t (some 45 mm): the axis spans it, without wasting half the chart.
  expect(out.motion).toBeGreaterThan(0.8 * out.rate * out.t);
  expect(out.motion).toBeLessThan(1.2 * out.rate * out.t);
  expect(out.dyScale).toBeGreaterThanOrEqual(out.motion);
  expect(out.dyScale).toBeLessThan(1.5 * out.motion);

  // A student setting damping to 0 at resonance: the live region says the same, no absurd number.
  await page.goto("/index.html?preset=resonance");
  await ready(page);
  const damping = widget(page).locator('input[id$="-damping-n"]');
  await damping.fill("0");
  await damping.press("Enter");
  const live = await widget(page).locator("[data-live]").textContent();
  expect(live).toMatch(/steady amplitude unbounded: grows ∝ t, [\d.]+ mm\/s\./);
  expect(live).not.toMatch(/\d{5,}|∞|Infinity|NaN/);
  await expect(widget(page).locator('[data-out="x"]')).toHaveText(/^unbounded: grows ∝ t, [\d.]+ mm\/s$/);
});
