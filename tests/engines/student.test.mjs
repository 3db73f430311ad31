// What students and textbook authors do with the widget, once, in every
// engine: load the pages, play and pause, drag a slider, type a value, pick a
// preset, use the textbook page's figures, read it at phone width and in a
// dark theme, frame the embed page, and follow a hostile link. The runner
// fails each test on any page error (console error or warning, uncaught
// exception, unhandled rejection, failed load) in the engine it ran in.
import assert from "node:assert/strict";
import { PRESETS } from "../../www/src/presets.js";
import { Key } from "selenium-webdriver";
import { test } from "./harness.mjs";

const simTime = (page, i = 0) => page.widget((el) => el.sim.time, i);
/** Whether a play button says it is playing (aria-pressed="true"). */
const pressed = async (el) => (await el.getAttribute("aria-pressed")) === "true";

/** The shown play button of widget `i` (the transport's or, without controls, the mini bar's). */
async function play(page, i = 0) {
  const el = await page.widget((el) => [...el.shadowRoot.querySelectorAll('[data-act="play"]')].find((b) => b.getClientRects().length > 0), i);
  assert.ok(el, `widget ${i} shows a play button`);
  return el;
}

/** Mean relative luminance (0 black … 1 white) of the screenshot inside `rect` (CSS px). */
function luminance(shot, rect, dpr) {
  let sum = 0, n = 0;
  for (let y = Math.round(rect.top * dpr); y < Math.min(shot.height, (rect.top + rect.height) * dpr); y += 2)
    for (let x = Math.round(rect.left * dpr); x < Math.min(shot.width, (rect.left + rect.width) * dpr); x += 2) {
      const i = (y * shot.width + x) * 4;
      sum += (0.2126 * shot.rgba[i] + 0.7152 * shot.rgba[i + 1] + 0.0722 * shot.rgba[i + 2]) / 255;
      n++;
    }
  return sum / n;
}

for (const path of ["/index.html", "/textbook.html", "/embed.html?autoplay", "/csp/textbook.html"]) {
  test(`${path} loads with no page error, every canvas drawn, scrolled to the end`, async (page) => {
    await page.goto(path);
    await page.ready();
    await page.eval(() => scrollTo(0, document.scrollingElement.scrollHeight));
    const blanks = () =>
      page.eval(() =>
        [...document.querySelectorAll("washing-machine-sim")].flatMap((el, i) =>
        [...el.shadowRoot.querySelectorAll("canvas")]
          .filter((c) => c.getClientRects().length > 0)
          .filter((c) => {
            const px = c.getContext("2d").getImageData(0, 0, c.width, c.height).data;
            for (let k = 3; k < px.length; k += 4) if (px[k] !== 0) return false;
            return true;
          })
          .map((c) => `widget ${i}: ${c.getAttribute("aria-label")}`),
        ),
      );
    // Each widget scrolled into view sizes and paints its canvases within a few frames of its own.
    await page.frames(10);
    let blank = await blanks();
    for (let tries = 0; blank.length && tries < 20; tries++) {
      await page.frames(5);
      blank = await blanks();
    }
    assert.deepEqual(blank, [], "canvases with nothing drawn, after 110 frames");
  });
}

// Issue 20, item 4: a page whose policy forbids WebAssembly gets the fix in
// words, in every engine's own phrasing of the refusal (Firefox says
// "call to WebAssembly.instantiateStreaming() blocked by CSP").
test("under a CSP without 'wasm-unsafe-eval' the widget names the directive to add", async (page) => {
  await page.goto("/csp-no-wasm/index.html");
  const text = await page.until(() => document.querySelector("washing-machine-sim")?.shadowRoot?.querySelector(".error")?.textContent, { what: "the widget's message", failOnErrors: false });
  assert.match(text, /'wasm-unsafe-eval'/, text);
  assert.match(text, /script-src/, text);
}, { expectErrors: true });

