// The widget as a student and a textbook author use it, in headless Chromium
// against the built dist/ pages.
import { test, expect, ready, advance, frames } from "./support.mjs";
import { PRESETS } from "../../www/src/presets.js";

const widget = (page, i = 0) => page.locator("washing-machine-sim").nth(i);
const pixels = (w, panel) => w.locator(`.${panel} canvas`).evaluate((c) => c.toDataURL());
const readout = (w, key) => w.locator(`[data-out="${key}"]`).textContent();
const simTime = (w) => w.evaluate((el) => el.sim.time);

test("the scene's pixels change from frame to frame", async ({ page }) => {
  await page.goto("/index.html?preset=resonance");
  await ready(page);
  const a = await pixels(widget(page), "scene");
  await advance(page, 150);
  const b = await pixels(widget(page), "scene");
  expect(a).not.toBe(b);
});

test("moving the drum-speed slider changes the readouts and the chart", async ({ page }) => {
  await page.goto("/index.html?preset=below");
  await ready(page);
  const w = widget(page);
  await w.locator('[data-act="play"]:visible').click(); // pause
  await expect(w.locator('[data-act="play"]:visible')).toHaveText("Play");
  const before = { r: await readout(w, "r"), x: await readout(w, "x"), chart: await pixels(w, "chart") };
  const slider = w.locator('.field[data-key="drumSpeed"] input[type="range"]');
  await slider.focus();
  for (let i = 0; i < 60; i++) await page.keyboard.press("ArrowRight");
  await expect.poll(() => readout(w, "r")).not.toBe(before.r);
  expect(await readout(w, "x")).not.toBe(before.x);
  await w.locator('[data-act="step"]').click();
  expect(await pixels(w, "chart")).not.toBe(before.chart);
  const last = await w.evaluate((el) => {
    const s = el.samples;
    return s.data.speed[s.at(s.length - 1)];
  });
  expect(last).toBeCloseTo(await w.evaluate((el) => el.sim.params().drumSpeed), 9);
});

test("reset restores the initial picture", async ({ page }) => {
  await page.goto("/textbook.html");
  await ready(page);
  const w = widget(page, 2); // the beats figure: no autoplay
  await w.scrollIntoViewIfNeeded();
  await frames(page, 4); // its canvases sized and painted where it now is
  const initial = [await pixels(w, "scene"), await pixels(w, "chart")];
  await w.locator('[data-act="play"]:visible').click();
  await expect.poll(() => simTime(w)).toBeGreaterThan(0.3);
  await w.locator('[data-act="play"]:visible').click();
  expect(await pixels(w, "scene")).not.toBe(initial[0]);
  await w.locator('[data-act="reset"]:visible').click();
  expect(await simTime(w)).toBe(0);
  expect([await pixels(w, "scene"), await pixels(w, "chart")]).toEqual(initial);
});

test("each preset loads", async ({ page }) => {
  await page.goto("/index.html");
  await ready(page);
  const w = widget(page);
  // Paused, so t stays at the preset's start however slowly a loaded machine runs the test.
  await w.locator('[data-act="play"]:visible').click();
  await expect(w.locator('[data-act="play"]:visible')).toHaveText("Play");
  for (const [name, preset] of Object.entries(PRESETS)) {
    await w.locator('[data-act="preset"]').selectOption(name);
    // Subscripts are markup (m<sub>c</sub>), so the text reads "mc".
    await expect(w.locator("[data-note]")).toHaveText(preset.note.replace(/_/g, ""));
    expect(await w.locator("[data-note] sub").count()).toBe((preset.note.match(/_/g) ?? []).length);
    const p = await w.evaluate((el) => ({ params: el.sim.params(), d: el.sim.derived(), t: el.sim.time }));
    expect(p.t).toBeLessThan(0.2);
    // A run-down preset has stopped the drum: its target speed is 0 from the start.
    for (const [k, v] of Object.entries(preset.params)) expect(p.params[k]).toBe(preset.stop && k === "drumSpeed" ? 0 : v);
    if (preset.ratio !== undefined) expect(p.d.frequencyRatio).toBeCloseTo(preset.ratio, 12);
    expect(await w.locator('[data-act="timescale"]').inputValue()).toBe(String(preset.view.timeScale));
  }
});

