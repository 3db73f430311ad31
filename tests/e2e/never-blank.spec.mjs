// Issue 18, "never blank": a widget hidden and shown again, taken out of the
// page and put back, or given a new backing store comes back whole within a
// frame, paused or playing. Each case is checked by comparing every canvas,
// pixel for pixel, with a freshly created widget driven to the same
// simulated state (paused), or with the same widget painted whole again from
// the state it shows (playing: no fresh widget can be put in a state reached
// by real frames). Simulated time is driven by the test (el.advance), never
// by the wall clock; the only waits are for animation frames.
import { test, expect, frames } from "./support.mjs";

const PANELS = "scene chart response controls equation energy transmissibility phase";
const SPAN = 2.5; // s of simulated time before hiding: every plot has a trace and a trail


/**
 * On a page with the module loaded: a widget of `preset` with every panel,
 * in a box of its own (id `box-<name>`), started, paused and driven to `SPAN`
 * s at 60 frames/s of simulated time, drawn as the loop would draw.
 */
async function place(page, name, preset) {
  await page.evaluate(
    async ({ name, preset, PANELS }) => {
      const box = document.createElement("div");
      box.id = `box-${name}`;
      box.style.width = "900px";
      const el = document.createElement("washing-machine-sim");
      el.id = name;
      el.setAttribute("preset", preset);
      el.setAttribute("panels", PANELS);
      box.append(el);
      document.body.prepend(box);
      await new Promise((ok) => (el.sim && Number.isFinite(el.firstFrameAt) ? ok(null) : el.addEventListener("wms-ready", ok, { once: true })));
    },
    { name, preset, PANELS },
  );
  await frames(page, 3); // the canvases sized (their ResizeObserver answers in a frame)
  await page.evaluate(
    ({ name, SPAN }) => {
      const el = /** @type {any} */ (document.getElementById(name));
      el.pause();
      el.reset();
      for (let t = 0; t < SPAN - 1e-9; t += 1 / 60) {
        el.advance(1 / 60);
        el.draw();
      }
      el.draw(); // paused: the numbers drawn on canvas are those of this moment (while time runs they follow the readout clock)
    },
    { name, SPAN },
  );
}

/**
 * Keeps in the page, as `window.__snaps[key]`, every shown canvas of widget
 * `name`: its panel, size and pixels (RGBA, device px). Pixels stay in the
 * page (megabytes each); only comparisons come back.
 */
const pixels = async (page, name) => {
  const key = `${name}-${Math.random()}`;
  await page.evaluate(
    ({ name, key }) => {
      const el = /** @type {any} */ (document.getElementById(name));
      const w = /** @type {any} */ (window);
      w.__snaps ??= {};
      w.__snaps[key] = [...el.shadowRoot.querySelectorAll("canvas")]
        .filter((c) => c.getBoundingClientRect().width > 0)
        .map((c) => ({
          panel: c.closest(".panel")?.className ?? "?",
          w: c.width,
          h: c.height,
          data: c.getContext("2d").getImageData(0, 0, c.width, c.height).data,
        }));
    },
    { name, key },
  );
  return key;
};

/**
 * Per canvas of two snapshots: the share of pixels that differ by more than
 * antialiasing can (any channel off by more than 48 of 255), and the share
 * that has anything drawn; the sizes must agree.
 */
async function compare(page, ka, kb) {
  const out = await page.evaluate(
    ({ ka, kb }) => {
      const w = /** @type {any} */ (window);
      const a = w.__snaps[ka];
      const b = w.__snaps[kb];
      const sizes = [a.map((c) => [c.w, c.h]), b.map((c) => [c.w, c.h])];
      if (JSON.stringify(sizes[0]) !== JSON.stringify(sizes[1])) return { sizes, rows: [] };
      const rows = a.map((ca, i) => {
        const cb = b[i];
        let off = 0;
        let inked = 0;
        for (let p = 0; p < ca.data.length; p += 4) {
          if (ca.data[p + 3] > 0 || cb.data[p + 3] > 0) inked++;
          for (let q = 0; q < 4; q++) {
            if (Math.abs(ca.data[p + q] - cb.data[p + q]) > 48) {
              off++;
              break;
            }
          }
        }
        return { panel: ca.panel, off: off / (ca.w * ca.h), inked: inked / (ca.w * ca.h) };
      });
      return { sizes, rows };
    },
    { ka, kb },
  );
  expect(out.sizes[0], "the canvases and their sizes").toEqual(out.sizes[1]);
  expect(out.rows.length).toBeGreaterThan(4);
  return out.rows;
}

