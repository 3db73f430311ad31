// Issue 8: the Python widget in a real, headless JupyterLab 4 (started by
// scripts/test-jupyter.sh with the notebook tests/jupyter/widget.ipynb in its
// root). Runs the notebook's cells one at a time, as a student would:
//   0. w = WashingMachine(preset="spin"); w   → the widget animates
//   typing "100" into drum speed              → 100 rad/s, and no dialog opens
//   1. w.set_params(damping=200)               → applied mid-run, no restart
//   a slider moved with the arrow keys        → reaches Python
//   2. print(...)                              → what Python now holds
import { test, expect } from "@playwright/test";

const TOKEN = process.env.WMS_JUPYTER_TOKEN ?? "";
// Outside test-results/, which every Playwright run empties (screenshots/ is git-ignored).
const SHOTS = process.env.WMS_JUPYTER_SHOTS ?? "screenshots/jupyter";

/** The prompt of cell `i` ("[ ]:", "[*]:" while it runs, "[3]:" when done) and its output's text. */
async function cellState(page, i) {
  return page.locator(".jp-Notebook .jp-Cell").nth(i).evaluate((cell) => ({
    prompt: (cell.querySelector(".jp-InputPrompt")?.textContent ?? "").trim(),
    output: (cell.querySelector(".jp-OutputArea")?.textContent ?? "").trim(),
  }));
}

/**
 * Runs cell `i` of the open notebook (selects it in command mode, then
 * Shift+Enter) and waits until the kernel has finished it: its prompt holds
 * a new execution count. A Shift+Enter that JupyterLab drops while it is
 * still settling (the prompt neither "[*]" nor a new count after 15 s) is
 * pressed once more; the cell cannot run twice, as it never started. A
 * timeout says what the prompt and output showed.
 */
async function runCell(page, i) {
  const cell = page.locator(".jp-Notebook .jp-Cell").nth(i);
  const before = (await cellState(page, i)).prompt;
  const press = async () => {
    await cell.locator(".jp-InputPrompt").click();
    await page.keyboard.press("Shift+Enter");
  };
  const changed = async () => (await cellState(page, i)).prompt !== before;
  await press();
  try {
    await expect.poll(changed, { timeout: 15_000 }).toBe(true);
  } catch {
    console.log(`cell ${i}: Shift+Enter changed nothing in 15 s (prompt ${before}); pressing it again`);
    await press();
  }
  try {
    await expect.poll(async () => {
      const { prompt } = await cellState(page, i);
      return /\[\d+\]/.test(prompt) && prompt !== before;
    }, { timeout: 90_000 }).toBe(true);
  } catch {
    const { prompt, output } = await cellState(page, i);
    throw new Error(`cell ${i} did not finish within 90 s: its prompt reads ${JSON.stringify(prompt)}, its output ${JSON.stringify(output.slice(0, 400))}`);
  }
}

/** Two of the page's animation frames. */
const twoFrames = (page) => page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));

/** The widget element's state, read in the page. */
const widget = (page) =>
  page.evaluate(() => {
    const w = /** @type {any} */ (document.querySelector("washing-machine-sim"));
    return w?.sim ? { time: w.sim.time, params: w.params(), playing: w.playing, ready: Number.isFinite(w.firstFrameAt) } : null;
  });

