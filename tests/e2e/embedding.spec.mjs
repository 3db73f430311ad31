// Issue 7, embedding where textbooks live: strict CSP and Trusted Types, the
// host API, the embed page and the single file, host CSS, RTL, theme, print
// and fallback content. The test server (scripts/serve.mjs) serves dist/ under
// /csp/ with the strict policy as a real header, and under /csp-no-wasm/
// without 'wasm-unsafe-eval'.
import { test, expect, ready, frames } from "./support.mjs";
import { resolve } from "node:path";
import { pathToFileURL } from "node:url";

/** Collects CSP violations, uncaught errors and console errors from every frame of the page. */
async function watch(page) {
  const seen = { violations: [], errors: [] };
  page.on("pageerror", (e) => seen.errors.push(String(e)));
  page.on("console", (m) => m.type() === "error" && seen.errors.push(m.text()));
  await page.exposeFunction("__wmsViolation", (v) => seen.violations.push(v));
  await page.addInitScript(() => {
    document.addEventListener("securitypolicyviolation", (e) =>
      /** @type {any} */ (window).__wmsViolation(`${e.violatedDirective} blocked ${e.blockedURI || "(inline)"} at ${e.sourceFile}:${e.lineNumber}`),
    );
  });
  return seen;
}

/** The page's (first) iframe's Frame, once it is attached. */
async function innerFrame(page) {
  const frame = await (await page.waitForSelector("iframe")).contentFrame();
  if (!frame) throw new Error("the iframe has no frame");
  return frame;
}
const times = (frame) => frame.$$eval("washing-machine-sim", (all) => all.map((el) => el.sim.time));

test.describe("3. strict CSP and Trusted Types", () => {
  for (const path of ["index.html", "textbook.html", "embed.html?autoplay"]) {
    test(`${path} under the strict policy: no violation, styled, and it animates`, async ({ page }) => {
      const seen = await watch(page);
      const response = await page.goto(`/csp/${path}`);
      expect(response.headers()["content-security-policy"]).toContain("require-trusted-types-for 'script'");
      await ready(page);
      const t0 = await times(page);
      const playing = await page.$$eval("washing-machine-sim", (all) => all.map((el) => el.playing && el.visible)); // off-screen widgets rest
      // Each playing widget's own frames move it on, under this policy too.
      await expect.poll(async () => (await times(page)).every((t, i) => !playing[i] || t > t0[i]), { message: "every playing widget moves on" }).toBe(true);
      expect(playing.some(Boolean)).toBe(true);
      // The adopted stylesheet applied: real colours, canvases sized by CSS (not 300 × 150).
      const look = await page.locator("washing-machine-sim").first().evaluate((el) => {
        const c = el.shadowRoot.querySelector("canvas:not([hidden])");
        return { bg: el.colors.bg, styleElements: el.shadowRoot.querySelectorAll("style").length, w: c.clientWidth, h: c.clientHeight };
      });
      expect(look.bg).not.toBe("#888");
      expect(look.styleElements).toBe(0);
      expect([look.w, look.h]).not.toEqual([300, 150]);
      expect(seen.violations).toEqual([]);
      expect(seen.errors).toEqual([]);
    });
  }

  test("without 'wasm-unsafe-eval' the widget names the directive to add", async ({ page }) => {
    const seen = await watch(page);
    await page.goto("/csp-no-wasm/index.html");
    const error = page.locator("washing-machine-sim").first().locator(".error");
    await expect(error).toContainText("'wasm-unsafe-eval'");
    await expect(error).toContainText("script-src");
    // The only violation is the wasm compilation itself.
    expect(seen.violations.every((v) => v.startsWith("script-src") && v.includes("wasm-eval"))).toBe(true);
  });
});

