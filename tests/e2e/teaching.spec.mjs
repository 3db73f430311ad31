// Issue 11 (teaching) and issue 9 item 9 (CSV), as a student meets them:
// the new presets play and show what their notes promise, measured from the
// motion; the equation panel's numbers follow a change; the `window`
// attribute fixes the chart's span; the response table downloads.
import { test, expect, ready, frames } from "./support.mjs";

const widget = (page) => page.locator("washing-machine-sim").first();

/** Runs the widget's own loop body for `seconds` of simulated time, paused, in 60 frames/s steps. */
async function advance(page, seconds) {
  await widget(page).evaluate((el, s) => {
    el.pause();
    const frame = 1 / 60;
    for (let t = 0; t < s; t += frame) el.advance(frame);
    el.readouts(true);
    el.draw();
  }, seconds);
}

for (const preset of ["isolation", "free", "undamped", "overdamped"]) {
  test(`preset ${preset} loads and plays without errors`, async ({ page }) => {
    const errors = [];
    page.on("pageerror", (e) => errors.push(e.message));
    page.on("console", (m) => m.type() === "error" && errors.push(m.text()));
    await page.goto(`/index.html?preset=${preset}`);
    await ready(page);
    await widget(page).evaluate((el) => el.play());
    await page.waitForFunction(() => document.querySelector("washing-machine-sim").sim.time > 0.05);
    expect(await widget(page).evaluate((el) => el.preset)).toBe(preset);
    expect(errors).toEqual([]);
  });
}

test("free vibration: the decrement measured from the peaks agrees with 2πζ/√(1 − ζ²) to 1 %", async ({ page }) => {
  await page.goto("/index.html?preset=free");
  await ready(page);
  await advance(page, 1.2);
  const row = widget(page).locator('[data-readout="delta"]');
  await expect(row).toBeVisible();
  const text = await row.locator("dd").textContent();
  const [measured, theory] = [...text.matchAll(/(\d+\.\d+)/g)].map((m) => Number(m[1]));
  const zeta = await widget(page).evaluate((el) => el.derived.dampingRatio);
  const exact = (2 * Math.PI * zeta) / Math.sqrt(1 - zeta * zeta);
  expect(Math.abs(theory / exact - 1)).toBeLessThan(1e-3);
  expect(Math.abs(measured / exact - 1)).toBeLessThan(0.01);
  // A forced machine has no decrement to show.
  await page.goto("/index.html?preset=resonance");
  await ready(page);
  await expect(widget(page).locator('[data-readout="delta"]')).toBeHidden();
});

test("overdamped: let go, the housing creeps back without crossing equilibrium", async ({ page }) => {
  await page.goto("/index.html?preset=overdamped");
  await ready(page);
  const out = await widget(page).evaluate((el) => {
    el.pause();
    let least = Infinity;
    for (let i = 0; i < 240; i++) {
      el.advance(1 / 60);
      least = Math.min(least, el.sim.displacement);
    }
    return { least, zeta: el.derived.dampingRatio, last: el.sim.displacement };
  });
  expect(out.zeta).toBeGreaterThan(1.9);
  expect(out.least).toBeGreaterThan(0);
  expect(out.last).toBeLessThan(0.005 * 0.5);
});

test("undamped resonance grows in proportion to t, as the note says", async ({ page }) => {
  await page.goto("/index.html?preset=undamped");
  await ready(page);
  await advance(page, 2);
  await expect(widget(page).locator('[data-out="x"]')).toContainText("unbounded");
  const peak = await widget(page).evaluate((el) => {
    let m = 0;
    for (let i = 0; i < 60; i++) {
      el.advance(1 / 60);
      m = Math.max(m, Math.abs(el.sim.displacement));
    }
    return { m, t: el.sim.time };
  });
  // F0/(2 m_T ω_n) ≈ 29.8 mm/s for the default machine: about 90 mm by t = 3 s.
  expect(peak.m).toBeGreaterThan(0.0298 * peak.t * 0.9);
  expect(peak.m).toBeLessThan(0.0298 * peak.t * 1.1);
});