test("Play and Pause stop and resume simulated time", async (page) => {
  await page.goto("/index.html?preset=resonance");
  await page.ready();
  await page.until(() => document.querySelector("washing-machine-sim").sim.time > 0.05, { what: "time to advance while playing" });
  const button = await play(page);
  assert.equal(await pressed(button), true, "playing");
  await button.click();
  assert.equal(await pressed(button), false, "paused");
  const t = await simTime(page);
  await page.frames(10);
  assert.equal(await simTime(page), t, "time stands still while paused");
  await button.click();
  assert.equal(await pressed(button), true, "playing again");
  await page.until((t) => document.querySelector("washing-machine-sim").sim.time > t, { args: [t], what: "time to advance again" });
});

test("dragging the drum-speed slider and typing a damping value set the model and its readouts", async (page) => {
  await page.goto("/index.html?preset=below");
  await page.ready();
  await (await play(page)).click(); // pause: the readouts then change only through the controls
  const before = await page.widget((el) => ({ speed: el.sim.params().drumSpeed, r: el.shadowRoot.querySelector('[data-out="r"]').textContent }));
  const slider = await page.part('.field[data-key="drumSpeed"] input[type="range"]');
  await page.driver.executeScript("arguments[0].scrollIntoView({ block: 'center' })", slider);
  const { width } = await slider.getRect();
  // Press on the thumb's side of the track, drag a third of the track to the right, release.
  await page.actions().move({ origin: slider, x: Math.round(-width / 2 + 8), y: 0 }).press().move({ origin: slider, x: Math.round(-width / 6), y: 0, duration: 200 }).release().perform();
  const after = await page.widget((el) => ({ speed: el.sim.params().drumSpeed, r: el.shadowRoot.querySelector('[data-out="r"]').textContent, range: el.shadowRoot.querySelector('.field[data-key="drumSpeed"] input[type="range"]').value }));
  assert.ok(after.speed > before.speed * 1.2, `the drag raised the drum speed (${before.speed} → ${after.speed} rad/s)`);
  assert.notEqual(after.r, before.r, "the frequency-ratio readout followed");

  const box = await page.part('.field[data-key="damping"] .num input');
  await box.clear();
  await box.sendKeys("300", Key.ENTER);
  const typed = await page.widget((el) => ({ c: el.sim.params().damping, zeta: el.shadowRoot.querySelector('[data-out="zeta"]').textContent, d: el.sim.derived().dampingRatio }));
  assert.equal(typed.c, 300);
  assert.match(typed.zeta, /\d/);
  assert.ok(Math.abs(Number(typed.zeta.replace(/[^\d.]/g, "")) - typed.d) <= 0.01 * typed.d + 0.0005, `ζ readout ${typed.zeta} for ζ = ${typed.d}`);
});

test("choosing a preset from the menu loads it", async (page) => {
  await page.goto("/index.html");
  await page.ready();
  await (await play(page)).click();
  for (const name of ["beats", "hop", "spinup"]) {
    await (await page.part('[data-act="preset"]')).click();
    await (await page.part(`[data-act="preset"] option[value="${name}"]`)).click();
    await page.until((name) => document.querySelector("washing-machine-sim").preset === name, { args: [name], what: `preset ${name}` });
    const got = await page.widget((el) => ({ note: el.shadowRoot.querySelector("[data-note]").textContent, params: el.sim.params() }));
    // The note as read: "ω_n" may be set as ω with a subscript n.
    const read = (t) => t.replace(/_\{([^}]*)\}|_/g, "$1").replace(/\s+/g, " ");
    assert.equal(read(got.note), read(PRESETS[name].note));
    for (const [k, v] of Object.entries(PRESETS[name].params)) assert.equal(got.params[k], v, `${name}: ${k}`);
  }
});

