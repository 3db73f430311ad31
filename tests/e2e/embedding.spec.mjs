// Issue 7, embedding where textbooks live: strict CSP and Trusted Types, the
// host API, the embed page and the single file, host CSS, RTL, theme, print
// and fallback content. The test server (scripts/serve.mjs) serves dist/ under
// /csp/ with the strict policy as a real header, and under /csp-no-wasm/
// without 'wasm-unsafe-eval'.
import { test, expect } from "@playwright/test";

/** Collects CSP violations, uncaught errors and console errors from every frame of the page. */
function watch(page) {
  const seen = { violations: [], errors: [] };
  page.on("pageerror", (e) => seen.errors.push(String(e)));
  page.on("console", (m) => m.type() === "error" && seen.errors.push(m.text()));
  page.exposeFunction("__wmsViolation", (v) => seen.violations.push(v));
  page.addInitScript(() => {
    document.addEventListener("securitypolicyviolation", (e) =>
      /** @type {any} */ (window).__wmsViolation(`${e.violatedDirective} blocked ${e.blockedURI || "(inline)"} at ${e.sourceFile}:${e.lineNumber}`),
    );
  });
  return seen;
}

/** Waits until every widget in `frame` (a Page or Frame) has drawn its first frame. */
async function ready(frame) {
  await frame.waitForFunction(() => {
    const all = [...document.querySelectorAll("washing-machine-sim")];
    return all.length > 0 && all.every((el) => el.sim && Number.isFinite(el.firstFrameAt));
  });
}
const times = (frame) => frame.$$eval("washing-machine-sim", (all) => all.map((el) => el.sim.time));

test.describe("3. strict CSP and Trusted Types", () => {
  for (const path of ["index.html", "textbook.html"]) {
    test(`${path} under the strict policy: no violation, styled, and it animates`, async ({ page }) => {
      const seen = watch(page);
      const response = await page.goto(`/csp/${path}`);
      expect(response.headers()["content-security-policy"]).toContain("require-trusted-types-for 'script'");
      await ready(page);
      const t0 = await times(page);
      const playing = await page.$$eval("washing-machine-sim", (all) => all.map((el) => el.playing && el.visible)); // off-screen widgets rest
      await page.waitForTimeout(600);
      const t1 = await times(page);
      playing.forEach((p, i) => p && expect(t1[i]).toBeGreaterThan(t0[i]));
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
    const seen = watch(page);
    await page.goto("/csp-no-wasm/index.html");
    const error = page.locator("washing-machine-sim").first().locator(".error");
    await expect(error).toContainText("'wasm-unsafe-eval'");
    await expect(error).toContainText("script-src");
    // The only violation is the wasm compilation itself.
    expect(seen.violations.every((v) => v.startsWith("script-src") && v.includes("wasm-eval"))).toBe(true);
  });
});