test("the widget in JupyterLab: animates, takes typed numbers without shortcuts, follows Python mid-run, and reports back", async ({ page }) => {
  const errors = [];
  page.on("pageerror", (e) => errors.push(String(e)));
  await page.goto(`/lab/tree/widget.ipynb?token=${TOKEN}`);
  await expect(page.locator(".jp-Notebook .jp-Cell")).toHaveCount(3, { timeout: 90_000 });
  // The kernel is up when the notebook's execution indicator says idle.
  await expect(page.locator(".jp-Notebook-ExecutionIndicator"), "the kernel's status: idle").toHaveAttribute("data-status", "idle", { timeout: 120_000 });

  await runCell(page, 0);
  try {
    await page.waitForFunction(() => {
      const w = /** @type {any} */ (document.querySelector("washing-machine-sim"));
      return w?.sim && Number.isFinite(w.firstFrameAt);
    }, null, { timeout: 60_000 });
  } catch {
    const { prompt, output } = await cellState(page, 0);
    const view = await page.evaluate(() => {
      const w = /** @type {any} */ (document.querySelector("washing-machine-sim"));
      return w ? { sim: Boolean(w.sim), firstFrameAt: w.firstFrameAt, text: w.shadowRoot?.textContent?.slice(0, 300) } : "no <washing-machine-sim> element";
    });
    throw new Error(`the widget did not start within 60 s of cell 0 finishing (prompt ${prompt}); output ${JSON.stringify(output.slice(0, 400))}; element: ${JSON.stringify(view)}`);
  }
  const el = page.locator("washing-machine-sim");
  await el.scrollIntoViewIfNeeded();

  // It animates: simulated time advances and the scene's pixels change.
  const t0 = (await widget(page)).time;
  await expect.poll(async () => (await widget(page)).time, { message: "simulated time advances" }).toBeGreaterThan(t0);
  expect((await widget(page)).playing).toBe(true);

  // Typing "100" into drum speed: all three keys reach the box, none reaches
  // JupyterLab's shortcuts ("0 0" would ask to restart the kernel).
  const box = page.locator('washing-machine-sim input[id$="-drumSpeed-n"]');
  await box.click();
  await box.press("Control+a");
  await page.keyboard.type("100", { delay: 80 });
  expect(await box.inputValue()).toBe("100");
  await page.keyboard.press("Enter");
  await expect.poll(async () => (await widget(page)).params.drumSpeed).toBe(100);
  await twoFrames(page); // a shortcut's dialog would be open by now
  await expect(page.locator(".jp-Dialog")).toHaveCount(0);
  // The cell is still a code cell (the "1" was not "to heading 1" / "to markdown").
  await expect(page.locator(".jp-Notebook .jp-Cell").nth(0)).toHaveClass(/jp-CodeCell/);
  await page.screenshot({ path: `${SHOTS}/jupyterlab-widget.png` });

  // Python changes one parameter mid-run: no restart (time goes on, the typed speed stays).
  const before = await widget(page);
  await runCell(page, 1);
  await expect.poll(async () => (await widget(page)).params.damping, { timeout: 30_000 }).toBe(200);
  const after = await widget(page);
  expect(after.time).toBeGreaterThan(before.time);
  expect(after.params.drumSpeed).toBe(100);

  // A slider moved with the arrow keys (JupyterLab would have taken them) reaches Python.
  const slider = page.locator('washing-machine-sim input[id$="-damping-r"]');
  await slider.focus();
  for (let i = 0; i < 5; i++) await page.keyboard.press("ArrowRight");
  await expect.poll(async () => (await widget(page)).params.damping).not.toBe(200);
  const moved = (await widget(page)).params.damping;
  // The comm message is on its way to the kernel: print until Python holds the moved value.
  const out = page.locator(".jp-Notebook .jp-Cell").nth(2).locator(".jp-OutputArea-output");
  const movedPy = `damping=${JSON.stringify(moved).replace(/^(-?\d+)$/, "$1.0")}`;
  await expect.poll(async () => {
    await runCell(page, 2);
    return out.innerText();
  }, { message: `Python's view of the slider (${movedPy})`, timeout: 60_000 }).toContain(movedPy);
  const text = await out.innerText();
  expect(text).toContain("drumSpeed=100.0");
  expect(text).toContain(movedPy);
  expect(text).toContain(`params.damping=${moved}`);
  expect(text).toContain("error=''");
  // The chart's samples reached Python (a DataFrame: pandas is in the test virtualenv).
  expect(Number(/rows=(\d+)/.exec(text)?.[1])).toBeGreaterThan(10);
  const zeta = await page.evaluate(() => /** @type {any} */ (document.querySelector("washing-machine-sim")).derived.dampingRatio);
  expect(text).toContain(`zeta=${zeta.toFixed(4)}`);
  await expect(page.locator(".jp-Dialog")).toHaveCount(0);
  await el.scrollIntoViewIfNeeded();
  await page.screenshot({ path: `${SHOTS}/jupyterlab-after.png` });

  // JupyterLab's dark theme (Settings → Theme) turns the widget dark (theme "auto").
  expect(await page.evaluate(() => /** @type {any} */ (document.querySelector("washing-machine-sim")).theme)).toBe("light");
  await page.locator(".lm-MenuBar-itemLabel", { hasText: "Settings" }).click();
  await page.locator(".lm-Menu-itemLabel", { hasText: /^Theme$/ }).click();
  await page.locator(".lm-Menu-itemLabel", { hasText: /^JupyterLab Dark$/ }).click();
  await expect.poll(() => page.evaluate(() => /** @type {any} */ (document.querySelector("washing-machine-sim")).theme)).toBe("dark");
  // JupyterLab marks the body once the dark theme's CSS has loaded.
  await expect(page.locator("body")).toHaveAttribute("data-jp-theme-light", "false");
  await twoFrames(page);
  await el.scrollIntoViewIfNeeded();
  await page.screenshot({ path: `${SHOTS}/jupyterlab-dark.png` });
  expect(errors).toEqual([]);
});
