//! The JS API: a thin `#[wasm_bindgen]` facade over [`crate::Simulation`].
//!
//! It only translates and validates at the boundary: a params object becomes a
//! list of `(Param, f64)` changes, checked key by key (unknown keys, non-numbers)
//! before the physics sees them, and Rust errors become JS `Error`s whose
//! message names the key, the value and the range. Every export returns a
//! `Result` instead of panicking; a panic would still be reported to the console
//! by the hook below rather than as a bare `unreachable` trap.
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
use crate::model::{Param, ParamError, Params, SPECS};
use crate::simulation::{StepError, SAMPLE_FIELDS, STEP_RANGE};
#[cfg(feature = "rk4-baseline")]
use crate::{rk4, spin::Spin};
use js_sys::Array;
use wasm_bindgen::prelude::*;

fn install_panic_hook() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        std::panic::set_hook(Box::new(|info| {
            // Only the location: formatting the payload would pull Rust's
            // float formatting into the download.
            let at = info.location().map(|l| format!(" at {}:{}", l.file(), l.line())).unwrap_or_default();
            web_sys::console::error_1(&format!("washing-machine-sim: internal error{at}").into());
        }));
    });
}

// A JS exception must never unwind through wasm: it would skip restoring the
// shadow-stack pointer and leave the object's borrow flag set, poisoning the
// instance. So the facade calls no import that can run user code except
// through these two, which cannot throw: `Array.isArray` is `catch` (it
// throws only for a revoked Proxy, and returns no JS value, so wasm-bindgen's
// catch path leaks nothing), and `readParams` catches everything in JS.
#[wasm_bindgen]
extern "C" {
    /// `Array.isArray(v)`.
    #[wasm_bindgen(js_namespace = Array, js_name = isArray, catch)]
    fn try_is_array(v: &JsValue) -> Result<bool, JsValue>;
}

#[wasm_bindgen(module = "/src/read-params.js")]
extern "C" {
    /// `[true, key, value, …]` or `[false, message]`; see the file.
    #[wasm_bindgen(js_name = readParams)]
    fn read_params(obj: &JsValue) -> Array;
    /// `new Error(message)`, marked as returned by wasm (see src/facade.js).
    #[wasm_bindgen(js_name = returnedError)]
    fn returned_error(message: &str) -> JsValue;
    /// A plain object of the comma-separated `keys` and `values`, and
    /// `text_key: text` unless `text_key` is empty, built with defined (not
    /// assigned) properties.
    fn record(keys: &str, values: &[f64], text_key: &str, text: &str) -> JsValue;
}

/// Longest piece of user text quoted in a message.
const QUOTE_LIMIT: usize = 80;

fn clip(s: &str) -> String {
    // By chars, not by slicing: a slice's char-boundary panic would pull
    // core's Unicode tables (several KB) into the download.
    let mut out: String = s.chars().take(QUOTE_LIMIT).collect();
    if s.chars().nth(QUOTE_LIMIT).is_some() {
        out.push('…');
    }
    out
}

/// What a non-number JS value was, for error messages. Runs no user code.
fn describe(v: &JsValue) -> String {
    if let Some(n) = v.as_f64() {
        format!("the number {}", js_num(n))
    } else if v.is_undefined() {
        "undefined".into()
    } else if v.is_null() {
        "null".into()
    } else if let Some(s) = v.as_string() {
        format!("the string \"{}\"", clip(&s))
    } else if let Some(b) = v.as_bool() {
        format!("the boolean {b}")
    } else if v.is_bigint() {
        "a BigInt".into()
    } else if v.is_symbol() {
        "a Symbol".into()
    } else if v.is_function() {
        "a function".into()
    } else {
        match try_is_array(v) {
            Ok(true) => "an array".into(),
            Ok(false) => "an object".into(),
            Err(_) => "a revoked Proxy".into(),
        }
    }
}

/// JavaScript's own `String(v)`, so that messages print numbers as JS users
/// expect and the wasm carries no float-formatting code.
fn js_num(v: f64) -> String {
    js_sys::Number::from(v).to_string_with_radix(10).map(String::from).unwrap_or_default()
}

fn js_err(message: &str) -> JsValue {
    returned_error(message)
}

fn param_err(e: ParamError) -> JsValue {
    js_err(&e.message(&js_num))
}

fn step_err(e: StepError) -> JsValue {
    js_err(&e.message(&js_num))
}

/// The numeric changes of a params object, and its `floorContact` if given.
type Changes = (Vec<(Param, f64)>, Option<FloorContact>);

/// Reads a params object into validated-by-type changes. `undefined` and
/// `null` are an empty object when `optional`. Keys are read as `Object.keys`
/// would, by `readParams` in JS, so that a throwing getter or Proxy trap
/// becomes an `Error` naming the key. `floorContact` is the one key whose
/// value is a string: `"fixed"` or `"unilateral"`, nothing else.
fn read_changes(value: &JsValue, optional: bool) -> Result<Changes, JsValue> {
    if optional && (value.is_undefined() || value.is_null()) {
        return Ok((Vec::new(), None));
    }
    if !value.is_object() || try_is_array(value) != Ok(false) {
        return Err(param_err(ParamError::NotAnObject { got: describe(value) }));
    }
    // A fresh array built by readParams: indexing it runs no user code.
    let read = read_params(value);
    if !read.get(0).is_truthy() {
        return Err(js_err(&read.get(1).as_string().unwrap_or_default()));
    }
    let pairs = (read.length() - 1) / 2;
    let mut changes: Vec<(Param, f64)> = Vec::with_capacity(pairs as usize);
    let mut floor = None;
    for i in 0..pairs {
        let name = read.get(1 + 2 * i).as_string().unwrap_or_default();
        let v = read.get(2 + 2 * i);
        if name == FLOOR_KEY {
            let chosen = v.as_string().and_then(|s| FloorContact::from_name(&s));
            floor = Some(chosen.ok_or_else(|| param_err(ParamError::FloorContact { got: describe(&v) }))?);
            continue;
        }
        let param = Param::from_name(&name).map_err(param_err)?;
        let number = v.as_f64().ok_or_else(|| param_err(ParamError::NotANumber { param, got: describe(&v) }))?;
        changes.push((param, number));
    }
    Ok((changes, floor))
}

