// Issue 9 (and the DOM part of issue 10): what a student sees and hears.
// The preset menu, reflow at 320 px, the one live region, the Play toggle,
// canvases in words, the phone layout, the readouts, the hop flag, the
// equilibrium jump, the spin-up time, notation as markup, the author's
// attributes (heading-level, controls), and the ζ text node.
import { test, expect, ready, advance, frames } from "./support.mjs";
import { mm } from "../../www/src/numbers.js";

const widget = (page, i = 0) => page.locator("washing-machine-sim").nth(i);
async function host(page, path, body) {
  const html = `<!doctype html><html lang="en"><meta charset="utf-8"><title>host</title><main>${body}</main><script type="module" src="/washing-machine-sim.js"></script>`;
  await page.route(`**${path}`, (route) => route.fulfill({ contentType: "text/html", body: html }));
  await page.goto(path);
  await ready(page);
}

test.describe("the preset menu", () => {
  test("arrowing through it does not load each preset; Enter, leaving it, or a pointer choice does; Escape puts it back", async ({ page }) => {
    await page.goto("/index.html?preset=resonance");
    await ready(page);
    const w = widget(page);
    const menu = w.locator('[data-act="preset"]');
    const state = () => w.evaluate((el) => ({ preset: el.preset, value: el.shadowRoot.querySelector('[data-act="preset"]').value, t: el.sim.time }));
    await advance(page, 300);
    await menu.focus();
    await page.keyboard.press("ArrowDown");
    await page.keyboard.press("ArrowDown");
    let s = await state();
    // The menu moved (Chromium fires change for each arrow on a closed select), the run did not restart.
    expect(s.value).toBe("spinup");
    expect(s.preset).toBe("resonance");
    expect(s.t).toBeGreaterThan(0.05);
    await page.keyboard.press("Enter");
    s = await state();
    expect(s.preset).toBe("spinup");
    // Escape: back to the loaded one, nothing loaded.
    await page.keyboard.press("ArrowDown");
    await page.keyboard.press("Escape");
    s = await state();
    expect([s.preset, s.value]).toEqual(["spinup", "spinup"]);
    // Leaving the menu commits what is chosen.
    await page.keyboard.press("ArrowUp");
    expect((await state()).preset).toBe("spinup");
    await page.keyboard.press("Tab");
    expect((await state()).preset).toBe("above");
    // A pointer (or any change not made by arrowing) applies at once.
    await menu.selectOption("hop");
    expect((await state()).preset).toBe("hop");
  });
});

test("reflow at 320 CSS px (400 % zoom): no readout clipped, no page scrolling sideways", async ({ page }) => {
  await page.setViewportSize({ width: 320, height: 800 });
  for (const path of ["/index.html?preset=resonance", "/index.html?preset=hop", "/textbook.html", "/embed.html?preset=spinup&panels=chart+response"]) {
    await page.goto(path);
    await ready(page);
    await frames(page, 6);
    if (path.includes("hop")) {
      // The longest readout is the flight's while in the air after a few hops: written then, and held.
      await page.waitForFunction(() => {
        const el = document.querySelector("washing-machine-sim");
        return !el.sim.inContact && el.sim.hopCount >= 2;
      });
      await page.evaluate(() => {
        const el = document.querySelector("washing-machine-sim");
        el.pause();
        el.readouts(true);
      });
    }
    const bad = await page.evaluate(() =>
      [...document.querySelectorAll("washing-machine-sim")].flatMap((el) => {
        const host = el.getBoundingClientRect();
        return [...el.shadowRoot.querySelectorAll("[data-out], .readouts dt, .field label, .num, .extra, .ts")]
          .filter((e) => e.getClientRects().length)
          .flatMap((e) => {
            const r = e.getBoundingClientRect();
            const out = [];
            if (e.scrollWidth > e.clientWidth && getComputedStyle(e).display !== "inline") out.push(`${e.textContent} scrolls: ${e.scrollWidth} > ${e.clientWidth}`);
            if (r.right > host.right + 0.5 || r.left < host.left - 0.5) out.push(`${e.textContent} outside the widget: ${r.left}–${r.right} vs ${host.left}–${host.right}`);
            return out;
          });
      }),
    );
    expect(bad, path).toEqual([]);
    expect(await page.evaluate(() => document.documentElement.scrollWidth), path).toBeLessThanOrEqual(320);
  }
});

