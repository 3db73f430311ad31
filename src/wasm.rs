//! The JS API: a thin `#[wasm_bindgen]` facade over [`crate::Simulation`].
//!
//! It only translates and validates at the boundary: a params object becomes a
//! list of `(Param, f64)` changes, checked key by key (unknown keys, non-numbers)
//! by `src/read-params.js` before the physics sees them, and Rust errors become
//! JS `Error`s whose message names the key, the value and the range. The
//! messages are worded in JS too: this file passes an error code and its
//! numbers ([`Fail`]), so that the wasm carries neither the sentences nor
//! Rust's string formatting. Every export returns a `Result` instead of
//! panicking, and the wasm has no panic path at all: every index is provably
//! in range or taken with `get`, nothing is unwrapped, no `Vec` grows and no
//! `std::sync` lock is taken in the code it reaches, so std's panic
//! machinery, and `core::fmt` with it, stays out of the download
//! (tests/js/wasm.test.mjs checks that the build holds no panic's source
//! location). Should a panic path come back, the panic would trap
//! (`unreachable`) and src/facade.js would stop the module, saying so.
//!
//! No JS exception may unwind through wasm: it would skip restoring the
//! shadow-stack pointer and leave the object's borrow flag set, poisoning the
//! instance. So everything that can run user code happens in JS, in
//! `src/read-params.js`, which catches it (reading a params object, whose
//! getters and Proxy traps are user code) or avoids it (result objects are
//! built by defining properties, so setters on `Object.prototype` never run),
//! and calls on freed, forged or busy objects are refused by `src/facade.js`
//! before they reach wasm. Errors this facade returns are marked by
//! `read-params.js`, so that `facade.js` can tell them from an exception that
//! escaped from inside wasm (a stack overflow, a trap), which stops the module.
//!
//! Per frame the page makes one `advanceSampled` call and reads a few `f64`
//! getters: numbers cross the boundary, never objects. `params()` and
//! `derived()` build plain objects and are meant for configuration and
//! readouts, not for the hot path.

use crate::energy::ENERGY_FIELDS;
use crate::floor::FloorContact;
use crate::model::{Param, ParamError, Params, SteadyStartError, SPECS};
use crate::simulation::{StepError, SAMPLE_FIELDS};
#[cfg(feature = "rk4-baseline")]
use crate::{rk4, spin::Spin};
use wasm_bindgen::prelude::*;

// A JS exception must never unwind through wasm: it would skip restoring the
// shadow-stack pointer and leave the object's borrow flag set, poisoning the
// instance. So the facade calls no import that can run user code except
// `readParams`, which catches everything in JS; the others run none.
#[wasm_bindgen(module = "/src/read-params.js")]
extern "C" {
    /// Reads a params object: the number of numeric changes it holds (fetch
    /// them with `take_params`), or an `Error` naming what was wrong with it
    /// (a key, a non-number, a getter that threw); see the file.
    #[wasm_bindgen(js_name = readParams)]
    fn read_params(obj: &JsValue, optional: bool) -> JsValue;
    /// Writes the changes the last `read_params` found into `out`:
    /// `[floor (−1: none, 0: fixed, 1: unilateral), index, value, …]`.
    #[wasm_bindgen(js_name = takeParams)]
    fn take_params(out: &mut [f64]);
    /// The `Error` for [`Fail`] `code` with its numbers (and, for
    /// [`Fail::NotANumber`], the value), worded in JS and marked as returned
    /// by wasm (see src/facade.js).
    fn fail(code: u32, numbers: &[f64], value: &JsValue) -> JsValue;
    /// A plain object of `values` under the keys of record `kind` (0:
    /// `params()`, whose `floorContact` is `floor`; 1: `derived()`; 2:
    /// `steadyStart()`), built with defined (not assigned) properties.
    fn record(kind: u32, values: &[f64], floor: u32) -> JsValue;
}

