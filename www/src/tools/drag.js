// Dragging the housing in the scene to where a run should start (issue 11,
// item 7): press on it with a mouse, pen or finger, move it up or down, let
// go, and the run starts again from there, a free vibration with the drum at
// rest or a forced one with it turning.
//
// While held, the run is paused and the housing follows the pointer: its
// bottom's height above the equilibrium line, in CSS px, over the scene's
// pixels per metre times the magnification, is the Δy(0) being set (shown in
// a label beside the housing, over the canvas, so nothing below moves). It is clamped to what the simulation accepts
// for initialDisplacement (read from its own refusal, so the range is the
// API's) and to what the scene draws unclipped, so the housing never leaves
// the pointer's grip. Let go: initialDisplacement becomes that Δy (to 4
// significant digits, well under a pixel at any magnification) and
// initialVelocity 0, released from rest: the notebook's free-vibration start,
// and one that a student can repeat (a fling's speed estimated from the last
// few pointer moves would differ every time; the Δẏ(0) slider sets one on
// purpose). The run then restarts and plays through the element's own
// restart path, so sliders, the CSV's parameter log, the live region and
// `wms-change` follow as for any change. Escape, a pointercancel, or a
// press that never moved (a click) puts everything back as it was.
//
// Touch: the page keeps scrolling when a touch starts anywhere but on the
// housing. One that starts on it cancels its touchstart (that gesture only;
// the listener is the scene canvas's own, not passive). That is what keeps
// the drag from scrolling: the browser settles a touch's panning when it
// starts, so touch-action set in pointerdown comes too late for it (tested
// in Chromium: the page scrolled and the drag was cancelled). While held the
// canvas still has touch-action: none, so a second finger does not zoom.

import { mm } from "../numbers.js";
import { h, setText } from "../dom.js";

/** CSS px a press must move before it is a drag rather than a click. */
const SLOP = { mouse: 3, touch: 6 };
/** CSS px around the housing that still grab it with a finger or pen. */
const TOUCH_MARGIN = 8;
export class HousingDrag {
  /**
   * @param {any} el the widget (the element)
   * @param {import("../draw/canvas.js").Surface} surface the scene's
   * @param {HTMLElement} panel the scene's panel, which gets the label (its hint is in the element's bundle: tools/index.js dragReady)
   * @param {(key: string) => {min: number, max: number} | null} accepted the range the simulation accepts for a parameter (attributes.js acceptedRange)
   */
  constructor(el, surface, panel, accepted) {
    this.el = el;
    this.accepted = accepted;
    this.surface = surface;
    this.canvas = surface.canvas;
    /** The Δy being set while the housing is held, m; null otherwise (draw() shows it). @type {number | null} */
    this.held = null;
    /** The press in progress: its pointer, where it grabbed, whether it moved, and how to undo the pause. */
    this.press = /** @type {{id: number, y0: number, grip: number, moved: boolean, slop: number, wasPlaying: boolean} | null} */ (null);
    this.panel = panel;
    // The Δy being set, beside the held housing; a visual echo only (the release is announced).
    this.label = h("span", { class: "caption", "data-drag": true, "aria-hidden": "true", hidden: true });
    const st = this.label.style; // CSSOM, not a style attribute, so a strict style-src allows it
    Object.assign(st, { position: "absolute", margin: "0", padding: "1px 6px", whiteSpace: "nowrap", pointerEvents: "none", transform: "translateY(-50%)" });
    Object.assign(st, { color: "var(--wms-accent)", background: "var(--wms-bg)", border: "1px solid var(--wms-accent)", borderRadius: "4px", fontVariantNumeric: "tabular-nums" });
    panel.append(this.label);
    this.onKey = this.onKey.bind(this);
    // Its listeners; the events of its first use, kept while this module
    // loaded, come through handle() too (tools/index.js onFirstUse).
    for (const type of ["pointerdown", "pointermove", "pointerup", "pointercancel", "lostpointercapture", "pointerleave"]) this.canvas.addEventListener(type, (e) => this.handle(e));
    // A touch that starts on the housing is the drag's, not the page's scroll.
    this.canvas.addEventListener("touchstart", (e) => this.press && e.cancelable && e.preventDefault(), { passive: false });
  }

  /** One pointer event on the scene. @param {Event} e */
  handle(e) {
    const el = this.el;
    if (!el.sim) return;
    el.guard(() => {
      const p = /** @type {PointerEvent} */ (e);
      if (e.type === "pointerdown") this.down(p);
      else if (e.type === "pointermove") this.move(p);
      else if (e.type === "pointerup") this.up(p);
      else if (e.type === "pointercancel" || e.type === "lostpointercapture") this.cancel();
      else if (e.type === "pointerleave" && !this.press) this.canvas.style.cursor = "";
    });
  }

  /** Where the housing was last drawn, and its scale (the scene panel's housing(), scene.js housingOf), for tests and pages. */
  get box() {
    return this.el.panels.scene.housing();
  }

  /** Whether a drag may start now: a running widget showing its scene, not stopped or printing. */
  usable() {
    const el = this.el;
    return !!el.sim && el.shown.includes("scene") && !el.halted && !el.live;
  }

  /** The pointer's height in the scene, CSS px from its top. @param {PointerEvent} e */
  y(e) {
    const r = this.canvas.getBoundingClientRect();
    return ((e.clientY - r.top) * this.surface.height) / (r.height || 1);
  }