test.describe("the live region and the Play toggle", () => {
  test("one live region per widget; the Play button keeps its name and toggles aria-pressed", async ({ page }) => {
    await page.goto("/textbook.html");
    await ready(page);
    const counts = await page.evaluate(() =>
      [...document.querySelectorAll("washing-machine-sim")].map(
        (el) => el.shadowRoot.querySelectorAll('[aria-live], [role="status"], [role="alert"], [role="log"], output').length,
      ),
    );
    // <output> is an implicit status region: the magnification readout is not one any more.
    expect(counts.length).toBeGreaterThanOrEqual(3);
    expect(counts).toEqual(counts.map(() => 1));
    const play = page.getByRole("button", { name: "Play", exact: true }).last();
    await expect(play).toHaveAttribute("aria-pressed", "false");
    await play.click();
    await expect(play).toHaveAttribute("aria-pressed", "true");
    await expect(page.getByRole("button", { name: "Play", exact: true }).last()).toHaveAccessibleName("Play");
  });

  test("a spin-up says when it crosses resonance and when the amplitude has peaked; messages are rate-limited", async ({ page }) => {
    await page.goto("/index.html?preset=spinup");
    await ready(page);
    const said = await widget(page).evaluate((el) => {
      el.pause();
      const out = [];
      const say = el.announcer.say.bind(el.announcer);
      el.announcer.say = (text, now) => (out.push(text), say(text, now));
      el.reset();
      // 16 s of simulated time, the readouts refreshed every 0.1 s as four times a second of wall time would at ×0.4.
      for (let i = 0; i < 160; i++) {
        el.advance(0.1);
        el.readouts(true);
      }
      return out;
    });
    const crossing = said.findIndex((s) => s.startsWith("Crossing resonance"));
    const peak = said.findIndex((s) => s.startsWith("Peak amplitude"));
    expect(crossing, said.join("\n")).toBeGreaterThanOrEqual(0);
    expect(peak).toBeGreaterThan(crossing);
    expect(said.filter((s) => s.startsWith("Crossing")).length).toBe(1);
    expect(said[peak]).toMatch(/Peak amplitude [\d.]+ mm at r = 1\.\d+/);
    // Rate limit: three messages from the run in a row are read as the first and, 1.5 s later, the last.
    const seen = await widget(page).evaluate(async (el) => {
      const region = el.shadowRoot.querySelector("[data-live]");
      const texts = [];
      el.announcer.flush(); // what the spin-up left waiting
      new MutationObserver(() => texts.push([Math.round(performance.now()), region.textContent])).observe(region, { childList: true, characterData: true, subtree: true });
      await new Promise((ok) => setTimeout(ok, 1600));
      const t0 = performance.now();
      el.announce("one");
      el.announce("two");
      el.announce("three");
      await new Promise((ok) => setTimeout(ok, 1800));
      return texts.map(([t, s]) => [t - Math.round(t0), s]);
    });
    expect(seen.map(([, s]) => s)).toEqual(["one", "three"]);
    expect(seen[1][0] - seen[0][0]).toBeGreaterThanOrEqual(1400);
  });

  test("hopping: the flag is stable from one cycle to the next, and said once", async ({ page }) => {
    await page.goto("/index.html?preset=hop");
    await ready(page);
    const w = widget(page);
    const flags = [];
    for (let i = 0; i < 20; i++) {
      flags.push(await w.locator('[data-out="floor"]').textContent());
      await advance(page, 100);
    }
    expect(flags.filter((f) => !f.includes("hops!"))).toEqual([]);
    await expect(w.locator("[data-live]")).toContainText("The machine hops");
  });
});

