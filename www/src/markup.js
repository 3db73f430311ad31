// The widget's shadow DOM: panels, transport, readouts, sliders and view
// controls, built as elements (src/dom.js), never parsed from HTML. Only
// constants and the element's own id go in here; anything a page author or a
// link supplies is set later as text.

import { PRESETS } from "./presets.js";
import { FIELDS, fieldDom } from "./fields.js";
import { h } from "./dom.js";

/** The time-scale menu; any other accepted scale gets the one extra option marked data-custom. */
export const TIME_SCALES = [1, 0.5, 0.25, 0.1, 0.05, 0.02];

/** The whole widget, built as DOM. @param {string} id a prefix unique to this widget */
export function widgetDom(id) {
  const canvas = (label) => h("canvas", { role: "img", "aria-label": label });
  const button = (act, text, extra = {}) => h("button", { "data-act": act, ...extra }, text);
  const play = () => button("play", "Play", { class: "primary", "aria-pressed": "false" });
  const readout = (term, key) => h("div", {}, h("dt", {}, term), h("dd", { "data-out": key }));
  const check = (act, text) => h("label", {}, h("input", { type: "checkbox", "data-act": act }), ` ${text}`);
  return h(
    "div",
    { class: "wms", part: "widget" },
    h("div", { class: "error", "data-problems": true, role: "alert", hidden: true }),
    h("div", { class: "panel scene", "data-panel": "scene" }, canvas("Animated washing machine on its feet")),
    h(
      "div",
      { class: "panel chart", "data-panel": "chart" },
      h("h3", {}, "Displacement Δy(t) and floor force"),
      canvas("Strip chart of displacement and floor force against time"),
    ),
    h(
      "div",
      { class: "panel response", "data-panel": "response" },
      h("h3", {}, "Frequency response"),
      canvas("Steady amplitude against frequency ratio"),
      h(
        "p",
        { class: "caption" },
        "Green: the steady amplitude theory predicts for each speed; blue: the amplitude measured from the motion (traced while the speed changes); ring: the target speed.",
      ),
    ),
    h("div", { class: "panel mini bar", "data-panel": "mini" }, play(), button("reset", "Reset"), h("span", { class: "summary", "data-out": "summary" })),
    h(
      "div",
      { class: "panel transport", "data-panel": "controls" },
      h("div", { class: "bar" }, play(), button("step", "Step", { "aria-label": "Single step" }), button("reset", "Reset"), button("spinup", "Spin up from rest")),
      h(
        "div",
        { class: "bar" },
        h("label", { for: `${id}-preset` }, "Preset"),
        h("select", { id: `${id}-preset`, "data-act": "preset" }, Object.entries(PRESETS).map(([k, p]) => h("option", { value: k }, p.label))),
      ),
      h("p", { class: "note", "data-note": true }),
      h(
        "dl",
        { class: "readouts" },
        readout("natural frequency ω_n", "wn"),
        readout("damping ratio ζ", "zeta"),
        readout("drum speed now θ̇", "speed"),
        readout("frequency ratio r", "r"),
        readout("steady amplitude X", "x"),
        readout("amplitude measured", "xm"),
        readout("phase lag φ", "phase"),
        readout("floor force F_floor", "floor"),
      ),
    ),
    h(
      "div",
      { class: "panel controls", "data-panel": "controls" },
      h("div", { class: "sliders" }, FIELDS.map((f) => fieldDom(f, id))),
      h(
        "div",
        { class: "view" },
        h(
          "label",
          {},
          "Motion ×",
          h("input", { type: "range", min: 0, max: 2.3, step: 0.01, "data-act": "mag", "aria-label": "Motion magnification" }),
          h("output", { "data-out": "mag" }),
        ),
        h(
          "label",
          {},
          "Time ",
          h(
            "select",
            { "data-act": "timescale", "aria-label": "Time scale" },
            TIME_SCALES.map((s) => h("option", { value: s }, s === 1 ? "real time" : `×${s} slow motion`)),
            h("option", { "data-custom": true, hidden: true }),
          ),
        ),
        check("forcing", "forcing overlay"),
        check("envelope", "±X envelope"),
        button("csv", "Download CSV"),
      ),
    ),
    h("p", { class: "sr", "aria-live": "polite", "data-live": true }),
  );
}

/**
 * Fills the widget's problem box: why it stopped, if it did, and what is
 * wrong with its attributes; as text, never as markup (values come from
 * pages and links).
 * @param {HTMLElement} box @param {string} halted @param {string[]} lines
 */
export function showProblems(box, halted, lines) {
  const el = (tag, text = "") => h(tag, {}, text);
  box.replaceChildren();
  if (halted) box.append(el("p", halted));
  if (lines.length) {
    const list = el("ul");
    for (const l of lines) list.append(el("li", l));
    box.append(el("p", "Check this widget's attributes:"), list);
  }
  box.hidden = !box.childElementCount;
}
