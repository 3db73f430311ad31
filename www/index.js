// The standalone page (index.html): its settings live in the address bar,
// ?preset=…&drumSpeed=…&timeScale=…&magnification=…, so a link shares them.
// Only the element's own attribute names are applied, and each value goes
// through the element's own checks (it reports a bad one inside itself); any
// other key is shown on the page and never applied, so a link cannot set an
// event handler or a style.
import { applyQuery } from "./washing-machine-sim.js";

const el = /** @type {HTMLElement} */ (document.getElementById("sim"));
applyQuery(el, /** @type {HTMLElement} */ (document.getElementById("url-problems")), location.search);

el.addEventListener("wms-change", (e) => {
  const { preset, params, timeScale, magnification } = /** @type {CustomEvent} */ (e).detail;
  const u = new URLSearchParams({ preset });
  for (const [k, v] of Object.entries(params)) u.set(k, typeof v === "number" ? String(Number(v.toPrecision(6))) : String(v));
  u.set("timeScale", String(timeScale));
  u.set("magnification", String(magnification));
  history.replaceState(null, "", `?${u}`);
});