/// The refusals the wasm reports, by number: `MESSAGES` in
/// src/read-params.js words each one from the numbers listed.
#[derive(Clone, Copy)]
enum Fail {
    /// `[param, value]`
    OutOfRange = 0,
    /// `[rate, natural frequency, damping rate, drum speed]`
    TooFast = 1,
    /// `[amplitude, speed, param, value, …]`
    ParamsWouldOverflow = 2,
    /// `[]`
    UndampedResonance = 3,
    /// `[param, value, drum speed, amplitude]`
    SteadyOutOfRange = 4,
    /// `[arg, value]`
    ArgOutOfRange = 5,
    /// `[arg, value, limit, span, rate, unilateral]`
    TooLong = 6,
    /// `[arg, value, amplitude, speed]`
    StepWouldOverflow = 7,
    /// `[arg, value, switches]`
    TooManySwitches = 8,
    /// `[arg]`, and the value
    NotANumber = 9,
    /// `[omega]`
    OmegaOutOfRange = 10,
    /// An error that src/read-params.js refuses first (unknown keys,
    /// non-numbers), so never sent.
    Internal = 11,
}

/// A numeric argument's number in src/read-params.js's `ARGS`.
#[derive(Clone, Copy)]
enum Arg {
    Dt = 0,
    Until = 1,
    Interval = 2,
    FirstIndex = 3,
    Omega = 4,
}

impl Arg {
    /// The argument a [`StepError`] names.
    fn named(name: &str) -> Arg {
        match name {
            "dt" => Arg::Dt,
            "until" => Arg::Until,
            "interval" => Arg::Interval,
            _ => Arg::FirstIndex,
        }
    }
}

fn err(code: Fail, numbers: &[f64]) -> JsValue {
    fail(code as u32, numbers, &JsValue::UNDEFINED)
}

fn index(p: Param) -> f64 {
    f64::from(p as u8)
}

fn param_err(e: ParamError) -> JsValue {
    match e {
        ParamError::OutOfRange { param, value } => err(Fail::OutOfRange, &[index(param), value]),
        ParamError::TooFast { rate, natural_frequency, damping_rate, drum_speed } => {
            err(Fail::TooFast, &[rate, natural_frequency, damping_rate, drum_speed])
        }
        ParamError::WouldOverflow { changes, amplitude, speed } => {
            // Each key at most once (src/simulation.rs), so 14 at most.
            let mut numbers = [0.0; 2 + 2 * SPECS.len()];
            numbers[0] = amplitude;
            numbers[1] = speed;
            let mut n = 2;
            for (i, &(param, value)) in changes.as_slice().iter().take(SPECS.len()).enumerate() {
                numbers[2 + 2 * i] = index(param);
                numbers[3 + 2 * i] = value;
                n = 4 + 2 * i;
            }
            err(Fail::ParamsWouldOverflow, numbers.get(..n).unwrap_or(&numbers))
        }
        _ => err(Fail::Internal, &[]),
    }
}

fn step_err(e: StepError) -> JsValue {
    let arg = |name: &str| f64::from(Arg::named(name) as u8);
    match e {
        StepError::OutOfRange { name, value, .. } => err(Fail::ArgOutOfRange, &[arg(name), value]),
        StepError::TooLong { name, value, limit, span, rate, unilateral } => {
            err(Fail::TooLong, &[arg(name), value, limit, span, rate, f64::from(u8::from(unilateral))])
        }
        StepError::WouldOverflow { name, value, amplitude, speed } => {
            err(Fail::StepWouldOverflow, &[arg(name), value, amplitude, speed])
        }
        StepError::TooManySwitches { name, value, switches } => {
            err(Fail::TooManySwitches, &[arg(name), value, switches as f64])
        }
    }
}

fn steady_err(e: SteadyStartError) -> JsValue {
    match e {
        SteadyStartError::UndampedResonance => err(Fail::UndampedResonance, &[]),
        SteadyStartError::OutOfRange { param, value, drum_speed, amplitude } => {
            err(Fail::SteadyOutOfRange, &[index(param), value, drum_speed, amplitude])
        }
    }
}