test("canvases in words (at most once a second) and data tables computed by the simulation", async ({ page }) => {
  await page.goto("/index.html?preset=resonance");
  await ready(page);
  const w = widget(page);
  await advance(page, 1500);
  const chart = w.locator(".chart canvas");
  await expect(chart).toHaveAccessibleDescription(/^Δy oscillates ±[\d.]+ mm at 39\.1 rad\/s, lagging the forcing by 90°/);
  await expect(w.locator(".scene canvas")).toHaveAccessibleDescription(/The housing moves up and down about ±[\d.]+ mm \(drawn ×10\)/);
  await expect(w.locator(".response canvas")).toHaveAccessibleDescription(/largest 4\.9\d mm at r = 1\.0\d/);
  // At most once a second: count the description's changes over 2.5 s of play.
  const changes = await w.evaluate(async (el) => {
    const d = el.shadowRoot.querySelector('[data-describe="chart"]');
    let n = 0;
    new MutationObserver(() => n++).observe(d, { characterData: true, childList: true, subtree: true });
    await new Promise((ok) => setTimeout(ok, 2500));
    return n;
  });
  expect(changes).toBeGreaterThanOrEqual(1);
  expect(changes).toBeLessThanOrEqual(3);
  // The response table: r, X, φ from the simulation itself.
  const table = await w.evaluate((el) => {
    const rows = [...el.shadowRoot.querySelectorAll('[data-table="response"] tbody tr')].filter((r) => !r.hidden);
    const wn = el.sim.derived().naturalFrequency;
    return rows.map((r) => {
      const [rr, x, phi] = [...r.cells].map((c) => c.textContent);
      return { r: Number(rr), x: Number(x), phi: Number(phi), xSim: el.sim.steadyAmplitudeAt(Number(rr) * wn) * 1000, phiSim: (el.sim.phaseAt(Number(rr) * wn) * 180) / Math.PI };
    });
  });
  expect(table.length).toBe(21);
  for (const row of table) {
    expect(Math.abs(row.x - row.xSim)).toBeLessThanOrEqual(Math.max(0.006 * row.xSim, 1e-6));
    expect(Math.abs(row.phi - row.phiSim)).toBeLessThanOrEqual(0.5);
  }
  const samples = await w.locator('[data-table="samples"] tbody tr:not([hidden])').count();
  expect(samples).toBe(10);
});

test("on a phone the scene and the chart stay in view while a slider moves", async ({ page }, info) => {
  await page.setViewportSize({ width: 390, height: 844 });
  await page.goto("/index.html?preset=below");
  await ready(page);
  const w = widget(page);
  for (const key of ["drumSpeed", "damping", "spinUpTime"]) {
    const slider = w.locator(`.field[data-key="${key}"] input[type="range"]`);
    await slider.focus();
    for (let i = 0; i < 5; i++) await page.keyboard.press("ArrowRight");
    const g = await w.evaluate((el, k) => {
      const box = (sel) => el.shadowRoot.querySelector(sel).getBoundingClientRect();
      return { chart: box(".chart canvas"), scene: box(".scene canvas"), figs: box(".figs"), slider: box(`.field[data-key="${k}"] input[type="range"]`), h: innerHeight };
    }, key);
    expect(g.chart.bottom, key).toBeLessThanOrEqual(g.h);
    expect(g.scene.top, key).toBeGreaterThanOrEqual(0);
    expect(g.slider.top, key).toBeGreaterThanOrEqual(g.figs.bottom); // not under the sticky figures
    expect(g.slider.bottom, key).toBeLessThanOrEqual(g.h);
  }
  await page.screenshot({ path: info.outputPath("phone-slider.png") });
});

test("readouts: F0, m_T, F_T beside F_floor, the static sag and y_eq, from the simulation's own values", async ({ page }) => {
  await page.goto("/index.html?preset=above");
  await ready(page);
  const w = widget(page);
  await w.evaluate((el) => el.pause());
  const v = await w.evaluate((el) => {
    const p = el.sim.params();
    const d = el.sim.derived();
    const text = (k) => el.shadowRoot.querySelector(`[data-out="${k}"]`).textContent;
    const speed = el.sim.drumSpeedNow;
    return {
      f0: [text("f0"), p.clothesMass * p.eccentricity * speed ** 2],
      mt: [text("mt"), d.totalMass],
      weight: text("weight"),
      ft: [text("ft"), el.sim.steadyAmplitudeAt(speed) * Math.hypot(p.stiffness, p.damping * speed), d.totalMass * p.gravity],
      sag: [text("sag"), (d.totalMass * p.gravity) / p.stiffness],
      yeq: [text("yeq"), d.equilibrium, p.freeLength - (d.totalMass * p.gravity) / p.stiffness],
    };
  });
  expect(v.f0[0]).toBe(`${Math.round(v.f0[1])} N`);
  expect(v.mt[0]).toBe(`${Number(v.mt[1].toPrecision(3))} kg`);
  expect(v.ft[0]).toBe(`${Math.round(v.ft[1])} N`);
  expect(v.weight).toBe(`${Math.round(v.ft[2])} N`);
  expect(v.sag[0]).toBe(mm(v.sag[1]));
  expect(v.yeq[2]).toBeCloseTo(v.yeq[1], 12);
  expect(v.yeq[0]).toBe(mm(v.yeq[1]));
});

