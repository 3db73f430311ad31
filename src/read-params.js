// The JS side of the wasm facade (src/wasm.rs): reads and checks params
// objects, builds result objects, words every error, and never throws into
// wasm.
//
// Reading a params object without ever throwing into wasm. A params object
// can run arbitrary code: getters, Proxy traps, a thrown value's `toString`.
// Each is caught here and becomes a message, because an exception unwinding
// through wasm leaves the object borrowed and the shadow stack unrestored,
// and because wasm-bindgen's `catch` imports leak one externref table slot
// each time one that returns a JS value throws (measured: the table doubled
// every ~20 000 throws).
//
// Keys are read as `Object.keys` would (own, enumerable, strings), values as
// `obj[key]` would. The builtins are captured at load so that a page that
// later replaces `Reflect.get` cannot make this throw either.
//
// Messages are worded here, not in Rust, so that the wasm carries no string
// formatting (issue 18): wasm passes a code and the numbers (`fail`), and
// this file writes the very sentences the Rust facade used to, numbers as
// JavaScript's own `String(n)` prints them (tests/js/golden.test.mjs holds
// them to the byte). The parameters' keys and ranges below are those of
// SPECS in src/model.rs, in its order (a test in src/model.rs compares them).

const { ownKeys, getOwnPropertyDescriptor, get, defineProperty } = Reflect;
const toText = String;
const JsError = Error;
const isArray = Array.isArray;
/**
 * Marks the Errors that wasm returns (as opposed to exceptions escaping from
 * inside wasm, which src/facade.js treats as fatal): a registered symbol, so
 * the facade can see it without importing this file.
 */
const RETURNED = Symbol.for("washing-machine-sim.returned-error");
const KEY_LIMIT = 80;
const TEXT_LIMIT = 200;

/** The parameters: key and range in words, in the order of SPECS (src/model.rs). */
const PARAMS = [
  ["washerMass", "> 0 and ≤ 1e4 kg"],
  ["drumMass", "> 0 and ≤ 1e4 kg"],
  ["clothesMass", "> 0 and ≤ 1e3 kg"],
  ["drumInertia", "≥ 0 and ≤ 1e4 kg·m²"],
  ["eccentricity", "≥ 0 and ≤ 10 m"],
  ["stiffness", "≥ 1e-3 and ≤ 1e9 N/m"],
  ["damping", "≥ 0 and ≤ 1e8 N·s/m"],
  ["drumSpeed", "≥ 0 and ≤ 1e4 rad/s"],
  ["gravity", "≥ 0 and ≤ 1e3 m/s²"],
  ["freeLength", "≥ -1e3 and ≤ 1e3 m"],
  ["spinUpTime", "≥ 0 and ≤ 1e4 s"],
  ["runDownTime", "≥ 0 and ≤ 1e4 s"],
  ["initialDisplacement", "≥ -1e3 and ≤ 1e3 m"],
  ["initialVelocity", "≥ -1e4 and ≤ 1e4 m/s"],
];
const FLOOR_KEY = "floorContact";
const FLOORS = ["fixed", "unilateral"];
const DERIVED = ["totalMass", "equilibrium", "naturalFrequency", "dampingRatio", "frequencyRatio", "forcingAmplitude", "steadyAmplitude", "phase", "floorForceAmplitude", "liftOffSpeed", "dampedFrequency", "logDecrement"];
const STEADY = ["initialDisplacement", "initialVelocity"];
/**
 * The numeric arguments (codes as in src/wasm.rs): name, range when out of
 * range, range when not a number.
 */
const ARGS = [
  ["dt", "> 0 and ≤ 10 s", "> 0 and ≤ 10 s (simulated seconds to advance)"],
  ["until", "from the current time to 10 s later", "from the current time to 10 s later"],
  ["interval", "> 0 s", "> 0 s"],
  ["firstIndex", "≥ 0", "≥ 0"],
  ["omega", "≥ 0 and finite (rad/s)", "≥ 0 and finite (rad/s)"],
];
const WORK_LIMIT = "2e5";
const MAX_MAGNITUDE = "1e150";
const MAX_RATE = "1e5";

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
 * The string as wasm received strings (UTF-8): each lone surrogate becomes
 * U+FFFD, as `TextEncoder` makes it.
 * @param {string} s
 */
