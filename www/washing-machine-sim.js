// <washing-machine-sim>: the embeddable widget. One ES module; import it and
// write the element, as many times per page as you like:
//
//   <script type="module" src="washing-machine-sim.js"></script>
//   <washing-machine-sim preset="spinup" panels="scene chart" autoplay></washing-machine-sim>
//
// Attributes (src/attributes.js has the list and the checks; src/configure.js
// reads them): `preset` (src/presets.js), any simulation parameter by its API
// name (`drumSpeed="40"`; HTML folds it to `drumspeed`, and `drum-speed`
// works too), `panels`, `sliders`, `controls`, `heading-level`, `theme`,
// `autoplay` (read once, at start), `time-scale`, `magnification`, the fixed
// axes of src/axes.js and the comparison's `compare-…` (src/tools/compare.js).
// Changing `preset` restarts the run; changing a parameter applies it mid-run
// as a slider does; the view attributes never touch the run. It fires
// `wms-change` when a user changes it, `wms-ready` when it has started.
//
// The element is the widget's life in the page (its callbacks) and the host
// page's API below; src/widget.js conducts everything else.

import { Widget } from "./src/widget.js";
import { useWasmBytes } from "./src/platform/wasm.js";
import * as attrs from "./src/attributes.js";

/** For the pages: which query keys may set which attributes, and how to say which it ignored. */
export const { attributesFromQuery, ignoredKeysMessage, applyQuery, queryAfterChange } = attrs;
/** For the single-file build (www/single.js): the wasm's bytes, inline. */
export { useWasmBytes };

/** Where the wasm is, beside this module (asked only when a build does not carry its bytes: a blob: module has no base). */
const wasmUrl = () => new URL("./pkg/washing_machine_sim_bg.wasm", import.meta.url);

const message = (err) => (err instanceof Error ? err.message : String(err));

export class WashingMachineSim extends Widget {
  static get observedAttributes() {
    return attrs.ELEMENT_ATTRIBUTES;
  }

  connectedCallback() {
    this.connect(wasmUrl);
  }

  disconnectedCallback() {
    this.disconnect();
  }

  attributeChangedCallback(name, old, value) {
    this.attributeChanged(name, old, value);
  }

  // ---- the host page's API ------------------------------------------------------
  // For pages and notebook front ends that drive the widget from script. None
  // of these fires `wms-change`, which reports a student's own changes only.

  /**
   * Sets simulation parameters (API names: `{ damping: 200, drumSpeed: 40 }`)
   * mid-run, as a slider does: the motion goes on from where it is, and a new
   * drum speed ramps over `spinUpTime`. All or nothing: a refused set throws
   * the simulation's `Error` (naming the key, the value and the range) and
   * changes nothing. Before the wasm has loaded the values are kept and
   * applied when the widget starts (a refusal is then shown in the widget).
   * @param {Record<string, number>} values
   */
  setParams(values) {
    // One read of the caller's object (a getter or a Proxy answers once), before anything changes.
    if (values !== null && typeof values === "object") {
      try {
        values = Object.fromEntries(Object.entries(values));
      } catch (err) {
        let why = "an exception";
        try {
          why = message(err);
        } catch {
          // a thrown value that cannot be said either
        }
        throw new Error(`setParams: reading its argument threw ${why}; nothing was changed`);
      }
    }
    if (!this.sim) {
      this.pendingParams = { ...this.pendingParams, ...values };
      return;
    }
    this.sim.setParams(values); // throws, leaving everything as it was
    if (Object.hasOwn(values, "drumSpeed")) this.runDown = null;
    const resume = this.unhalt();
    this.problems.delete("setParams");
    this.guard(() => {
      this.paramsChanged();
      this.markModified();
      this.showProblems();
      if (resume) this.setPlaying(true);
    });
  }

  /** The simulation's present parameters (a copy), or null until the wasm has loaded (`wms-ready`). */
  params() {
    return this.sim ? this.sim.params() : null;
  }

  /** Starts the animation (before `wms-ready`: starts it as soon as it can). */
  play() {
    if (!this.sim) this.pendingPlay = true;
    else this.setPlaying(true);
  }

  /** Stops the animation where it is. */
  pause() {
    if (!this.sim) this.pendingPlay = false;
    else this.setPlaying(false);
  }

  /** Back to t = 0 and the initial conditions, with the present parameters; playing or paused as before. */
  reset() {
    this.resetRun();
  }
}

if (!customElements.get("washing-machine-sim")) customElements.define("washing-machine-sim", WashingMachineSim);