test("a change of k mid-run says that Δy jumped because the equilibrium moved", async ({ page }) => {
  await page.goto("/index.html?preset=resonance");
  await ready(page);
  const w = widget(page);
  await w.evaluate((el) => el.pause());
  const before = await w.evaluate((el) => ({ y: el.sim.position, dy: el.sim.displacement, eq: el.sim.derived().equilibrium }));
  const box = w.locator('.field[data-key="stiffness"] .num input');
  await box.fill("20000");
  await box.press("Enter");
  const after = await w.evaluate((el) => ({ y: el.sim.position, dy: el.sim.displacement, eq: el.sim.derived().equilibrium }));
  // The housing stays where it was; Δy jumps by the move of the reference (m_T g/k: 6.4 mm at 1e5 N/m, 32 mm at 2e4).
  expect(after.y).toBeCloseTo(before.y, 12);
  expect(after.dy - before.dy).toBeCloseTo(before.eq - after.eq, 12);
  expect((after.dy - before.dy) * 1000).toBeGreaterThan(25);
  const note = await w.locator("[data-note]").textContent();
  expect(note).toBe(`Δy jumped by ${mm(after.dy - before.dy)}: the equilibrium yeq moved from ${mm(before.eq)} to ${mm(after.eq)} above the floor; the housing itself did not move.`);
  expect(await w.locator("[data-note] sub").first().textContent()).toBe("eq");
  await expect(w.locator("[data-live]")).toContainText("Δy jumped by");
});

test("Spin up from rest shows and says that it set the spin-up time", async ({ page }) => {
  await page.goto("/index.html?preset=resonance");
  await ready(page);
  const w = widget(page);
  await expect(w.locator('[data-out="ts"]')).toBeHidden();
  await w.locator('[data-act="spinup"]').click();
  await expect(w.locator('[data-out="ts"]')).toBeVisible();
  await expect(w.locator('[data-out="ts"]')).toHaveText("Ts set to 12 s: speed changes now ramp over it.");
  await expect(w.locator("[data-live]")).toContainText("spin-up time T s is now 12 s");
  // Setting T_s again (here to 0) is the student's own choice: the note goes.
  const box = w.locator('.field[data-key="spinUpTime"] .num input');
  await box.fill("0");
  await box.press("Enter");
  await expect(w.locator('[data-out="ts"]')).toBeHidden();
});

test("notation is markup: subscripts and the dot of θ̇ (drawn by CSS, shown by every engine)", async ({ page }) => {
  await page.goto("/index.html");
  await ready(page);
  const w = widget(page);
  const subs = await w.evaluate((el) => [...el.shadowRoot.querySelectorAll("dt sub, .field label sub")].map((s) => s.textContent));
  for (const s of ["n", "T", "0", "floor", "eq", "w", "d", "c", "s"]) expect(subs).toContain(s);
  // θ̇: the letter, a dot drawn above it by CSS (every engine shows it), and "θ dot" for screen readers.
  const dot = await w.evaluate((el) => {
    const d = el.shadowRoot.querySelector('[data-readout="speed"] dt .dot');
    const letter = d.querySelector("[aria-hidden]");
    const range = document.createRange();
    range.selectNodeContents(letter);
    const after = getComputedStyle(letter, "::after");
    return { letter: letter.textContent, spoken: d.querySelector(".sr").textContent, w: parseFloat(after.width), bg: after.backgroundColor, color: getComputedStyle(letter).color, top: parseFloat(after.top), glyph: range.getBoundingClientRect().height };
  });
  expect(dot).toMatchObject({ letter: "θ", spoken: "θ dot" });
  expect(dot.w).toBeGreaterThan(1.5);
  expect(dot.bg).toBe(dot.color);
  expect(dot.top).toBeLessThan(0.2 * dot.glyph);
  expect(await page.evaluate(() => document.body.innerHTML.includes("_"))).toBe(false);
});

test("the ζ text is one text node, updated through its data", async ({ page }) => {
  await page.goto("/index.html?preset=resonance");
  await ready(page);
  const w = widget(page);
  await w.evaluate((el) => {
    const z = el.shadowRoot.querySelector(`#${el.id_}-zeta`);
    window.zNode = z.firstChild;
  });
  const box = w.locator('.field[data-key="damping"] .num input');
  await box.fill("400");
  await box.press("Enter");
  const r = await w.evaluate((el) => {
    const z = el.shadowRoot.querySelector(`#${el.id_}-zeta`);
    return { same: z.firstChild === window.zNode, nodes: z.childNodes.length, text: z.textContent, zeta: el.sim.derived().dampingRatio };
  });
  expect(r.same).toBe(true);
  expect(r.nodes).toBe(1);
  expect(r.text).toBe(`ζ = ${Number(r.zeta.toPrecision(3))}`);
});