/// The numeric changes of a params object (at most one per parameter), and
/// its `floorContact` if given.
struct Changes {
    list: [(Param, f64); SPECS.len()],
    len: usize,
    floor: Option<FloorContact>,
}

impl Changes {
    fn list(&self) -> &[(Param, f64)] {
        self.list.get(..self.len).unwrap_or(&[])
    }
}

/// Reads a params object into checked-by-type changes. `undefined` and
/// `null` are an empty object when `optional`. Everything about the object
/// itself (its keys, read as `Object.keys` would, so that a throwing getter
/// or Proxy trap becomes an `Error` naming the key; the values' types;
/// `floorContact`, `"fixed"` or `"unilateral"`) is checked by `readParams`
/// in JS; the ranges are checked here.
fn read_changes(value: &JsValue, optional: bool) -> Result<Changes, JsValue> {
    let read = read_params(value, optional);
    let Some(count) = read.as_f64() else { return Err(read) };
    let mut raw = [0.0; 1 + 2 * SPECS.len()];
    take_params(&mut raw);
    let mut changes = Changes { list: [(Param::Damping, 0.0); SPECS.len()], len: 0, floor: None };
    changes.floor = if raw[0] == 0.0 {
        Some(FloorContact::Fixed)
    } else if raw[0] == 1.0 {
        Some(FloorContact::Unilateral)
    } else {
        None
    };
    let len = (count as usize).min(SPECS.len());
    for (i, slot) in changes.list.iter_mut().enumerate().take(len) {
        let (Some(&key), Some(&value)) = (raw.get(1 + 2 * i), raw.get(2 + 2 * i)) else { break };
        let Some(spec) = SPECS.get(key as usize) else { return Err(err(Fail::Internal, &[])) };
        *slot = (spec.param, value);
    }
    changes.len = len;
    Ok(changes)
}

/// A numeric argument: a JS number (NaN and ±∞ included; ranges are checked
/// by the physics), or an `Error` naming the argument and its range.
fn number_arg(arg: Arg, v: &JsValue) -> Result<f64, JsValue> {
    v.as_f64().ok_or_else(|| fail(Fail::NotANumber as u32, &[f64::from(arg as u8)], v))
}

fn params_from(value: &JsValue) -> Result<Params, JsValue> {
    let mut params = Params::default();
    let changes = read_changes(value, true)?;
    for &(param, v) in changes.list() {
        params.set(param, v).map_err(param_err)?;
    }
    if let Some(f) = changes.floor {
        params.floor_contact = f;
    }
    params.check_rates().map_err(param_err)?;
    Ok(params)
}

fn step_length(dt: &JsValue) -> Result<f64, JsValue> {
    number_arg(Arg::Dt, dt)
}

/// Records one `advanceSampled` call can write (a frame needs a handful).
const SAMPLE_RECORDS: usize = 256;

/// One washing machine: `new Simulation(params?)`, then `step(dt)` each frame.
#[wasm_bindgen]
pub struct Simulation {
    inner: crate::Simulation,
    /// Where `advanceSampled` writes, read by JS through a `Float64Array`
    /// view on wasm memory. In the object itself: one allocation per
    /// Simulation, which the allocator (src/heap.rs) rounds up the least.
    records: [f64; SAMPLE_RECORDS * SAMPLE_FIELDS],
    /// Where `energyRecord` writes.
    energy: [f64; ENERGY_FIELDS],
}

#[wasm_bindgen]
impl Simulation {
    /// `params`: a plain object with any of the keys of `params()`; missing
    /// keys take the documented defaults. Throws on a bad key or value.
    #[wasm_bindgen(constructor)]
    pub fn new(params: JsValue) -> Result<Simulation, JsValue> {
        let inner = crate::Simulation::new(params_from(&params)?).map_err(param_err)?;
        Ok(Simulation { inner, records: [0.0; SAMPLE_RECORDS * SAMPLE_FIELDS], energy: [0.0; ENERGY_FIELDS] })
    }