test("two widgets on one page do not affect each other", async ({ page }) => {
  await page.goto("/textbook.html");
  await ready(page);
  const [a, c] = [widget(page, 0), widget(page, 2)];
  const aParams = await a.evaluate((el) => JSON.stringify(el.sim.params()));
  await c.scrollIntoViewIfNeeded();
  const damping = c.locator('.field[data-key="damping"] .num input');
  await damping.fill("300");
  await damping.press("Enter");
  expect(await c.evaluate((el) => el.sim.params().damping)).toBe(300);
  expect(await a.evaluate((el) => JSON.stringify(el.sim.params()))).toBe(aParams);
  expect(await simTime(c)).toBe(0); // c is paused; a ran (until scrolled away)
  expect(await simTime(a)).toBeGreaterThan(0);
});

test("the whole widget works from the keyboard alone", async ({ page }) => {
  await page.goto("/index.html?preset=resonance");
  await ready(page);
  const w = widget(page);
  const focused = () => w.evaluate((el) => {
    const f = el.shadowRoot.activeElement;
    return f ? { act: f.getAttribute("data-act"), id: f.id, outline: getComputedStyle(f).outlineStyle } : null;
  });
  // Tab from the page into the widget until the play button has focus.
  let f = null;
  for (let i = 0; i < 10 && f?.act !== "play"; i++) {
    await page.keyboard.press("Tab");
    f = await focused();
  }
  expect(f?.act).toBe("play");
  expect(f.outline).not.toBe("none");
  await page.keyboard.press("Space");
  await expect(w.locator('[data-act="play"]:visible')).toHaveAttribute("aria-pressed", "false");
  const t = await simTime(w);
  await page.keyboard.press("Tab"); // step
  await page.keyboard.press("Enter");
  expect(await simTime(w)).toBeGreaterThan(t);
  for (let i = 0; i < 10 && (await focused())?.act !== "preset"; i++) await page.keyboard.press("Tab");
  // Arrowing only moves the choice (issue 9); Enter loads it.
  await page.keyboard.press("ArrowDown");
  expect(await w.evaluate((el) => el.preset)).toBe("resonance");
  await page.keyboard.press("Enter");
  await expect.poll(() => w.evaluate((el) => el.preset)).not.toBe("resonance");
  for (let i = 0; i < 10 && !(await focused())?.id.endsWith("drumSpeed-n"); i++) await page.keyboard.press("Tab");
  await page.keyboard.press("Control+A");
  await page.keyboard.type("55");
  await page.keyboard.press("Enter");
  expect(await w.evaluate((el) => el.sim.params().drumSpeed)).toBe(55);
  await page.keyboard.press("Tab"); // rpm box
  await page.keyboard.press("Tab"); // the slider
  await page.keyboard.press("ArrowRight");
  expect(await w.evaluate((el) => el.sim.params().drumSpeed)).toBeCloseTo(55.1, 9);
  await expect(w.locator("[data-live]")).not.toBeEmpty();
});

for (const path of ["/index.html", "/textbook.html"]) {
  test(`${path}: no console errors or warnings, no requests beyond its own files`, async ({ page, baseURL }) => {
    const messages = [];
    const foreign = [];
    page.on("console", (m) => ["error", "warning"].includes(m.type()) && messages.push(m.text()));
    page.on("pageerror", (e) => messages.push(String(e)));
    page.on("request", (r) => !r.url().startsWith(baseURL) && !r.url().startsWith("blob:") && !r.url().startsWith("data:") && foreign.push(r.url()));
    await page.goto(path);
    await ready(page);
    await page.mouse.wheel(0, 3000);
    await frames(page, 30); // every widget scrolled past has drawn, and parked or woken
    expect(messages).toEqual([]);
    expect(foreign).toEqual([]);
  });
}

test("a widget that cannot load WebAssembly says so", async ({ page }) => {
  await page.route("**/*.wasm", (route) => route.abort());
  await page.goto("/index.html");
  await expect(widget(page).locator(".error")).toContainText("WebAssembly failed to load");
});

test("reduced motion: nothing plays by itself", async ({ page }) => {
  await page.emulateMedia({ reducedMotion: "reduce" });
  await page.goto("/index.html");
  await ready(page);
  await frames(page, 6);
  await expect(widget(page).locator('[data-act="play"]:visible')).toHaveText("Play");
  expect(await simTime(widget(page))).toBe(0);
});