function wellFormed(s) {
  let out = "";
  for (let i = 0; i < s.length; i++) {
    const c = s.charCodeAt(i);
    if (c < 0xd800 || c > 0xdfff) {
      out += s[i];
    } else if (c <= 0xdbff && i + 1 < s.length && (s.charCodeAt(i + 1) & 0xfc00) === 0xdc00) {
      out += s[i] + s[i + 1];
      i++;
    } else {
      out += "\uFFFD";
    }
  }
  return out;
}

/**
 * The code points of a well-formed string.
 * @param {string} s
 * @returns {string[]}
 */
function codePoints(s) {
  const out = [];
  for (let i = 0; i < s.length; i++) {
    const pair = (s.charCodeAt(i) & 0xfc00) === 0xd800 && i + 1 < s.length;
    out[out.length] = pair ? s[i] + s[++i] : s[i];
  }
  return out;
}

/**
 * What a non-number was, for messages; runs no user code (a revoked Proxy
 * makes `Array.isArray` throw, which is caught).
 * @param {unknown} v
 */
export function describe(v) {
  if (typeof v === "number") return `the number ${toText(v)}`;
  if (v === undefined) return "undefined";
  if (v === null) return "null";
  if (typeof v === "string") {
    const chars = codePoints(wellFormed(v));
    let s = "";
    for (let i = 0; i < chars.length && i < KEY_LIMIT; i++) s += chars[i];
    return `the string "${s}${chars.length > KEY_LIMIT ? "…" : ""}"`;
  }
  if (typeof v === "boolean") return `the boolean ${v}`;
  if (typeof v === "bigint") return "a BigInt";
  if (typeof v === "symbol") return "a Symbol";
  if (typeof v === "function") return "a function";
  try {
    return isArray(v) ? "an array" : "an object";
  } catch {
    return "a revoked Proxy";
  }
}

/** `s` with ASCII capitals lowered, as Rust's `to_ascii_lowercase`. */
function asciiLower(/** @type {string} */ s) {
  let out = "";
  for (let i = 0; i < s.length; i++) {
    const c = s.charCodeAt(i);
    out += c >= 65 && c <= 90 ? toText.fromCharCode(c + 32) : s[i];
  }
  return out;
}

/** Levenshtein distance over code points. */
function editDistance(/** @type {string[]} */ a, /** @type {string[]} */ b) {
  const row = [];
  for (let j = 0; j <= b.length; j++) row[j] = j;
  for (let i = 0; i < a.length; i++) {
    let prev = row[0];
    row[0] = i + 1;
    for (let j = 0; j < b.length; j++) {
      const cur = row[j + 1];
      row[j + 1] = Math.min(prev + (a[i] !== b[j] ? 1 : 0), row[j] + 1, cur + 1);
      prev = cur;
    }
  }
  return row[b.length];
}

/** The message for an unknown key: the nearest valid key within two edits, if any, and the list. */
function unknownKey(/** @type {string} */ key) {
  const k = wellFormed(key);
  const lower = codePoints(asciiLower(k));
  let near = "";
  let best = 3;
  let all = "";
  for (let i = 0; i < PARAMS.length; i++) {
    const name = PARAMS[i][0];
    const d = editDistance(lower, codePoints(asciiLower(name)));
    if (d < best) [best, near] = [d, name];
    all += `${i ? ", " : ""}${name}`;
  }
  return `unknown parameter "${k}"${near ? ` (did you mean "${near}"?)` : ""}; valid keys are ${all}`;
}

/** An Error for wasm to return, marked as returned. */
function returned(/** @type {string} */ message) {
  const e = new JsError(message);
  defineProperty(e, RETURNED, { value: true });
  return e;
}

/** What readParams found, for takeParams: `[floor, index0, value0, …]` (floor −1: none). */
let pending = [-1];

/**
 * Reads a params object (`undefined` and `null` are `{}` when `optional`)
 * into checked-by-type changes: every key a parameter's or `floorContact`,
 * every parameter a number, `floorContact` `"fixed"` or `"unilateral"`.
 * Returns how many numeric changes it found (wasm then fetches them with
 * `takeParams`), or an Error naming what was wrong. Checks in key order
 * once every value has been read, as the Rust facade did.
 * @param {unknown} obj
 * @param {boolean} optional
 * @returns {number | Error}
 */
