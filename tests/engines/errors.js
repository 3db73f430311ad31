// Injected by tests/engines/server.mjs as the first script of every page:
// records uncaught errors, unhandled rejections, failed loads, CSP
// violations and console errors and warnings in `top.__wmsErrors` (the top
// window's, so an iframe's errors are reported with its host page's).
(() => {
  let sink;
  try {
    sink = top.__wmsErrors ??= [];
  } catch {
    sink = window.__wmsErrors ??= [];
  }
  const where = location.pathname + location.search;
  const add = (kind, text) => sink.push(`${kind}: ${text} [${where}]`);
  addEventListener(
    "error",
    (e) => {
      const t = e.target;
      if (t && t !== window && t.nodeType === 1) add("failed to load", t.src || t.href || t.tagName);
      else add("uncaught", e.message || String(e.error));
    },
    true,
  );
  addEventListener("unhandledrejection", (e) => add("unhandled rejection", String(e.reason && e.reason.stack ? e.reason.stack : e.reason)));
  addEventListener("securitypolicyviolation", (e) => add("content security policy", `${e.violatedDirective} ${e.blockedURI}`));
  for (const level of ["error", "warn"]) {
    const original = console[level];
    console[level] = function (...args) {
      add(`console.${level}`, args.map(String).join(" "));
      return original.apply(this, args);
    };
  }
})();
