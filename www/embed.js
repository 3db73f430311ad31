// The embed page (embed.html), for an <iframe> in an LMS or a book: the
// widget alone, configured by the query string through the element's own
// attribute allow-list (src/attributes.js), as the standalone page is:
//
//   embed.html?preset=spinup&panels=chart+response&autoplay&theme=light
//
// After every change of its content height it posts
// `{ type: "washing-machine-sim:resize", height }` (CSS pixels) to the parent,
// so a host script of a few lines can size the frame (README, "Embedding").
import { applyQuery } from "./washing-machine-sim.js";

/** The message's `type`, which a host checks before trusting `height`. */
export const RESIZE = "washing-machine-sim:resize";

const el = /** @type {HTMLElement} */ (document.getElementById("sim"));
applyQuery(el, /** @type {HTMLElement} */ (document.getElementById("url-problems")), location.search);

const root = document.documentElement;
let posted = -1;
function post() {
  const height = Math.ceil(root.getBoundingClientRect().height);
  if (height === posted) return;
  posted = height;
  if (parent !== window) parent.postMessage({ type: RESIZE, height }, "*");
}
new ResizeObserver(post).observe(root);
// The host applied a height (the frame's viewport is now what was posted):
// from here on the frame never needs its own scrollbar.
addEventListener("resize", () => {
  if (posted > 0 && Math.abs(innerHeight - posted) <= 1) root.classList.add("sized");
});