test("number-box errors use the label and unit the student sees", async ({ page }) => {
  await page.goto("/index.html");
  await ready(page);
  const w = widget(page);
  const box = w.locator('.field[data-key="clothesMass"] .num input');
  await box.fill("-2");
  await box.press("Enter");
  const msg = w.locator('.field[data-key="clothesMass"] .msg');
  await expect(msg).toContainText('Clothes lump mc (kg): "-2" is out of range');
  expect(await msg.locator("sub").textContent()).toBe("c");
  await expect(w.locator("[data-live]")).toContainText('Clothes lump m c (kg): "-2" is out of range');
});

test.describe("what an author chooses", () => {
  test("heading-level sets the panels' headings; a bad value is reported", async ({ page }) => {
    await host(page, "/h.html", `<h1>T</h1><washing-machine-sim heading-level="2"></washing-machine-sim><washing-machine-sim heading-level="7"></washing-machine-sim>`);
    const levels = (i) => widget(page, i).evaluate((el) => [...el.shadowRoot.querySelectorAll(".heading")].map((e) => e.tagName));
    const all = (tags, want) => tags.length >= 3 && tags.every((t) => t === want);
    expect(all(await levels(0), "H2")).toBe(true);
    expect(all(await levels(1), "H3")).toBe(true);
    await expect(widget(page, 1).locator(".error")).toContainText('heading-level="7" must be from 1 to 6');
    await widget(page, 1).evaluate((el) => el.setAttribute("heading-level", "4"));
    expect(all(await levels(1), "H4")).toBe(true);
  });

  test("controls keeps the parts named; without a chart no overlays or CSV; optional sliders only when named", async ({ page }) => {
    await host(
      page,
      "/c.html",
      `<washing-machine-sim controls="transport readouts sliders"></washing-machine-sim>
<washing-machine-sim panels="scene controls"></washing-machine-sim>
<washing-machine-sim sliders="gravity freeLength damping"></washing-machine-sim>`,
    );
    const a = widget(page, 0);
    await expect(a.locator('[data-act="preset"]')).toBeHidden();
    await expect(a.locator(".view")).toBeHidden();
    await expect(a.locator('[data-act="spinup"]')).toBeVisible();
    await expect(a.locator(".readouts")).toBeVisible();
    const b = widget(page, 1);
    for (const sel of ['[data-act="forcing"]', '[data-act="envelope"]', '[data-act="csv"]']) await expect(b.locator(sel)).toBeHidden();
    await expect(b.locator('[data-act="mag"]')).toBeVisible();
    expect(await a.locator('.field[data-key="gravity"]').isHidden()).toBe(true);
    const c = widget(page, 2);
    await expect(c.locator('.field[data-key="gravity"]')).toBeVisible();
    await expect(c.locator('.field[data-key="freeLength"]')).toBeVisible();
    await c.locator('.field[data-key="gravity"] .num input').fill("1.62");
    await c.locator('.field[data-key="gravity"] .num input').press("Enter");
    expect(await c.evaluate((el) => el.params().gravity)).toBe(1.62);
  });

  test("one figure fills a wide container; two share it", async ({ page }) => {
    await host(
      page,
      "/w.html",
      `<washing-machine-sim panels="chart" style="width:800px"></washing-machine-sim><washing-machine-sim panels="scene chart" style="width:800px"></washing-machine-sim>`,
    );
    const widths = (i) =>
      widget(page, i).evaluate((el) => {
        const inner = el.shadowRoot.querySelector(".wms").getBoundingClientRect().width - 20;
        return { inner, panels: [...el.shadowRoot.querySelectorAll(".panel:not([hidden])")].filter((p) => !p.classList.contains("mini")).map((p) => p.getBoundingClientRect().width) };
      });
    const one = await widths(0);
    expect(one.panels[0]).toBeGreaterThan(0.98 * one.inner);
    const two = await widths(1);
    expect(two.panels[0] + two.panels[1]).toBeGreaterThan(0.95 * two.inner);
  });
});
