// The JS side of the wasm facade (src/wasm.rs): reads params objects, builds
// result objects and errors, and never throws into wasm.
//
// Reading a params object without ever throwing into wasm. A params object can run arbitrary code: getters, Proxy
// traps, a thrown value's `toString`. Each is caught here and becomes a
// message, because an exception unwinding through wasm leaves the object
// borrowed and the shadow stack unrestored, and because wasm-bindgen's
// `catch` imports leak one externref table slot each time one that returns a
// JS value throws (measured: the table doubled every ~20 000 throws).
//
// Keys are read as `Object.keys` would (own, enumerable, strings), values as
// `obj[key]` would. The builtins are captured at load so that a page that
// later replaces `Reflect.get` cannot make this throw either.

const { ownKeys, getOwnPropertyDescriptor, get, defineProperty } = Reflect;
const toText = String;
const JsError = Error;
/**
 * Marks the Errors that wasm returns (as opposed to exceptions escaping from
 * inside wasm, which src/facade.js treats as fatal): a registered symbol, so
 * the facade can see it without importing this file.
 */
const RETURNED = Symbol.for("washing-machine-sim.returned-error");
const KEY_LIMIT = 80;
const TEXT_LIMIT = 200;

/** @param {string} s */
const clip = (s, limit = KEY_LIMIT) => (s.length > limit ? `${s.slice(0, limit)}…` : s);

/** @param {unknown} e */
function text(e) {
  try {
    return clip(toText(e), TEXT_LIMIT);
  } catch {
    return "a value that cannot be converted to text";
  }
}

/**
 * @param {object} obj
 * @returns {unknown[]} `[true, key0, value0, key1, value1, …]`, or `[false, message]`
 */
export function readParams(obj) {
  const out = [true];
  let at = "params";
  try {
    let keys;
    try {
      keys = ownKeys(obj);
    } catch (e) {
      return [false, `params: listing its keys threw ${text(e)}`];
    }
    for (let i = 0; i < keys.length; i++) {
      const key = keys[i];
      if (typeof key !== "string") continue; // symbols are not parameters
      at = `params["${clip(key)}"]`;
      let d;
      try {
        d = getOwnPropertyDescriptor(obj, key);
      } catch (e) {
        return [false, `${at}: reading its property descriptor threw ${text(e)}`];
      }
      if (d === undefined || !d.enumerable) continue;
      let value;
      try {
        value = get(obj, key);
      } catch (e) {
        return [false, `${at}: reading its value threw ${text(e)}`];
      }
      out[out.length] = key;
      out[out.length] = value;
    }
    return out;
  } catch (e) {
    return [false, `${at}: could not be read (${text(e)})`];
  }
}

/**
 * An Error for wasm to return, marked as returned.
 * @param {string} message
 */
export function returnedError(message) {
  const e = new JsError(message);
  defineProperty(e, RETURNED, { value: true });
  return e;
}

/**
 * A plain object `{ key0: values[0], …, textKey: text }` for `params()`,
 * `derived()` and `steadyStart()` (`textKey` empty: no text entry). Its
 * properties are defined, not assigned, so setters a page may have put on
 * Object.prototype never run (assignment would call them, and one that
 * throws would throw into wasm).
 * @param {string} keys comma-separated
 * @param {Float64Array} values
 * @param {string} textKey
 * @param {string} text
 */
export function record(keys, values, textKey, text) {
  const o = {};
  const names = keys.split(",");
  const field = { value: 0, writable: true, enumerable: true, configurable: true };
  for (let i = 0; i < names.length; i++) {
    defineProperty(o, names[i], { ...field, value: values[i] });
  }
  if (textKey) defineProperty(o, textKey, { ...field, value: text });
  return o;
}
