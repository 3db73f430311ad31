// The canvas labels' notation (www/src/draw/label.js) and its HTML twin
// (www/src/dom.js `plain`): "_x" lowers a run of letters and decimal digits,
// "_{…}" anything, and a superscript after a subscript stays on the symbol,
// as in "ω_n²" (ω with n below and ² above, not "n²" below).
import { test } from "node:test";
import assert from "node:assert/strict";
import { parse } from "../../www/src/draw/label.js";
import { plain } from "../../www/src/dom.js";

const runs = (text) => parse(text).map((r) => (r.sub ? `_${r.text}` : r.text));

test("a subscript is a run of letters and decimal digits, not the superscript after it", () => {
  assert.deepEqual(runs("ω_n²"), ["ω", "_n", "²"]);
  assert.deepEqual(runs("F_T / (m_c e ω_n²) = r² TR"), ["F", "_T", " / (m", "_c", " e ω", "_n", "²) = r² TR"]);
  assert.deepEqual(runs("m_T g"), ["m", "_T", " g"]);
  assert.deepEqual(runs("F_{floor} < 0"), ["F", "_floor", " < 0"]);
  assert.deepEqual(runs("x_12 y"), ["x", "_12", " y"]);
});

test("screen readers hear the same notation spelled out", () => {
  assert.equal(plain("ω_n²"), "ω n²");
  assert.equal(plain("m_T g"), "m T g");
  assert.equal(plain("F_{floor}"), "F floor");
});
