// The three engines through W3C WebDriver, with selenium-webdriver as the
// client. Each driver is started here from an explicit path, on an explicit
// port, and the client only connects to it (`usingServer`, with the
// SELENIUM_REMOTE_URL-style overrides off), so selenium-manager is never
// asked to find or download a browser or a driver: the suite passes in a
// network namespace with nothing but loopback.
// Chromium and Firefox sessions ask for BiDi (`webSocketUrl`), which their
// drivers have; WebKitGTK's driver speaks classic WebDriver only.
import { execFileSync, spawn } from "node:child_process";
import { fileURLToPath } from "node:url";
import { Builder } from "selenium-webdriver";

/** @typedef {{ name: string, bidi: boolean, driverPort: number, command: string[], capabilities: object }} Engine */

const CHROMIUM_ARGS = [
  "--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
  "--disable-background-networking", "--disable-component-update", "--disable-sync",
  "--no-first-run", "--hide-scrollbars", "--window-size=1280,900",
];

/**
 * The engines this machine has, from the paths scripts/toolchain.sh found
 * (WMS_CHROMEDRIVER, WMS_CHROMIUM, WMS_GECKODRIVER, WMS_FIREFOX,
 * WMS_WEBKITDRIVER, WMS_XVFB_RUN); an engine whose paths are unset is absent.
 * @param {number} basePort the first of three free ports for the drivers (Firefox takes two)
 * @returns {Engine[]}
 */
export function engines(basePort, env = process.env) {
  const out = [];
  if (env.WMS_CHROMEDRIVER && env.WMS_CHROMIUM)
    out.push({
      name: "chromium", bidi: true, driverPort: basePort,
      command: [env.WMS_CHROMEDRIVER, `--port=${basePort}`],
      capabilities: { browserName: "chrome", webSocketUrl: true, "goog:chromeOptions": { binary: env.WMS_CHROMIUM, args: CHROMIUM_ARGS } },
    });
  if (env.WMS_GECKODRIVER && env.WMS_FIREFOX)
    out.push({
      name: "firefox", bidi: true, driverPort: basePort + 1,
      // geckodriver's BiDi socket defaults to 9222; keep it in our range.
      command: [env.WMS_GECKODRIVER, "--port", String(basePort + 1), "--websocket-port", String(basePort + 2)],
      capabilities: {
        browserName: "firefox", webSocketUrl: true,
        "moz:firefoxOptions": { binary: env.WMS_FIREFOX, args: ["-headless", "-width=1280", "-height=900"], prefs: { "app.update.disabledForTesting": true, "browser.safebrowsing.update.enabled": false } },
      },
    });
  if (env.WMS_WEBKITDRIVER)
    out.push({
      name: "webkit", bidi: false, driverPort: basePort + 3,
      // MiniBrowser has no headless mode: an X server it can draw into.
      command: [...(env.WMS_XVFB_RUN ? [env.WMS_XVFB_RUN, "-a", "-s", "-screen 0 1920x2600x24"] : []), env.WMS_WEBKITDRIVER, `--port=${basePort + 3}`],
      capabilities: { browserName: "MiniBrowser", "webkitgtk:browserOptions": { args: ["--automation"] } },
    });
  return out;
}

/**
 * The WMS_* paths above as scripts/toolchain.sh finds them (its find_*
 * functions are the one place that knows where browsers live), for the
 * variables not already set. Absent tools stay unset.
 */
export function toolchainEnv(env = process.env) {
  const toolchain = fileURLToPath(new URL("../../scripts/toolchain.sh", import.meta.url));
  const script = `source "$1"
    c=$(find_chromium) && d=$(find_chromedriver) || { c=; d=; }
    f=$(find_firefox) && g=$(find_geckodriver) || { f=; g=; }
    w=$(find_webkitdriver) && have_display || w=
    x=; [ -n "$w" ] && [ -z "\${DISPLAY:-}" ] && x=$(command -v xvfb-run)
    printf '%s\\n' "$c" "$d" "$f" "$g" "$w" "$x"`;
  const lines = execFileSync("bash", ["-c", script, "toolchain", toolchain], { encoding: "utf8", env }).split("\n");
  const names = ["WMS_CHROMIUM", "WMS_CHROMEDRIVER", "WMS_FIREFOX", "WMS_GECKODRIVER", "WMS_WEBKITDRIVER", "WMS_XVFB_RUN"];
  const out = { ...env };
  names.forEach((n, i) => {
    if (out[n] === undefined && lines[i]) out[n] = lines[i];
  });
  return out;
}

