// The embed page (embed.html), for an <iframe> in an LMS or a book: the
// widget alone, configured by the query string through the element's own
// attribute allow-list (src/attributes.js), as the standalone page is:
//
//   embed.html?preset=spinup&panels=chart+response&autoplay&theme=light
//
// After every change of its content height it posts
// `{ type: "washing-machine-sim:resize", height }` (CSS pixels) to the parent,
// so a host script of a few lines can size the frame (README, "Embedding").
//
// The parent may also steer it and listen (README, "Steering a frame"):
//   → { type: "washing-machine-sim:command", id, command, value }
//     command: setParams (value: an object), preset, theme (value: a name),
//     play, pause, reset, getState
//   ← { type: "washing-machine-sim:reply", id, ok: true, state } or
//     { type: "washing-machine-sim:reply", id, ok: false, error }
//   ← { type: "washing-machine-sim:state", state } (the element's wms-state:
//     after each change, four times a second while playing)
//   ← { type: "washing-machine-sim:error", message } (its wms-error)
// with state = { preset, params, time, playing }; the last two only once the
// parent has sent a command (getState will do), so a host that only sizes
// the frame gets only resize messages. Only the parent window is heard;
// `?origin=https://lms.example.edu` (repeatable) also limits which origins,
// and is then where state and errors are posted.
import { applyQuery } from "./washing-machine-sim.js";

/** The message's `type`, which a host checks before trusting `height`. */
export const RESIZE = "washing-machine-sim:resize";
export const COMMAND = "washing-machine-sim:command";
export const REPLY = "washing-machine-sim:reply";
export const STATE = "washing-machine-sim:state";
export const ERROR = "washing-machine-sim:error";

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

// ---- steering from the parent -------------------------------------------------
const origins = new URLSearchParams(location.search).getAll("origin");
const framed = parent !== window;
/** Set by the parent's first command: only a parent that speaks the protocol is sent state and errors unasked. */
let listening = false;
/** Posts `msg` to the parent: to each allowed origin, or to any if none was given. @param {object} msg */
function tell(msg) {
  if (!framed || !listening) return;
  for (const o of origins.length ? origins : ["*"]) parent.postMessage(msg, o);
}
const widget = /** @type {any} */ (el);
/** Where the run stands: the element's last wms-state (each command's own change has fired one by the time it returns). @type {object | null} */
let last = null;
const state = () => last ?? { preset: el.getAttribute("preset"), params: widget.params(), time: 0, playing: false };
/** @type {Record<string, (value: any) => void>} */
const COMMANDS = {
  setParams: (v) => {
    if (!v || typeof v !== "object") throw new Error(`setParams: value must be an object of parameters, not ${JSON.stringify(v)}`);
    widget.setParams(v);
  },
  preset: (v) => widget.setAttribute("preset", String(v)),
  theme: (v) => widget.setAttribute("theme", String(v)),
  play: () => widget.play(),
  pause: () => widget.pause(),
  reset: () => widget.reset(),
  getState: () => {},
};
addEventListener("message", (e) => {
  // Only the window that framed this page, and only from an allowed origin.
  if (!framed || e.source !== parent || (origins.length && !origins.includes(e.origin))) return;
  const m = e.data;
  if (!m || typeof m !== "object" || m.type !== COMMAND) return;
  listening = true;
  const reply = (/** @type {object} */ r) => /** @type {Window} */ (e.source).postMessage({ type: REPLY, id: m.id, ...r }, e.origin === "null" ? "*" : e.origin);
  const run = Object.hasOwn(COMMANDS, m.command) ? COMMANDS[m.command] : null;
  if (!run) return reply({ ok: false, error: `unknown command ${JSON.stringify(String(m.command))}: one of ${Object.keys(COMMANDS).join(", ")}` });
  try {
    run(m.value);
    reply({ ok: true, state: state() });
  } catch (err) {
    reply({ ok: false, error: err instanceof Error ? err.message : String(err) });
  }
});
el.addEventListener("wms-state", (e) => {
  last = /** @type {CustomEvent} */ (e).detail;
  tell({ type: STATE, state: last });
});
el.addEventListener("wms-error", (e) => tell({ type: ERROR, message: /** @type {CustomEvent} */ (e).detail.message }));
