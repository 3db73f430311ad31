// The widget's shadow DOM: panels, transport, readouts, sliders and view
// controls. Only constants and the element's own id go into this markup;
// anything a page author or a link supplies is set later as text.

import { CSS } from "./styles.js";
import { PRESETS } from "./presets.js";
import { FIELDS, fieldHtml } from "./fields.js";

/** The time-scale menu; any other accepted scale gets the one extra option marked data-custom. */
export const TIME_SCALES = [1, 0.5, 0.25, 0.1, 0.05, 0.02];

/** @param {string} id a prefix unique to this widget */
export function widgetHtml(id) {
  const presetOptions = Object.entries(PRESETS).map(([k, p]) => `<option value="${k}">${p.label}</option>`).join("");
  const scales = TIME_SCALES.map((s) => `<option value="${s}">${s === 1 ? "real time" : `×${s} slow motion`}</option>`).join("");
  return `<style>${CSS}</style>
      <div class="wms" part="widget">
        <div class="error" data-problems role="alert" hidden></div>
        <div class="panel scene" data-panel="scene"><canvas role="img" aria-label="Animated washing machine on its feet"></canvas></div>
        <div class="panel chart" data-panel="chart"><h3>Displacement Δy(t) and floor force</h3><canvas role="img" aria-label="Strip chart of displacement and floor force against time"></canvas></div>
        <div class="panel response" data-panel="response"><h3>Frequency response</h3><canvas role="img" aria-label="Steady amplitude against frequency ratio"></canvas>
          <p class="caption">Green: the steady amplitude theory predicts for each speed; blue: the amplitude measured from the motion (traced while the speed changes); ring: the target speed.</p></div>
        <div class="panel mini bar" data-panel="mini">
          <button class="primary" data-act="play" aria-pressed="false">Play</button>
          <button data-act="reset">Reset</button>
          <span class="summary" data-out="summary"></span>
        </div>
        <div class="panel transport" data-panel="controls">
          <div class="bar">
            <button class="primary" data-act="play" aria-pressed="false">Play</button>
            <button data-act="step" aria-label="Single step">Step</button>
            <button data-act="reset">Reset</button>
            <button data-act="spinup">Spin up from rest</button>
          </div>
          <div class="bar"><label for="${id}-preset">Preset</label>
            <select id="${id}-preset" data-act="preset">${presetOptions}</select></div>
          <p class="note" data-note></p>
          <dl class="readouts">
            <div><dt>natural frequency ω_n</dt><dd data-out="wn"></dd></div>
            <div><dt>damping ratio ζ</dt><dd data-out="zeta"></dd></div>
            <div><dt>drum speed now θ̇</dt><dd data-out="speed"></dd></div>
            <div><dt>frequency ratio r</dt><dd data-out="r"></dd></div>
            <div><dt>steady amplitude X</dt><dd data-out="x"></dd></div>
            <div><dt>amplitude measured</dt><dd data-out="xm"></dd></div>
            <div><dt>phase lag φ</dt><dd data-out="phase"></dd></div>
            <div><dt>floor force F_floor</dt><dd data-out="floor"></dd></div>
          </dl>
        </div>
        <div class="panel controls" data-panel="controls">
          <div class="sliders">${FIELDS.map((f) => fieldHtml(f, id)).join("")}</div>
          <div class="view">
            <label>Motion ×<input type="range" min="0" max="2.3" step="0.01" data-act="mag" aria-label="Motion magnification"><output data-out="mag"></output></label>
            <label>Time <select data-act="timescale" aria-label="Time scale">${scales}<option data-custom hidden></option></select></label>
            <label><input type="checkbox" data-act="forcing"> forcing overlay</label>
            <label><input type="checkbox" data-act="envelope"> ±X envelope</label>
            <button data-act="csv">Download CSV</button>
          </div>
        </div>
        <p class="sr" aria-live="polite" data-live></p>
      </div>`;
}

/**
 * Fills the widget's problem box: why it stopped, if it did, and what is
 * wrong with its attributes; as text, never as markup (values come from
 * pages and links).
 * @param {HTMLElement} box @param {string} halted @param {string[]} lines
 */
export function showProblems(box, halted, lines) {
  const el = (tag, text = "") => Object.assign(document.createElement(tag), { textContent: text });
  box.replaceChildren();
  if (halted) box.append(el("p", halted));
  if (lines.length) {
    const list = el("ul");
    for (const l of lines) list.append(el("li", l));
    box.append(el("p", "Check this widget's attributes:"), list);
  }
  box.hidden = !box.childElementCount;
}