export function readParams(obj, optional) {
  pending = [-1];
  if (optional && (obj === undefined || obj === null)) return 0;
  const pairs = [];
  let at = "params";
  try {
    let object;
    try {
      object = typeof obj === "object" && obj !== null && !isArray(obj);
    } catch {
      object = false; // a revoked Proxy
    }
    if (!object) return returned(`params must be an object of parameter values, got ${describe(obj)}`);
    let keys;
    try {
      keys = ownKeys(/** @type {object} */ (obj));
    } catch (e) {
      return returned(`params: listing its keys threw ${text(e)}`);
    }
    for (let i = 0; i < keys.length; i++) {
      const key = keys[i];
      if (typeof key !== "string") continue; // symbols are not parameters
      at = `params["${clip(key)}"]`;
      let d;
      try {
        d = getOwnPropertyDescriptor(/** @type {object} */ (obj), key);
      } catch (e) {
        return returned(`${at}: reading its property descriptor threw ${text(e)}`);
      }
      if (d === undefined || !d.enumerable) continue;
      let value;
      try {
        value = get(/** @type {object} */ (obj), key);
      } catch (e) {
        return returned(`${at}: reading its value threw ${text(e)}`);
      }
      pairs[pairs.length] = [key, value];
    }
    const out = [-1];
    for (let i = 0; i < pairs.length; i++) {
      const [key, value] = pairs[i];
      if (key === FLOOR_KEY) {
        const floor = typeof value === "string" ? FLOORS.indexOf(value) : -1;
        if (floor < 0) return returned(`floorContact must be "fixed" or "unilateral", got ${describe(value)}`);
        out[0] = floor;
        continue;
      }
      let p = 0;
      while (p < PARAMS.length && PARAMS[p][0] !== key) p++;
      if (p === PARAMS.length) return returned(unknownKey(key));
      if (typeof value !== "number") return returned(`${key} must be a number ${PARAMS[p][1]}, got ${describe(value)}`);
      out[out.length] = p;
      out[out.length] = value;
    }
    pending = out;
    return (out.length - 1) / 2;
  } catch (e) {
    return returned(`${at}: could not be read (${text(e)})`);
  }
}

/**
 * Writes what the last readParams found into `out` (a view on wasm memory
 * made for this call, so a memory that grew while a getter ran is no
 * matter).
 * @param {Float64Array} out
 */
export function takeParams(out) {
  for (let i = 0; i < pending.length && i < out.length; i++) out[i] = pending[i];
}

