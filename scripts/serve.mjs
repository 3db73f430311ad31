// A tiny static file server for `npm start` and the browser tests: no
// dependencies, loopback only, correct MIME types (wasm streaming needs
// application/wasm), no caching so a rebuild shows at once.
//
// The same files are also served under /csp/ with the strict policy many
// course platforms send (STRICT_CSP), and under /csp-no-wasm/ with that
// policy minus 'wasm-unsafe-eval', so a page can be tried under both:
// http://localhost:8080/csp/textbook.html.
import { createServer } from "node:http";
import { readFile, stat } from "node:fs/promises";
import { extname, join, normalize, resolve } from "node:path";

const TYPES = {
  ".html": "text/html; charset=utf-8",
  ".js": "text/javascript; charset=utf-8",
  ".mjs": "text/javascript; charset=utf-8",
  ".css": "text/css; charset=utf-8",
  ".wasm": "application/wasm",
  ".json": "application/json",
  ".svg": "image/svg+xml",
  ".png": "image/png",
  ".ico": "image/x-icon",
};

/** The policy the widget is tested under (and the README quotes). */
export const STRICT_CSP =
  "default-src 'self'; script-src 'self' 'wasm-unsafe-eval'; style-src 'self'; img-src 'self'; require-trusted-types-for 'script'";
const POLICIES = new Map([
  ["/csp/", STRICT_CSP],
  ["/csp-no-wasm/", STRICT_CSP.replace(" 'wasm-unsafe-eval'", "")],
]);

export function serve(rootDir, port = 0, host = "127.0.0.1") {
  const root = resolve(rootDir);
  const server = createServer(async (req, res) => {
    try {
      const url = new URL(req.url, "http://localhost");
      let pathname = url.pathname;
      /** @type {Record<string, string>} */
      const headers = {};
      for (const [prefix, policy] of POLICIES) {
        if (!pathname.startsWith(prefix)) continue;
        pathname = pathname.slice(prefix.length - 1);
        headers["content-security-policy"] = policy;
      }
      let path = normalize(join(root, decodeURIComponent(pathname)));
      if (!path.startsWith(root)) throw Object.assign(new Error("outside root"), { code: "ENOENT" });
      if ((await stat(path)).isDirectory()) path = join(path, "index.html");
      const body = await readFile(path);
      res.writeHead(200, { "content-type": TYPES[extname(path)] ?? "application/octet-stream", "cache-control": "no-store", ...headers });
      res.end(body);
    } catch (e) {
      res.writeHead(e.code === "ENOENT" || e.code === "ENOTDIR" ? 404 : 500, { "content-type": "text/plain" });
      res.end(e.code === "ENOENT" ? "not found" : "error");
    }
  });
  return new Promise((ok) => server.listen(port, host, () => ok(server)));
}

if (import.meta.url === `file://${process.argv[1]}`) {
  const [dir = "www", port = "8080"] = process.argv.slice(2);
  const server = await serve(dir, Number(port));
  console.log(`serving ${dir}/ at http://localhost:${server.address().port}/  (Ctrl-C to stop)`);
}
