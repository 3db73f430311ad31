// Numbers as a person writes them, and numbers as a person reads them.
//
// Attributes, URL values and number boxes accept plain decimal and scientific
// notation only: "40", "-0.5", ".5", "1e3", "2.5E-4". Everything JavaScript's
// Number() would also take ("0x10", "0b1", "", " ", "Infinity", "1_000" is
// NaN but "0x10" is 16) is an error that quotes what was typed, so a typo
// never silently becomes 0 or 16.
//
// On the way out no value prints as a 17-digit number: very large or very
// small magnitudes are written as a × 10ⁿ, and an infinite one (undamped
// resonance) as ∞.

const DECIMAL = /^[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?$/;

/**
 * Parses a decimal or scientific number; surrounding white space is allowed,
 * anything else is not.
 * @param {string | null | undefined} text
 * @returns {{ ok: boolean, value: number, why: string }} `why` completes "…typed" when not ok
 */
export function parseNumber(text) {
  const s = String(text ?? "").trim();
  if (s === "") return { ok: false, value: NaN, why: "is empty: type a number" };
  if (!DECIMAL.test(s)) return { ok: false, value: NaN, why: "is not a number" };
  const value = Number(s);
  if (!Number.isFinite(value)) return { ok: false, value: NaN, why: "is too large to be a number here" };
  return { ok: true, value, why: "" };
}

/**
 * What someone typed, quoted for a message: control and bidirectional
 * formatting characters dropped (so a link cannot reorder the message around
 * it), at most 40 characters.
 */
export function quote(text) {
  // eslint-disable-next-line no-control-regex
  const s = String(text).replace(/[\u0000-\u001f\u007f-\u009f\u200e\u200f\u2028-\u202e\u2066-\u2069]/g, "");
  return `"${s.length > 40 ? s.slice(0, 39) + "…" : s}"`;
}

const SUPERSCRIPT = { "-": "⁻", 0: "⁰", 1: "¹", 2: "²", 3: "³", 4: "⁴", 5: "⁵", 6: "⁶", 7: "⁷", 8: "⁸", 9: "⁹" };

/**
 * A number with `digits` significant digits and no float noise; beyond 10⁶
 * and below 10⁻⁴ as a × 10ⁿ. Infinite values read "∞", NaN "—".
 */
export function fmt(v, digits = 3) {
  if (Number.isNaN(v)) return "—";
  if (!Number.isFinite(v)) return v > 0 ? "∞" : "−∞";
  const a = Math.abs(v);
  if (a !== 0 && (a >= 1e6 || a < 1e-4)) {
    const [m, e] = v.toExponential(digits - 1).split("e");
    const exp = String(Number(e)).replace(/./g, (ch) => SUPERSCRIPT[ch]);
    return `${Number(m)} × 10${exp}`;
  }
  return String(Number(v.toPrecision(digits)));
}

/** A displacement in millimetres (metres beyond 1 m), never 17 digits. */
export function mm(v) {
  if (Number.isNaN(v)) return "—";
  if (!Number.isFinite(v)) return v > 0 ? "∞" : "−∞";
  if (Math.abs(v) >= 1) return `${fmt(v)} m`;
  return `${(v * 1000).toFixed(Math.abs(v) < 0.01 ? 2 : 1)} mm`;
}

/**
 * A steady amplitude. It is infinite at undamped resonance, where there is no
 * steady motion: Δy grows in proportion to t, its amplitude at `rate` (m/s,
 * F0/(2 m_T ω_n)), written in mm/s when given.
 */
export function amplitude(v, rate = NaN) {
  if (v !== Infinity) return mm(v);
  return Number.isFinite(rate) ? `unbounded: grows ∝ t, ${fmt(rate * 1000)} mm/s` : "unbounded: grows ∝ t";
}

/** A whole number of units (newtons, rpm, degrees) without 17 digits. */
export function whole(v) {
  return Number.isFinite(v) && Math.abs(v) < 1e6 ? String(Math.round(v)) : fmt(v);
}