/// The key of the floor model in params objects.
const FLOOR_KEY: &str = "floorContact";

/// A numeric argument: a JS number (NaN and ±∞ included; ranges are checked
/// by the physics), or an `Error` naming the argument and its range.
fn number_arg(name: &str, range: &str, v: &JsValue) -> Result<f64, JsValue> {
    v.as_f64().ok_or_else(|| js_err(&format!("{name} must be a number {range}, got {}", describe(v))))
}

fn params_from(value: &JsValue) -> Result<Params, JsValue> {
    let mut params = Params::default();
    let (changes, floor) = read_changes(value, true)?;
    for (param, v) in changes {
        params.set(param, v).map_err(param_err)?;
    }
    if let Some(f) = floor {
        params.floor_contact = f;
    }
    params.check_rates().map_err(param_err)?;
    Ok(params)
}

/// `params()`'s keys, in the order of SPECS (tests/web.rs checks both lists).
const PARAM_KEYS: &str = "washerMass,drumMass,clothesMass,drumInertia,eccentricity,stiffness,damping,\
                          drumSpeed,gravity,freeLength,spinUpTime,runDownTime,initialDisplacement,initialVelocity";
const DERIVED_KEYS: &str = "totalMass,equilibrium,naturalFrequency,dampingRatio,frequencyRatio,\
                            forcingAmplitude,steadyAmplitude,phase,floorForceAmplitude,liftOffSpeed,dampedFrequency,logDecrement";

fn step_length(dt: &JsValue) -> Result<f64, JsValue> {
    number_arg("dt", &format!("{STEP_RANGE} (simulated seconds to advance)"), dt)
}

/// Records one `advanceSampled` call can write (a frame needs a handful).
const SAMPLE_RECORDS: usize = 256;

/// One washing machine: `new Simulation(params?)`, then `step(dt)` each frame.
#[wasm_bindgen]
pub struct Simulation {
    inner: crate::Simulation,
    /// Where `advanceSampled` writes; allocated once, read by JS through a
    /// `Float64Array` view on wasm memory.
    records: Vec<f64>,
    /// Where `energyRecord` writes.
    energy: [f64; ENERGY_FIELDS],
}

#[wasm_bindgen]
impl Simulation {
    /// `params`: a plain object with any of the keys of `params()`; missing
    /// keys take the documented defaults. Throws on a bad key or value.
    #[wasm_bindgen(constructor)]
    pub fn new(params: JsValue) -> Result<Simulation, JsValue> {
        install_panic_hook();
        let inner = crate::Simulation::new(params_from(&params)?).map_err(param_err)?;
        Ok(Simulation { inner, records: vec![0.0; SAMPLE_RECORDS * SAMPLE_FIELDS], energy: [0.0; ENERGY_FIELDS] })
    }

    /// An independent machine in the same state, with the same parameters and
    /// energy books: a run to compare against from this instant on.
    pub fn copy(&self) -> Simulation {
        Simulation {
            inner: self.inner.clone(),
            records: vec![0.0; SAMPLE_RECORDS * SAMPLE_FIELDS],
            energy: self.energy,
        }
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
        let until = number_arg("until", "from the current time to 10 s later", &until)?;
        let interval = number_arg("interval", "> 0 s", &interval)?;
        let first_index = number_arg("firstIndex", "≥ 0", &first_index)?;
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
        let (changes, floor) = read_changes(&partial, false)?;
        self.inner.set_params_and_floor(&changes, floor).map_err(param_err)
    }

    /// All current parameters, as a plain object: the numbers, then
    /// `floorContact` (`"fixed"` or `"unilateral"`).
    pub fn params(&self) -> JsValue {
        let p = self.inner.params();
        record(PARAM_KEYS, &SPECS.map(|s| p.get(s.param)), FLOOR_KEY, p.floor_contact.name())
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
        record(DERIVED_KEYS, &values, "", "")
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
        let (x0, v0) = self.inner.params().steady_start().map_err(|e| js_err(&e.message(&js_num)))?;
        Ok(record("initialDisplacement,initialVelocity", &[x0, v0], "", ""))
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

/// `omega`'s range in messages.
const OMEGA_RANGE: &str = "≥ 0 and finite (rad/s)";

/// A drum speed argument, or an `Error` naming it, its value and range.
fn omega_arg(omega: &JsValue) -> Result<f64, JsValue> {
    let omega = number_arg("omega", OMEGA_RANGE, omega)?;
    if omega.is_finite() && omega >= 0.0 {
        Ok(omega)
    } else {
        Err(js_err(&format!("omega = {} is out of range: it must be {OMEGA_RANGE}", js_num(omega))))
    }
}

impl Simulation {
    /// `(X, φ)` at `omega`, or an `Error` naming it.
    fn response_at(&self, omega: &JsValue) -> Result<(f64, f64), JsValue> {
        let omega = number_arg("omega", OMEGA_RANGE, omega)?;
        if omega.is_finite() && omega >= 0.0 {
            Ok(self.inner.params().steady_response(omega))
        } else {
            Err(js_err(&format!("omega = {} is out of range: it must be {OMEGA_RANGE}", js_num(omega))))
        }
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