test.describe("8. host API: setParams, params, play, pause, reset", () => {
  test("wms-state reports preset, parameters, time and play state: on each change, four times a second while playing, never while paused", async ({ page }) => {
    await page.addInitScript(() => {
      /** @type {any} */ (window).states = [];
      document.addEventListener("wms-ready", () => /** @type {any} */ (window).states.push("ready"));
      document.addEventListener("wms-state", (e) => /** @type {any} */ (window).states.push(/** @type {CustomEvent} */ (e).detail));
    });
    await page.goto("/index.html?preset=below");
    await ready(page);
    const w = page.locator("washing-machine-sim");
    await w.evaluate((el) => el.pause());
    const first = await page.evaluate(() => window.states);
    expect(first[0]).toBe("ready"); // none before it
    const last = first.at(-1);
    expect(last).toMatchObject({ preset: "below", playing: false });
    expect(last.params.damping).toBe(await w.evaluate((el) => el.params().damping));
    const count = () => page.evaluate(() => window.states.length);
    // A change: one state with the new value.
    const n0 = await count();
    await w.evaluate((el) => el.setParams({ damping: 123 }));
    expect(await count()).toBe(n0 + 1);
    expect((await page.evaluate(() => window.states.at(-1))).params.damping).toBe(123);
    // Paused, frames go by and nothing is said.
    await frames(page, 20);
    expect(await count()).toBe(n0 + 1);
    // Playing: 60 frames of its own loop body, one second, say four states with the time rising.
    await w.evaluate((el) => el.play());
    expect((await page.evaluate(() => window.states.at(-1))).playing).toBe(true);
    const run = await w.evaluate((el) => {
      el.pause();
      el.setPlaying(true); // playing, and only these frames move it (the loop cannot run inside this call)
      const k = /** @type {any} */ (window).states.length;
      for (let i = 1; i <= 60; i++) el.frame(1 / 60, { readouts: i % 15 === 0, words: i % 60 === 0 });
      el.pause();
      return /** @type {any} */ (window).states.slice(k);
    });
    // Four on the readout clock, then the pause's own.
    expect(run.map((s) => s.playing)).toEqual([true, true, true, true, false]);
    const times = run.map((s) => s.time);
    expect(times.slice(0, 4).every((t, i) => i === 0 || t > times[i - 1])).toBe(true);
    expect(times[4]).toBe(times[3]);
  });

  // Issue 20, item 6: what the widget says is wrong reaches the host page as
  // an event too, with the same words: a refused attribute, a stop, a wasm
  // that may not load.
  test("wms-error carries the widget's message: a refused attribute, and a page whose CSP forbids wasm", async ({ page }) => {
    await page.addInitScript(() => {
      /** @type {any} */ (window).errorsSeen = [];
      document.addEventListener("wms-error", (e) => /** @type {any} */ (window).errorsSeen.push(/** @type {CustomEvent} */ (e).detail.message));
    });
    await page.goto("/index.html?preset=below");
    await ready(page);
    expect(await page.evaluate(() => window.errorsSeen)).toEqual([]);
    await page.locator("washing-machine-sim").evaluate((el) => el.setAttribute("stiffness", "-3"));
    await expect.poll(() => page.evaluate(() => window.errorsSeen.length), { message: "a wms-error for stiffness=-3" }).toBe(1);
    const [said] = await page.evaluate(() => window.errorsSeen);
    expect(said).toContain("stiffness");
    expect(said).toContain("-3");
    expect(await page.locator("washing-machine-sim .error").first().textContent()).toContain(said.split(":")[0]);
    await page.goto("/csp-no-wasm/index.html");
    await expect.poll(() => page.evaluate(() => window.errorsSeen), { message: "a wms-error for the blocked wasm" }).toEqual([expect.stringContaining("'wasm-unsafe-eval'")]);
  });

  test("setParams applies mid-run like a slider, without a restart, and refuses a bad set whole", async ({ page }) => {
    const seen = await watch(page);
    await page.goto("/index.html?preset=below");
    await ready(page);
    const w = page.locator("washing-machine-sim");
    await expect.poll(() => w.evaluate((el) => el.sim.time)).toBeGreaterThan(0.2);
    const changes = await w.evaluate((el) => {
      const events = [];
      el.addEventListener("wms-change", () => events.push("wms-change"));
      el.pause();
      const before = { t: el.sim.time, y: el.sim.displacement, zeta: el.shadowRoot.querySelector('[data-out="zeta"]').textContent };
      el.setParams({ damping: 300, drumSpeed: 30 });
      const after = { t: el.sim.time, y: el.sim.displacement, zeta: el.shadowRoot.querySelector('[data-out="zeta"]').textContent };
      const p = el.params();
      let refusal = "";
      try {
        el.setParams({ damping: 50, stifness: 1 });
      } catch (e) {
        refusal = e.message;
      }
      return { before, after, p, refusal, damping: el.params().damping, box: el.shadowRoot.querySelector('.field[data-key="damping"] input[type="text"]').value, events };
    });
    expect(changes.after.t).toBe(changes.before.t); // no restart
    expect(changes.after.y).toBe(changes.before.y); // the motion is continuous
    expect(changes.after.zeta).not.toBe(changes.before.zeta); // readouts follow
    expect(changes.p).toMatchObject({ damping: 300, drumSpeed: 30 });
    expect(changes.refusal).toContain('did you mean "stiffness"');
    expect(changes.damping).toBe(300); // all or nothing
    expect(changes.box).toBe("300"); // the number box shows it, as after a slider
    expect(changes.events).toEqual([]); // wms-change is for a student's changes only
    expect(seen.errors).toEqual([]);
  });

  test("play, pause and reset", async ({ page }) => {
    await page.goto("/index.html?preset=resonance");
    await ready(page);
    const w = page.locator("washing-machine-sim");
    const t = () => w.evaluate((el) => el.sim.time);
    await w.evaluate((el) => el.pause());
    await expect(w.locator('[data-act="play"]:visible')).toHaveText("Play");
    const parked = await t();
    await frames(page, 6);
    expect(await t()).toBe(parked);
    await w.evaluate((el) => el.play());
    await expect(w.locator('[data-act="play"]:visible')).toHaveAttribute("aria-pressed", "true");
    await expect.poll(t).toBeGreaterThan(parked);
    await w.evaluate((el) => {
      el.pause();
      el.reset();
    });
    expect(await t()).toBe(0);
    await expect(w.locator('[data-act="play"]:visible')).toHaveText("Play");
  });

  test("calls made before the wasm has loaded are applied when it starts", async ({ page }) => {
    await page.goto("/index.html");
    await ready(page);
    const r = await page.evaluate(async () => {
      const el = /** @type {any} */ (document.createElement("washing-machine-sim"));
      el.setAttribute("preset", "above");
      el.setParams({ damping: 222 });
      el.play();
      const early = el.params();
      document.body.append(el);
      await new Promise((ok) => el.addEventListener("wms-ready", ok, { once: true }));
      return { early, damping: el.params().damping, playing: el.playing };
    });
    expect(r).toEqual({ early: null, damping: 222, playing: true });
  });
});

