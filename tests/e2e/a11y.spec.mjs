// Issue 9, accessibility: axe-core (vendored as a dev dependency, injected
// from node_modules, nothing fetched) on every page, light and dark, desktop
// and phone widths, the widgets' open shadow roots included. WCAG 2.2 A/AA
// and best-practice rules: zero violations.
import { test, expect, ready, advance } from "./support.mjs";
import { createRequire } from "node:module";

const AXE = createRequire(import.meta.url).resolve("axe-core/axe.min.js");

const PAGES = [
  "/index.html",
  "/index.html?preset=hop&panels=scene+chart+response",
  "/textbook.html",
  "/embed.html?preset=spinup&panels=chart+response",
  "/embed.html?preset=beats&panels=scene+controls&sliders=damping+drumSpeed",
];

/** axe's violations on the page as it is now, as "rule: target" lines. */
async function violations(page) {
  if (!(await page.evaluate(() => "axe" in window))) await page.addScriptTag({ path: AXE });
  const result = await page.evaluate(async () => {
    // @ts-ignore axe is the injected global
    const r = await window.axe.run(document, {
      runOnly: { type: "tag", values: ["wcag2a", "wcag2aa", "wcag21a", "wcag21aa", "wcag22a", "wcag22aa", "best-practice"] },
      resultTypes: ["violations"],
    });
    return r.violations.map((v) => v.nodes.map((n) => `${v.id}: ${JSON.stringify(n.target)} ${n.failureSummary?.split("\n")[1] ?? ""}`)).flat();
  });
  return result;
}

// One page per address and width, checked in both palettes: the page's
// colour scheme changes under it (the widgets follow it), and axe runs again.
for (const width of [1280, 390]) {
  for (const url of PAGES) {
    test(`axe: ${url} ${width}px, light and dark`, async ({ page }) => {
      await page.setViewportSize({ width, height: 900 });
      await page.emulateMedia({ colorScheme: "light", reducedMotion: "reduce" });
      await page.goto(url);
      await ready(page);
      for (const scheme of /** @type {const} */ (["light", "dark"])) {
        await page.emulateMedia({ colorScheme: scheme, reducedMotion: "reduce" });
        // The widgets' own theme follows the page; check that it did, so both palettes are really checked.
        const themes = () => page.evaluate(() => [...new Set([...document.querySelectorAll("washing-machine-sim")].map((el) => el.theme))]);
        await expect.poll(themes, { message: `every widget's theme once the page turned ${scheme}` }).toEqual([scheme]);
        expect(await violations(page), `axe on the ${scheme} page`).toEqual([]);
      }
    });
  }
}

test("axe: a dark widget on a light page (theme attribute), playing", async ({ page }) => {
  await page.emulateMedia({ colorScheme: "light" });
  await page.goto("/embed.html?preset=hop&theme=dark&autoplay");
  await ready(page);
  await advance(page, 400); // a few frames of the run
  expect(await page.evaluate(() => document.querySelector("washing-machine-sim").theme)).toBe("dark");
  expect(await violations(page)).toEqual([]);
});
