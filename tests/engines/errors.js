// Injected by tests/engines/server.mjs as the first script of every page:
// records uncaught errors, unhandled rejections, failed loads, CSP
// violations, console errors and warnings, and a canvas resized inside a
// ResizeObserver callback in `top.__wmsErrors` (the top window's, so an
// iframe's errors are reported with its host page's).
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
  // Issue 10's WebKit defect, by its cause: a canvas's backing store resized
  // inside a ResizeObserver callback can land in the same frame as a layout
  // switch (a "ResizeObserver loop" error, a canvas sized for the old box).
  // It showed in about 2 % of loads; this sees the cause on every load of
  // every test, whatever the timing. The wrappers call the originals.
  const Observer = window.ResizeObserver;
  let inside = 0;
  if (Observer) {
    window.ResizeObserver = class extends Observer {
      constructor(callback) {
        super((entries, observer) => {
          inside++;
          try {
            return callback.call(observer, entries, observer);
          } finally {
            inside--;
          }
        });
      }
    };
  }
  for (const side of ["width", "height"]) {
    const d = Object.getOwnPropertyDescriptor(HTMLCanvasElement.prototype, side);
    if (!d || !d.set) continue;
    Object.defineProperty(HTMLCanvasElement.prototype, side, {
      ...d,
      set(v) {
        if (inside && Number(v) !== d.get.call(this)) add("canvas resized inside a ResizeObserver callback", `${this.getAttribute("aria-label") || "a canvas"}: ${side} ${d.get.call(this)} → ${v}`);
        return d.set.call(this, v);
      },
    });
  }
  for (const level of ["error", "warn"]) {
    const original = console[level];
    console[level] = function (...args) {
      add(`console.${level}`, args.map(String).join(" "));
      return original.apply(this, args);
    };
  }
})();
