// The widget's shadow DOM: panels, transport, readouts, sliders and view
// controls, built as elements (src/dom.js), never parsed from HTML. Only
// constants and the element's own id go in here; anything a page author or a
// link supplies is set later as text.
//
// Screen readers: each canvas is an image with a name and a description of
// what it shows now (describe.js keeps it current), each data panel has a
// visually hidden table, and the widget has one live region ([data-live]).
// Parts an author can hide (the `controls` attribute) carry data-part.

import { PRESETS } from "./presets.js";
import { FIELDS, fieldDom } from "./fields.js";
import { h, rich } from "./dom.js";

/** The time-scale menu; any other accepted scale gets the one extra option marked data-custom. */
export const TIME_SCALES = [1, 0.5, 0.25, 0.1, 0.05, 0.02];

/** The readout list: key, term (with notation), in display order. */
export const READOUTS = [
  ["wn", "natural frequency ω_n"],
  ["zeta", "damping ratio ζ"],
  ["speed", "drum speed now θ̇"],
  ["r", "frequency ratio r"],
  ["mt", "total mass m_T"],
  ["f0", "forcing F_0 = m_c e θ̇²"],
  ["x", "steady amplitude X"],
  ["xm", "amplitude measured"],
  ["phase", "phase lag φ"],
  ["phasem", "phase lag measured"],
  ["delta", "log decrement δ"],
  ["floor", "floor force F_floor now"],
  ["ft", "floor-force amplitude F_T"],
  ["weight", "weight m_T g"],
  ["sag", "static sag m_T g / k"],
  ["yeq", "equilibrium y_eq"],
  ["liftoff", "lift-off speed (steady)"],
  ["flight", "the feet now"],
];

/** The whole widget, built as DOM. @param {string} id a prefix unique to this widget */
export function widgetDom(id) {
  const button = (act, text, extra = {}) => h("button", { type: "button", "data-act": act, ...extra }, text);
  // A toggle: its name stays "Play"; aria-pressed (and the icon drawn by CSS) says whether it is playing.
  const play = () => button("play", "Play", { class: "primary", "aria-pressed": "false" });
  const readout = ([key, term]) => h("div", { "data-readout": key }, h("dt", {}, rich(term)), h("dd", { "data-out": key }));
  const check = (act, text) => h("label", { "data-needs": "chart" }, h("input", { type: "checkbox", "data-act": act }), ` ${text}`);
  const heading = (text) => h("h3", { class: "heading" }, rich(text));
  const box = (panel, title, kind = "") => h("div", { class: `panel ${kind}${panel}`, "data-panel": panel }, heading(title));
  return h(
    "div",
    { class: "wms", part: "widget" },
    h("div", { class: "error", "data-problems": true, hidden: true }),
    // Each panel's box and heading; its module (src/panels/) builds the rest inside.
    h("div", { class: "figs" }, h("div", { class: "panel scene", "data-panel": "scene" }), box("chart", "Displacement Δy(t) and floor force")),
    box("response", "Frequency response"),
    box("equation", "The equation of motion"),
    box("transmissibility", "Transmissibility: the force on the floor", "ratio "),
    box("phase", "Phase lag", "ratio "),
    box("energy", "Where the energy goes"),
    h(
      "div",
      { class: "panel mini bar", "data-panel": "mini" },
      play(),
      button("reset", "Reset"),
      // Fixed words and notation, with a text node per number (readouts.js writes them).
      h(
        "span",
        { class: "summary", "data-out": "summary" },
        "r = ",
        h("span", { "data-sum": "r" }, "—"),
        " · X = ",
        h("span", { "data-sum": "x" }, "—"),
        " · measured ",
        h("span", { "data-sum": "xm" }, "—"),
        " · ",
        rich("F_floor"),
        " ",
        h("span", { "data-sum": "floor" }, "—"),
      ),
      h("span", { class: "pace", "data-out": "pace", hidden: true }),
    ),
    h(
      "div",
      { class: "panel transport", "data-panel": "controls" },
      h(
        "div",
        { class: "bar", "data-part": "transport" },
        play(),
        button("step", "Step", { "aria-label": "Single step" }),
        button("reset", "Reset"),
        button("spinup", "Spin up from rest"),
        button("stop", "Stop the drum"),
        h("span", { class: "ts", "data-out": "ts", hidden: true }),
        h("span", { class: "pace", "data-out": "pace", hidden: true }),
      ),
      h(
        "div",
        { class: "bar", "data-part": "preset" },
        h("label", { for: `${id}-preset` }, "Preset"),
        h("select", { id: `${id}-preset`, "data-act": "preset" }, Object.entries(PRESETS).map(([k, p]) => h("option", { value: k }, p.label))),
      ),
      h("p", { class: "note", "data-note": true }),
      h("dl", { class: "readouts", "data-part": "readouts" }, READOUTS.map(readout)),
    ),
    h(
      "div",
      { class: "panel controls", "data-panel": "controls" },
      h(
        "div",
        { class: "sliders", "data-part": "sliders" },
        FIELDS.map((f) => fieldDom(f, id)),
        // floorContact: "unilateral" (checked) or "fixed", the notebook's model.
        h("label", { class: "check contact" }, h("input", { type: "checkbox", "data-act": "contact" }), " Feet may leave the floor (they push, never pull)"),
      ),
      h(
        "div",
        { class: "view", "data-part": "view" },
        h(
          "label",
          { "data-needs": "scene" },
          "Motion ×",
          h("input", { type: "range", min: 0, max: 2.3, step: 0.01, "data-act": "mag", "aria-label": "Motion magnification" }),
          // Not an <output>: that is a live region of its own, and the widget has one.
          h("span", { "data-out": "mag" }),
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
        // Its words say what it will do ("Remove the comparison" once one is shown).
        button("pin", "Pin this run", { title: "Keep this design to compare against: change a parameter and both run on" }),
        button("csv", "Download run (CSV)", { "data-needs": "chart" }),
        button("csv-response", "Download response (CSV)", { "data-needs": "response" }),
      ),
    ),
    h("p", { class: "sr", "aria-live": "polite", "data-live": true }),
  );
}

/**
 * Gives the panels' headings level `n` (1–6): each <hN> is replaced by one
 * of the new level with the same content.
 * @param {ParentNode} root @param {number} n
 */
export function setHeadingLevel(root, n) {
  for (const old of root.querySelectorAll(".heading")) {
    if (old.tagName === `H${n}`) continue;
    const el = h(`h${n}`, { class: "heading" });
    el.append(...old.childNodes);
    old.replaceWith(el);
  }
}

/**
 * Fills the widget's problem box: why it stopped, if it did, and what is
 * wrong with its attributes; as text, never as markup (values come from
 * pages and links). Returns the box's text, for the live region.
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
  // What is said: each paragraph and item its own sentence (textContent would run them together).
  return [halted, lines.length ? "Check this widget's attributes:" : "", ...lines].filter(Boolean).join(" ");
}