test("the textbook page's figures run, pause and take input independently", async (page) => {
  await page.goto("/textbook.html");
  await page.ready();
  // Figures 9.7 to 9.9 open the page; the later ones (9.10 onwards) follow.
  assert.ok((await page.eval(() => document.querySelectorAll("washing-machine-sim").length)) >= 3);
  // Figure 9.7: autoplay, mini bar only.
  const mini = await play(page, 0);
  await page.driver.executeScript("arguments[0].scrollIntoView({ block: 'center' })", mini);
  await page.until(() => document.querySelector("washing-machine-sim").sim.time > 0, { what: "figure 9.7 to run" });
  assert.equal(await pressed(mini), true, "figure 9.7 plays");
  await mini.click();
  assert.equal(await pressed(mini), false, "figure 9.7 paused");
  const t0 = await simTime(page, 0);
  // Figure 9.9: paused until Play; its damping box is one of the two sliders it keeps.
  const params0 = JSON.stringify(await page.widget((el) => el.sim.params(), 0));
  const third = await play(page, 2);
  await page.driver.executeScript("arguments[0].scrollIntoView({ block: 'center' })", third);
  assert.equal(await simTime(page, 2), 0);
  await third.click();
  await page.until(() => document.querySelectorAll("washing-machine-sim")[2].sim.time > 0.1, { what: "figure 9.9 to run after Play" });
  const damping = await page.part('.field[data-key="damping"] .num input', 2);
  await damping.clear();
  await damping.sendKeys("150", Key.ENTER);
  assert.equal(await page.widget((el) => el.sim.params().damping, 2), 150);
  assert.equal(await page.widget((el) => getComputedStyle(el.shadowRoot.querySelector('.field[data-key="stiffness"]')).display, 2), "none");
  assert.equal(JSON.stringify(await page.widget((el) => el.sim.params(), 0)), params0, "figure 9.7 kept its parameters");
  assert.equal(await simTime(page, 0), t0, "figure 9.7 stayed paused");
  // Figure 9.8 (chart and response, autoplay) drew its spin-up.
  await page.driver.executeScript("arguments[0].scrollIntoView({ block: 'center' })", await page.eval(() => document.querySelectorAll("washing-machine-sim")[1]));
  await page.until(() => document.querySelectorAll("washing-machine-sim")[1].sim.time > 0, { what: "figure 9.8 to run" });
});

for (const path of ["/index.html", "/textbook.html"]) {
  test(`${path} at phone width (a 390 px frame): stacked panels, nothing wider than the screen`, async (page) => {
    await page.goto(`/__engines/phone.html?src=${encodeURIComponent(path)}`);
    await page.frame(await page.eval(() => document.getElementById("phone")));
    await page.ready();
    const m = await page.eval(() => {
      // The layout width: 390 px less a classic scrollbar where the engine draws one (Firefox).
      const vw = document.documentElement.clientWidth;
      const wide = [];
      for (const el of document.querySelectorAll("washing-machine-sim"))
        for (const p of el.shadowRoot.querySelectorAll(".panel")) {
          const r = p.getBoundingClientRect();
          if (r.width && (r.left < -0.5 || r.right > vw + 0.5)) wide.push(`${p.className}: ${r.left.toFixed(0)}–${r.right.toFixed(0)}`);
        }
      // Stacked: no two panels of a widget side by side.
      const side = [];
      for (const el of document.querySelectorAll("washing-machine-sim")) {
        const shown = [...el.shadowRoot.querySelectorAll(".panel")].map((p) => [p.className, p.getBoundingClientRect()]).filter(([, r]) => r.width > 0 && r.height > 0);
        for (const [a, ra] of shown) for (const [b, rb] of shown) if (a < b && ra.top < rb.bottom - 1 && rb.top < ra.bottom - 1) side.push(`${a} beside ${b}`);
      }
      return { vw, iw: innerWidth, scroll: document.scrollingElement.scrollWidth, wide, side };
    });
    assert.equal(m.iw, 390);
    assert.ok(m.scroll <= m.vw, `the page scrolls sideways: ${m.scroll} px wide`);
    assert.deepEqual(m.wide, [], "panels sticking out of the 390 px screen");
    assert.deepEqual(m.side, [], "panels side by side at phone width");
  });
}

