// Issues 10 and 11 in every engine: frame pacing in an engine that draws
// only a few frames per second, and a second design compared in the same
// axes (compare-* attributes, "Pin this run").
import assert from "node:assert/strict";
import { test, sleep } from "./harness.mjs";

/**
 * Simulated seconds per second of the time scale between two frames `ms`
 * apart (the frames' own timestamps, so timer jitter does not count), and
 * the pace note.
 */
function pace(page, ms) {
  return page.evalAsync(async (ms) => {
    const el = document.querySelector("washing-machine-sim");
    const t0 = el.sim.time;
    const w0 = window.__frameAt;
    await new Promise((r) => setTimeout(r, ms));
    const note = el.shadowRoot.querySelector('.transport [data-out="pace"]');
    return { ratio: (el.sim.time - t0) / (((window.__frameAt - w0) / 1000) * el.timeScale), shown: !note.hidden, text: note.textContent };
  }, ms);
}

test("at 3 frames/s simulated time keeps up with real time; at 1 frame/s the widget says how far behind it is", async (page) => {
  await page.goto("/__engines/slow.html?interval=300");
  await page.ready();
  // Real frames from a timer here (WebDriver has no clock to drive): what is
  // asserted holds at any speed, measured between frames by their own
  // timestamps; a loaded machine only delays the timer's frames.
  await sleep(1000); // past the start (its first frame is a nominal 1/60 s)
  const frames = await page.eval(() => typeof window.__frameAt);
  assert.equal(frames, "number", "the page's frames come from the slow timer");
  let m = await pace(page, 3000);
  assert.ok(Math.abs(m.ratio - 1) < 1e-6, `ratio ${m.ratio} at 3 frames/s`);
  assert.equal(m.shown, false, "no note while it keeps up");
  await page.goto("/__engines/slow.html?interval=1000");
  await page.ready();
  await sleep(2500);
  m = await pace(page, 3000);
  assert.ok(m.ratio > 0.4 && m.ratio < 0.6, `ratio ${m.ratio} at 1 frame/s`);
  assert.equal(m.shown, true, "the note is up");
  // The rate it names is the one it measured: a timer at 1 s intervals on a loaded machine draws 0.9 frames/s.
  const said = /^Slower than real time: (\d+) % \(this browser draws (\d\.\d) frames\/s\)$/.exec(m.text);
  assert.ok(said, `the note says ${JSON.stringify(m.text)}`);
  assert.ok(Number(said[2]) >= 0.8 && Number(said[2]) <= 1.1, `drawn rate ${said[2]} frames/s`);
  assert.ok(Number(said[1]) >= 35 && Number(said[1]) <= 65, `${said[1]} % of real time`);
});

test("compare-damping: the comparison is an independent machine with c = 1600 in its own colour; Pin and Remove", async (page) => {
  await page.goto("/index.html?preset=resonance&compare-damping=1600&timeScale=1");
  await page.ready();
  await page.until(() => document.querySelector("washing-machine-sim").sim.time > 0.6, { what: "0.6 s of the run" });
  const out = await page.widget((el) => {
    el.pause();
    // The same machine, rebuilt: a copy of the run with c = 1600, back at t = 0.
    const ref = el.sim.copy();
    ref.setParams({ damping: 1600 });
    ref.reset();
    const s = el.samples;
    let worst = 0;
    let n = 0;
    for (let k = 1; k < s.length; k++) {
      const i = s.at(k);
      const t = s.data.t[i];
      if (t > ref.time) ref.step(t - ref.time);
      worst = Math.max(worst, Math.abs(s.data.cmpDy[i] - ref.displacement));
      n++;
    }
    ref.free();
    // Pixels of the comparison's colour in the chart.
    const cv = el.shadowRoot.querySelector('[data-panel="chart"] canvas');
    const probe = document.createElement("canvas").getContext("2d");
    probe.fillStyle = el.colors.compare;
    probe.fillRect(0, 0, 1, 1);
    const [r0, g0, b0] = probe.getImageData(0, 0, 1, 1).data;
    const px = cv.getContext("2d").getImageData(0, 0, cv.width, cv.height).data;
    let colored = 0;
    for (let i = 0; i < px.length; i += 4) if (Math.abs(px[i] - r0) + Math.abs(px[i + 1] - g0) + Math.abs(px[i + 2] - b0) < 40) colored++;
    return { worst, n, colored, label: el.compareLabel, curve: !!el.panels.response.plot.compare };
  });
  assert.ok(out.n > 30, `${out.n} samples`);
  assert.ok(out.worst < 1e-12, `comparison Δy off by ${out.worst} m`);
  assert.ok(out.colored > 100, `${out.colored} pixels in the comparison colour`);
  assert.equal(out.label, "compare: c = 1600 N·s/m");
  assert.ok(out.curve, "its X(r) on the response plot");
  const pin = await page.part('[data-act="pin"]');
  await page.driver.executeScript("arguments[0].scrollIntoView({ block: 'center' })", pin);
  await pin.click(); // Remove the comparison
  assert.equal(await page.widget((el) => el.comparison.sim), null);
  await pin.click(); // Pin this run
  const pinned = await page.widget((el) => ({ t: el.comparison.sim.time, tMain: el.sim.time, label: el.compareLabel, text: el.shadowRoot.querySelector('[data-act="pin"]').textContent }));
  assert.equal(pinned.t, pinned.tMain);
  assert.equal(pinned.label, "pinned: the same design");
  assert.equal(pinned.text, "Remove the comparison");
});

