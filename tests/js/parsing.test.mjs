// The front end's parsing and formatting modules on their own (moved here
// from Playwright: no browser is needed): what counts as a number, how
// values print, which URL keys map to which attributes.
import { test } from "node:test";
import assert from "node:assert/strict";
import { parseNumber, fmt, mm, amplitude, whole, quote } from "../../www/src/numbers.js";
import { attributeForKey, attributesFromQuery, readPreset, readRange, readList, refusal, TIME_SCALE } from "../../www/src/attributes.js";

test("parseNumber takes decimal and scientific notation only", () => {
  for (const [text, value] of [["40", 40], ["-0.5", -0.5], [".5", 0.5], ["5.", 5], ["+3", 3], ["1e3", 1000], ["2.5E-4", 2.5e-4], [" 7 ", 7], ["0", 0]]) {
    assert.deepEqual(parseNumber(text), { ok: true, value, why: "" }, text);
  }
  for (const text of ["0x10", "0b1", "0o7", "", "  ", " 1 2", "Infinity", "-Infinity", "NaN", "1_000", "1,5", "1e", "e3", ".", "-", "1e999", "١٢", "１２", null, undefined]) {
    assert.equal(parseNumber(text).ok, false, String(text));
  }
  assert.equal(parseNumber("").why, "is empty: type a number");
  assert.equal(parseNumber("lots").why, "is not a number");
});

test("formatting never prints 17 digits, NaN or Infinity", () => {
  assert.equal(fmt(1.05e13), "1.05 × 10¹³");
  assert.equal(fmt(3e-7), "3 × 10⁻⁷");
  assert.equal(fmt(0.30000000000000004), "0.3");
  assert.equal(fmt(Infinity), "∞");
  assert.equal(fmt(NaN), "—");
  assert.equal(mm(1.05e13), "1.05 × 10¹³ m");
  assert.equal(mm(0.00488), "4.88 mm");
  assert.equal(amplitude(Infinity), "unbounded: grows ∝ t");
  assert.equal(amplitude(Infinity, 0.02983), "unbounded: grows ∝ t, 29.8 mm/s");
  assert.equal(whole(1.05e18), "1.05 × 10¹⁸");
  assert.equal(whole(-700.4), "-700");
  assert.equal(quote("a\u202Eb\u0000c" + "x".repeat(60)), `"abc${"x".repeat(36)}…"`);
});

test("URL keys map to the element's own attributes only", () => {
  assert.equal(attributeForKey("timeScale"), "time-scale");
  assert.equal(attributeForKey("drumSpeed"), "drumspeed");
  assert.equal(attributeForKey("drum-speed"), "drum-speed");
  assert.equal(attributeForKey("PRESET"), "preset");
  for (const k of ["style", "onmouseover", "id", "class", "a b", "__proto__", "constructor", "toString", "slot", "is"]) assert.equal(attributeForKey(k), null, k);
  assert.deepEqual(attributesFromQuery("?preset=spin&onclick=x&preset=hop&damping=1&a%20b=2&onclick=y"), {
    apply: [["preset", "hop"], ["damping", "1"]],
    ignored: ["onclick", "a b"],
  });
});

test("attribute readers report rather than guess", () => {
  const unknown = readPreset("__proto__", "resonance");
  assert.equal(unknown.value, "resonance");
  assert.match(unknown.problem ?? "", /unknown preset "__proto__"/);
  assert.deepEqual(readPreset("spin", "resonance"), { value: "spin" });
  assert.equal(readRange("time-scale", "1e-322", TIME_SCALE).problem, 'time-scale="1e-322" must be from 0.001 to 1');
  assert.deepEqual(readRange("time-scale", "0.001", TIME_SCALE), { value: 0.001 });
  assert.deepEqual(readList("panels", "scene, chart valueOf", ["scene", "chart"]), { value: ["scene", "chart"], problem: 'panels: unknown "valueOf" (choose from scene, chart)' });
  const err = new Error("stiffness = -3 is out of range: it must be ≥ 1e-3 and ≤ 1e9 N/m");
  assert.equal(refusal("stiffness", "-3", err), 'Stiffness k: "-3" is out of range: it must be ≥ 1e-3 and ≤ 1e9 N/m');
  assert.equal(refusal("damping", "5", new Error("the natural frequency is too high")), 'Damping c: "5" was refused: the natural frequency is too high');
});