test("a host page's dark theme turns the widget dark, and back", async (page) => {
  await page.goto("/index.html?preset=resonance");
  await page.ready();
  const rect = await page.eval(() => {
    const r = document.querySelector("washing-machine-sim").shadowRoot.querySelector(".scene").getBoundingClientRect();
    return { left: r.left, top: r.top, width: r.width, height: r.height, dpr: devicePixelRatio };
  });
  // Painted and on screen, as the dark one below: the first frame drawn is
  // not yet in the window's picture (WebKitGTK once read 0.54 here, in about a dozen runs).
  await page.frames(3);
  const light = luminance(await page.screenshot(), rect, rect.dpr);
  await page.eval(() => document.documentElement.setAttribute("data-theme", "dark"));
  await page.until(() => document.querySelector("washing-machine-sim").theme === "dark", { what: "the widget to follow the host's theme" });
  await page.frames(3); // repainted in it
  const dark = luminance(await page.screenshot(), rect, rect.dpr);
  await page.eval(() => document.documentElement.setAttribute("data-theme", "light"));
  await page.until(() => document.querySelector("washing-machine-sim").theme === "light", { what: "the widget to turn light again" });
  assert.ok(light > 0.6, `the light scene is light (mean luminance ${light.toFixed(2)})`);
  assert.ok(dark < 0.35, `the dark scene is dark (mean luminance ${dark.toFixed(2)})`);
});

test("embed.html in an LMS's frame tells its height and runs", async (page) => {
  await page.goto("/__engines/host.html");
  await page.frame(await page.eval(() => document.getElementById("figure")));
  await page.ready();
  await page.top();
  // The height settles once the widget has its layout; then the frame is exactly as tall as its document.
  let h = 0;
  for (let i = 0; i < 40; i++) {
    await page.frames(8);
    const now = await page.eval(() => (Math.abs(document.getElementById("figure").getBoundingClientRect().height - window.lastHeight) < 1 ? window.lastHeight : 0));
    if (now && now === h) break;
    h = now;
  }
  assert.ok(h > 300, `the frame took the posted height (${h} px)`);
  await page.frame(await page.eval(() => document.getElementById("figure")));
  const inner = await page.eval(() => ({ doc: document.documentElement.getBoundingClientRect().height, scroll: document.scrollingElement.scrollHeight, vh: innerHeight }));
  assert.ok(Math.abs(inner.doc - h) <= 1, `posted ${h} px for a document ${inner.doc} px tall`);
  assert.ok(inner.scroll <= inner.vh + 1, `the frame needs no scrollbar (${inner.scroll} px of content in ${inner.vh} px)`);
  await page.until(() => document.querySelector("washing-machine-sim").sim.time > 0.05, { what: "the framed widget to play" });
});

test("a hostile link is refused with a visible message, and nothing it carries runs", async (page) => {
  await page.goto(`/index.html?onmouseover=alert(1)&ONCLICK=alert(2)&preset=${encodeURIComponent("<img src=x onerror=alert(3)>")}&stiffness=-3`);
  await page.ready();
  const notice = await page.driver.findElement({ id: "url-problems" });
  assert.ok(await notice.isDisplayed(), "the page shows what it ignored");
  const said = await notice.getText();
  for (const k of ["onmouseover", "ONCLICK"]) assert.ok(said.includes(`"${k}"`), `the notice names "${k}": ${said}`);
  const error = await page.part(".error");
  assert.ok(await error.isDisplayed(), "the widget shows its problems");
  const problems = await error.getText();
  assert.ok(problems.includes('unknown preset "<img src=x onerror=alert(3)>"'), problems);
  assert.ok(problems.includes('Stiffness k: "-3" is out of range'), problems);
  // Hover and click on the widget: an alert would stop the next command with "unexpected alert open".
  const host = await page.eval(() => document.querySelector("washing-machine-sim"));
  await page.actions().move({ origin: host }).click().perform();
  await page.frames(6);
  const after = await page.widget((el) => ({ attrs: el.getAttributeNames(), imgs: el.shadowRoot.querySelectorAll("img").length, t: el.sim.time }));
  assert.deepEqual(after.attrs.filter((n) => n.startsWith("on") || n === "style"), []);
  assert.equal(after.imgs, 0);
  assert.ok(after.t > 0, "the widget still runs");
});

