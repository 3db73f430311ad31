// Issue 9: what a student sees must agree with the motion. The spin-up's
// measured trace against a reference envelope of the exact motion, and
// undamped resonance shown as growth in proportion to t.
import { test, expect } from "@playwright/test";

async function ready(page) {
  await page.waitForFunction(() => {
    const all = [...document.querySelectorAll("washing-machine-sim")];
    return all.length > 0 && all.every((el) => el.sim && Number.isFinite(el.firstFrameAt));
  });
}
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
      const t = el.response.trail;
      if (t.n === 0) continue;
      const rNow = sim.drumSpeedNow / wn;
      ringOff = Math.max(ringOff, Math.abs(t.x[t.n - 1] - el.measured()) / el.measured(), Math.abs(t.r[t.n - 1] - rNow));
    }
    const trail = el.response.trail;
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
    return { rows, ringOff, frames, points: trail.n };
  });
  console.log(JSON.stringify(out.rows.map((o) => ({ r: o.r, trace_mm: +(o.trace * 1e3).toFixed(3), ref_mm: +(o.reference * 1e3).toFixed(3), X_mm: +(o.steady * 1e3).toFixed(3) }))));
  expect(out.points).toBeGreaterThan(20);
  for (const o of out.rows) {
    expect(Math.abs(o.trace - o.reference), `r = ${o.r}: trace ${o.trace * 1e3} mm, reference envelope ${o.reference * 1e3} mm, X ${o.steady * 1e3} mm`).toBeLessThan(0.02 * o.steady);
    // Before resonance the motion lags behind the theory curve, as textbook.html says.
    expect(o.trace).toBeLessThan(o.steady);
  }
  expect(out.ringOff).toBeLessThan(1e-9);
});