const sleep = (ms) => new Promise((ok) => setTimeout(ok, ms));

/** Waits until a driver answers /status with ready, or throws after `ms`. */
async function waitReady(port, child, ms = 20_000) {
  const t0 = Date.now();
  while (Date.now() - t0 < ms) {
    if (child.exitCode !== null) throw new Error(`the driver exited with code ${child.exitCode}`);
    try {
      const r = await fetch(`http://127.0.0.1:${port}/status`);
      if (r.ok && (await r.json()).value?.ready !== false) return;
    } catch {}
    await sleep(100);
  }
  throw new Error(`the driver did not answer on port ${port} within ${ms / 1000} s`);
}

/**
 * Starts the engine's driver (in its own process group, so that stopping it
 * also ends Xvfb and the browser) and a session on it. A session that fails
 * to start is tried once more with a fresh driver.
 * @param {Engine} engine
 * @returns {Promise<{ driver: import("selenium-webdriver").WebDriver, stop: () => Promise<void> }>}
 */
export async function startSession(engine, log = () => {}) {
  let lastError;
  for (let attempt = 1; attempt <= 2; attempt++) {
    const child = spawn(engine.command[0], engine.command.slice(1), {
      detached: true,
      stdio: ["ignore", "ignore", "pipe"],
      env: { ...process.env, WEBKIT_DISABLE_DMABUF_RENDERER: "1" },
    });
    let stderr = "";
    child.stderr.on("data", (d) => (stderr = (stderr + d).slice(-2000)));
    const kill = async () => {
      if (child.exitCode !== null || child.signalCode !== null) return;
      try { process.kill(-child.pid, "SIGTERM"); } catch {}
      for (let i = 0; i < 30 && child.exitCode === null && child.signalCode === null; i++) await sleep(100);
      try { process.kill(-child.pid, "SIGKILL"); } catch {}
    };
    killers.add(kill);
    try {
      await waitReady(engine.driverPort, child);
      const driver = await new Builder().disableEnvironmentOverrides().usingServer(`http://127.0.0.1:${engine.driverPort}`).withCapabilities(engine.capabilities).build();
      // Generous: they only bound how long a failure takes to be reported. One
      // script (the never-blank check, its frames in the page) took over 20 s
      // with one core busy elsewhere.
      await driver.manage().setTimeouts({ script: 150_000, pageLoad: 120_000 });
      const stop = async () => {
        try { await Promise.race([driver.quit(), sleep(10_000)]); } catch {}
        await kill();
        killers.delete(kill);
      };
      return { driver, stop, pid: child.pid };
    } catch (e) {
      lastError = new Error(`${engine.name}: ${e.message}${stderr ? `\n${stderr.trim()}` : ""}`);
      log(`${engine.name}: session start failed (attempt ${attempt}): ${e.message}`);
      await kill();
      killers.delete(kill);
    }
  }
  throw lastError;
}

/** Stops every driver still running (on exit or a signal). */
const killers = new Set();
export async function stopAll() {
  await Promise.all([...killers].map((k) => k()));
}
for (const sig of ["SIGINT", "SIGTERM"]) process.on(sig, () => stopAll().finally(() => process.exit(130)));
process.on("exit", () => {
  for (const k of killers) k(); // best effort: SIGTERM is sent synchronously
});

/**
 * For the benchmark scripts: sets the window so that the page's viewport is
 * `width` × `height` CSS px (a window's frame differs by engine), in up to
 * three tries. @param {import("selenium-webdriver").WebDriver} driver
 */
export async function viewport(driver, width, height) {
  for (let i = 0; i < 3; i++) {
    const [iw, ih] = await driver.executeScript("return [innerWidth, innerHeight]");
    if (iw === width && ih === height) return;
    const r = await driver.manage().window().getRect();
    await driver.manage().window().setRect({ x: 0, y: 0, width: r.width + width - iw, height: r.height + height - ih });
  }
}

/**
 * For the benchmark scripts: waits until every widget on the page has drawn
 * its first frame; throws naming the engine after `ms`.
 * @param {import("selenium-webdriver").WebDriver} driver @param {string} name
 */
export async function widgetsDrawn(driver, name, ms = 30_000) {
  for (let t0 = Date.now(); Date.now() - t0 < ms; await sleep(100))
    if (await driver.executeScript('const w = [...document.querySelectorAll("washing-machine-sim")]; return w.length > 0 && w.every((el) => el.sim && Number.isFinite(el.firstFrameAt))')) return;
  throw new Error(`${name}: the widgets never drew`);
}
