// Issue 18, "never blank", in every engine: a widget hidden and shown again
// (display: none, the hidden attribute, detached and re-attached, a
// <details> toggle, content-visibility: auto, a resize to 0), paused, must
// come back with every canvas as a freshly created widget in the same
// simulated state draws it; playing, as the same widget painted whole again
// from the state it shows. tests/e2e/never-blank.spec.mjs says the same in
// Chromium, case by case; here each case runs in the page in one call
// (WebDriver round trips are slow in WebKitGTK). Simulated time is driven by
// the test; the only waits are for animation frames.
import assert from "node:assert/strict";
import { test } from "./harness.mjs";

/** In the page: runs every case and returns, per case, the worst canvas's share of pixels unlike the reference. */
async function neverBlank() {
  const PANELS = "scene chart response controls equation energy transmissibility phase";
  const frames = (n) => new Promise((ok) => { let k = 0; const f = () => (++k >= n ? ok(null) : requestAnimationFrame(f)); requestAnimationFrame(f); });
  /** A widget in a box of its own at the top of the page, or in the place (and style) of box `at`. */
  const place = async (preset, at = null) => {
    const box = document.createElement("div");
    box.style.width = "900px";
    // In the same place: canvases at other sub-pixel offsets round to other device sizes (Firefox).
    if (at) box.style.cssText = at.style.cssText;
    const el = /** @type {any} */ (document.createElement("washing-machine-sim"));
    el.setAttribute("preset", preset);
    el.setAttribute("panels", PANELS);
    box.append(el);
    if (at) at.replaceWith(box);
    else document.body.prepend(box);
    await new Promise((ok) => (el.sim && Number.isFinite(el.firstFrameAt) ? ok(null) : el.addEventListener("wms-ready", ok, { once: true })));
    await frames(3);
    el.pause();
    el.reset();
    for (let t = 0; t < 2.5 - 1e-9; t += 1 / 60) {
      el.advance(1 / 60);
      el.draw();
    }
    el.draw();
    return { box, el };
  };
  const snap = (el) =>
    [...el.shadowRoot.querySelectorAll("canvas")]
      .filter((c) => c.getBoundingClientRect().width > 0)
      .map((c) => ({ panel: c.closest(".panel")?.className ?? "?", w: c.width, h: c.height, data: c.getContext("2d").getImageData(0, 0, c.width, c.height).data }));
  /** The worst canvas: share of pixels off by more than antialiasing (> 48 of 255), and the least share with ink. */
  const compare = (a, b) => {
    if (a.length !== b.length || a.some((c, i) => c.w !== b[i].w || c.h !== b[i].h)) return { off: 1, inked: 0, panel: `sizes ${JSON.stringify(a.map((c) => [c.w, c.h]))} against ${JSON.stringify(b.map((c) => [c.w, c.h]))}` };
    let worst = { off: 0, inked: 1, panel: "" };
    a.forEach((ca, i) => {
      const cb = b[i];
      let off = 0;
      let inked = 0;
      for (let p = 0; p < ca.data.length; p += 4) {
        if (ca.data[p + 3] > 0 || cb.data[p + 3] > 0) inked++;
        for (let q = 0; q < 4; q++) if (Math.abs(ca.data[p + q] - cb.data[p + q]) > 48) { off++; break; }
      }
      const n = ca.w * ca.h;
      if (off / n > worst.off) worst = { ...worst, off: off / n, panel: ca.panel };
      worst.inked = Math.min(worst.inked, inked / n);
    });
    return worst;
  };
  /** @type {Record<string, [(box: HTMLElement) => void, (box: HTMLElement) => void]>} */
  const ways = {
    "display: none": [(b) => (b.style.display = "none"), (b) => (b.style.display = "")],
    hidden: [(b) => (b.hidden = true), (b) => (b.hidden = false)],
    "detached and re-attached": [(b) => b.remove(), (b) => document.body.prepend(b)],
    "<details> closed and opened": [
      (b) => {
        const d = document.createElement("details");
        d.open = true;
        b.replaceWith(d);
        d.append(b);
        d.open = false;
      },
      (b) => (/** @type {HTMLDetailsElement} */ (b.parentElement).open = true),
    ],
    "content-visibility: auto, scrolled away and back": [
      (b) => {
        b.style.contentVisibility = "auto";
        const spacer = document.createElement("div");
        spacer.style.height = "20000px";
        b.before(spacer);
        scrollTo(0, 0);
      },
      (b) => b.scrollIntoView(),
    ],
    "resized to 0 and back": [(b) => (b.style.width = "0px"), (b) => (b.style.width = "900px")],
  };
  const out = [];
  const clear = () => {
    for (const n of [...document.body.children]) if (!n.matches("main, script")) n.remove();
    scrollTo(0, 0);
  };
  for (const [way, [hide, show]] of Object.entries(ways)) {
    clear();
    const a = await place("spinup");
    hide(a.box);
    await frames(3);
    show(a.box);
    await frames(2);
    const after = snap(a.el);
    const b = await place("spinup", a.box);
    out.push({ way, state: "paused", ...compare(after, snap(b.el)) });
  }
  for (const way of ["display: none", "detached and re-attached", "resized to 0 and back"]) {
    clear();
    const a = await place("spinup");
    a.el.play();
    await frames(3);
    ways[way][0](a.box);
    await frames(3);
    ways[way][1](a.box);
    await frames(2);
    a.el.pause();
    a.el.draw();
    const shown = snap(a.el);
    for (const s of a.el.surfaces) s.generation++;
    a.el.draw();
    out.push({ way, state: "playing", ...compare(shown, snap(a.el)) });
  }
  clear();
  return out;
}

test("never blank: hidden and shown again, paused or playing, every canvas is whole within two frames", async (page) => {
  await page.goto("/embed.html?panels=scene");
  await page.ready();
  const rows = await page.evalAsync(neverBlank);
  const bad = rows.filter((r) => !(r.off < 0.002 && r.inked > 0.02)).map((r) => `${r.state}, ${r.way}: ${r.panel} ${(100 * r.off).toFixed(2)} % of pixels unlike the reference, ink ${(100 * r.inked).toFixed(1)} %`);
  assert.equal(rows.length, 9);
  assert.deepEqual(bad, []);
  assert.deepEqual(await page.errors(), []);
}, { timeout: 180_000 });
