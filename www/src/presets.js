// Named starting points for a lesson. Each preset is a full set of parameter
// overrides on top of the defaults (so switching presets never inherits a
// leftover value), plus how to show it. `ratio` asks for a drum speed of
// r·ω_n for the preset's own machine, so "at resonance" stays at resonance
// whatever the masses are. `steady` starts the machine on its steady motion
// (Simulation.steadyStart), so a lesson about steady behaviour is not
// opened by a start-up transient. `stop` stops the drum at t = 0
// (Simulation.stopDrum): it runs down from its speed over runDownTime, and
// Reset replays that.

/** @typedef {{label: string, params: Record<string, number | string>, ratio?: number, steady?: boolean, stop?: boolean, view: {timeScale: number, magnification: number}, note: string}} Preset */

/** @type {Record<string, Preset>} */
export const PRESETS = {
  spin: {
    label: "Spin at 1000 rpm",
    params: { drumSpeed: (1000 * 2 * Math.PI) / 60 },
    steady: true,
    view: { timeScale: 0.05, magnification: 20 },
    note: "A normal spin, well above resonance: the machine moves a few millimetres, opposite to the clothes.",
  },
  below: {
    label: "Below resonance (r = 0.5)",
    params: {},
    ratio: 0.5,
    steady: true,
    view: { timeScale: 0.25, magnification: 40 },
    note: "Slow drum: the housing follows the clothes, in phase, and barely moves.",
  },
  resonance: {
    label: "At resonance (r = 1)",
    params: {},
    ratio: 1,
    view: { timeScale: 0.25, magnification: 10 },
    note: "Drum speed equal to the natural frequency: the shaking builds up until only damping limits it, and Δy lags the forcing by 90°.",
  },
  above: {
    label: "Above resonance (r = 3)",
    params: {},
    ratio: 3,
    steady: true,
    view: { timeScale: 0.05, magnification: 20 },
    note: "Fast drum: the amplitude settles near m_c e / m_T and Δy moves against the forcing (phase near 180°).",
  },
  spinup: {
    label: "Spin-up through resonance",
    params: { drumSpeed: (1000 * 2 * Math.PI) / 60, spinUpTime: 12 },
    view: { timeScale: 1, magnification: 10 },
    note: "The motor accelerates from rest to 1000 rpm in 12 s and crosses resonance on the way, as every spin cycle does.",
  },
  beats: {
    label: "Light damping: beats",
    params: { damping: 25, clothesMass: 0.2 },
    ratio: 0.9,
    view: { timeScale: 1, magnification: 5 },
    note: "Almost no damping and a speed near ω_n: free and forced motion drift in and out of phase, so the amplitude swells and fades.",
  },
  hop: {
    label: "Overloaded: the machine hops",
    params: { clothesMass: 4, eccentricity: 0.25, drumSpeed: (1400 * 2 * Math.PI) / 60, floorContact: "unilateral" },
    steady: true,
    view: { timeScale: 0.05, magnification: 5 },
    note: "A big lump at 1400 rpm: the glued-down model's floor force would swing below zero, which feet cannot give. Here the feet may leave the floor (they push but never pull), so the machine hops on every turn of the drum and lands again.",
  },
  rundown: {
    label: "Run-down: the spin ends",
    params: { drumSpeed: (1000 * 2 * Math.PI) / 60, runDownTime: 10 },
    steady: true,
    stop: true,
    view: { timeScale: 1, magnification: 10 },
    note: "The drum turns at 1000 rpm and the motor stops it over 10 s. On the way down it passes back through resonance, about 6 s in, and the machine shakes again: the second peak every spin cycle ends with.",
  },
  isolation: {
    label: "Isolation: soft feet (r = 3)",
    params: {},
    ratio: 3,
    steady: true,
    view: { timeScale: 0.05, magnification: 20 },
    note: "At r = 3, about 1120 rpm, the soft feet pass on only about 17 % of the unbalance force: beyond r = √2 a soft mount isolates the floor. Feet ten times stiffer would put this speed at r ≈ 0.95, next to resonance, and pass on about 7 times the force.",
  },
  free: {
    label: "Free vibration: let go from 5 mm",
    params: { drumSpeed: 0, damping: 200, initialDisplacement: 0.005 },
    view: { timeScale: 0.25, magnification: 5 },
    note: "No forcing: the drum stands still and the housing is let go 5 mm above equilibrium. Every peak is the one before divided by the same factor; its logarithm, the logarithmic decrement δ, is measured from the peaks and compared with 2πζ/√(1 − ζ²).",
  },
  undamped: {
    label: "No damping at resonance",
    params: { damping: 0 },
    ratio: 1,
    view: { timeScale: 0.25, magnification: 2 },
    note: "No damping and the drum at exactly ω_n: nothing limits the motion. It grows in proportion to t, by F_0/(2 m_T ω_n), about 30 mm every second, with no steady amplitude to settle at.",
  },
  overdamped: {
    label: "Overdamped (ζ = 2)",
    params: { drumSpeed: 0, damping: 10240, initialDisplacement: 0.005 },
    view: { timeScale: 0.25, magnification: 5 },
    note: "Damping twice the critical value: let go 5 mm above equilibrium, the housing creeps back without ever crossing it, and no peak follows.",
  },
};

export const DEFAULT_PRESET = "resonance";

/**
 * The preset called `name`, or undefined: own names only, so "constructor",
 * "__proto__" or "toString" are unknown presets like any other.
 * @param {string} name
 * @returns {Preset | undefined}
 */
export const presetNamed = (name) => (Object.hasOwn(PRESETS, name) ? PRESETS[name] : undefined);
