// The widget's own inputs: the transport buttons, the preset menu, the
// sliders and their number boxes, the view controls (magnification, time
// scale, overlays), and keeping them in step with the run. Each handler runs
// guarded, as a frame does (a throw stops this widget only, with a message).
// Every function takes the element (`el`) and changes it only through its
// own methods and fields.

import { FIELDS, RPM, RPM_LABEL, fromSlider, toSlider, labelWithUnit } from "./fields.js";
import { TIME_SCALES } from "./markup.js";
import { PRESETS, presetNamed } from "./presets.js";
import * as attrs from "./attributes.js";
import { rich, plain, setText } from "./dom.js";
import { fmt, amplitude, mm } from "./numbers.js";
import { growthRate } from "./readouts.js";

/** Connects the element's inputs. @param {any} el */
export function wire(el) {
  const $ = el.$;
  const on = (target, type, fn) => target.addEventListener(type, (e) => el.sim && el.guard(() => fn(e)));
  const value = (e) => /** @type {HTMLInputElement} */ (e.target).value;
  on(el.root, "click", (e) => {
    // Several buttons share an action (the compact bar repeats play and reset).
    const act = /** @type {HTMLElement} */ (e.target).closest?.("[data-act]")?.getAttribute("data-act");
    if (act === "play") el.setPlaying(!el.playing);
    else if (act === "step") el.singleStep();
    else if (act === "reset") el.userReset();
    else if (act === "spinup") el.spinUp();
    else if (act === "stop") el.stopDrum();
    else if (act === "pin") el.togglePin();
    else if (act === "csv" || act === "csv-response") el.downloadCsv(act);
  });
  wirePresetMenu(el, on);
  on($('[data-act="mag"]'), "input", (e) => {
    el.magnification = Math.round(10 ** Number(value(e)));
    syncView(el);
    el.draw();
  });
  on($('[data-act="timescale"]'), "change", (e) => {
    el.setTimeScale(Number(value(e)));
    el.changed(`Time scale ×${fmt(el.timeScale)}.`);
  });
  for (const k of ["forcing", "envelope"]) {
    on($(`[data-act="${k}"]`), "change", (e) => {
      el.overlays[k] = /** @type {HTMLInputElement} */ (e.target).checked;
      el.draw();
    });
  }
  for (const f of FIELDS) {
    const range = /** @type {HTMLInputElement} */ ($(`#${el.id_}-${f.key}-r`));
    const num = /** @type {HTMLInputElement} */ ($(`#${el.id_}-${f.key}-n`));
    on(range, "input", () => setParam(el, f.key, fromSlider(f, Number(range.value)), num));
    on(num, "change", () => typed(el, f.key, num, 1));
  }
  on($('[data-act="contact"]'), "change", (e) => {
    const free = /** @type {HTMLInputElement} */ (e.target).checked;
    el.sim.setParams({ floorContact: free ? "unilateral" : "fixed" });
    el.paramsChanged();
    el.markModified();
    el.changed(free ? "The feet may now leave the floor: they push on it but never pull." : "The feet are held to the floor, as the notebook's model assumes.");
  });
  const rpm = /** @type {HTMLInputElement} */ ($(`#${el.id_}-rpm`));
  on(rpm, "change", () => typed(el, "drumSpeed", rpm, 1 / RPM));
}

/**
 * The preset menu loads a preset when the choice is committed, not while
 * the student arrows through it: Chromium (and others) fire `change` on
 * every arrow key of a closed <select>, and each load restarts the run. A
 * change that follows a key which only moves the selection (arrows,
 * Home/End, Page keys, type-ahead) waits for Enter or for the menu to lose
 * focus; Escape puts the loaded preset back. A mouse or touch choice, or
 * one made in the open list (whose keys the page does not see, and which
 * fires one change when it closes), applies at once.
 */
