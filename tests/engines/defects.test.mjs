// Issue 10, items 1–3: defects first seen in WebKitGTK, tested in every engine.
import assert from "node:assert/strict";
import { test } from "./harness.mjs";

// 1. A ResizeObserver loop error at load (about 2 % of loads in WebKitGTK),
// with a canvas whose backing store missed its box's final size. Its cause,
// a backing store resized inside an observer callback, is seen on every
// load of every test by tests/engines/errors.js, and the first round here
// resizes each page after it has started so that every engine's observers
// report new boxes. Checked with the cause put back (canvas.js resizing in
// the callback): every engine failed at the first resize. The loads on top
// look for what else a load's timing may do: 20 in WebKitGTK (where it
// showed; it had 50 before the cause was checked directly), 8 in Firefox,
// 4 in Chromium (where tests/e2e/canvas.spec.mjs checks the same, and 83
// goto calls in the Playwright specs load these two pages): each a whole
// number of rounds of both pages at both widths.
// WMS_ENGINE_LOADS sets the count for all.
const loads = (engine) => Number(process.env.WMS_ENGINE_LOADS ?? ({ webkit: 20, firefox: 8 }[engine] ?? 4));
test("repeated page loads: no ResizeObserver loop error, every canvas's backing store = its box × devicePixelRatio", async (page) => {
  const LOADS = loads(page.engine);
  // Both pages, at a desktop width and at WebKitGTK's default window width,
  // where the defect was seen (the scene's box 443 px wide).
  const paths = ["/index.html", "/textbook.html"];
  const widths = (process.env.WMS_ENGINE_WIDTHS ?? "1024,1280").split(",").map(Number);
  /** Two frames after the first (the layout and every resize callback settled), then no error and every canvas its box's size. */
  const check = async (what) => {
    await page.evalAsync(() => new Promise((ok) => requestAnimationFrame(() => requestAnimationFrame(ok))));
    assert.deepEqual(await page.errors(), [], what);
    const off = await page.eval(() => {
      const dpr = Math.min(devicePixelRatio || 1, 3);
      const bad = [];
      for (const [i, el] of [...document.querySelectorAll("washing-machine-sim")].entries())
        for (const c of el.shadowRoot.querySelectorAll("canvas")) {
          const r = c.getBoundingClientRect();
          if (!r.width) continue;
          if (Math.abs(c.width - r.width * dpr) > dpr + 0.5 || Math.abs(c.height - r.height * dpr) > dpr + 0.5)
            bad.push(`widget ${i} ${c.getAttribute("aria-label")}: ${c.width} × ${c.height} for a box of ${r.width.toFixed(1)} × ${r.height.toFixed(1)} at ×${dpr}`);
        }
      return bad;
    });
    assert.deepEqual(off, [], what);
  };
  for (let n = 0; n < LOADS; n++) {
    const path = paths[n % paths.length];
    const width = widths[Math.floor(n / paths.length) % widths.length];
    if (n % paths.length === 0) await page.size(width, 730);
    await page.goto(path);
    await page.ready();
    await check(`load ${n + 1} of ${LOADS} (${path} at ${width} px)`);
    // The first round also resizes the window under each page and back, so
    // that the observers report new boxes (and a layout switch) after the
    // start: tests/engines/errors.js then sees, whatever the timing, any
    // canvas resized inside an observer callback, the defect's cause.
    // WebKit has no device-pixel box, so only a real change reaches it there.
    if (n < paths.length * widths.length) {
      const other = widths.find((w) => w !== width) ?? width - 256;
      await page.size(other, 730);
      await check(`${path} resized from ${width} to ${other} px`);
      await page.size(width, 730);
      await check(`${path} resized back to ${width} px`);
    }
  }
}, { timeout: 15_000 + loads("webkit") * 4000 });

// 2. The dot of θ̇. Wherever the page draws a θ that is meant to carry a dot
// (in HTML, or with fillText on a canvas), there must be ink just above
// where a plain θ in the same font has its topmost ink, within the θ's
// width. A control measured the same way must find next to none, or the
// test proves nothing.

/**
 * In the page: the rectangle of the first θ (with its marks) in `selector`'s
 * text, and of two plain θ probes in the same font and colour, placed in a
 * corner of the viewport at the same sub-pixel offset as that θ.
 */