    /// An independent machine in the same state, with the same parameters and
    /// energy books: a run to compare against from this instant on.
    pub fn copy(&self) -> Simulation {
        Simulation { inner: self.inner.clone(), records: [0.0; SAMPLE_RECORDS * SAMPLE_FIELDS], energy: self.energy }
    }

    /// Advances exactly `dt` simulated seconds (0 < dt ≤ 10).
    pub fn step(&mut self, dt: JsValue) -> Result<(), JsValue> {
        self.inner.step(step_length(&dt)?).map_err(step_err)
    }

    /// The longest `dt` (or `until − time`) that one call accepts now, s: 10,
    /// or less where the parameters make the motion so fast that a longer
    /// call would exceed the work one call may do (a few ms).
    #[wasm_bindgen(getter, js_name = maxStep)]
    pub fn max_step(&self) -> f64 {
        self.inner.max_step()
    }

    /// For charts: advances to time `until`, stopping exactly at each sample
    /// time `(firstIndex + k) · interval` to record `[t, Δy, F_floor, forcing,
    /// θ̇, X(θ̇)]`. Returns how many records it wrote; read them with
    /// `new Float64Array(memory.buffer, sim.sampleRecords(), 6 * count)`. If
    /// the record buffer (256) fills, it stops at the last record: call again.
    /// One call per frame replaces a step and six getters per sample.
    #[wasm_bindgen(js_name = advanceSampled)]
    pub fn advance_sampled(&mut self, until: JsValue, interval: JsValue, first_index: JsValue) -> Result<u32, JsValue> {
        let until = number_arg(Arg::Until, &until)?;
        let interval = number_arg(Arg::Interval, &interval)?;
        let first_index = number_arg(Arg::FirstIndex, &first_index)?;
        let n = self.inner.advance_sampled(until, interval, first_index, &mut self.records).map_err(step_err)?;
        Ok(n as u32)
    }

    /// Address of the record buffer in wasm memory (see `advanceSampled`).
    #[wasm_bindgen(js_name = sampleRecords)]
    pub fn sample_records(&self) -> *const f64 {
        self.records.as_ptr()
    }

    /// Back to t = 0 and the initial conditions, parameters kept.
    pub fn reset(&mut self) {
        self.inner.reset();
    }

    /// Changes any parameters mid-run, all or nothing. `floorContact:
    /// "unilateral"` lets the feet leave the floor (`"fixed"`, the default,
    /// holds them to it); the state carries on unchanged.
    #[wasm_bindgen(js_name = setParams)]
    pub fn set_params(&mut self, partial: JsValue) -> Result<(), JsValue> {
        let changes = read_changes(&partial, false)?;
        self.inner.set_params_and_floor(changes.list(), changes.floor).map_err(param_err)
    }

    /// All current parameters, as a plain object: the numbers, then
    /// `floorContact` (`"fixed"` or `"unilateral"`).
    pub fn params(&self) -> JsValue {
        let p = self.inner.params();
        let floor = match p.floor_contact {
            FloorContact::Fixed => 0,
            FloorContact::Unilateral => 1,
        };
        record(0, &SPECS.map(|s| p.get(s.param)), floor)
    }

    /// `{ totalMass, equilibrium, naturalFrequency, dampingRatio,
    /// frequencyRatio, forcingAmplitude, steadyAmplitude, phase,
    /// floorForceAmplitude, liftOffSpeed, dampedFrequency, logDecrement }` for
    /// the target drum speed; `liftOffSpeed` (rad/s) is the lowest drum speed
    /// at which the steady floor force reaches zero (`Infinity` if none, 0
    /// without gravity); `logDecrement` is `Infinity` and `dampedFrequency` 0
    /// when ζ ≥ 1.
    pub fn derived(&self) -> JsValue {
        let d = self.inner.derived();
        let values = [
            d.total_mass,
            d.equilibrium,
            d.natural_frequency,
            d.damping_ratio,
            d.frequency_ratio,
            d.forcing_amplitude,
            d.steady_amplitude,
            d.phase,
            d.floor_force_amplitude,
            d.lift_off_speed,
            d.damped_frequency,
            d.log_decrement,
        ];
        record(1, &values, 0)
    }

