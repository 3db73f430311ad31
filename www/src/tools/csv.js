// The two CSV downloads: the whole run (its record is src/record.js), and
// the frequency-response curve. Loaded when a download is asked for
// (tools/index.js). Numbers are written in the shortest form that reads back
// to the same number.
//
// Each file starts with `#` comment lines (pandas: `read_csv(f, comment="#")`;
// numpy's loadtxt skips them by default): what the columns are, every
// parameter with its value and unit, and each parameter change made mid-run
// with the time it was made at.

import { MAX_ROWS, WIDTH, CHUNK } from "../record.js";

/** Units of the simulation's parameters (API names), as its range messages state them. */
export const UNITS = new Map([
  ["washerMass", "kg"],
  ["drumMass", "kg"],
  ["clothesMass", "kg"],
  ["drumInertia", "kg·m²"],
  ["eccentricity", "m"],
  ["stiffness", "N/m"],
  ["damping", "N·s/m"],
  ["drumSpeed", "rad/s"],
  ["gravity", "m/s²"],
  ["freeLength", "m"],
  ["spinUpTime", "s"],
  ["runDownTime", "s"],
  ["initialDisplacement", "m"],
  ["initialVelocity", "m/s"],
]);

const COLUMNS = ["t_s", "dy_m", "floor_force_N", "forcing_N", "drum_speed_rad_s", "steady_amplitude_m"];
/** Written only for a run that had a comparison (see compare.js) beside it. */
const COMPARE_COLUMNS = ["compare_dy_m", "compare_floor_force_N"];

/** A number as CSV reads it back: shortest round trip; infinities as `inf`, which pandas and numpy read. */
const num = (v) => (typeof v !== "number" || Number.isFinite(v) ? String(v) : Number.isNaN(v) ? "nan" : v > 0 ? "inf" : "-inf");

/** `# key,value,unit` for each parameter in `params` (any key the unit table lacks is listed without one). */
function paramLines(params, prefix = "# ") {
  return Object.keys(params).map((k) => `${prefix}${k},${num(params[k])},${UNITS.get(k) ?? ""}`);
}

/**
 * Run record `rec` (src/record.js) as CSV text, with its commented header;
 * for a run that had a comparison, `compare` names it (how it differs, and
 * its parameters, as last shown).
 * @param {import("../record.js").RunRecord} rec
 */
export function runCsv(rec, compare = rec.compare) {
  const first = rec.rows ? rec.value(0, 0) : NaN;
  const last = rec.rows ? rec.value(rec.rows - 1, 0) : NaN;
  const lines = [
    "# washing-machine-sim: the run since its last reset, one row per chart sample, SI units",
    "# columns: time t (s), displacement from static equilibrium Δy (m), floor force F_floor (N),",
    "#   unbalance forcing m_c e (θ̇² sin θ − θ̈ cos θ) (N), drum speed θ̇ (rad/s), steady amplitude X at θ̇ (m)",
    rec.rows
      ? `# ${rec.rows} rows, t = ${num(first)} to ${num(last)} s` +
        (rec.dropped ? ` (the first ${rec.dropped} rows were dropped: the record keeps the latest ${MAX_ROWS})` : "")
      : "# no samples yet",
    "# parameters at the start of the run (name,value,unit):",
    ...paramLines(rec.initial ?? {}),
  ];
  for (const [t, diff] of rec.changes) lines.push(`# changed at t = ${num(t)} s:`, ...paramLines(diff));
  const both = rec.compared;
  if (both) {
    lines.push(
      `# compare_dy_m, compare_floor_force_N: the machine compared against, on the same samples (nan where it was not running)${compare ? `; ${compare.label}` : ""}`,
    );
    if (compare) lines.push("# its parameters, as last shown (name,value,unit):", ...paramLines(compare.params));
  }
  lines.push((both ? [...COLUMNS, ...COMPARE_COLUMNS] : COLUMNS).join(","));
  for (let k = 0; k < rec.rows; k++) {
    const c = rec.chunks[Math.floor(k / CHUNK)];
    const o = (k % CHUNK) * WIDTH;
    const row = `${num(c[o])},${num(c[o + 1])},${num(c[o + 2])},${num(c[o + 3])},${num(c[o + 4])},${num(c[o + 5])}`;
    lines.push(both ? `${row},${num(c[o + 6])},${num(c[o + 7])}` : row);
  }
  return lines.join("\n") + "\n";
}

/**
 * The frequency-response curve as CSV: r from 0 to `rMax` in `n` steps (r = 1
 * among them), with ω, the steady amplitude X and phase lag φ the simulation
 * computes, and from them the floor-force amplitude F_T = X √(k² + (cω)²) and
 * the transmissibility TR = F_T / F0, F0 = m_c e ω² (where F0 = 0, TR is its
 * closed form √(1 + (2ζr)²) / √((1 − r²)² + (2ζr)²), 1 at r = 0).
 * @param {{ steadyAmplitudeAt(w: number): number, phaseAt(w: number): number }} sim
 * @param {Record<string, number>} p parameters @param {{ naturalFrequency: number, dampingRatio: number }} d derived
 */
export function responseCsv(sim, p, d, rMax = 3, n = 600) {
  const wn = d.naturalFrequency;
  const lines = [
    "# washing-machine-sim: steady response to the unbalance against frequency ratio r = ω/ω_n, SI units",
    `# ω_n = ${num(wn)} rad/s, ζ = ${num(d.dampingRatio)}; X is the steady amplitude of Δy, φ its phase lag behind the forcing,`,
    "# F_T the amplitude of the force the feet pass to the floor (about its static part), TR = F_T / (m_c e ω²)",
    "# parameters (name,value,unit):",
    ...paramLines(p),
    "r,omega_rad_s,amplitude_m,phase_deg,floor_force_amplitude_N,transmissibility",
  ];
  const rs = Array.from({ length: n + 1 }, (_, i) => (rMax * i) / n);
  if (rMax > 1 && !rs.includes(1)) rs.splice(rs.findIndex((r) => r > 1), 0, 1);
  const z = d.dampingRatio;
  for (const r of rs) {
    const w = r * wn;
    const x = sim.steadyAmplitudeAt(w);
    const phi = (sim.phaseAt(w) * 180) / Math.PI;
    const ft = x * Math.hypot(p.stiffness, p.damping * w);
    const f0 = p.clothesMass * p.eccentricity * w * w;
    // Without an unbalance (m_c e = 0, or r = 0) TR is its closed form's value.
    const tr = f0 > 0 ? ft / f0 : Math.hypot(1, 2 * z * r) / Math.hypot(1 - r * r, 2 * z * r);
    lines.push(`${num(r)},${num(w)},${num(x)},${num(phi)},${num(ft)},${num(tr)}`);
  }
  return lines.join("\n") + "\n";
}

/** Offers `text` as a file download named `name`. */
export function download(text, name) {
  const a = document.createElement("a");
  a.href = URL.createObjectURL(new Blob([text], { type: "text/csv" }));
  a.download = name;
  a.click();
  setTimeout(() => URL.revokeObjectURL(a.href), 1000);
}
