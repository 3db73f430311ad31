// The CSV downloads (www/src/tools/csv.js, the run's record www/src/record.js): the run record's limit, restarts and
// parameter log, and the frequency-response table against closed forms.
import { test } from "node:test";
import assert from "node:assert/strict";
import { readFileSync } from "node:fs";
import { initSync, Simulation } from "../../www/pkg/washing_machine_sim.js";
import { RunRecord, MAX_ROWS } from "../../www/src/record.js";
import { UNITS, responseCsv, runCsv } from "../../www/src/tools/csv.js";

initSync({ module: readFileSync(new URL("../../www/pkg/washing_machine_sim_bg.wasm", import.meta.url)) });

/** Data rows (after the comment lines and the column header) as arrays of numbers. */
function rows(text) {
  const lines = text.trimEnd().split("\n").filter((l) => !l.startsWith("#"));
  return { header: lines[0], data: lines.slice(1).map((l) => l.split(",").map(Number)) };
}

test("every numeric parameter has the unit its range message states", () => {
  const sim = new Simulation();
  for (const [k, v] of Object.entries(sim.params())) {
    if (typeof v !== "number") continue;
    assert.ok(UNITS.has(k), `${k} has a unit`);
    let message = "";
    try {
      sim.setParams({ [k]: 1e300 });
    } catch (err) {
      message = String(/** @type {Error} */ (err).message);
    }
    assert.match(message, new RegExp(` ${UNITS.get(k).replace(/[.*+?^${}()|[\]\\]/g, "\\$&")}\\b|${UNITS.get(k)}$`), `${k}: ${message}`);
  }
});

test("the run record keeps every sample up to its limit, then the latest, and says so", () => {
  const r = new RunRecord();
  r.noteParams(0, { damping: 800, stiffness: 1e5 });
  const n = MAX_ROWS + 5000;
  for (let i = 0; i < n; i++) r.push(i / 240, Math.sin(i), 1, 2, 3, 4);
  const text = runCsv(r);
  const { header, data } = rows(text);
  assert.equal(header, "t_s,dy_m,floor_force_N,forcing_N,drum_speed_rad_s,steady_amplitude_m");
  assert.ok(MAX_ROWS / 240 >= 600, "at least 10 minutes at 240 samples/s");
  assert.ok(data.length <= MAX_ROWS && data.length > 0.9 * MAX_ROWS, `${data.length} rows`);
  const dropped = n - data.length;
  assert.match(text, new RegExp(`the first ${dropped} rows were dropped`));
  // Contiguous, the newest last, each value as it was pushed.
  data.forEach((row, j) => {
    const i = dropped + j;
    assert.equal(row[0], i / 240);
    assert.equal(row[1], Math.sin(i));
  });
  assert.match(text, /^# damping,800,N·s\/m$/m);
  assert.match(text, /^# stiffness,100000,N\/m$/m);
});

test("a repeated instant is one row; an earlier time is a new run; mid-run changes are logged with their time", () => {
  const r = new RunRecord();
  r.noteParams(0, { damping: 800 });
  r.push(0, 1, 0, 0, 0, 0);
  r.push(0.5, 2, 0, 0, 0, 0);
  r.push(0.5, 2, 0, 0, 0, 0);
  r.noteParams(0.5, { damping: 200 });
  r.push(1, 3, 0, 0, 0, 0);
  let text = runCsv(r);
  assert.deepEqual(rows(text).data.map((x) => x[0]), [0, 0.5, 1]);
  assert.match(text, /# changed at t = 0.5 s:\n# damping,200,N·s\/m/);
  r.restart();
  r.noteParams(0, { damping: 200 });
  r.push(0, 9, 0, 0, 0, 0);
  text = runCsv(r);
  assert.deepEqual(rows(text).data, [[0, 9, 0, 0, 0, 0]]);
  assert.doesNotMatch(text, /changed at/);
  assert.match(text, /^# damping,200,/m);
  r.push(-1, 0, 0, 0, 0, 0); // back in time without a reset: a new run too
  assert.equal(rows(runCsv(r)).data.length, 1);
});

test("the response table matches the closed forms for X, φ and transmissibility", () => {
  const sim = new Simulation({ damping: 300 });
  const p = sim.params();
  const d = sim.derived();
  const { header, data } = rows(responseCsv(sim, p, d, 3, 300));
  assert.equal(header, "r,omega_rad_s,amplitude_m,phase_deg,floor_force_amplitude_N,transmissibility");
  const m = d.totalMass;
  const z = d.dampingRatio;
  assert.ok(data.some((row) => row[0] === 1), "r = 1 is a row");
  for (const [r, w, x, phi, ft, tr] of data) {
    const f0 = p.clothesMass * p.eccentricity * w * w;
    const re = p.stiffness - m * w * w;
    const im = p.damping * w;
    const xRef = f0 / Math.hypot(re, im);
    const phiRef = (Math.atan2(im, re) * 180) / Math.PI;
    const trRef = Math.hypot(1, 2 * z * r) / Math.hypot(1 - r * r, 2 * z * r);
    assert.ok(Math.abs(x - xRef) <= 1e-12 * xRef + 1e-300, `X at r = ${r}`);
    assert.ok(Math.abs(phi - phiRef) <= 1e-9, `φ at r = ${r}: ${phi} vs ${phiRef}`);
    assert.ok(Math.abs(tr - trRef) <= 1e-12 * trRef, `TR at r = ${r}: ${tr} vs ${trRef}`);
    assert.ok(Math.abs(ft - tr * f0) <= 1e-12 * ft + 1e-300, `F_T at r = ${r}`);
    if (r > Math.SQRT2 + 1e-9) assert.ok(tr < 1, `isolation beyond √2: TR(${r}) = ${tr}`);
  }
  sim.free();
});

test("undamped resonance is written as inf, which CSV readers parse", () => {
  const sim = new Simulation({ damping: 0 });
  const d = sim.derived();
  const text = responseCsv(sim, sim.params(), d, 2, 4);
  const line = text.split("\n").find((l) => l.startsWith("1,"));
  assert.match(/** @type {string} */ (line), /^1,[^,]+,inf,/);
  sim.free();
});