// The host snippet the README gives for an iframe (section "Embedding").
const RESIZE_SNIPPET = `<script>
  addEventListener("message", (e) => {
    if (e.data?.type !== "washing-machine-sim:resize") return;
    for (const f of document.querySelectorAll("iframe"))
      if (f.contentWindow === e.source) f.style.height = e.data.height + "px";
  });
</script>`;

/** Serves `html` at `path` on the test origin (a host page of the test's own). */
async function host(page, path, html) {
  await page.route(`**${path}`, (route) => route.fulfill({ contentType: "text/html", body: html }));
  await page.goto(path);
}

test.describe("1. the embed page in an iframe", () => {
  for (const width of [320, 480, 800]) {
    test(`at ${width} px the posted heights fit the content, with no inner scrollbar`, async ({ page }) => {
      const seen = await watch(page);
      await page.addInitScript(() => {
        /** @type {any} */ (window).__posted = [];
        addEventListener("message", (e) => e.data?.type === "washing-machine-sim:resize" && /** @type {any} */ (window).__posted.push(e.data.height));
      });
      await host(
        page,
        `/host-embed-${width}.html`,
        `<!doctype html><meta charset="utf-8"><title>host</title><body style="margin:0">
<iframe src="/embed.html?preset=spinup&amp;autoplay" title="Washing machine" style="width:${width}px; height:200px; border:0; display:block"></iframe>
${RESIZE_SNIPPET}`,
      );
      const frame = page.frameLocator("iframe");
      const inner = await innerFrame(page);
      await ready(inner);
      // Settled: the frame is as tall as the last posted height, and that is the content's height.
      await expect
        .poll(async () => {
          const posted = await page.evaluate(() => /** @type {any} */ (window).__posted.at(-1));
          const frameHeight = await page.locator("iframe").evaluate((f) => f.getBoundingClientRect().height);
          const content = await inner.evaluate(() => Math.ceil(document.documentElement.getBoundingClientRect().height));
          return posted === frameHeight && posted === content;
        })
        .toBe(true);
      const view = await inner.evaluate(() => ({
        scrollbar: innerWidth - document.documentElement.clientWidth,
        overflow: document.documentElement.scrollHeight - innerHeight,
        widget: document.querySelector("washing-machine-sim").getBoundingClientRect().width,
      }));
      expect(view).toEqual({ scrollbar: 0, overflow: 0, widget: width });
      await expect(frame.locator("washing-machine-sim canvas").first()).toBeVisible();
      expect(seen.errors).toEqual([]);
    });
  }

  test("the query string sets preset, panels, parameters and view; unknown keys are shown, not applied", async ({ page }) => {
    await page.goto("/embed.html?preset=above&panels=scene+chart&damping=150&timeScale=0.5&onclick=alert(1)");
    await ready(page);
    const w = page.locator("washing-machine-sim");
    expect(await w.evaluate((el) => [el.preset, el.params().damping, el.timeScale, el.getAttribute("onclick")])).toEqual(["above", 150, 0.5, null]);
    await expect(w.locator('[data-panel="response"]')).toBeHidden();
    await expect(page.locator("#url-problems")).toContainText('"onclick"');
    // The widget alone: the page's one heading is for screen readers only (axe's page-has-heading-one), not shown.
    expect(await page.locator("main > h1").evaluate((e) => e.getBoundingClientRect().height)).toBeLessThanOrEqual(1);
    expect(await page.evaluate(() => getComputedStyle(document.body).backgroundColor)).toBe("rgba(0, 0, 0, 0)");
  });
});