    /// Simulated time t, s.
    #[wasm_bindgen(getter)]
    pub fn time(&self) -> f64 {
        self.inner.time()
    }

    /// Δy, m, from static equilibrium.
    #[wasm_bindgen(getter)]
    pub fn displacement(&self) -> f64 {
        self.inner.displacement()
    }

    /// Δẏ, m/s.
    #[wasm_bindgen(getter)]
    pub fn velocity(&self) -> f64 {
        self.inner.velocity()
    }

    /// y, m.
    #[wasm_bindgen(getter)]
    pub fn position(&self) -> f64 {
        self.inner.position()
    }

    /// θ, rad, cumulative.
    #[wasm_bindgen(getter, js_name = drumAngle)]
    pub fn drum_angle(&self) -> f64 {
        self.inner.drum_angle()
    }

    /// θ̇, rad/s.
    #[wasm_bindgen(getter, js_name = drumSpeedNow)]
    pub fn drum_speed_now(&self) -> f64 {
        self.inner.drum_speed_now()
    }

    /// The forcing now, m_c e (θ̇² sin θ − θ̈ cos θ), N. (Beyond the issue's
    /// getter list: the chart overlays it.)
    #[wasm_bindgen(getter)]
    pub fn forcing(&self) -> f64 {
        self.inner.forcing()
    }

    /// Steady amplitude X (m) for a drum turning at `omega` rad/s with the
    /// current parameters: the frequency-response curve, one point per call.
    /// `Infinity` only at undamped resonance. Throws unless `omega` is a finite
    /// number ≥ 0.
    #[wasm_bindgen(js_name = steadyAmplitudeAt)]
    pub fn steady_amplitude_at(&self, omega: JsValue) -> Result<f64, JsValue> {
        Ok(self.response_at(&omega)?.0)
    }

    /// Phase lag φ (rad, 0..π) of the steady response at `omega` rad/s.
    /// Throws unless `omega` is a finite number ≥ 0.
    #[wasm_bindgen(js_name = phaseAt)]
    pub fn phase_at(&self, omega: JsValue) -> Result<f64, JsValue> {
        Ok(self.response_at(&omega)?.1)
    }

    /// Force of the feet on the floor, N (negative: the machine would hop).
    /// With `floorContact: "unilateral"` the floor force R, never negative
    /// (0 while the machine flies).
    #[wasm_bindgen(getter, js_name = floorForce)]
    pub fn floor_force(&self) -> f64 {
        self.inner.floor_force()
    }

    /// Whether the feet press on the floor now (always true with
    /// `floorContact: "fixed"`).
    #[wasm_bindgen(getter, js_name = inContact)]
    pub fn in_contact(&self) -> bool {
        self.inner.in_contact()
    }

    /// Height of the feet above the floor, m, `max(0, y − y0)` (0 while they
    /// touch it, and always with `floorContact: "fixed"`).
    #[wasm_bindgen(getter)]
    pub fn clearance(&self) -> f64 {
        self.inner.clearance()
    }

    /// Hops since the last reset: flights in which the feet left the floor.
    #[wasm_bindgen(getter, js_name = hopCount)]
    pub fn hop_count(&self) -> f64 {
        self.inner.hop_count() as f64
    }

    /// Downward speed at the last touchdown, m/s (0 before any since reset).
    #[wasm_bindgen(getter, js_name = lastImpactSpeed)]
    pub fn last_impact_speed(&self) -> f64 {
        self.inner.last_impact_speed()
    }
}

