// The JS API's entry module, `pkg/washing_machine_sim.js`: wasm-bindgen's
// generated glue (renamed `washing_machine_sim_glue.js` by the build), with
// every method and getter of `Simulation` (and of `Rk4Baseline`, in the
// benchmark's build, which has it) checked in JS before it enters wasm.
//
// Why in JS: wasm-bindgen's glue passes the object's pointer straight to wasm.
// On a freed object that pointer is 0 and the generated Rust shim throws, and
// an exception unwinding through wasm skips restoring the shadow-stack
// pointer (wasm-bindgen issue #1959): every such call leaks stack until
// healthy objects trap with "memory access out of bounds". A call made from
// inside the same object's `setParams` (a getter on the params object calling
// back) would throw "recursive use of an object detected" the same way. So
// these calls are refused here, with a clear `Error`, and never reach wasm:
//
// - the receiver must be an object this module constructed and has not freed,
//   with its pointer untouched (a forged or copied `__wbg_ptr` is refused);
// - while `setParams` reads its argument (which can run user code), any other
//   call on the same object is refused;
// - constructors and `setParams` calls nested inside one another's getters
//   are refused beyond MAX_NESTING levels: each level holds wasm stack, and
//   about a thousand levels overflowed wasm's shadow stack into its memory.
//
// One more way in remains that JS cannot refuse in advance: an exception
// thrown from inside a wasm frame, such as "Maximum call stack size exceeded"
// when a page's own runaway recursion calls the API with the JS stack all but
// exhausted, or a trap. What that leaves behind cannot be repaired from JS (a
// borrow flag set, the shadow stack pointer moved), so the module stops: that
// call and every later one throws an Error saying so, instead of running on a
// corrupted instance. The Errors the simulation reports (bad arguments) are
// returned by wasm, not thrown through it, and carry a mark (RETURNED, set by
// src/read-params.js) that tells them apart.
//
// The checks cost one WeakMap lookup and a try block per call, and allocate
// nothing unless they throw.

import init, * as glue from "./washing_machine_sim_glue.js";

export { initSync } from "./washing_machine_sim_glue.js";
export default init;

/** @type {WeakMap<object, number>} live objects and the pointer each was given */
const live = new WeakMap();
/** @type {WeakSet<object>} objects inside a call that can run user code */
const busy = new WeakSet();
/** Methods that read user objects (getters, Proxies) and so may be re-entered. */
const REENTRANT = new Set(["setParams"]);
/** Methods that return a new object of the same class (`copy`). */
const MAKERS = new Set(["copy"]);
/** How deeply constructors and setParams may nest inside one another's getters. */
const MAX_NESTING = 16;
let nesting = 0;
/** @type {string | null} why the module stopped, once it has */
let stopped = null;
const RETURNED = Symbol.for("washing-machine-sim.returned-error");

/** True for an Error that wasm returned (see src/read-params.js). */
function returned(/** @type {unknown} */ e) {
  try {
    return e instanceof Error && Object.getOwnPropertyDescriptor(e, RETURNED)?.value === true;
  } catch {
    return false;
  }
}

/**
 * What to throw for `e`, caught from a call into wasm (`what`): an Error wasm
 * returned passes through; anything else escaped from inside wasm and stops
 * the module.
 */
function escaped(/** @type {string} */ what, /** @type {unknown} */ e) {
  if (returned(e)) return e;
  stopped =
    `washing-machine-sim stopped: ${what} was interrupted inside WebAssembly (${String(e).slice(0, 120)}), ` +
    "which leaves its memory in an unknown state, so every simulation on this page refuses further calls; reload the page";
  return new Error(stopped);
}

/** A call into wasm that can run user code: one nesting level, and `escaped` on a throw. */
function nested(/** @type {string} */ what, /** @type {() => any} */ enter) {
  if (nesting >= MAX_NESTING) {
    throw new Error(`${what} refused: constructors and setParams nested more than ${MAX_NESTING} deep inside one another's getters`);
  }
  if (stopped) throw new Error(stopped);
  nesting++;
  try {
    return enter();
  } catch (e) {
    throw escaped(what, e);
  } finally {
    nesting--;
  }
}

/**
 * @template {abstract new (...args: any) => any} C
 * @param {C} cls
 * @param {string} name
 * @returns {C}
 */
function guarded(cls, name) {
  const proto = cls.prototype;
  // Per frame the element makes a handful of these calls: the checks below
  // allocate nothing unless they throw.
  const check = (/** @type {any} */ self, /** @type {string} */ member) => {
    if (stopped) throw new Error(stopped);
    const ptr = live.get(self);
    if (ptr === undefined) {
      let freed = false;
      try {
        freed = self instanceof cls && self.__wbg_ptr === 0;
      } catch {
        // a revoked Proxy as the receiver: not a Simulation either
      }
      throw new Error(freed ? `this ${name} has been freed` : `${name}.${member} called on something that is not a ${name}`);
    }
    if (self.__wbg_ptr !== ptr) throw new Error(`this ${name}'s internal pointer was tampered with; create a new ${name}`);
    if (busy.has(self)) {
      throw new Error(`${name}.${member} was called from inside this ${name}'s own setParams (a getter or Proxy on its argument); call it afterwards`);
    }
  };
  for (const member of Object.getOwnPropertyNames(proto)) {
    if (member === "constructor" || member.startsWith("__")) continue;
    const what = `${name}.${member}`;
    const d = /** @type {PropertyDescriptor} */ (Object.getOwnPropertyDescriptor(proto, member));
    if (typeof d.value === "function") {
      const fn = d.value;
      if (member === "free") {
        d.value = {
          free() {
            check(this, member);
            live.delete(this);
            if (!stopped) fn.call(this); // after a stop, leave the memory alone
          },
        }.free;
      } else if (REENTRANT.has(member)) {
        d.value = {
          [member](/** @type {any[]} */ ...args) {
            check(this, member);
            busy.add(this);
            try {
              return nested(what, () => fn.apply(this, args));
            } finally {
              busy.delete(this);
            }
          },
        }[member];
      } else if (MAKERS.has(member)) {
        d.value = {
          [member]() {
            check(this, member);
            let made;
            try {
              made = fn.apply(this, arguments);
            } catch (e) {
              throw escaped(what, e);
            }
            live.set(made, made.__wbg_ptr); // made in wasm, not through the constructor: record it here
            return made;
          },
        }[member];
      } else {
        d.value = {
          [member]() {
            check(this, member);
            try {
              return fn.apply(this, arguments);
            } catch (e) {
              throw escaped(what, e);
            }
          },
        }[member];
      }
    }
    if (d.get) {
      const get = d.get;
      d.get = function () {
        check(this, member);
        try {
          return get.call(this);
        } catch (e) {
          throw escaped(what, e);
        }
      };
    }
    Object.defineProperty(proto, member, d);
  }
  // Construction goes through a Proxy so that each new object is recorded;
  // `instanceof`, `prototype` and statics are the class's own.
  return new Proxy(cls, {
    construct(target, args, newTarget) {
      const self = nested(`new ${name}`, () => Reflect.construct(target, args, newTarget));
      live.set(self, self.__wbg_ptr);
      return self;
    },
  });
}

export const Simulation = guarded(glue.Simulation, "Simulation");
// The benchmark's build (scripts/build-wasm.sh --bench) appends its
// `Rk4Baseline` export here, guarded the same way; the web build has none.
