// How every browser script here launches Chromium: the system's (Debian's
// /usr/bin/chromium, or CHROME_PATH), never a downloaded one, with the flags
// that keep it from reaching for the network.
import { existsSync } from "node:fs";

export function chromiumPath() {
  for (const p of [process.env.CHROME_PATH, "/usr/bin/chromium", "/usr/bin/chromium-browser", "/usr/bin/google-chrome"]) {
    if (p && existsSync(p)) return p;
  }
  throw new Error("no Chromium found: install it (Debian: apt-get install chromium) or set CHROME_PATH");
}

export const launchOptions = () => ({
  executablePath: chromiumPath(),
  args: [
    "--no-sandbox",
    "--disable-gpu",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--disable-quic",
    "--no-first-run",
  ],
});