#[wasm_bindgen]
impl Simulation {
    /// `{ initialDisplacement, initialVelocity }` that start the machine on its
    /// steady motion at the current drumSpeed (no start-up transient); pass it
    /// to `setParams` and `reset()`. Throws at undamped resonance, where the
    /// amplitude grows without bound and no steady motion exists, and near it,
    /// where the steady motion needs an initialDisplacement or initialVelocity
    /// that `setParams` refuses (the message names it, its value and range).
    /// With `floorContact: "unilateral"` it is the same fixed-floor steady
    /// motion: exact below `derived().liftOffSpeed`, and above it the start
    /// from which the machine first leaves the floor where the steady floor
    /// force reaches zero.
    #[wasm_bindgen(js_name = steadyStart)]
    pub fn steady_start(&self) -> Result<JsValue, JsValue> {
        let (x0, v0) = self.inner.params().steady_start().map_err(steady_err)?;
        Ok(record(2, &[x0, v0], 0))
    }
}

/// Energy (issue 11): the notebook's stores, the motor's work on the vertical
/// motion and the dashpot's loss (see `src/energy.rs`), the transmitted
/// force, and stopping the drum.
#[wasm_bindgen]
impl Simulation {
    /// T, J: the kinetic energy of housing, drum and clothes as the notebook
    /// writes it, ½ m_T ẏ² + m_c e θ̇ ẏ cos θ + ½ (I_cd + m_c e²) θ̇².
    #[wasm_bindgen(getter, js_name = kineticEnergy)]
    pub fn kinetic_energy(&self) -> f64 {
        self.inner.energy().kinetic
    }

    /// U, J: gravity plus spring about static equilibrium, ½ k Δy² + m_c g e sin θ
    /// (0 at rest at equilibrium with the lump level with the axis).
    #[wasm_bindgen(getter, js_name = potentialEnergy)]
    pub fn potential_energy(&self) -> f64 {
        self.inner.energy().potential
    }

    /// E_v = ½ m_T Δẏ² + ½ k Δy², J: the energy of the vertical vibration,
    /// which changes by motorWork − dampingLoss (+ parameterWork).
    #[wasm_bindgen(getter, js_name = vibrationEnergy)]
    pub fn vibration_energy(&self) -> f64 {
        self.inner.energy().vibration
    }

    /// W_motor = ∫ f Δẏ dt since the last reset, J: the motor's work on the
    /// vertical motion, f = m_c e (θ̇² sin θ − θ̈ cos θ).
    #[wasm_bindgen(getter, js_name = motorWork)]
    pub fn motor_work(&self) -> f64 {
        self.inner.energy().motor_work
    }

    /// D = ∫ c Δẏ² dt since the last reset, J: the energy the dashpot took.
    #[wasm_bindgen(getter, js_name = dampingLoss)]
    pub fn damping_loss(&self) -> f64 {
        self.inner.energy().damping_loss
    }

    /// The jumps of vibrationEnergy at parameter changes since the last reset, J.
    #[wasm_bindgen(getter, js_name = parameterWork)]
    pub fn parameter_work(&self) -> f64 {
        self.inner.energy().parameter_work
    }

    /// f Δẏ, W: the motor's power into the vertical motion now.
    #[wasm_bindgen(getter, js_name = motorPower)]
    pub fn motor_power(&self) -> f64 {
        self.inner.energy().motor_power
    }

    /// c Δẏ², W: the dashpot's power now.
    #[wasm_bindgen(getter, js_name = dampingPower)]
    pub fn damping_power(&self) -> f64 {
        self.inner.energy().damping_power
    }

    /// For a panel, one crossing per frame: writes `[kineticEnergy,
    /// potentialEnergy, vibrationEnergy, motorWork, dampingLoss,
    /// parameterWork (J), motorPower, dampingPower (W), rotorEnergy (J)]`
    /// (rotorEnergy = ½ (I_cd + m_c e²) θ̇², the motor's part of T) and
    /// returns its address: `new Float64Array(memory.buffer,
    /// sim.energyRecord(), 9)`.
    #[wasm_bindgen(js_name = energyRecord)]
    pub fn energy_record(&mut self) -> *const f64 {
        self.energy = self.inner.energy().record();
        self.energy.as_ptr()
    }