test("dragging the housing with the mouse sets Δy(0) by the pointer's travel and starts the run from there", async (page) => {
  await page.goto("/index.html?preset=free&timeScale=1");
  await page.ready();
  await page.until(() => document.querySelector("washing-machine-sim").panels.scene.housing(), { what: "the housing drawn" });
  const canvas = await page.part(".scene canvas");
  await page.driver.executeScript("arguments[0].scrollIntoView({ block: 'center' })", canvas);
  await page.frames(3);
  const g = await page.widget((el) => {
    el.pause(); // the housing stays where it is read
    el.draw();
    const r = el.shadowRoot.querySelector(".scene canvas").getBoundingClientRect();
    const b = el.panels.scene.housing();
    return { cx: r.width / 2, cy: r.height / 2, x: b.left + b.width / 2, y: b.top + b.height * 0.35, perPx: 1 / (b.pxPerM * b.magnification), limit: b.limit / (b.pxPerM * b.magnification), shown: (b.eqY - (b.top + b.height)) / (b.pxPerM * b.magnification) };
  });
  const lift = 20; // CSS px up
  // Offsets from the canvas's centre (WebDriver's origin for an element), in whole CSS px.
  const dx = Math.round(g.x - g.cx);
  const dy = Math.round(g.y - g.cy);
  await page.actions().move({ origin: canvas, x: dx, y: dy }).press().move({ origin: canvas, x: dx, y: dy - 10 }).move({ origin: canvas, x: dx, y: dy - lift }).release().perform();
  await page.frames(3);
  const after = await page.widget((el) => ({ y0: el.params().initialDisplacement, v0: el.params().initialVelocity, playing: el.playing }));
  // Grabbed where it was drawn (Δy then, rounded to whole px by the driver), lifted by 20 px.
  const want = Math.min(g.shown + lift * g.perPx, g.limit);
  assert.ok(Math.abs(after.y0 - want) <= 1.01 * g.perPx, `Δy(0) ${after.y0} m, expected ${want} ± one pixel (${g.perPx} m)`);
  assert.equal(after.v0, 0, "released at rest");
  assert.equal(after.playing, true, "the run plays from there");
  await page.until(() => { const el = document.querySelector("washing-machine-sim"); return el.sim.time > 0.2; }, { what: "the run to go on" });
});

/** The response plot's crosshair as drawn: shown, and its label's lines as seen. */
const crosshair = (page) =>
  page.widget((el) => {
    const box = el.shadowRoot.querySelector(".response .cursor-wrap > div[aria-hidden]");
    const label = box.children[3].cloneNode(true);
    for (const e of label.querySelectorAll(".sr")) e.remove();
    return { shown: !box.hidden, lines: [...label.children].map((d) => d.textContent) };
  });

test("the read-off cursor: hover, arrow keys and Enter on the response plot, against the simulation's numbers", async (page) => {
  await page.goto("/index.html?preset=above");
  await page.ready();
  await page.widget((el) => el.pause());
  const canvas = await page.part(".response canvas");
  await page.driver.executeScript("arguments[0].scrollIntoView({ block: 'center' })", canvas);
  // Hover at 40 % of the canvas's width from its left edge (WebDriver's origin is the element's centre).
  const { width } = await canvas.getRect();
  await page.actions().move({ origin: canvas, x: Math.round(-0.1 * width), y: 0 }).perform();
  await page.until(() => document.querySelector("washing-machine-sim").shadowRoot.querySelector(".response .cursor-wrap > div[aria-hidden]")?.hidden === false, { what: "the crosshair on hover (its module comes with the first pointer)" });
  /** r, X (mm) and φ (°) read from the label; the simulation's X and φ at r ω_n. */
  const check = async () => {
    const { lines } = await crosshair(page);
    const text = lines.join(" ");
    const r = Number(/r = ([\d.]+)/.exec(text)?.[1]);
    const x = Number(/X = ([\d.]+) mm/.exec(text)?.[1]);
    const phi = Number(/φ = ([\d.]+)°/.exec(text)?.[1]);
    const want = await page.widget((el, r) => ({ x: el.sim.steadyAmplitudeAt(r * el.derived.naturalFrequency) * 1000, phi: (el.sim.phaseAt(r * el.derived.naturalFrequency) * 180) / Math.PI }), 0, r);
    assert.ok(r > 0, `r read from "${text}"`);
    assert.ok(Math.abs(x - want.x) <= 0.006 * want.x + 1e-3, `X ${x} mm at r = ${r}, simulation ${want.x}`);
    assert.ok(Math.abs(phi - want.phi) <= 0.6, `φ ${phi}° at r = ${r}, simulation ${want.phi}`);
    return r;
  };
  const r0 = await check();
  // Keys on the focused plot: Right moves it to a larger r, said in the live region.
  await page.driver.executeScript("arguments[0].focus()", canvas);
  await page.actions().sendKeys("\uE014").perform(); // ArrowRight
  await page.frames(2);
  const r1 = await check();
  assert.ok(r1 > r0, `ArrowRight moved r from ${r0} to ${r1}`);
  const said = await page.widget((el) => el.shadowRoot.querySelector("[aria-live]").textContent);
  assert.match(said, /r = [\d.]+/, "the move is said");
  // Enter sets the drum speed there.
  await page.actions().sendKeys("\uE007").perform();
  await page.until((r1) => { const el = document.querySelector("washing-machine-sim"); return Math.abs(el.params().drumSpeed - r1 * el.derived.naturalFrequency) < 1e-6 * el.derived.naturalFrequency + 1e-9; }, { args: [r1], what: "the drum speed set to r ω_n" });
});
