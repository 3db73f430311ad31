// Printing: every widget on the page swaps in a still for as long as the
// page is printed (or print-previewed, or emulated as print), then goes back
// to its live run exactly where it was. Both `beforeprint` and
// `matchMedia("print")` are listened to: browsers differ in which comes
// first, and tools that emulate print media fire only the second.

/** @type {Set<{ beforePrint(): void, afterPrint(): void }>} */
const widgets = new Set();
let listening = false;

const each = (fn) => () => {
  for (const w of widgets) fn(w);
};
const before = each((w) => w.beforePrint());
const after = each((w) => w.afterPrint());

/**
 * Calls `w.beforePrint()` and `w.afterPrint()` around printing. Each may come
 * twice (the event and the media change), in either order at the end: both
 * must be idempotent, and the first "after" restores.
 */
export function watchPrint(w) {
  widgets.add(w);
  if (listening) return;
  listening = true;
  addEventListener("beforeprint", before);
  addEventListener("afterprint", after);
  matchMedia("print").addEventListener("change", (e) => (e.matches ? before() : after()));
}

export function unwatchPrint(w) {
  widgets.delete(w);
}