/** Ways a host page hides a widget (`hide`) and shows it again (`show`), run in the page on box `#box-<name>`. */
const WAYS = {
  "display: none": {
    hide: (box) => (box.style.display = "none"),
    show: (box) => (box.style.display = ""),
  },
  "the hidden attribute": {
    hide: (box) => (box.hidden = true),
    show: (box) => (box.hidden = false),
  },
  "detached and re-attached": {
    hide: (box) => box.remove(),
    show: (box) => document.body.prepend(box),
  },
  "a <details> closed and opened": {
    hide: (box) => {
      const d = document.createElement("details");
      d.open = true;
      box.replaceWith(d);
      d.append(box);
      d.open = false;
    },
    show: (box) => (/** @type {HTMLDetailsElement} */ (box.parentElement).open = true),
  },
  "content-visibility: auto, scrolled far away and back": {
    hide: (box) => {
      box.style.contentVisibility = "auto";
      const spacer = document.createElement("div");
      spacer.id = "spacer";
      spacer.style.height = "20000px";
      box.before(spacer);
      scrollTo(0, 0);
    },
    show: (box) => box.scrollIntoView(),
  },
  "resized to 0 and back": {
    hide: (box) => (box.style.width = "0px"),
    show: (box) => (box.style.width = "900px"),
  },
};

const run = (page, name, way, which) =>
  page.evaluate(
    ({ name, src }) => {
      // A detached box is not in the document to be found: the page keeps it.
      const kept = (/** @type {any} */ (window).__boxes ??= {});
      const box = (kept[name] = document.getElementById(`box-${name}`) ?? kept[name]);
      new Function("box", `(${src})(box)`)(box);
    },
    { name, src: WAYS[way][which].toString() },
  );

for (const preset of ["spinup", "resonance"]) {
  for (const way of Object.keys(WAYS)) {
    test(`${preset}, paused: after ${way}, every canvas matches a fresh widget in the same state`, async ({ page }) => {
      const errors = [];
      page.on("pageerror", (e) => errors.push(e.message));
      await page.goto("/embed.html?panels=scene");
      await page.waitForFunction(() => customElements.get("washing-machine-sim"));
      await place(page, "a", preset);
      const before = await pixels(page, "a");
      await run(page, "a", way, "hide");
      await frames(page, 3);
      await run(page, "a", way, "show");
      await frames(page, 2); // the surfaces refit in one frame and are painted in it
      const after = await pixels(page, "a");
      await place(page, "b", preset);
      const fresh = await pixels(page, "b");
      await compare(page, before, after); // the same canvases, the same sizes
      for (const r of await compare(page, after, fresh)) {
        expect.soft(r.inked, `${r.panel}: has something drawn`).toBeGreaterThan(0.02);
        expect.soft(r.off, `${r.panel}: share of pixels unlike a fresh widget's`).toBeLessThan(0.002);
      }
      expect(errors).toEqual([]);
    });
  }
}

for (const way of ["display: none", "detached and re-attached", "resized to 0 and back"]) {
  test(`playing: after ${way}, every canvas is whole within a frame of coming back`, async ({ page }) => {
    await page.goto("/embed.html?panels=scene");
    await page.waitForFunction(() => customElements.get("washing-machine-sim"));
    await place(page, "a", "spinup");
    await page.evaluate(() => /** @type {any} */ (document.getElementById("a")).play());
    await frames(page, 3);
    await run(page, "a", way, "hide");
    await frames(page, 3);
    await run(page, "a", way, "show");
    await frames(page, 2);
    // Stopped where it is and drawn once more (paused, the numbers on canvas
    // are those of the moment: while time ran they followed the readout
    // clock), then, the reference, painted whole again from that very state.
    await page.evaluate(() => {
      const el = /** @type {any} */ (document.getElementById("a"));
      el.pause();
      el.draw();
    });
    const shown = await pixels(page, "a");
    await page.evaluate(() => {
      const el = /** @type {any} */ (document.getElementById("a"));
      for (const s of el.surfaces) s.generation++;
      el.draw();
    });
    const whole = await pixels(page, "a");
    for (const r of await compare(page, shown, whole)) {
      expect.soft(r.inked, `${r.panel}: has something drawn`).toBeGreaterThan(0.02);
      expect.soft(r.off, `${r.panel}: share of pixels unlike a whole repaint`).toBeLessThan(0.002);
    }
  });
}

test("a lost 2D context, restored blank, is painted whole again in the same frame", async ({ page }) => {
  await page.goto("/embed.html?panels=scene");
  await page.waitForFunction(() => customElements.get("washing-machine-sim"));
  await place(page, "a", "spinup");
  const before = await pixels(page, "a");
  await page.evaluate(() => {
    const el = /** @type {any} */ (document.getElementById("a"));
    for (const c of el.shadowRoot.querySelectorAll("canvas")) {
      const g = c.getContext("2d");
      g.setTransform(1, 0, 0, 1, 0, 0);
      g.clearRect(0, 0, c.width, c.height); // what the browser gives back
      c.dispatchEvent(new Event("contextrestored"));
    }
  });
  const after = await pixels(page, "a");
  for (const r of await compare(page, after, before)) expect.soft(r.off, `${r.panel}: share of pixels lost`).toBeLessThan(0.002);
});

// A move to a screen of another pixel ratio is not tested here: Chromium's
// emulated ratio (CDP's setDeviceMetricsOverride) fires neither the
// device-pixel ResizeObserver nor a resolution media query, which a real
// move does; a ratio that differs from the start is covered by the HiDPI
// tests (canvas.spec.mjs) and the DPR-2 runs of ink.spec.mjs.