    /// Stops the drum: the target drumSpeed becomes 0, reached from the
    /// present speed over runDownTime seconds (at once if 0); spinUpTime is
    /// kept for the next start. Nothing changes if the target is already 0.
    #[wasm_bindgen(js_name = stopDrum)]
    pub fn stop_drum(&mut self) -> Result<(), JsValue> {
        self.inner.stop_drum().map_err(param_err)
    }

    /// Transmissibility TR = √(k² + (cω)²) / √((k − m_T ω²)² + (cω)²) at
    /// `omega` rad/s: the floor force's amplitude over the forcing's. `Infinity`
    /// only at undamped resonance. Throws unless `omega` is a finite number ≥ 0.
    #[wasm_bindgen(js_name = transmissibilityAt)]
    pub fn transmissibility_at(&self, omega: JsValue) -> Result<f64, JsValue> {
        Ok(self.inner.params().transmissibility(omega_arg(&omega)?))
    }

    /// The transmitted force amplitude F_T = m_c e ω² TR at `omega` rad/s, N.
    /// `Infinity` only at undamped resonance. Throws unless `omega` is a
    /// finite number ≥ 0.
    #[wasm_bindgen(js_name = transmittedForceAt)]
    pub fn transmitted_force_at(&self, omega: JsValue) -> Result<f64, JsValue> {
        Ok(self.inner.params().transmitted_force(omega_arg(&omega)?))
    }
}

/// A drum speed argument, or an `Error` naming it, its value and range.
fn omega_arg(omega: &JsValue) -> Result<f64, JsValue> {
    let omega = number_arg(Arg::Omega, omega)?;
    if omega.is_finite() && omega >= 0.0 {
        Ok(omega)
    } else {
        Err(err(Fail::OmegaOutOfRange, &[omega]))
    }
}

impl Simulation {
    /// `(X, φ)` at `omega`, or an `Error` naming it.
    fn response_at(&self, omega: &JsValue) -> Result<(f64, f64), JsValue> {
        Ok(self.inner.params().steady_response(omega_arg(omega)?))
    }
}

/// The benchmark's baseline: one plain RK4 step of length `dt` per call, on
/// the same equation, with no substepping. Not for the widget: at spin speeds
/// and frame steps it is inaccurate or unstable, which is the point. Only in
/// builds with the `rk4-baseline` feature (scripts/bench-wasm.mjs's).
#[cfg(feature = "rk4-baseline")]
#[wasm_bindgen(js_name = Rk4Baseline)]
pub struct Rk4Baseline {
    coeffs: crate::integrator::Coefficients,
    spin: Spin,
    time: f64,
    state: crate::integrator::State,
}

#[cfg(feature = "rk4-baseline")]
#[wasm_bindgen(js_class = Rk4Baseline)]
impl Rk4Baseline {
    #[wasm_bindgen(constructor)]
    pub fn new(params: JsValue) -> Result<Rk4Baseline, JsValue> {
        let p = params_from(&params)?;
        Ok(Rk4Baseline {
            coeffs: crate::simulation::coefficients(&p),
            spin: Spin::start(p.drum_speed, p.spin_up_time),
            time: 0.0,
            state: [p.initial_displacement, p.initial_velocity],
        })
    }

    pub fn step(&mut self, dt: JsValue) -> Result<(), JsValue> {
        let dt = StepError::check_dt(step_length(&dt)?).map_err(step_err)?;
        rk4::step(&self.coeffs, &self.spin, self.time, &mut self.state, dt);
        self.time += dt;
        Ok(())
    }

    #[wasm_bindgen(getter)]
    pub fn time(&self) -> f64 {
        self.time
    }

    #[wasm_bindgen(getter)]
    pub fn displacement(&self) -> f64 {
        self.state[0]
    }
}