function wirePresetMenu(el, on) {
  const menu = /** @type {HTMLSelectElement} */ (el.$('[data-act="preset"]'));
  let browsing = false; // the last key only moved the selection
  let pending = false; // a change is waiting for Enter or blur
  const commit = () => {
    pending = false;
    if (menu.value === el.preset || !presetNamed(menu.value)) return;
    el.applyPreset(menu.value, {});
    el.changed(`Preset: ${PRESETS[el.preset].label}.`);
  };
  menu.addEventListener("pointerdown", () => (browsing = false));
  on(menu, "keydown", (e) => {
    const k = /** @type {KeyboardEvent} */ (e);
    if (k.key === "Enter") {
      browsing = false;
      // A choice waiting is loaded; Enter then does not also open the list (Chromium on Linux opens it on Enter).
      if (pending) k.preventDefault();
      commit();
    } else if (k.key === "Escape" && pending) {
      pending = false;
      menu.value = el.preset;
    } else {
      // Alt+arrow, space and F4 open the list, whose keys the page does not see.
      browsing = !k.altKey && (/^(Arrow(Up|Down|Left|Right)|Home|End|Page(Up|Down))$/.test(k.key) || (k.key.length === 1 && k.key !== " "));
    }
  });
  on(menu, "change", () => {
    if (browsing) pending = menu.value !== el.preset;
    else commit();
  });
  on(menu, "blur", () => pending && commit());
}

/** A number box's text, parsed as written, times `scale` (1/RPM for the rpm box). */
function typed(el, key, input, scale) {
  const shown = scale === 1 ? labelWithUnit(key) : RPM_LABEL;
  // The range only in the box's own unit (the rpm box's would be in rad/s).
  const r = attrs.readParam(key, input.value, shown, scale === 1 ? el.sim : null);
  if (r.problem) return inputProblem(el, key, input, r.problem);
  const v = Number(r.value) * scale;
  setParam(el, key, v, input, input.value, shown, scale === 1 ? "" : ` (that is ${fmt(v)} rad/s)`);
}

/** A number box's refusal, under the box (the label in notation, what was typed as text) and in the live region. */
function inputProblem(el, key, input, text) {
  input.setAttribute("aria-invalid", "true");
  const label = [labelWithUnit(key), RPM_LABEL].find((l) => text.startsWith(l));
  const msg = el.$(`#${el.id_}-${key}-m`);
  if (label) msg.replaceChildren(...rich(label), text.slice(label.length));
  else msg.textContent = text;
  el.announce(plain(text));
}

/**
 * One parameter from a control (a slider, a box, the response plot's
 * cursor): applied mid-run, or refused under its box with the run untouched.
 */
export function setParam(el, key, value, input, raw = String(value), label = labelWithUnit(key), aside = "") {
  const before = el.derived?.equilibrium;
  const dy = el.sim.displacement;
  try {
    el.sim.setParams({ [key]: value });
  } catch (err) {
    return inputProblem(el, key, input, attrs.refusal(key, raw, err, label) + aside);
  }
  if (key === "drumSpeed") el.runDown = null; // a new target speed: no run-down to replay
  input.removeAttribute("aria-invalid");
  el.$(`#${el.id_}-${key}-m`).textContent = "";
  if (key === "spinUpTime") el.showSpinUpTime(false);
  // Initial conditions are where a run starts: the run starts again from them.
  if (key === "initialDisplacement" || key === "initialVelocity") el.restart();
  else el.paramsChanged();
  el.markModified();
  const d = el.derived;
  let jump = "";
  // Δy is measured from the static equilibrium; a new k, mass, g or free length moves it, and Δy jumps while the housing does not.
  if (before !== undefined && Math.abs(d.equilibrium - before) > 1e-7) {
    const moved = `Δy jumped by ${mm(el.sim.displacement - dy)}: the equilibrium y_eq moved from ${mm(before)} to ${mm(d.equilibrium)} above the floor; the housing itself did not move.`;
    el.$("[data-note]").replaceChildren(...rich(moved));
    el.modified = true;
    jump = ` ${plain(moved)}`;
  }
  el.changed(
    `${plain(attrs.PARAM_LABELS.get(key) ?? key)} ${fmt(value, 4)}: r = ${fmt(d.frequencyRatio)}, steady amplitude ${amplitude(d.steadyAmplitude, growthRate(d, d.frequencyRatio * d.naturalFrequency))}.${jump}`,
  );
}