test("the chart's data downloads as CSV", async ({ page }) => {
  await page.goto("/index.html?preset=resonance");
  await ready(page);
  await advance(page, 500);
  const [download] = await Promise.all([page.waitForEvent("download"), widget(page).locator('[data-act="csv"]').click()]);
  const text = await (await download.createReadStream()).toArray().then((c) => Buffer.concat(c).toString());
  // A commented header lists every parameter with its unit, then the columns.
  expect(text).toMatch(/^# damping,800,N·s\/m$/m);
  expect(text).toMatch(/^# drumSpeed,[0-9.e+-]+,rad\/s$/m);
  const lines = text.trim().split("\n").filter((l) => !l.startsWith("#"));
  expect(lines[0]).toBe("t_s,dy_m,floor_force_N,forcing_N,drum_speed_rad_s,steady_amplitude_m");
  expect(lines.length).toBeGreaterThan(20);
  const times = lines.slice(1).map((l) => Number(l.split(",")[0]));
  const steps = times.slice(1).map((t, i) => t - times[i]);
  // Evenly spaced in simulated time, whatever the frame rate was.
  expect(Math.max(...steps) - Math.min(...steps)).toBeLessThan(1e-9);
});

test("an off-screen widget stops and resumes where it was", async ({ page }) => {
  await page.setViewportSize({ width: 1000, height: 700 });
  await page.goto("/textbook.html");
  await ready(page);
  const a = widget(page, 0);
  await expect.poll(() => simTime(a)).toBeGreaterThan(0.02);
  await page.locator("h2").last().scrollIntoViewIfNeeded();
  await frames(page, 4); // the observer has seen it leave
  await expect.poll(async () => { const t = await simTime(a); await frames(page, 2); return (await simTime(a)) === t; }, { message: "the widget scrolled away stops" }).toBe(true);
  const parked = await simTime(a);
  await frames(page, 10);
  expect(await simTime(a)).toBe(parked);
  await a.scrollIntoViewIfNeeded();
  await expect.poll(() => simTime(a)).toBeGreaterThan(parked);
});

test("settings survive in the URL", async ({ page }) => {
  await page.goto("/index.html?preset=above");
  await ready(page);
  const damping = widget(page).locator('.field[data-key="damping"] .num input');
  await damping.fill("1234");
  await damping.press("Enter");
  await expect.poll(() => page.url()).toContain("damping=1234");
  await page.reload();
  await ready(page);
  expect(await widget(page).evaluate((el) => [el.preset, el.sim.params().damping])).toEqual(["above", 1234]);
});

test("a hopping machine is flagged", async ({ page }) => {
  await page.goto("/index.html?preset=hop");
  await ready(page);
  await expect(widget(page).locator('[data-out="floor"]')).toContainText("hops", { timeout: 60_000 });
  await expect(widget(page).locator("[data-live]")).toContainText("hop");
});

test("bad attributes are reported in the widget, not thrown", async ({ page }) => {
  await page.goto("/index.html?preset=nope&stiffness=-3");
  await expect(widget(page).locator(".error")).toContainText('unknown preset "nope"');
  await expect(widget(page).locator(".error")).toContainText('Stiffness k: "-3" is out of range');
});

test("a figure without the controls panel can still be paused, reset and read", async ({ page }) => {
  await page.goto("/textbook.html");
  await ready(page);
  const w = widget(page, 0); // panels="scene chart", autoplay
  const pause = w.locator('.mini [data-act="play"]');
  await expect(pause).toBeVisible();
  // A toggle named "Play" whichever it does (issue 9): pressed while playing.
  await expect(pause).toHaveAttribute("aria-pressed", "true");
  await expect(pause).toHaveText("Play");
  await pause.click();
  await expect(pause).toHaveAttribute("aria-pressed", "false");
  await expect(w.locator('[data-out="summary"]')).toContainText("r = ");
  await w.locator('.mini [data-act="reset"]').click();
  expect(await simTime(w)).toBe(0);
  // The third figure keeps only the sliders it names.
  const c = widget(page, 2);
  await expect(c.locator('.field[data-key="damping"]')).toBeVisible();
  await expect(c.locator('.field[data-key="stiffness"]')).toBeHidden();
});
