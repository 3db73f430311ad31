// The front end's parsing and formatting modules on their own (no browser
// needed): what counts as a number, how values print, which URL keys map to
// which attributes.
import { test, expect } from "@playwright/test";
import { parseNumber, fmt, mm, amplitude, whole, quote } from "../../www/src/numbers.js";
import { attributeForKey, attributesFromQuery, readPreset, readRange, readList, refusal, TIME_SCALE } from "../../www/src/attributes.js";

test("parseNumber takes decimal and scientific notation only", () => {
  for (const [text, value] of [["40", 40], ["-0.5", -0.5], [".5", 0.5], ["5.", 5], ["+3", 3], ["1e3", 1000], ["2.5E-4", 2.5e-4], [" 7 ", 7], ["0", 0]]) {
    expect(parseNumber(text), text).toEqual({ ok: true, value, why: "" });
  }
  for (const text of ["0x10", "0b1", "0o7", "", "  ", " 1 2", "Infinity", "-Infinity", "NaN", "1_000", "1,5", "1e", "e3", ".", "-", "1e999", "١٢", "１２", null, undefined]) {
    expect(parseNumber(text).ok, String(text)).toBe(false);
  }
  expect(parseNumber("").why).toBe("is empty: type a number");
  expect(parseNumber("lots").why).toBe("is not a number");
});

test("formatting never prints 17 digits, NaN or Infinity", () => {
  expect(fmt(1.05e13)).toBe("1.05 × 10¹³");
  expect(fmt(3e-7)).toBe("3 × 10⁻⁷");
  expect(fmt(0.30000000000000004)).toBe("0.3");
  expect(fmt(Infinity)).toBe("∞");
  expect(fmt(NaN)).toBe("—");
  expect(mm(1.05e13)).toBe("1.05 × 10¹³ m");
  expect(mm(0.00488)).toBe("4.88 mm");
  expect(amplitude(Infinity)).toBe("unbounded: grows ∝ t");
  expect(amplitude(Infinity, 0.02983)).toBe("unbounded: grows ∝ t, 29.8 mm/s");
  expect(whole(1.05e18)).toBe("1.05 × 10¹⁸");
  expect(whole(-700.4)).toBe("-700");
  expect(quote("a\u202Eb\u0000c" + "x".repeat(60))).toBe(`"abc${"x".repeat(36)}…"`);
});

test("URL keys map to the element's own attributes only", () => {
  expect(attributeForKey("timeScale")).toBe("time-scale");
  expect(attributeForKey("drumSpeed")).toBe("drumspeed");
  expect(attributeForKey("drum-speed")).toBe("drum-speed");
  expect(attributeForKey("PRESET")).toBe("preset");
  for (const k of ["style", "onmouseover", "id", "class", "a b", "__proto__", "constructor", "toString", "slot", "is"]) expect(attributeForKey(k), k).toBe(null);
  expect(attributesFromQuery("?preset=spin&onclick=x&preset=hop&damping=1&a%20b=2&onclick=y")).toEqual({
    apply: [["preset", "hop"], ["damping", "1"]],
    ignored: ["onclick", "a b"],
  });
});

test("attribute readers report rather than guess", () => {
  expect(readPreset("__proto__", "resonance")).toMatchObject({ value: "resonance", problem: expect.stringContaining('unknown preset "__proto__"') });
  expect(readPreset("spin", "resonance")).toEqual({ value: "spin" });
  expect(readRange("time-scale", "1e-322", TIME_SCALE).problem).toBe('time-scale="1e-322" must be from 0.001 to 1');
  expect(readRange("time-scale", "0.001", TIME_SCALE)).toEqual({ value: 0.001 });
  expect(readList("panels", "scene, chart valueOf", ["scene", "chart"])).toEqual({ value: ["scene", "chart"], problem: 'panels: unknown "valueOf" (choose from scene, chart)' });
  const err = new Error("stiffness = -3 is out of range: it must be ≥ 1e-3 and ≤ 1e9 N/m");
  expect(refusal("stiffness", "-3", err)).toBe('Stiffness k: "-3" is out of range: it must be ≥ 1e-3 and ≤ 1e9 N/m');
  expect(refusal("damping", "5", new Error("the natural frequency is too high"))).toBe('Damping c: "5" was refused: the natural frequency is too high');
});