function thetaRects(selector) {
  const host = document.querySelector("washing-machine-sim").shadowRoot.querySelector(selector);
  const rectOf = (text, index) => {
    const r = document.createRange();
    r.setStart(text, index);
    // With the marks that follow it: a range splitting a cluster can measure 0 px wide.
    let end = index + 1;
    while (end < text.data.length && /\p{M}/u.test(text.data[end])) end++;
    r.setEnd(text, end);
    const b = r.getBoundingClientRect();
    return { left: b.left, top: b.top, right: b.right, bottom: b.bottom };
  };
  const walker = document.createTreeWalker(host, NodeFilter.SHOW_TEXT);
  let theta = null, where = null;
  for (let t = walker.nextNode(); t && !theta; t = walker.nextNode()) {
    const i = t.data.indexOf("θ");
    if (i >= 0) [theta, where] = [rectOf(t, i), t.parentElement];
  }
  if (!theta) return null;
  const look = getComputedStyle(where);
  const probe = (x) => {
    const p = document.createElement("span");
    p.textContent = "θ";
    p.style.cssText = `position: fixed; left: ${x}px; top: 8px; padding: 12px; z-index: 2147483647; white-space: pre; background: #fff; color: ${look.color}; font: ${look.fontStyle} ${look.fontWeight} ${look.fontSize} ${look.fontFamily}`;
    document.body.append(p);
    // Nudge it to the label's sub-pixel position, so both rasterize alike.
    const r = rectOf(p.firstChild, 0);
    p.style.left = `${x + (theta.left - Math.floor(theta.left)) - (r.left - Math.floor(r.left))}px`;
    p.style.top = `${8 + (theta.top - Math.floor(theta.top)) - (r.top - Math.floor(r.top))}px`;
    return rectOf(p.firstChild, 0);
  };
  return { theta, plain: [probe(8), probe(80)], size: parseFloat(look.fontSize), dpr: devicePixelRatio };
}

/** How dark each pixel of `rect` (CSS px, `up` px taller at the top) is, 0 … 1, against its commonest colour. */
function darkness(shot, rect, up, dpr) {
  const x0 = Math.floor(rect.left * dpr), y0 = Math.floor((rect.top - up) * dpr);
  const w = Math.ceil(rect.right * dpr) - x0, h = Math.ceil(rect.bottom * dpr) - y0;
  const lum = [];
  for (let y = y0; y < y0 + h; y++)
    for (let x = x0; x < x0 + w; x++) {
      const i = (y * shot.width + x) * 4;
      lum.push(0.2126 * shot.rgba[i] + 0.7152 * shot.rgba[i + 1] + 0.0722 * shot.rgba[i + 2]);
    }
  const sorted = [...lum].sort((a, b) => a - b);
  const bg = sorted[sorted.length - 1], fg = sorted[0];
  return { w, h, d: lum.map((l) => (bg - fg > 30 ? (bg - l) / (bg - fg) : 0)) };
}

/** Ink in `img` in the rows above the topmost inked row of `ref` (same size), in covered pixels. */
function inkAbove(img, ref) {
  let top = 0;
  while (top < ref.h && !ref.d.slice(top * ref.w, (top + 1) * ref.w).some((v) => v > 0.3)) top++;
  let ink = 0;
  for (let y = 0; y < Math.min(top - 1, img.h); y++) for (let x = 0; x < Math.min(img.w, ref.w); x++) ink += img.d[y * img.w + x];
  return ink;
}

test("θ̇ shows its dot in the HTML readout “drum speed now θ̇”", async (page) => {
  await page.goto("/index.html?preset=resonance");
  await page.ready();
  await (await page.widget((el) => [...el.shadowRoot.querySelectorAll('[data-act="play"]')].find((b) => b.getClientRects().length))).click();
  const label = await page.eval(() => {
    const dd = document.querySelector("washing-machine-sim").shadowRoot.querySelector('[data-out="speed"]');
    dd.previousElementSibling.setAttribute("data-theta-label", "");
    dd.previousElementSibling.scrollIntoView({ block: "center" });
    return dd.previousElementSibling.textContent;
  });
  await page.frames(3); // scrolled and painted
  const r = await page.eval(thetaRects, "[data-theta-label]");
  assert.ok(r, `a θ in the label ${JSON.stringify(label)}`);
  const shot = await page.screenshot();
  const up = 0.3 * r.size;
  const [label0, plain1, plain2] = [r.theta, ...r.plain].map((rect) => darkness(shot, rect, up, r.dpr));
  const control = inkAbove(plain2, plain1);
  const dot = inkAbove(label0, plain1);
  assert.ok(control <= 0.5, `a plain θ has ink above a plain θ (${control.toFixed(2)} px): the measurement is off`);
  assert.ok(dot - control >= 0.75, `no dot above θ in ${JSON.stringify(label)} (${dot.toFixed(2)} px of ink above where a plain θ's ink begins)`);
});

