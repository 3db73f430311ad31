// The standalone page (index.html): its settings live in the address bar,
// ?preset=…&drumSpeed=…&timeScale=…&magnification=…&panels=…, so a link shares them.
// Only the element's own attribute names are applied, and each value goes
// through the element's own checks (it reports a bad one inside itself); any
// other key is shown on the page and never applied, so a link cannot set an
// event handler or a style.
import { applyQuery, queryAfterChange } from "./washing-machine-sim.js";

const el = /** @type {HTMLElement} */ (document.getElementById("sim"));
applyQuery(el, /** @type {HTMLElement} */ (document.getElementById("url-problems")), location.search);

// A student's change rewrites what it changed and keeps the rest of the link (panels, theme, compare-…).
el.addEventListener("wms-change", (e) => {
  history.replaceState(null, "", queryAfterChange(location.search, /** @type {CustomEvent} */ (e).detail));
});
