// What a test sees of a browser: one small interface over a WebDriver
// session, the same for every engine. Tests are written once against it.
import { createRequire } from "node:module";
import { decodePng } from "./png.mjs";

const require = createRequire(import.meta.url);
const sleep = (ms) => new Promise((ok) => setTimeout(ok, ms));

export class Page {
  /** @param {import("selenium-webdriver").WebDriver} driver @param {string} base @param {{ name: string, bidi: boolean }} engine */
  constructor(driver, base, engine) {
    this.driver = driver;
    this.base = base;
    this.engine = engine.name;
    this.bidi = engine.bidi;
    /** Console errors and warnings and uncaught exceptions reported over BiDi. */
    this.logged = [];
  }

  /** Subscribes to the session's log over BiDi, where the driver has it. */
  async listen() {
    if (!this.bidi) return;
    const LogInspector = require("selenium-webdriver/bidi/logInspector");
    this.inspector = await LogInspector(this.driver);
    await this.inspector.onLog((entry) => {
      if (entry.level === "error" || entry.level === "warn") this.logged.push(`${entry.type} ${entry.level} (BiDi): ${entry.text}`);
    });
  }

  /** Back to a blank 1280 × 900 window between tests. */
  async reset() {
    await this.driver.switchTo().defaultContent();
    await this.driver.get("about:blank");
    await this.size(1280, 900);
    this.logged.length = 0;
  }

  /** Sets the viewport (not the window) to `width` × `height` CSS px, as nearly as the window allows. */
  async size(width, height) {
    const win = this.driver.manage().window();
    for (let i = 0; i < 3; i++) {
      const [iw, ih] = await this.eval(() => [innerWidth, innerHeight]);
      if (iw === width && ih === height) return;
      const r = await win.getRect();
      await win.setRect({ x: 0, y: 0, width: r.width + width - iw, height: r.height + height - ih });
    }
  }

  async goto(path) {
    await this.driver.switchTo().defaultContent();
    await this.driver.get(this.base + path);
  }

  /** Runs `fn(...args)` in the page (or the current frame) and returns its result. */
  eval(fn, ...args) {
    return this.driver.executeScript(`return (${fn}).apply(null, arguments)`, ...args);
  }

  /** Runs async `fn(...args)` in the page and waits for its promise. */
  evalAsync(fn, ...args) {
    return this.driver.executeAsyncScript(
      `const done = arguments[arguments.length - 1];
       Promise.resolve((${fn}).apply(null, [].slice.call(arguments, 0, -1))).then((v) => done({ ok: v }), (e) => done({ error: String(e && e.stack || e) }));`,
      ...args,
    ).then((r) => {
      if (r.error) throw new Error(`in the page: ${r.error}`);
      return r.ok;
    });
  }

  /** Errors recorded since the last reset: the injected recorder's and BiDi's. */
  async errors() {
    const injected = await this.driver.executeScript("try { return top.__wmsErrors || [] } catch (e) { return window.__wmsErrors || [] }");
    return [...injected, ...this.logged];
  }

  /**
   * Polls `fn` in the page until it returns something truthy; fails early on
   * a page error (unless `failOnErrors` is false: a test that expects
   * some). The timeout is generous (a loaded machine, three engines side by
   * side): it only bounds how long a failure takes to be reported.
   */
  async until(fn, { timeout = 60_000, what = String(fn), args = [], failOnErrors = true } = {}) {
    const t0 = Date.now();
    for (;;) {
      const v = await this.eval(fn, ...args);
      if (v) return v;
      const errors = failOnErrors ? await this.errors() : [];
      if (errors.length) throw new Error(`page error while waiting for ${what}: ${errors.join("; ")}`);
      if (Date.now() - t0 > timeout) throw new Error(`timed out after ${timeout / 1000} s waiting for ${what}`);
      await sleep(50);
    }
  }

  /**
   * Waits for `n` of the page's own animation frames, however long they take
   * (for a check that nothing happens while frames go by, or that the engine
   * has painted).
   */
  async frames(n) {
    await this.driver.executeAsyncScript(
      "const done = arguments[arguments.length - 1]; let k = 0; const n = arguments[0];" +
        "const step = () => (++k >= n ? done(null) : requestAnimationFrame(step)); requestAnimationFrame(step);",
      n,
    );
  }

  /** Waits until every widget in the page (or frame) has its simulation and a first frame. */
  ready(opts = {}) {
    return this.until(() => {
      const all = [...document.querySelectorAll("washing-machine-sim")];
      return all.length > 0 && all.every((el) => el.sim && Number.isFinite(el.firstFrameAt));
    }, { what: "every widget's first frame", ...opts });
  }

  /** The element matching `selector` in widget `i`'s shadow root (throws if none). */
  async part(selector, i = 0) {
    const el = await this.eval((s, i) => document.querySelectorAll("washing-machine-sim")[i]?.shadowRoot.querySelector(s), selector, i);
    if (!el) throw new Error(`no ${selector} in widget ${i}`);
    return el;
  }

  /** Evaluates `fn(widgetElement, ...args)` for widget `i`. */
  widget(fn, i = 0, ...args) {
    return this.eval(`(i, ...a) => (${fn})(document.querySelectorAll("washing-machine-sim")[i], ...a)`, i, ...args);
  }

  /** The viewport as pixels, { width, height, rgba }. */
  async screenshot() {
    return decodePng(Buffer.from(await this.driver.takeScreenshot(), "base64"));
  }

  /** Actions (pointer and keys) through WebDriver. */
  actions() {
    return this.driver.actions({ async: true });
  }

  async frame(el) {
    await this.driver.switchTo().frame(el);
  }
  async top() {
    await this.driver.switchTo().defaultContent();
  }
}