/** Each error code of src/wasm.rs (`Fail`), worded; `n` are its numbers, `v` its value. */
const MESSAGES = [
  // OutOfRange [param, value]
  (n) => `${PARAMS[n[0]][0]} = ${toText(n[1])} is out of range: it must be ${PARAMS[n[0]][1]}`,
  // TooFast [rate, natural frequency, damping rate, drum speed]
  (n) =>
    `these parameters move faster than the simulation supports: natural frequency √(stiffness/total mass) = ${toText(n[1])} rad/s, ` +
    `damping/total mass = ${toText(n[2])} 1/s and drumSpeed = ${toText(n[3])} rad/s add up to ${toText(n[0])}, which must be ≤ ${MAX_RATE}; ` +
    "lower stiffness, damping or drumSpeed, or raise the masses",
  // WouldOverflow (a parameter change) [amplitude, speed, param0, value0, …]
  (n) => {
    let changes = "";
    for (let i = 2; i + 1 < n.length; i += 2) changes += `${i > 2 ? ", " : ""}${PARAMS[n[i]][0]} to ${toText(n[i + 1])}`;
    return (
      `changing ${changes} was refused: with the machine moving as it does now, the motion would grow beyond what the simulation ` +
      `can represent (its amplitude √(Δy² + (Δẏ/ω_n)²) would be ${toText(n[0])} m and its peak speed ${toText(n[1])} m/s, and both ` +
      `must stay ≤ ${MAX_MAGNITUDE}); nothing changed. Change less at once, add damping, or reset() first`
    );
  },
  // UndampedResonance (steadyStart)
  () => "no steady motion exists at undamped resonance (damping = 0 and drumSpeed = natural frequency)",
  // SteadyOutOfRange [param, value, drum speed, amplitude]
  (n) =>
    `no usable steady start: at drumSpeed = ${toText(n[2])} the steady amplitude is ${toText(n[3])} m, and starting on it needs ` +
    `${PARAMS[n[0]][0]} = ${toText(n[1])}, which is out of range (it must be ${PARAMS[n[0]][1]}). The drum is too close to undamped ` +
    "resonance; add damping or move drumSpeed away from the natural frequency",
  // ArgOutOfRange [arg, value]
  (n) => `${ARGS[n[0]][0]} = ${toText(n[1])} is out of range: it must be a number ${ARGS[n[0]][1]}`,
  // TooLong [arg, value, limit, span, rate, unilateral]
  (n) => {
    const name = ARGS[n[0]][0];
    const bound = n[0] === 0 ? `> 0 and ≤ ${toText(n[2])} s` : `≤ ${toText(n[2])} (at most ${toText(n[3])} s past the current time)`;
    const work = n[5]
      ? `one call spends at most a tenth of its ${WORK_LIMIT} units of work on substeps of about a radian each (the rest is kept for the machine's switches between standing and flying)`
      : `one call integrates at most ${WORK_LIMIT} substeps of about a radian each (a sixth of that during a spin-up)`;
    return (
      `${name} = ${toText(n[1])} is out of range: with these parameters it must be ${bound}. The motion's fastest rate ` +
      `(natural frequency + damping/total mass + drum speed) is ${toText(n[4])} rad/s, and ${work}, so that no call runs long; take several shorter steps`
    );
  },
  // WouldOverflow (a step) [arg, value, amplitude, speed]
  (n) =>
    `${ARGS[n[0]][0]} = ${toText(n[1])} was refused: the motion would grow beyond what the simulation can represent ` +
    `(its amplitude √(Δy² + (Δẏ/ω_n)²) would reach ${toText(n[2])} m and its peak speed ${toText(n[3])} m/s, and both ` +
    `must stay ≤ ${MAX_MAGNITUDE}); nothing changed. Add damping, or reset()`,
  // TooManySwitches [arg, value, switches]
  (n) =>
    `${ARGS[n[0]][0]} = ${toText(n[1])} was refused: the machine switched between standing on the floor and flying ${toText(n[2])} ` +
    `times before this call used up the work one call may do (${WORK_LIMIT} units); nothing changed. Take shorter steps`,
  // NotANumber (an argument) [arg], v
  (n, v) => `${ARGS[n[0]][0]} must be a number ${ARGS[n[0]][2]}, got ${describe(v)}`,
  // OmegaOutOfRange [value]
  (n) => `omega = ${toText(n[0])} is out of range: it must be ${ARGS[4][1]}`,
  // Internal: an error the JS side checks first (unknown keys, non-numbers)
  () => "washing-machine-sim: internal error (an unexpected refusal)",
];

/**
 * The Error for wasm to return for error `code` with numbers `n` (and the
 * offending value `v` where there is one). Never throws.
 * @param {number} code
 * @param {Float64Array} n
 * @param {unknown} v
 */
export function fail(code, n, v) {
  let message;
  try {
    message = MESSAGES[code](n, v);
  } catch {
    message = `washing-machine-sim: error ${code} (${toText(n)})`;
  }
  return returned(message);
}

/** Keys of the records wasm builds: params(), derived(), steadyStart(). */
const RECORDS = [PARAMS.map((p) => p[0]), DERIVED, STEADY];

/**
 * A plain object of `values` under the keys of record `kind` (0:
 * `params()`, with `floorContact` from `floor`; 1: `derived()`; 2:
 * `steadyStart()`). Its properties are defined, not assigned, so setters a
 * page may have put on Object.prototype never run (assignment would call
 * them, and one that throws would throw into wasm).
 * @param {number} kind
 * @param {Float64Array} values
 * @param {number} floor
 */
export function record(kind, values, floor) {
  const o = {};
  const names = RECORDS[kind];
  const field = { value: 0, writable: true, enumerable: true, configurable: true };
  for (let i = 0; i < names.length; i++) {
    defineProperty(o, names[i], { ...field, value: values[i] });
  }
  if (kind === 0) defineProperty(o, FLOOR_KEY, { ...field, value: FLOORS[floor] });
  return o;
}