test("isolation: the floor-force readout is the transmissibility times F0, below 1 at r = 3", async ({ page }) => {
  await page.goto("/index.html?preset=isolation");
  await ready(page);
  const [f0, ft] = await Promise.all(["f0", "ft"].map((k) => widget(page).locator(`[data-out="${k}"]`).textContent()));
  const out = await widget(page).evaluate((el) => ({ r: el.derived.frequencyRatio, z: el.derived.dampingRatio }));
  const tr = Math.hypot(1, 2 * out.z * out.r) / Math.hypot(1 - out.r ** 2, 2 * out.z * out.r);
  expect(out.r).toBeCloseTo(3, 9);
  expect(Math.abs(parseFloat(ft) / parseFloat(f0) / tr - 1)).toBeLessThan(0.01);
  expect(tr).toBeLessThan(0.2);
});

test("steady motion: the phase lag measured from the motion matches theory", async ({ page }) => {
  await page.goto("/index.html?preset=below");
  await ready(page);
  await advance(page, 0.5);
  const [theory, measured] = await Promise.all(["phase", "phasem"].map((k) => widget(page).locator(`[data-out="${k}"]`).textContent()));
  expect(measured).toBe(theory);
});

test("the equation panel typesets the model in MathML, and its numbers follow a change", async ({ page }) => {
  await page.goto("/index.html?preset=resonance&panels=equation%20controls");
  await ready(page);
  const panel = widget(page).locator('[data-panel="equation"]');
  await expect(panel).toBeVisible();
  expect(await panel.locator("math").count()).toBeGreaterThanOrEqual(4);
  const toggle = panel.getByRole("button", { name: "Show the numbers" });
  await toggle.click();
  await expect(toggle).toHaveAttribute("aria-pressed", "true");
  const first = panel.locator("math").first();
  await expect(first).toContainText("800");
  await expect(first).toContainText("100000");
  const box = widget(page).locator('input[id$="-damping-n"]');
  await box.fill("200");
  await box.press("Enter");
  await expect(first).toContainText("200");
  await expect(first).not.toContainText("800");
  // y_eq with its numbers: y0 − m_T g / k.
  const d = await widget(page).evaluate((el) => el.derived);
  await expect(panel.locator(".eq-line").nth(1)).toContainText(String(Number(d.equilibrium.toPrecision(4))));
  // Every line fits the panel, at a desktop's width and at a phone's: long ones wrap between their segments.
  for (const width of [1280, 390]) {
    await page.setViewportSize({ width, height: 900 });
    await frames(page, 3);
    const over = await panel.evaluate((p) => {
      const body = p.querySelector(".eq-body");
      const box = body.getBoundingClientRect();
      return [...body.querySelectorAll("math")].map((m) => m.getBoundingClientRect()).filter((r) => r.right > box.right + 0.5 || r.left < box.left - 0.5).length + (body.scrollWidth > body.clientWidth + 1 ? 100 : 0);
    });
    expect(over, `${width} px`).toBe(0);
  }
  await page.screenshot({ path: "test-results/equation-panel.png", fullPage: true });
});

test("window fixes the chart's span; a bad value is refused by name with its range", async ({ page }) => {
  await page.goto("/index.html?preset=resonance&window=2");
  await ready(page);
  expect(await widget(page).evaluate((el) => el.sampling.window)).toBe(2);
  await widget(page).evaluate((el) => el.setAttribute("time-scale", "0.1"));
  expect(await widget(page).evaluate((el) => el.sampling.window)).toBe(2);
  await widget(page).evaluate((el) => el.setAttribute("window", "600"));
  await expect(widget(page).locator("[data-problems]")).toContainText("window");
  await expect(widget(page).locator("[data-problems]")).toContainText("60 s");
  expect(await widget(page).evaluate((el) => el.sampling.window)).toBe(2);
  await widget(page).evaluate((el) => el.removeAttribute("window"));
  expect(await widget(page).evaluate((el) => el.sampling.window)).toBeCloseTo(0.5, 12);
});