test.describe("2. the single file", () => {
  /** Every request the page makes, in order (the first is the document). */
  const requests = (page) => {
    const seen = [];
    page.on("request", (r) => seen.push(r.url()));
    return seen;
  };

  test('in <iframe sandbox="allow-scripts"> it animates with no request after the document', async ({ page, baseURL }) => {
    const seen = await watch(page);
    const urls = requests(page);
    await host(
      page,
      "/host-sandbox.html",
      `<!doctype html><meta charset="utf-8"><title>host</title>
<iframe sandbox="allow-scripts" src="/washing-machine-sim.html?preset=resonance&amp;autoplay" title="Washing machine" style="width:700px; height:900px; border:0"></iframe>`,
    );
    const inner = await innerFrame(page);
    await ready(inner);
    const origin = await inner.evaluate(() => origin);
    expect(origin).toBe("null"); // really sandboxed
    const t0 = (await times(inner))[0];
    await expect.poll(async () => (await times(inner))[0]).toBeGreaterThan(t0);
    await frames(page, 6); // room for any late request
    expect(urls).toEqual([`${baseURL}/host-sandbox.html`, `${baseURL}/washing-machine-sim.html?preset=resonance&autoplay`]);
    expect(seen.errors).toEqual([]);
  });

  test("opened from file:// it animates with no request after the document", async ({ page }) => {
    const file = pathToFileURL(resolve(process.env.WMS_DIST ?? "dist", "washing-machine-sim.html")).href;
    const urls = requests(page);
    await page.goto(`${file}?preset=spinup&autoplay`);
    await ready(page);
    await expect.poll(async () => (await times(page))[0]).toBeGreaterThan(0.1);
    await frames(page, 6); // room for any late request
    expect(urls).toEqual([`${file}?preset=spinup&autoplay`]);
    await expect(page.locator("washing-machine-sim canvas").first()).toBeVisible();
  });
});

/**
 * The fraction of pixels that differ (any channel by more than 24 of 255)
 * between two PNG screenshots, decoded by the browser itself; 1 if their
 * sizes differ.
 */
async function pixelDiff(page, a, b) {
  return page.evaluate(
    async ([a, b]) => {
      const decode = async (b64) => {
        const bytes = Uint8Array.from(atob(b64), (c) => c.charCodeAt(0));
        const img = await createImageBitmap(new Blob([bytes], { type: "image/png" }));
        const c = new OffscreenCanvas(img.width, img.height);
        const ctx = /** @type {OffscreenCanvasRenderingContext2D} */ (c.getContext("2d"));
        ctx.drawImage(img, 0, 0);
        return ctx.getImageData(0, 0, img.width, img.height);
      };
      const [x, y] = [await decode(a), await decode(b)];
      if (x.width !== y.width || x.height !== y.height) return { size: [`${x.width}×${x.height}`, `${y.width}×${y.height}`], fraction: 1 };
      let differ = 0;
      for (let i = 0; i < x.data.length; i += 4) {
        if (Math.max(...[0, 1, 2, 3].map((k) => Math.abs(x.data[i + k] - y.data[i + k]))) > 24) differ++;
      }
      return { size: [`${x.width}×${x.height}`], fraction: differ / (x.width * y.height) };
    },
    [a.toString("base64"), b.toString("base64")],
  );
}