  /** Whether `e` is over the housing as last drawn. @param {PointerEvent} e */
  over(e) {
    const g = this.el.panels.scene.housing();
    if (!g || !this.usable()) return false;
    const r = this.canvas.getBoundingClientRect();
    const x = ((e.clientX - r.left) * this.surface.width) / (r.width || 1);
    const y = this.y(e);
    const m = e.pointerType === "mouse" ? 0 : TOUCH_MARGIN;
    return x >= g.left - m && x <= g.left + g.width + m && y >= g.top - m && y <= g.top + g.height + m;
  }

  /** @param {PointerEvent} e */
  down(e) {
    if (this.press || !e.isPrimary || (e.pointerType === "mouse" && e.button !== 0) || !this.over(e)) return;
    const g = /** @type {NonNullable<ReturnType<typeof import("../panels/scene.js").housingOf>>} */ (this.el.panels.scene.housing());
    e.preventDefault(); // no text selection, no focus moved
    // A press replayed after this module loaded may be over already: then there is nothing to capture.
    try {
      this.canvas.setPointerCapture(e.pointerId);
    } catch {
      return;
    }
    this.canvas.style.touchAction = "none";
    this.canvas.style.cursor = "grabbing";
    const y = this.y(e);
    // The housing's bottom as drawn, and how far above it the pointer took hold.
    const bottom = g.top + g.height;
    this.press = { id: e.pointerId, y0: y, grip: bottom - y, moved: false, slop: e.pointerType === "mouse" ? SLOP.mouse : SLOP.touch, wasPlaying: this.el.playing };
    this.el.setPlaying(false);
    this.hold(y);
    window.addEventListener("keydown", this.onKey, true);
  }

  /** @param {PointerEvent} e */
  move(e) {
    if (!this.press) {
      if (e.pointerType === "mouse") this.canvas.style.cursor = this.over(e) ? "grab" : "";
      return;
    }
    if (e.pointerId !== this.press.id) return;
    // The scene hidden (or the widget stopped) under the pointer: nothing left to hold.
    if (!this.usable()) return this.cancel();
    const y = this.y(e);
    if (Math.abs(y - this.press.y0) >= this.press.slop) this.press.moved = true;
    this.hold(y);
  }

  /** Holds the housing with its grip at pointer height `y` (CSS px), clamped; shows the Δy. @param {number} y */
  hold(y) {
    const g = this.el.panels.scene.housing();
    const press = this.press;
    if (!g || !press) return;
    const perM = g.pxPerM * g.magnification;
    const api = this.accepted("initialDisplacement");
    const lo = Math.max(-g.limit / perM, api?.min ?? -Infinity);
    const hi = Math.min(g.limit / perM, api?.max ?? Infinity);
    const dy = (g.eqY - (y + press.grip)) / perM;
    this.held = Math.min(hi, Math.max(lo, dy));
    this.el.draw();
    this.showLabel(`Δy(0) = ${mm(this.held)}`);
  }

  /**
   * Shows `text` left of the housing as just drawn, at its middle height (on
   * the housing where there is no room beside it).
   * @param {string} text
   */
  showLabel(text) {
    const g = this.el.panels.scene.housing();
    if (!g) return;
    setText(this.label, text);
    this.label.hidden = false;
    const c = this.canvas.getBoundingClientRect();
    const p = this.panel.getBoundingClientRect();
    const sx = c.width / (this.surface.width || 1);
    const sy = c.height / (this.surface.height || 1);
    const x = Math.max(4, g.left * sx - 6 - this.label.offsetWidth);
    this.label.style.left = `${c.left - p.left - this.panel.clientLeft + x}px`;
    this.label.style.top = `${c.top - p.top - this.panel.clientTop + (g.top + g.height / 2) * sy}px`;
  }

  /** @param {PointerEvent} e */
  up(e) {
    const press = this.press;
    if (!press || e.pointerId !== press.id) return;
    if (!press.moved || !this.usable()) return this.cancel();
    this.move(e);
    const dy = Number(/** @type {number} */ (this.held).toPrecision(4));
    this.end(this.over(e) ? "grab" : "");
    const el = this.el;
    el.sim.setParams({ initialDisplacement: dy, initialVelocity: 0 }); // within range: clamped above
    el.restart();
    el.markModified();
    el.setPlaying(true);
    const p = el.sim.params();
    const forced = p.drumSpeed > 0 && p.eccentricity > 0;
    el.changed(`Released from Δy(0) = ${mm(dy)} at rest: ${forced ? "a forced vibration, the drum turning" : "a free vibration, the drum at rest"}.`);
  }

  /** Escape, a pointercancel, lost capture or a click: everything as it was before the press. */
  cancel() {
    const press = this.press;
    if (!press) return;
    this.end("");
    this.el.setPlaying(press.wasPlaying);
    this.el.draw();
  }

  /** @param {KeyboardEvent} e */
  onKey(e) {
    if (e.key !== "Escape" || !this.press) return;
    e.preventDefault();
    e.stopPropagation();
    this.el.guard(() => this.cancel());
  }

  /** Lets go of the housing (the run's state is the caller's). @param {string} cursor */
  end(cursor) {
    const id = this.press?.id ?? -1;
    this.press = null;
    this.held = null;
    window.removeEventListener("keydown", this.onKey, true);
    if (this.canvas.hasPointerCapture(id)) this.canvas.releasePointerCapture(id);
    this.canvas.style.touchAction = "";
    this.canvas.style.cursor = cursor;
    this.label.hidden = true;
  }
}