test("the response table downloads, with X at r = 1 as the simulation computes it", async ({ page }) => {
  await page.goto("/index.html?preset=resonance");
  await ready(page);
  const [download] = await Promise.all([page.waitForEvent("download"), widget(page).locator('[data-act="csv-response"]').click()]);
  const text = await (await download.createReadStream()).toArray().then((c) => Buffer.concat(c).toString());
  expect(text).toMatch(/^# stiffness,100000,N\/m$/m);
  const rows = text.trim().split("\n").filter((l) => !l.startsWith("#"));
  expect(rows[0]).toBe("r,omega_rad_s,amplitude_m,phase_deg,floor_force_amplitude_N,transmissibility");
  const one = rows.find((l) => l.startsWith("1,")).split(",").map(Number);
  const x = await widget(page).evaluate((el) => el.sim.steadyAmplitudeAt(el.derived.naturalFrequency));
  expect(one[2]).toBe(x);
  expect(one[3]).toBeCloseTo(90, 9);
});

test("hop: the feet leave the floor, the floor force is never negative, and the flight is reported", async ({ page }) => {
  await page.goto("/index.html?preset=hop");
  await ready(page);
  const out = await widget(page).evaluate((el) => {
    el.pause();
    let airborne = 0;
    let least = Infinity;
    let highest = 0;
    for (let i = 0; i < 60; i++) {
      el.advance(1 / 60);
      if (!el.sim.inContact) airborne++;
      highest = Math.max(highest, el.sim.clearance);
      const s = el.samples;
      for (let k = 0; k < s.length; k++) least = Math.min(least, s.data.floor[s.at(k)]);
    }
    el.readouts(true);
    el.draw();
    // The glued-down model, stepped alongside: its floor force swings below zero where the real feet lift off.
    const s = el.samples;
    let glued = Infinity;
    let gluedSamples = 0;
    for (let k = 0; k < s.length; k++) {
      const v = s.data.glued[s.at(k)];
      if (Number.isFinite(v)) {
        gluedSamples++;
        glued = Math.min(glued, v);
      }
    }
    return {
      airborne, least, highest, glued, gluedSamples, samples: s.length, gluedShown: el.panels.chart.plot.gluedShown,
      hops: el.sim.hopCount, contact: el.sim.params().floorContact, box: el.root.querySelector('[data-act="contact"]').checked,
    };
  });
  expect(out.gluedSamples).toBe(out.samples);
  expect(out.glued).toBeLessThan(-1000);
  expect(out.gluedShown).toBe(true);
  expect(out.contact).toBe("unilateral");
  expect(out.box).toBe(true);
  expect(out.hops).toBeGreaterThan(10);
  expect(out.airborne).toBeGreaterThan(0);
  expect(out.highest).toBeGreaterThan(0.001);
  expect(out.least).toBeGreaterThanOrEqual(0);
  await expect(widget(page).locator('[data-readout="flight"]')).toBeVisible();
  await expect(widget(page).locator('[data-out="flight"]')).toContainText("hops");
  // Holding the feet down again is the notebook's model: no flight, the readout goes.
  await widget(page).locator('[data-act="contact"]').uncheck();
  expect(await widget(page).evaluate((el) => el.sim.params().floorContact)).toBe("fixed");
  await expect(widget(page).locator('[data-readout="flight"]')).toBeHidden();
});

test("floor-contact is an attribute: a word, checked by name", async ({ page }) => {
  await page.goto("/index.html?preset=resonance&floorContact=unilateral");
  await ready(page);
  expect(await widget(page).evaluate((el) => el.sim.params().floorContact)).toBe("unilateral");
  await widget(page).evaluate((el) => el.setAttribute("floor-contact", "glued"));
  await expect(widget(page).locator("[data-problems]")).toContainText('Floor contact: "glued" must be fixed or unilateral');
  expect(await widget(page).evaluate((el) => el.sim.params().floorContact)).toBe("unilateral");
});

test("hop: the feet are seen to leave the floor in the scene's pixels", async ({ page }) => {
  await page.goto("/index.html?preset=hop");
  await ready(page);
  /** Ink (pixels unlike the background) in the gap between the floor and the feet's lowest point, per foot. */
  const inkInGap = (el) => {
    const s = el.panels.scene.surface;
    const { floorY, footY, xs, half } = s.feet;
    const ctx = s.canvas.getContext("2d");
    const k = s.scale;
    const bg = ctx.getImageData(2, Math.round((floorY - 30) * k), 1, 1).data; // beside the machine, above the floor
    return xs.map((x) => {
      const x0 = Math.round((x - half - 2) * k);
      const y0 = Math.round((footY + 2) * k);
      const y1 = Math.round((floorY - 2) * k);
      if (y1 <= y0) return { gap: 0, ink: 0 };
      const d = ctx.getImageData(x0, y0, Math.round((2 * half + 4) * k), y1 - y0).data;
      let ink = 0;
      for (let i = 0; i < d.length; i += 4) if (Math.abs(d[i] - bg[0]) + Math.abs(d[i + 1] - bg[1]) + Math.abs(d[i + 2] - bg[2]) > 60) ink++;
      return { gap: (y1 - y0) / k, ink };
    });
  };
  // Step to the highest point of a flight in the first second, and draw it.
  const flying = await widget(page).evaluate((el, probe) => {
    el.pause();
    const f = new Function(`return (${probe})`)();
    let best = { clearance: 0, t: 0 };
    for (let i = 0; i < 240 && el.sim.time < 1; i++) {
      el.advance(1 / 240);
      if (el.sim.clearance > best.clearance) best = { clearance: el.sim.clearance, t: el.sim.time };
    }
    el.reset();
    el.pause();
    while (el.sim.time < best.t - 1e-9) el.advance(Math.min(1 / 240, best.t - el.sim.time));
    el.draw();
    return { clearance: el.sim.clearance, inContact: el.sim.inContact, feet: f(el) };
  }, inkInGap.toString());
  expect(flying.inContact).toBe(false);
  expect(flying.clearance).toBeGreaterThan(0.002);
  for (const foot of flying.feet) {
    expect(foot.gap).toBeGreaterThan(4); // several CSS px of floor showing under each foot
    expect(foot.ink).toBe(0);
  }
  await widget(page).locator(".scene canvas").screenshot({ path: "test-results/hop-flight.png" });
  // The same moment with the feet held down: the feet reach the floor.
  const held = await widget(page).evaluate((el, probe) => {
    const f = new Function(`return (${probe})`)();
    el.sim.setParams({ floorContact: "fixed" });
    el.paramsChanged();
    el.draw();
    return { feet: el.panels.scene.surface.feet, gaps: f(el) };
  }, inkInGap.toString());
  expect(held.feet.footY).toBe(held.feet.floorY);
});

test("run-down: the drum stops over the run-down time and passes back through resonance; Reset replays it", async ({ page }) => {
  await page.goto("/index.html?preset=rundown");
  await ready(page);
  const out = await widget(page).evaluate((el) => {
    el.pause();
    el.reset(); // the page may have played a few frames already
    const p = el.sim.params();
    const wn = el.derived.naturalFrequency;
    const w0 = el.sim.drumSpeedNow;
    let peak = { x: 0, t: 0, w: 0 };
    let speedAt3 = NaN;
    while (el.sim.time < 10.5) {
      el.advance(1 / 60);
      if (Math.abs(el.sim.time - 3) < 1 / 120) speedAt3 = el.sim.drumSpeedNow;
      if (el.sim.time > 1 && Math.abs(el.sim.displacement) > peak.x) peak = { x: Math.abs(el.sim.displacement), t: el.sim.time, w: el.sim.drumSpeedNow };
    }
    const end = el.sim.drumSpeedNow;
    el.reset();
    return { w0, wn, runDownTime: p.runDownTime, speedAt3, peak, end, again: el.sim.drumSpeedNow, target: el.sim.params().drumSpeed };
  });
  expect(out.w0).toBeCloseTo((1000 * 2 * Math.PI) / 60, 9);
  // Linear: θ̇ = ω0 (1 − t / T_r).
  expect(out.speedAt3).toBeCloseTo(out.w0 * (1 - 3 / out.runDownTime), 1);
  expect(out.end).toBe(0);
  // The largest shaking on the way down is near resonance (it lags a little behind r = 1).
  expect(out.peak.w / out.wn).toBeGreaterThan(0.8);
  expect(out.peak.w / out.wn).toBeLessThan(1.05);
  expect(out.again).toBeCloseTo(out.w0, 9);
  expect(out.target).toBe(0);
});

test("Stop the drum: from a steady spin the motor runs it down over runDownTime", async ({ page }) => {
  await page.goto("/index.html?preset=spin");
  await ready(page);
  await widget(page).getByRole("button", { name: "Stop the drum" }).click();
  const out = await widget(page).evaluate((el) => {
    el.pause();
    const w0 = el.sim.drumSpeedNow;
    const t0 = el.sim.time;
    const T = el.sim.params().runDownTime;
    while (el.sim.time < t0 + T / 2) el.advance(Math.min(1 / 60, t0 + T / 2 - el.sim.time));
    return { ratio: el.sim.drumSpeedNow / w0, target: el.sim.params().drumSpeed };
  });
  expect(out.target).toBe(0);
  expect(out.ratio).toBeCloseTo(0.5, 2);
});

test("initial conditions: Δy(0) and Δẏ(0) are in the controls, and a change starts the run from them", async ({ page }) => {
  await page.goto("/index.html?preset=free");
  await ready(page);
  const box = widget(page).locator('input[id$="-initialDisplacement-n"]');
  await expect(box).toBeVisible();
  await expect(widget(page).locator('input[id$="-initialVelocity-n"]')).toBeVisible();
  await widget(page).evaluate((el) => el.pause());
  await box.fill("0.02");
  await box.press("Enter");
  const out = await widget(page).evaluate((el) => ({ t: el.sim.time, dy: el.sim.displacement, v: el.sim.velocity }));
  expect(out.t).toBe(0);
  expect(out.dy).toBe(0.02);
  expect(out.v).toBe(0);
});

test("energy panel: the motor's work, the dashpot's loss and the stored energy balance, and over a steady cycle input equals dissipation", async ({ page }) => {
  await page.goto("/index.html?preset=below&panels=scene%20energy%20controls");
  await ready(page);
  const before = await widget(page).evaluate((el) => {
    const c = el.panels.energy.surface.canvas;
    return c.toDataURL();
  });
  const out = await widget(page).evaluate((el) => {
    el.pause();
    el.reset();
    el.pause();
    for (let i = 0; i < 300; i++) {
      el.advance(1 / 60);
      el.draw();
    }
    el.readouts(true);
    const p = el.sim.params();
    const w = el.sim.drumSpeedNow;
    const x = el.sim.steadyAmplitudeAt(w);
    return { last: el.panels.energy?.plot.last, theory: 0.5 * p.damping * w * w * x * x, words: el.shadowRoot.querySelector('[data-describe="energy"]').textContent };
  });
  expect(Math.abs(out.last.residual)).toBeLessThan(1e-9 * Math.max(out.last.W, out.last.D));
  expect(out.last.W).toBeGreaterThan(0);
  expect(out.last.span).toBeGreaterThan(3);
  // At steady state (the preset starts on it) the mean powers over whole cycles are both ½ c ω² X².
  expect(Math.abs(out.last.pIn / out.theory - 1)).toBeLessThan(1e-4);
  expect(Math.abs(out.last.pOut / out.theory - 1)).toBeLessThan(1e-4);
  expect(out.words).toContain("the dashpot dissipated");
  const after = await widget(page).evaluate((el) => el.panels.energy.surface.canvas.toDataURL());
  expect(after).not.toBe(before);
  await widget(page).locator(".energy").screenshot({ path: "test-results/energy-panel.png" });
});

test("transmissibility and phase panels: theory at known points, measured from the motion within 1 %, pixels drawn", async ({ page }) => {
  await page.goto("/index.html?preset=isolation&panels=transmissibility%20phase%20controls");
  await ready(page);
  const out = await widget(page).evaluate((el) => {
    el.pause();
    el.reset();
    el.pause();
    for (let i = 0; i < 30; i++) el.advance(1 / 60);
    el.draw();
    const tr = el.panels.transmissibility?.plot;
    const ph = el.panels.phase?.plot;
    // The curves: every ζ passes TR = 1 at r = √2; φ = 90° at r = 1.
    const near = (plot, r) => {
      let best = 0;
      for (let i = 0; i < plot.r.length; i++) if (Math.abs(plot.r[i] - r) < Math.abs(plot.r[best] - r)) best = i;
      return { r: plot.r[best], a: plot.a[best] };
    };
    return {
      z: el.derived.dampingRatio,
      rNow: tr.now.r,
      trNow: tr.now,
      phNow: ph.now,
      atRoot2: near(tr, Math.SQRT2),
      atOne: near(ph, 1),
      drawn: [el.panels.transmissibility.surface, el.panels.phase.surface].every((surf) => {
        const d = surf.canvas.getContext("2d").getImageData(0, 0, surf.canvas.width, surf.canvas.height).data;
        let ink = 0;
        for (let i = 3; i < d.length; i += 4) if (d[i] > 0) ink++;
        return ink > 0.02 * surf.canvas.width * surf.canvas.height;
      }),
    };
  });
  const { z, rNow: r } = out;
  const trTheory = Math.hypot(1, 2 * z * r) / Math.hypot(1 - r * r, 2 * z * r);
  const phTheory = (Math.atan2(2 * z * r, 1 - r * r) * 180) / Math.PI;
  expect(r).toBeCloseTo(3, 9);
  expect(Math.abs(out.trNow.theory / trTheory - 1)).toBeLessThan(1e-12);
  expect(Math.abs(out.phNow.theory - phTheory)).toBeLessThan(1e-9);
  expect(Math.abs(out.trNow.measured / trTheory - 1)).toBeLessThan(0.01);
  expect(Math.abs(out.phNow.measured / phTheory - 1)).toBeLessThan(0.01);
  const z2 = (rr) => Math.hypot(1, 2 * z * rr) / Math.hypot(1 - rr * rr, 2 * z * rr);
  expect(Math.abs(out.atRoot2.a - z2(out.atRoot2.r))).toBeLessThan(1e-12);
  expect(Math.abs(out.atRoot2.a - 1)).toBeLessThan(0.01);
  expect(Math.abs(out.atOne.a - 90)).toBeLessThan(0.5);
  expect(out.drawn).toBe(true);
});

test("the energy panel's words fit a phone's column, and a drum at rest is said as such", async ({ page }) => {
  await page.setViewportSize({ width: 390, height: 900 });
  await page.goto("/index.html?preset=free&panels=energy+controls");
  await ready(page);
  // The energy panel's module has come and its canvas has its phone-width box.
  await expect.poll(() => widget(page).evaluate((el) => !!el.panels.energy?.plot && el.panels.energy.surface.canvas.width > 0), { message: "the energy panel made and sized" }).toBe(true);
  await frames(page, 3);
  // From t = 0, paused, by the widget's own steps: the same numbers (and so
  // the same widths of words) on any machine. Played in real time first,
  // the balance's residual at the moment read was sometimes 0 J, short
  // enough for one line, and sometimes 10⁻¹⁶ J, which is not.
  await widget(page).evaluate((el) => {
    el.pause();
    el.reset();
  });
  await advance(page, 1.2);
  const narrow = await widget(page).evaluate((el) => ({ lines: el.panels.energy?.plot.lines.map((l) => l[0]), words: el.panels.energy?.plot.describe() }));
  // Cut in two where they did not fit: T and U, and the balance unless its residual is a short 0 J.
  expect(narrow.lines.filter((l) => /^\s/.test(l)).length, narrow.lines.join(" | ")).toBeGreaterThanOrEqual(/= 0 J/.test(narrow.lines[0]) ? 1 : 2);
  expect(narrow.lines.some((l) => /^\s\(T includes/.test(l)), narrow.lines.join(" | ")).toBe(true);
  expect(narrow.lines).toContain("the drum stands still: the motor puts in nothing");
  expect(narrow.words).not.toMatch(/—|NaN/);
  expect(narrow.words).not.toContain("whole drum periods");
  await page.setViewportSize({ width: 1280, height: 900 });
  await frames(page, 4);
  const wide = await widget(page).evaluate((el) => {
    el.singleStep();
    return el.panels.energy?.plot.lines.map((l) => l[0]);
  });
  expect(wide.length).toBe(3); // balance, the drum at rest, T and U: one line each
});

test("with every panel, the wide layout stacks them in reading order: figures, response and buttons, equation and energy, transmissibility and phase, controls", async ({ page }) => {
  await page.setViewportSize({ width: 1280, height: 900 });
  await page.goto("/index.html?preset=spinup&panels=scene+chart+response+controls+equation+energy+transmissibility+phase");
  await ready(page);
  const box = (sel) => widget(page).locator(sel).first().evaluate((e) => { const r = e.getBoundingClientRect(); return { top: r.top, left: r.left, bottom: r.bottom }; });
  const [scene, response, equation, energy, tr, phase, controls] = await Promise.all(
    ['[data-panel="scene"]', '[data-panel="response"]', '[data-panel="equation"]', '[data-panel="energy"]', '[data-panel="transmissibility"]', '[data-panel="phase"]', ".controls"].map(box),
  );
  expect(scene.bottom).toBeLessThanOrEqual(response.top);
  expect(response.bottom).toBeLessThanOrEqual(equation.top);
  expect(energy.top).toBe(equation.top); // side by side
  expect(Math.max(equation.bottom, energy.bottom)).toBeLessThanOrEqual(tr.top);
  expect(phase.top).toBe(tr.top);
  expect(phase.left).toBeGreaterThan(tr.left);
  expect(Math.max(tr.bottom, phase.bottom)).toBeLessThanOrEqual(controls.top);
});