test.describe("4. isolation from the host page", () => {
  const HOSTS = {
    plain: { html: "", css: "" },
    hostile: {
      html: "",
      css: `* { box-sizing: content-box; margin: 10px; font-size: 24px; line-height: 2 }
html { font-size: 20px; } body { font-family: Georgia, serif; letter-spacing: 0.1em; word-spacing: 0.4em; text-align: center;
  text-transform: uppercase; font-style: italic; font-weight: 700; color: #f0f; white-space: pre; text-indent: 3em; font-variant: small-caps; }
button, input, select { font: inherit; margin: 0; border-radius: 0; } [hidden] { display: block !important; }
canvas { width: 100% !important; height: auto !important; } h3 { font-size: 3rem; } dl, dd { margin: 0 0 1rem; }`,
    },
    rtl: { html: ' dir="rtl"', css: "body { text-align: right; }" },
  };
  const page_ = (name) => {
    const h = HOSTS[name];
    return `<!doctype html><html lang="en"${h.html}><meta charset="utf-8"><title>${name} host</title>
<style>washing-machine-sim { width: 760px; } ${h.css}</style>
<p>Some host text, ${name}.</p>
<washing-machine-sim preset="resonance"></washing-machine-sim>
<script type="module" src="/washing-machine-sim.js"></script>`;
  };
  /** The widget at t = 0, paused, after its first frame and readouts. */
  const shoot = async (page, name) => {
    await host(page, `/host-${name}.html`, page_(name));
    await ready(page);
    await frames(page, 6);
    return page.locator("washing-machine-sim").screenshot({ animations: "disabled", caret: "hide" });
  };

  for (const name of ["hostile", "rtl"]) {
    test(`a ${name} host changes nothing inside the widget`, async ({ page }) => {
      const plain = await shoot(page, "plain");
      const other = await shoot(page, name);
      const diff = await pixelDiff(page, plain, other);
      // Font hinting at different page offsets may move a few pixels; a leak of
      // font, line height, spacing or direction changes thousands.
      expect(diff.size.length, `sizes ${diff.size.join(" vs ")}`).toBe(1);
      expect(diff.fraction).toBeLessThan(0.002);
      const dirs = await page.locator("washing-machine-sim").evaluate((el) =>
        [...el.shadowRoot.querySelectorAll("[data-out], canvas, input")].map((e) => getComputedStyle(e).direction),
      );
      expect(new Set(dirs)).toEqual(new Set(["ltr"]));
    });
  }
});