/** The sliders, boxes and the feet's box as the parameters `p` are (a box being typed in is left alone). */
export function syncInputs(el, p, d) {
  const $ = el.$;
  for (const f of FIELDS) {
    const v = p[f.key];
    const num = /** @type {HTMLInputElement} */ ($(`#${el.id_}-${f.key}-n`));
    const range = /** @type {HTMLInputElement} */ ($(`#${el.id_}-${f.key}-r`));
    if (el.root.activeElement !== num) num.value = String(Number(v.toPrecision(5)));
    num.removeAttribute("aria-invalid");
    range.value = String(toSlider(f, v));
    range.setAttribute("aria-valuetext", `${fmt(v, 4)} ${f.unit}`);
    if (f.key === "damping") setText($(`#${el.id_}-zeta`), `ζ = ${fmt(d.dampingRatio)}`);
    const msg = $(`#${el.id_}-${f.key}-m`);
    if (msg.firstChild) msg.replaceChildren();
  }
  /** @type {HTMLInputElement} */ ($('[data-act="contact"]')).checked = p.floorContact === "unilateral";
  const rpm = /** @type {HTMLInputElement} */ ($(`#${el.id_}-rpm`));
  rpm.removeAttribute("aria-invalid");
  if (el.root.activeElement !== rpm) rpm.value = String(Math.round(p.drumSpeed * RPM));
}

/** The view controls as the element's view is: magnification, time scale, overlays. */
export function syncView(el) {
  const $ = el.$;
  const mag = /** @type {HTMLInputElement} */ ($('[data-act="mag"]'));
  mag.value = String(Math.log10(el.magnification));
  mag.setAttribute("aria-valuetext", `×${fmt(el.magnification)}`);
  setText($('[data-out="mag"]'), fmt(el.magnification));
  // A scale off the menu shows in its one spare option, so syncing never adds options.
  const ts = /** @type {HTMLSelectElement} */ ($('[data-act="timescale"]'));
  const custom = /** @type {HTMLOptionElement} */ (ts.querySelector("[data-custom]"));
  custom.hidden = TIME_SCALES.includes(el.timeScale);
  custom.value = custom.hidden ? "" : String(el.timeScale);
  setText(custom, custom.hidden ? "" : `×${fmt(el.timeScale)} slow motion`);
  ts.value = String(el.timeScale);
  /** @type {HTMLInputElement} */ ($('[data-act="forcing"]')).checked = el.overlays.forcing;
  /** @type {HTMLInputElement} */ ($('[data-act="envelope"]')).checked = el.overlays.envelope;
}

/**
 * The parts of the controls the author kept (`controls`), and the view
 * controls of figures that are shown (no chart: no overlays, no CSV; no
 * scene: no magnification). A controls panel left empty is hidden.
 * @param {any} el @param {string[]} panels the panels shown
 */
export function showParts(el, panels) {
  const parts = el.parts ?? attrs.CONTROL_PARTS;
  for (const x of el.root.querySelectorAll("[data-part]")) /** @type {HTMLElement} */ (x).hidden = !parts.includes(x.getAttribute("data-part") ?? "");
  for (const x of el.root.querySelectorAll("[data-needs]")) /** @type {HTMLElement} */ (x).hidden = !panels.includes(x.getAttribute("data-needs") ?? "");
  el.$(".transport").hidden = !panels.includes("controls") || !["preset", "transport", "readouts"].some((p) => parts.includes(p));
  el.$(".controls").hidden = !panels.includes("controls") || !["sliders", "view"].some((p) => parts.includes(p));
}