test("θ̇ shows its dot in the frequency-response axis label", async (page) => {
  await page.goto("/index.html?preset=resonance");
  await page.ready();
  // Record every text drawn with a θ, in any canvas or layer, during a full repaint.
  const found = await page.evalAsync(async () => {
    const el = document.querySelector("washing-machine-sim");
    el.pause?.();
    const calls = [];
    const protos = [CanvasRenderingContext2D.prototype, globalThis.OffscreenCanvasRenderingContext2D?.prototype].filter(Boolean);
    const saved = protos.map((p) => p.fillText);
    protos.forEach((p, k) =>
      (p.fillText = function (text, x, y, ...rest) {
        if (String(text).includes("θ"))
          calls.push({ ctx: this, text: String(text), x, y, font: this.font, align: this.textAlign, baseline: this.textBaseline, m: this.getTransform(), size: `${this.canvas.width}x${this.canvas.height}` });
        return saved[k].call(this, text, x, y, ...rest);
      }),
    );
    // A theme change redraws every panel, cached layers included; then back.
    document.documentElement.setAttribute("data-theme", "dark");
    el.themeChanged?.();
    await new Promise((ok) => requestAnimationFrame(() => requestAnimationFrame(ok)));
    protos.forEach((p, k) => (p.fillText = saved[k]));
    const scratch = document.createElement("canvas").getContext("2d");
    const inkBand = (ctx, c, text) => {
      scratch.font = c.font;
      scratch.textBaseline = c.baseline;
      const i = text.indexOf("θ");
      const whole = scratch.measureText(text).width;
      const start = c.align === "center" ? c.x - whole / 2 : c.align === "right" || c.align === "end" ? c.x - whole : c.x;
      const left = start + scratch.measureText(text.slice(0, i)).width;
      const right = left + scratch.measureText("θ").width;
      const size = parseFloat(/(\d+(\.\d+)?)px/.exec(c.font)[1]);
      const inkTop = c.y - scratch.measureText("θ").actualBoundingBoxAscent;
      const [x0, y0] = [c.m.a * left + c.m.e, c.m.d * (inkTop - 0.5 * size) + c.m.f];
      const [x1, y1] = [c.m.a * right + c.m.e, c.m.d * (inkTop - 0.25) + c.m.f];
      const img = ctx.getImageData(Math.floor(x0), Math.floor(y0), Math.max(1, Math.ceil(x1 - x0)), Math.max(1, Math.ceil(y1 - y0))).data;
      // Ink as covered pixels: at 11 px the dot is one or two anti-aliased pixels.
      let ink = 0;
      for (let k = 3; k < img.length; k += 4) ink += img[k] / 255;
      return ink;
    };
    // A canvas resized since (a layer sized for a passing layout) was cleared: only what is still there counts.
    const out = calls.filter((c) => c.size === `${c.ctx.canvas.width}x${c.ctx.canvas.height}`).map((c) => {
      // The control: the same text without any dot, drawn alone on a clear canvas of the same size and transform.
      const plain = document.createElement("canvas");
      plain.width = c.ctx.canvas.width;
      plain.height = c.ctx.canvas.height;
      const p = plain.getContext("2d");
      p.setTransform(c.m);
      Object.assign(p, { font: c.font, textAlign: c.align, textBaseline: c.baseline, fillStyle: "#000" });
      const bare = c.text.replace(/[\u0307\u02d9]/g, "");
      p.fillText(bare, c.x, c.y);
      return { text: c.text, dot: inkBand(c.ctx, c, c.text), control: inkBand(p, c, bare) };
    });
    document.documentElement.removeAttribute("data-theme");
    return out;
  });
  // The θ meant to carry a dot: followed by U+0307, or drawn alone (a label
  // renderer that draws the dot itself writes the letter on its own).
  const axis = found.filter((c) => /θ\u0307/.test(c.text) || c.text === "θ");
  assert.ok(axis.length > 0, `the axis label's θ is drawn (texts with θ: ${JSON.stringify(found.map((c) => c.text))})`);
  for (const c of axis) {
    const [dot, control] = [c.dot.toFixed(2), c.control.toFixed(2)];
    assert.ok(c.control <= 0.5, `the plain θ's band has ink (${control} px) in ${JSON.stringify(c.text)}: the measurement is off`);
    assert.ok(c.dot - c.control >= 0.75, `no dot above θ in ${JSON.stringify(c.text)} (${dot} px of ink where the dot goes, ${control} px above a plain θ)`);
  }
});

// 3. With the page scrolled to its end, the first click on a slider must
// not move the page (WebKitGTK scrolled up 16 px: a text span's
// textContent replaced during the click).
test("scrolled to the bottom, the first click on a slider leaves the page where it is", async (page) => {
  await page.size(1280, 700);
  await page.goto("/index.html?preset=resonance");
  await page.ready();
  await page.eval(() => scrollTo(0, document.scrollingElement.scrollHeight));
  await page.frames(6); // the scroll has settled
  const before = await page.eval(() => ({ y: scrollY, max: document.scrollingElement.scrollHeight - innerHeight }));
  assert.ok(before.max > 50 && Math.abs(before.y - before.max) < 1, `the page is scrolled to its end (${JSON.stringify(before)})`);
  // A slider wholly in view, the damping one if it is.
  const slider = await page.widget((el) => {
    const all = [...el.shadowRoot.querySelectorAll('.field input[type="range"]')].filter((s) => {
      const r = s.getBoundingClientRect();
      return r.width > 0 && r.top >= 0 && r.bottom <= innerHeight;
    });
    return all.find((s) => s.closest('[data-key="damping"]')) ?? all[0];
  });
  assert.ok(slider, "a slider in view at the bottom of the page");
  const { width } = await slider.getRect();
  await page.actions().move({ origin: slider, x: Math.round(width / 4), y: 0 }).click().perform();
  await page.frames(6); // what the click would scroll, it has
  const after = await page.eval(() => scrollY);
  assert.equal(after, before.y, `the click scrolled the page by ${after - before.y} px`);
});