test.describe("5. theme", () => {
  const themed = (htmlAttrs, bodyAttrs, widgetAttrs = "", css = "") =>
    `<!doctype html><html lang="en" ${htmlAttrs}><meta charset="utf-8"><title>theme host</title>
<style>washing-machine-sim { width: 600px; } ${css}</style>
<body ${bodyAttrs}><washing-machine-sim preset="resonance" panels="scene chart" ${widgetAttrs}></washing-machine-sim>
<script type="module" src="/washing-machine-sim.js"></script>`;
  const look = (page) =>
    page.locator("washing-machine-sim").evaluate((el) => {
      const chart = el.shadowRoot.querySelector(".chart canvas").toDataURL();
      return { theme: el.theme, bg: el.colors.bg, panel: getComputedStyle(el.shadowRoot.querySelector(".panel")).backgroundColor, fg: el.colors.fg, chart };
    });

  test("auto follows the host's data-theme over the OS, and repaints when the host switches", async ({ page }) => {
    await page.emulateMedia({ colorScheme: "dark" });
    await host(page, "/theme-data.html", themed('data-theme="light"', ""));
    await ready(page);
    const light = await look(page);
    expect(light).toMatchObject({ theme: "light", bg: "#ffffff", panel: "rgb(245, 246, 248)" });
    await page.evaluate(() => (document.documentElement.dataset.theme = "dark"));
    await expect.poll(async () => (await look(page)).theme).toBe("dark");
    const dark = await look(page);
    expect(dark.bg).toBe("#161b22");
    expect(dark.fg).not.toBe(light.fg);
    expect(dark.panel).toBe("rgb(31, 38, 48)");
    expect(dark.chart).not.toBe(light.chart); // the canvas was redrawn in the new colours (the widget is paused)
    // data-theme="auto" is no decision: the OS (dark here) decides.
    await page.evaluate(() => (document.documentElement.dataset.theme = "auto"));
    await expect.poll(async () => (await look(page)).theme).toBe("dark");
    await page.emulateMedia({ colorScheme: "light" });
    await expect.poll(async () => (await look(page)).theme).toBe("light");
  });

  test('class="dark" and Furo\'s data-theme on <body> are markers too; theme="light" overrides them', async ({ page }) => {
    await host(page, "/theme-class.html", themed('class="dark"', ""));
    await ready(page);
    expect((await look(page)).theme).toBe("dark");
    await host(page, "/theme-furo.html", themed("", 'data-theme="dark"'));
    await ready(page);
    expect((await look(page)).theme).toBe("dark");
    await page.locator("washing-machine-sim").evaluate((el) => el.setAttribute("theme", "light"));
    expect((await look(page)).theme).toBe("light");
    await page.locator("washing-machine-sim").evaluate((el) => el.setAttribute("theme", "purple"));
    await expect(page.locator("washing-machine-sim .error")).toContainText('theme: unknown "purple"');
  });

  // Issue 20, item 7: the book tools a course may publish with mark their
  // dark mode in their own way: Quarto a class on <body>, PreTeXt a class on
  // <html>, MkDocs Material an attribute on <body> (and switch it at run time).
  test("Quarto's quarto-dark, PreTeXt's dark-mode and MkDocs Material's slate turn it dark; their light markers keep it light", async ({ page }) => {
    await page.emulateMedia({ colorScheme: "light" });
    for (const [name, htmlAttrs, bodyAttrs, want] of [
      ["quarto", "", 'class="quarto-dark"', "dark"],
      ["pretext", 'class="pretext dark-mode"', "", "dark"],
      ["mkdocs", "", 'data-md-color-scheme="slate"', "dark"],
      ["mkdocs-light", "", 'data-md-color-scheme="default"', "light"],
    ]) {
      await host(page, `/theme-${name}.html`, themed(htmlAttrs, bodyAttrs));
      await ready(page);
      expect((await look(page)).theme, name).toBe(want);
    }
    await page.emulateMedia({ colorScheme: "dark" });
    await host(page, "/theme-quarto-light.html", themed("", 'class="quarto-light"'));
    await ready(page);
    expect((await look(page)).theme, "quarto-light on a dark OS").toBe("light");
    // MkDocs Material's palette toggle rewrites the attribute: the widget follows.
    await page.emulateMedia({ colorScheme: "light" });
    await host(page, "/theme-mkdocs-toggle.html", themed("", 'data-md-color-scheme="default"'));
    await ready(page);
    await page.evaluate(() => document.body.setAttribute("data-md-color-scheme", "slate"));
    await expect.poll(async () => (await look(page)).theme).toBe("dark");
  });

  test("a host's --wms-* properties set its own palette; ?theme=dark works on the embed page", async ({ page }) => {
    await host(page, "/theme-palette.html", themed("", "", "", "washing-machine-sim { --wms-bg: #fdf6e3; --wms-accent: #268bd2; }"));
    await ready(page);
    expect(await page.locator("washing-machine-sim").evaluate((el) => [el.colors.bg, el.colors.accent])).toEqual(["#fdf6e3", "#268bd2"]);
    await page.goto("/embed.html?theme=dark");
    await ready(page);
    expect((await look(page)).theme).toBe("dark");
  });
});

