// The tools, each a module loaded the first time a figure uses it (one
// fetch per page, whatever the number of widgets; the single-file and
// notebook builds carry them inline):
//
//   cursor.js   the read-off cursor of a plot: on the plot's first pointer
//               or keyboard focus
//   drag.js     dragging the housing to where a run starts: on the scene's
//               first pointer
//   compare.js  a second design run alongside: when a compare attribute is
//               set or "Pin this run" pressed
//   csv.js      the CSV files: when a download button is pressed
//
// What a keyboard or screen-reader user meets before any use is here, in the
// element's bundle: a plot is focusable and says its keys; the scene says
// its housing can be dragged. The events of a first use are kept while the
// module is on its way and handed to the tool when it is made, so the first
// hover shows the crosshair and the first press grabs the housing.

import { h } from "../dom.js";

/** @type {Record<string, () => Promise<any>>} */
const LAZY = {
  cursor: () => import("./cursor.js"),
  drag: () => import("./drag.js"),
  compare: () => import("./compare.js"),
  csv: () => import("./csv.js"),
};
/** @type {Record<string, any>} */
const loaded = {};
/** @type {Record<string, Promise<any>>} */
const loads = {};

/** Tool `name`'s module if it is here, else null. @param {string} name */
export const tool = (name) => loaded[name] ?? null;

/** Loads tool `name` (once; a failed load is tried again the next time). @param {string} name */
export function loadTool(name) {
  return (loads[name] ??= LAZY[name]().then(
    (mod) => (loaded[name] = mod),
    (err) => {
      delete loads[name];
      throw err;
    },
  ));
}

/** Keys a focused plot answers (their default, scrolling the page, is kept off while the cursor loads; Escape is left to the page). */
const KEYS = /^(Arrow(Left|Right|Up|Down)|Home|End|Page(Up|Down)|Enter)$/;

/**
 * Makes a tool on `target`'s first use: from the first event of `wake`,
 * every event of `kept` is kept until the module of tool `name` is here;
 * then `make(mod)` makes the tool (which listens for itself from then on)
 * and `replay(tool, e)` hands it the kept events in order.
 * @param {EventTarget} target @param {string[]} wake @param {string[]} kept @param {string} name
 * @param {(mod: any) => any} make @param {(t: any, e: Event) => void} replay
 */
export function onFirstUse(target, wake, kept, name, make, replay) {
  /** @type {Event[] | null} */
  let queue = null;
  const types = [...new Set([...wake, ...kept])];
  const listen = (e) => {
    if (queue) {
      if (e instanceof KeyboardEvent && KEYS.test(e.key)) e.preventDefault();
      return void (kept.includes(e.type) && queue.push(e));
    }
    if (!wake.includes(e.type)) return;
    queue = kept.includes(e.type) ? [e] : [];
    loadTool(name).then(
      (mod) => {
        for (const t of types) target.removeEventListener(t, listen);
        const made = make(mod);
        const q = /** @type {Event[]} */ (queue);
        queue = null;
        if (made) for (const ev of q) replay(made, ev);
      },
      (err) => {
        queue = null; // asked for again at the next use
        console.warn(`washing-machine-sim: the ${name} could not be loaded:`, err);
      },
    );
  };
  for (const t of types) target.addEventListener(t, listen);
}

/** What each plot's cursor adds to the keys' hint. */
const CURSOR_HINTS = {
  chart: "Up and Down switch between the displacement and the floor-force row.",
  response: "Enter, or a click, sets the drum speed at the cursor's r.",
};

/**
 * A plot's canvas as its cursor needs it, before the cursor is loaded: in a
 * positioned box (the crosshair's), focusable, its keys described, vertical
 * drags left to the page.
 * @param {HTMLCanvasElement} canvas @param {string} panel
 */
export function cursorReady(canvas, panel) {
  const wrap = h("div", { class: "cursor-wrap" });
  wrap.style.position = "relative";
  canvas.replaceWith(wrap);
  wrap.append(canvas);
  canvas.tabIndex = 0;
  canvas.setAttribute("role", "application");
  canvas.style.touchAction = "pan-y pinch-zoom";
  const described = canvas.getAttribute("aria-describedby");
  const hintId = `${described}-keys`;
  const more = CURSOR_HINTS[/** @type {keyof typeof CURSOR_HINTS} */ (panel)] ?? "";
  wrap.append(h("p", { class: "sr", id: hintId }, `Arrow keys move a read-off cursor and say the values under it; Shift for larger steps, Home and End for the ends, Escape hides it. ${more}`.trim()));
  canvas.setAttribute("aria-describedby", `${described} ${hintId}`);
}

/** The scene says its housing can be dragged (the Δy(0) slider is the keyboard's way). */
const DRAG_HINT =
  "The housing can be dragged up or down with a mouse, pen or finger; letting go starts the run again from there, at rest. From the keyboard, the initial displacement Δy(0) slider does the same.";

/**
 * The scene's canvas as dragging needs it before drag.js is loaded: the hint
 * in its description, and a first touch on the housing kept from scrolling
 * the page (the browser settles a touch's panning at its touchstart, before
 * the module could; drag.js does the same for itself once it is here).
 * @param {HTMLCanvasElement} canvas @param {HTMLElement} panel @param {string} id
 * @param {() => {left: number, top: number, width: number, height: number} | null} housing where the housing was last drawn, CSS px
 * @param {() => boolean} loaded whether drag.js has taken over
 */
export function dragReady(canvas, panel, id, housing, loaded) {
  const hint = h("p", { class: "sr", id: `${id}-scene-drag` }, DRAG_HINT);
  panel.append(hint);
  canvas.setAttribute("aria-describedby", `${canvas.getAttribute("aria-describedby") ?? ""} ${hint.id}`.trim());
  const MARGIN = 8; // CSS px around the housing that a finger still grabs (drag.js's TOUCH_MARGIN)
  canvas.addEventListener(
    "touchstart",
    (e) => {
      const g = housing();
      const t = e.touches[0];
      if (loaded() || !g || !t || !e.cancelable || e.touches.length > 1) return;
      const r = canvas.getBoundingClientRect();
      const x = ((t.clientX - r.left) * canvas.clientWidth) / (r.width || 1);
      const y = ((t.clientY - r.top) * canvas.clientHeight) / (r.height || 1);
      if (x >= g.left - MARGIN && x <= g.left + g.width + MARGIN && y >= g.top - MARGIN && y <= g.top + g.height + MARGIN) e.preventDefault();
    },
    { passive: false },
  );
}
