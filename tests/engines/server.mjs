// The pages under test, for the cross-engine suite: scripts/serve.mjs serves
// the build (or www/) as it does for every browser test, and this thin front
// adds two things: the suite's own fixture pages under /__engines/, and, in
// every HTML page, one first script that records errors from the moment the
// document starts (WebKitGTK's driver has no BiDi to report them, and a
// listener installed after load would miss errors raised during it).
import { createServer, request } from "node:http";
import { readFile } from "node:fs/promises";
import { fileURLToPath } from "node:url";
import { serve } from "../../scripts/serve.mjs";

const HERE = fileURLToPath(new URL(".", import.meta.url));
const PROBE = '<script src="/__engines/errors.js"></script>';
const TYPES = { ".html": "text/html; charset=utf-8", ".js": "text/javascript; charset=utf-8" };

/** Puts the error recorder before anything else the page runs. */
export function inject(html) {
  const head = /<head[^>]*>/i.exec(html);
  if (head) return html.slice(0, head.index + head[0].length) + PROBE + html.slice(head.index + head[0].length);
  const doctype = /^\s*<!doctype[^>]*>/i.exec(html);
  const at = doctype ? doctype[0].length : 0;
  return html.slice(0, at) + PROBE + html.slice(at);
}

/**
 * Serves `root` (through scripts/serve.mjs) with the suite's additions on
 * `port`. `isolate` adds the two headers that make the pages cross-origin
 * isolated, where every engine times `performance.now()` finely (Firefox and
 * WebKit round it to 1 ms otherwise), for scripts/measure-budgets.mjs.
 */
export async function start(root, port, { isolate = false } = {}) {
  const extra = isolate ? { "cross-origin-opener-policy": "same-origin", "cross-origin-embedder-policy": "require-corp" } : {};
  const inner = await serve(root, 0);
  const innerPort = inner.address().port;
  const front = createServer(async (req, res) => {
    const url = new URL(req.url, "http://localhost");
    if (url.pathname.startsWith("/__engines/")) {
      const name = url.pathname.slice("/__engines/".length);
      if (!/^[\w-]+\.(html|js)$/.test(name)) return void res.writeHead(404).end();
      try {
        const body = await readFile(`${HERE}${name === "errors.js" ? "" : "pages/"}${name}`, "utf8");
        const ext = name.slice(name.lastIndexOf("."));
        res.writeHead(200, { "content-type": TYPES[ext], "cache-control": "no-store", ...extra });
        res.end(ext === ".html" ? inject(body) : body);
      } catch {
        res.writeHead(404).end();
      }
      return;
    }
    const up = request({ host: "127.0.0.1", port: innerPort, path: req.url, method: req.method, headers: req.headers }, (r) => {
      if (!String(r.headers["content-type"]).startsWith("text/html")) {
        res.writeHead(r.statusCode, { ...r.headers, ...extra });
        return void r.pipe(res);
      }
      const chunks = [];
      r.on("data", (c) => chunks.push(c));
      r.on("end", () => {
        const body = inject(Buffer.concat(chunks).toString("utf8"));
        const { "content-length": _, ...headers } = r.headers;
        res.writeHead(r.statusCode, { ...headers, ...extra });
        res.end(body);
      });
    });
    up.on("error", () => res.writeHead(502).end());
    req.pipe(up);
  });
  await new Promise((ok, fail) => front.once("error", fail).listen(port, "127.0.0.1", ok));
  return { url: `http://127.0.0.1:${port}`, close: () => Promise.all([new Promise((ok) => front.close(ok)), new Promise((ok) => inner.close(ok))]) };
}