test.describe("6. print", () => {
  test("printed: no controls, light colours on a dark OS, whole figures, and a still that is not t = 0", async ({ page }) => {
    await page.emulateMedia({ colorScheme: "dark" });
    await host(
      page,
      "/print-host.html",
      `<!doctype html><meta charset="utf-8"><title>print host</title><style>washing-machine-sim { width: 700px; }</style>
<washing-machine-sim preset="spinup"></washing-machine-sim>
<script type="module" src="/washing-machine-sim.js"></script>`,
    );
    await ready(page);
    const w = page.locator("washing-machine-sim");
    const state = () =>
      w.evaluate((el) => ({
        t: el.sim.time,
        bg: el.colors.bg,
        scene: el.shadowRoot.querySelector(".scene canvas").toDataURL(),
        trail: el.panels.response.plot.trail.n,
      }));
    const screen = await state();
    expect(screen.t).toBe(0);
    expect(screen.bg).toBe("#161b22");
    await page.emulateMedia({ media: "print", colorScheme: "dark" });
    await expect.poll(async () => (await state()).t).toBeGreaterThan(12); // after the 12 s spin-up
    const printed = await state();
    expect(printed.bg).toBe("#ffffff");
    expect(printed.trail).toBeGreaterThan(10); // the measured amplitude traced over the spin-up
    expect(printed.scene).not.toBe(screen.scene);
    for (const sel of ['[data-panel="controls"]', '[data-panel="mini"]']) await expect(w.locator(sel).first()).toBeHidden();
    await expect(w.locator(".scene canvas")).toBeVisible();
    const css = await w.evaluate((el) => ({
      host: getComputedStyle(el).breakInside,
      panel: getComputedStyle(el.shadowRoot.querySelector(".panel")).breakInside,
      panelBg: getComputedStyle(el.shadowRoot.querySelector(".panel")).backgroundColor,
    }));
    expect(css).toEqual({ host: "avoid", panel: "avoid", panelBg: "rgb(245, 246, 248)" });
    // Back on screen: the live run exactly as it was, in the screen's colours.
    await page.emulateMedia({ media: "screen", colorScheme: "dark" });
    await expect.poll(async () => (await state()).t).toBe(0);
    expect(await state()).toEqual(screen);
  });
});

test("6. print: the beforeprint and afterprint events alone (a real print dialog) swap the still in and out", async ({ page }) => {
  await page.goto("/index.html?preset=spinup");
  await ready(page);
  const w = page.locator("washing-machine-sim");
  await w.evaluate((el) => el.pause());
  const t0 = await w.evaluate((el) => el.sim.time);
  expect(await w.evaluate((el) => (dispatchEvent(new Event("beforeprint")), el.sim.time))).toBeGreaterThan(12);
  expect(await w.evaluate((el) => (dispatchEvent(new Event("afterprint")), el.sim.time))).toBe(t0);
  await w.evaluate((el) => el.play());
  await expect.poll(() => w.evaluate((el) => el.sim.time)).toBeGreaterThan(t0); // and it runs again
});

test.describe("7. fallback content", () => {
  const FIGURE = `<!doctype html><meta charset="utf-8"><title>fallback host</title>
<figure>
  <washing-machine-sim preset="spinup" panels="chart response">
    <img src="/favicon.svg" alt="The measured amplitude during a spin-up, traced over the frequency response" width="64" height="64">
    <p>A 12 s spin-up through resonance (static picture: the interactive figure needs JavaScript and WebAssembly).</p>
  </washing-machine-sim>
  <figcaption>Figure 9.8. A spin-up to 1000 rpm.</figcaption>
</figure>
<script type="module" src="/washing-machine-sim.js"></script>`;

  test("the element's own children show when the wasm request is blocked, under the widget's message", async ({ page }) => {
    await page.route("**/*.wasm", (route) => route.abort());
    await host(page, "/fallback.html", FIGURE);
    const w = page.locator("washing-machine-sim");
    await expect(w.locator(".error")).toContainText("could not start");
    await expect(w.locator("img")).toBeVisible();
    await expect(w.getByText("static picture")).toBeVisible();
  });

  test("they show when scripts do not run at all", async ({ browser, baseURL }) => {
    const context = await browser.newContext({ javaScriptEnabled: false });
    const page = await context.newPage();
    await page.route("**/fallback-noscript.html", (route) => route.fulfill({ contentType: "text/html", body: FIGURE }));
    await page.goto(`${baseURL}/fallback-noscript.html`);
    await expect(page.locator("washing-machine-sim img")).toBeVisible();
    await expect(page.getByText("static picture")).toBeVisible();
    await context.close();
  });

  test("while the widget runs they stay hidden", async ({ page }) => {
    await host(page, "/fallback-ok.html", FIGURE);
    await ready(page);
    await expect(page.locator("washing-machine-sim img")).toBeHidden();
  });
});