test("hostile attributes are refused in their own widget, which says so; the others run", async (page) => {
  await page.goto("/__engines/attributes.html");
  await page.ready();
  const shown = [];
  for (let i = 0; i < 3; i++) {
    const error = await page.part(".error", i);
    shown.push((await error.isDisplayed()) ? await error.getText() : "");
  }
  assert.ok(shown[0].includes('unknown preset "__proto__"'), shown[0]);
  assert.ok(shown[1].includes('time-scale="1e-322" must be from 0.001 to 1'), shown[1]);
  assert.ok(shown[2].includes('Stiffness k: "-3" is out of range'), shown[2]);
  const t0 = await page.eval(() => [...document.querySelectorAll("washing-machine-sim")].map((el) => el.sim.time));
  await page.until((t0) => [...document.querySelectorAll("washing-machine-sim")].every((el, i) => el.sim.time > t0[i]), { args: [t0], what: "all three widgets to keep running" });
});

// Issue 20, item 2: in a container that sizes itself to its content (a
// centred flex row or column, a centred grid, a table cell, a float,
// Bootstrap's inline-block .figure) the widget takes a sensible width of
// its own, 720 px or the room there is, where it used to be 2 px wide; in a
// plain block it still fills the column.
for (const width of [1280, 390]) {
  test(`in shrink-to-fit containers at ${width} px the widget is min(720 px, the room) wide, and fills a plain block`, async (page) => {
    await page.size(width, 900);
    await page.goto("/__engines/containers.html");
    await page.ready();
    const { rows, scrollbar } = await page.eval(() => ({
      rows: [...document.querySelectorAll("section")].map((s) => ({
        what: s.dataset.case,
        room: s.getBoundingClientRect().width,
        got: s.querySelector("washing-machine-sim").getBoundingClientRect().width,
      })),
      scrollbar: innerWidth - document.documentElement.clientWidth,
    }));
    // A plain block and a <figure> (a block too) are not shrink-to-fit: the widget fills them.
    const fills = (r) => r.what === "a plain block" || r.what === "a figure";
    // In a table cell and an inline-block the room is itself sized by the
    // content, so max-width: 100% cannot bound it; 100vw does, and 100vw
    // counts a classic scrollbar (desktop Firefox: 12 px; none on phones).
    const cyclic = (r) => r.what === "a table cell" || r.what === "Bootstrap's .figure";
    const off = rows.filter((r) => {
      const want = fills(r) ? r.room : Math.min(720, r.room);
      return cyclic(r) && r.room < 720 ? !(r.got >= want - 1 && r.got <= want + scrollbar + 1) : Math.abs(r.got - want) > 1;
    });
    assert.deepEqual(off.map((r) => `${r.what}: ${r.got.toFixed(1)} px in ${r.room.toFixed(1)} px`), [], "widths");
  });
}

// Issue 20, item 6, in every engine: the page that frames embed.html steers
// it with commands and hears the replies (tests/e2e/readme.spec.mjs checks
// the rest, cross-origin, in Chromium).
test("a parent page steers embed.html: commands, replies and state", async (page) => {
  await page.goto("/__engines/host.html");
  await page.frame(await page.eval(() => document.getElementById("figure")));
  await page.ready();
  await page.top();
  await page.eval(() => {
    window.replies = [];
    addEventListener("message", (e) => e.data?.type === "washing-machine-sim:reply" && window.replies.push(e.data));
    const send = (id, command, value) => document.getElementById("figure").contentWindow.postMessage({ type: "washing-machine-sim:command", id, command, value }, "*");
    send(1, "pause");
    send(2, "setParams", { damping: 321 });
    send(3, "setParams", { damping: -1 });
    send(4, "getState");
  });
  const replies = await page.until(() => window.replies.length >= 4 && window.replies, { what: "four replies" });
  assert.deepEqual(replies.map((r) => [r.id, r.ok]), [[1, true], [2, true], [3, false], [4, true]]);
  assert.equal(replies[3].state.params.damping, 321);
  assert.equal(replies[3].state.playing, false);
  assert.match(replies[2].error, /damping/);
});
