//! The simulation as the widget drives it: parameters, state, clock and motor,
//! with `step`, `reset` and validated all-or-nothing parameter changes.
//!
//! State layout: `[q₀, q₁]` (m, m/s) in the integrator's
//! [`crate::integrator::Frame`]: `[Δy, Δẏ]` about the current static
//! equilibrium, or the centre of mass `[z, ż]`, `z = Δy + (m_c e / m_T) sin θ`,
//! whenever the drum runs above resonance (see [`crate::integrator`]); the
//! getters always report the housing's `Δy`, `Δẏ`.
//! Time `t` (s) and the motor segment ([`crate::spin::Spin`]) complete it.
//! Everything the JS API offers is here in plain Rust; `wasm.rs` only
//! translates.
//!
//! # Limits every accepted call keeps
//!
//! * **Bounded work.** One call may do at most [`WORK_LIMIT`] units of
//!   integrator work ([`crate::integrator::RAMP_COST`] per spin-up substep,
//!   one per constant-speed substep; a substep covers about one radian of the
//!   fastest motion, `ω_n + c/m_T + ω`). So `dt` (and `until − t`) must be at
//!   most [`Simulation::max_step`]: 10 s for ordinary machines, down to about
//!   2.2 s at constant speed and 0.33 s during a spin-up at the fastest rates
//!   the parameters allow (about 1e5 substeps per second). Measured: about
//!   6 ms natively and 7–14 ms in wasm under Node for the costliest accepted
//!   calls (`cargo bench --bench worst_case`, `scripts/bench-worst-case.mjs`),
//!   well inside the 50 ms the API promises even on a loaded machine.
//! * **Feet that leave the floor** (`floorContact: "unilateral"`,
//!   [`crate::floor`]): the work of each evaluation and switch is counted
//!   as it is done, substeps may take a tenth of [`WORK_LIMIT`] at
//!   [`Simulation::max_step`], and a call that would exceed the limit (a
//!   machine switching faster than once per π radians of its fastest
//!   motion) is refused with [`StepError::TooManySwitches`], nothing changed.
//! * **Finite state.** The amplitude of the motion and its peak speed stay
//!   within [`MAX_MAGNITUDE`], so
//!   every getter is finite (the one exception is the steady amplitude at
//!   undamped resonance, which is `+∞` by definition). A step or parameter
//!   change that would carry the motion beyond it (parameter changes can pump
//!   energy in: alternating the stiffness at quarter periods does) is refused
//!   and leaves everything as it was.
//!
//! # Parameter changes
//!
//! `y`, `ẏ` and `θ` stay continuous, so `Δy` moves by the change of the
//! static equilibrium, `(y0 − y0') + (s' − s)` with the sag `s = m_T g / k`,
//! whose change is formed from the changes of `m_T`, `g` and `k` (never as a
//! difference of two equilibria that contain the free length). An instant
//! speed change (`spinUpTime = 0`) is the limit of a short ramp: the forcing
//! `−m_c e d²(sin θ)/dt²` of any ramp from `ω` to `ω'` integrates to the
//! velocity impulse `−(m_c e / m_T)(ω' − ω) cos θ`, so `Δẏ` jumps by that (the
//! centre of mass's `ż` stays continuous).

use crate::energy::{Energy, Ledger};
use crate::floor::{self, FloorContact, FloorLog, Regime, Switch, SwitchLog};
use crate::integrator::{Coefficients, Integrator, State, DISPLACEMENT, VELOCITY};
use crate::model::{js_number, Asked, Derived, Param, ParamError, Params};
use crate::spin::Spin;
use std::fmt;

/// Largest `dt` one [`Simulation::step`] accepts, s, for any parameters; see
/// [`Simulation::max_step`] for the bound of the present ones.
pub const MAX_STEP: f64 = 10.0;

/// Work units one call may take (see the module docs): about 6 ms natively on
/// the development machine. (3e5 measured 7–9 ms natively and 11–21 ms in
/// wasm, with single runs up to 44 ms on the loaded machine: too little margin
/// under the 50 ms promise.)
pub const WORK_LIMIT: f64 = 2e5;
const WORK_LIMIT_TEXT: &str = "2e5";

/// Largest amplitude `A = √(Δy² + (Δẏ/ω_n)²)` (m) and peak speed `ω_n A`
/// (m/s) an accepted call may leave. `A` is the energy norm: without forcing
/// `½ m_T Δẏ² + ½ k Δy²` can only decrease (`c ≥ 0`), so from then on
/// `|Δy| ≤ A` and `|Δẏ| ≤ ω_n A` up to the bounded forced motion. Far beyond
/// any physical motion, and far enough below `f64::MAX` that no product in a
/// step (`k Δy ≤ 1e159`) or in the getters can overflow; only parameter
/// changes can pump `A` up that far.
pub const MAX_MAGNITUDE: f64 = 1e150;
pub(crate) const MAX_MAGNITUDE_TEXT: &str = "1e150";

/// An argument that [`Simulation::step`] or [`Simulation::advance_sampled`]
/// refused, and why; [`StepError::message`] says it in words.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum StepError {
    /// Outside its fixed range: the argument's name, the value given, the
    /// range in words.
    OutOfRange { name: &'static str, value: f64, range: &'static str },
    /// More than one call may integrate with these parameters
    /// ([`WORK_LIMIT`]): the largest value of the argument accepted now, the
    /// span from the current time that it allows (s), and the fastest rate of
    /// the motion (1/s).
    /// `unilateral`: with `floorContact: "unilateral"`, whose substeps may
    /// use only part of the budget.
    TooLong { name: &'static str, value: f64, limit: f64, span: f64, rate: f64, unilateral: bool },
    /// The step would carry the motion beyond [`MAX_MAGNITUDE`]: the
    /// amplitude `√(Δy² + (Δẏ/ω_n)²)` (m) and peak speed (`ω_n` times that,
    /// m/s) it would have reached.
    WouldOverflow { name: &'static str, value: f64, amplitude: f64, speed: f64 },
    /// `floorContact: "unilateral"` only: the machine switched between
    /// standing and flying so often (`switches` times before the budget ran
    /// out) that the call would exceed [`WORK_LIMIT`].
    TooManySwitches { name: &'static str, value: f64, switches: u64 },
}

impl StepError {
    /// `Ok(dt)` if `0 < dt ≤ MAX_STEP`, else the error naming it.
    pub fn check_dt(dt: f64) -> Result<f64, StepError> {
        if dt > 0.0 && dt <= MAX_STEP {
            Ok(dt)
        } else {
            Err(StepError::OutOfRange { name: "dt", value: dt, range: STEP_RANGE })
        }
    }

    /// The message, with the value written by `num` (see [`ParamError::message`]).
    pub fn message(&self, num: &dyn Fn(f64) -> String) -> String {
        match *self {
            StepError::OutOfRange { name, value, range } => {
                format!("{name} = {} is out of range: it must be a number {range}", num(value))
            }
            StepError::TooLong { name, value, limit, span, rate, unilateral } => {
                let bound = if name == "dt" {
                    format!("> 0 and ≤ {} s", num(limit))
                } else {
                    format!("≤ {} (at most {} s past the current time)", num(limit), num(span))
                };
                let work = if unilateral {
                    format!(
                        "one call spends at most a tenth of its {WORK_LIMIT_TEXT} units of work on substeps of \
                         about a radian each (the rest is kept for the machine's switches between standing and \
                         flying)"
                    )
                } else {
                    format!(
                        "one call integrates at most {WORK_LIMIT_TEXT} substeps of about a radian each (a sixth of \
                         that during a spin-up)"
                    )
                };
                format!(
                    "{name} = {} is out of range: with these parameters it must be {bound}. The motion's \
                     fastest rate (natural frequency + damping/total mass + drum speed) is {} rad/s, and {work}, \
                     so that no call runs long; take several shorter steps",
                    num(value),
                    num(rate)
                )
            }
            StepError::WouldOverflow { name, value, amplitude, speed } => format!(
                "{name} = {} was refused: the motion would grow beyond what the simulation can represent \
                 (its amplitude √(Δy² + (Δẏ/ω_n)²) would reach {} m and its peak speed {} m/s, and both \
                 must stay ≤ {MAX_MAGNITUDE_TEXT}); nothing changed. Add damping, or reset()",
                num(value),
                num(amplitude),
                num(speed)
            ),
            StepError::TooManySwitches { name, value, switches } => format!(
                "{name} = {} was refused: the machine switched between standing on the floor and flying {} \
                 times before this call used up the work one call may do ({WORK_LIMIT_TEXT} units); nothing \
                 changed. Take shorter steps",
                num(value),
                num(switches as f64)
            ),
        }
    }
}

/// Values in one record of [`Simulation::advance_sampled`]:
/// `t` (s), `Δy` (m), `F_floor` (N), forcing (N), `θ̇` (rad/s), and the steady
/// amplitude `X` at that `θ̇` (m).
pub const SAMPLE_FIELDS: usize = 6;

/// [`MAX_STEP`]'s range as text (a test keeps the two in step).
pub const STEP_RANGE: &str = "> 0 and ≤ 10 s";

impl fmt::Display for StepError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message(&js_number))
    }
}

impl std::error::Error for StepError {}

/// One washing machine in motion.
#[derive(Clone, Debug)]
pub struct Simulation {
    params: Params,
    integrator: Integrator,
    spin: Spin,
    time: f64,
    /// The state in the integrator's frame for the present time
    /// ([`Integrator::frame_at`]).
    state: State,
    /// Motor work, damping loss and parameter jumps since the last reset.
    ledger: Ledger,
    /// Hops, switches and the last touchdown (`floorContact: "unilateral"`).
    floor: FloorLog,
    /// Every switch since [`Simulation::record_switches`] turned this on.
    switches: Option<SwitchLog>,
    /// Work units left in the present call (unilateral mode counts them).
    budget: f64,
}

/// Why [`Simulation::advance_to`] refused.
enum Refusal {
    /// The amplitude and peak speed beyond [`MAX_MAGNITUDE`].
    Beyond(f64, f64),
    /// The call's work budget ran out (unilateral mode).
    OutOfWork,
}

/// The equation's coefficients for a parameter set.
pub fn coefficients(p: &Params) -> Coefficients {
    Coefficients {
        mass: p.total_mass(),
        damping: p.damping,
        stiffness: p.stiffness,
        unbalance: p.clothes_mass * p.eccentricity,
    }
}

/// `y_eq(before) − y_eq(after)`, m: how far `Δy` moves when the parameters
/// change under a housing that stays put. With the sag `s = m_T g / k`,
/// `y_eq = y0 − s`, and the change of sag is telescoped into the changes of
/// its inputs, `Δs = Δm g/k + m' Δg/k + m' g' (k − k')/(k k')`, each of which
/// is formed exactly (or to one rounding) from the parameters: no term is of
/// the size of `y0` or of `y_eq`.
pub fn equilibrium_shift(before: &Params, after: &Params) -> f64 {
    let (a, b) = (before, after);
    let dm = (b.washer_mass - a.washer_mass) + (b.drum_mass - a.drum_mass) + (b.clothes_mass - a.clothes_mass);
    let (m, k) = (b.total_mass(), a.stiffness);
    let dsag = dm * a.gravity / k
        + m * (b.gravity - a.gravity) / k
        + m * b.gravity * ((a.stiffness - b.stiffness) / a.stiffness / b.stiffness);
    (a.free_length - b.free_length) + dsag
}

/// The amplitude `A` and peak speed `ω_n A` of the housing's state `x` (see
/// [`MAX_MAGNITUDE`]), or `None` if they are within it.
fn beyond_limits(x: State, omega_n: f64) -> Option<(f64, f64)> {
    // Squared (this runs every step): overflow to ∞ and NaN both count as beyond.
    let (dy, scaled) = (x[DISPLACEMENT], x[VELOCITY] / omega_n);
    let squared = dy * dy + scaled * scaled;
    let limit = MAX_MAGNITUDE * MAX_MAGNITUDE;
    if squared <= limit && squared * (omega_n * omega_n) <= limit {
        return None;
    }
    let amplitude = dy.hypot(scaled);
    Some((amplitude, amplitude * omega_n))
}

impl Simulation {
    /// Starts at `t = 0` from the initial conditions in `params`.
    ///
    /// # Errors
    /// [`ParamError::TooFast`] if the parameters together exceed
    /// [`crate::model::MAX_RATE`]. (Individual ranges are enforced by
    /// [`Params::set`], the only way to change a field through the API.)
    pub fn new(params: Params) -> Result<Simulation, ParamError> {
        params.check_rates()?;
        let integrator = Integrator::new(coefficients(&params));
        let mut sim = Simulation {
            params,
            integrator,
            spin: Spin::start(0.0, 0.0),
            time: 0.0,
            state: [0.0; 2],
            floor: FloorLog::default(),
            switches: None,
            budget: WORK_LIMIT,
            ledger: Ledger::default(),
        };
        sim.reset();
        Ok(sim)
    }

    /// `(Δy, Δẏ)` now.
    fn housing(&self) -> State {
        let frame = self.integrator.frame_at(&self.spin, self.time);
        frame.to_housing(self.state, self.integrator.offset(), self.spin.state(self.time))
    }

    /// Sets `(Δy, Δẏ)` now.
    fn set_housing(&mut self, x: State) {
        let frame = self.integrator.frame_at(&self.spin, self.time);
        self.state = frame.from_housing(x, self.integrator.offset(), self.spin.state(self.time));
    }

    /// The longest `dt` that [`Simulation::step`] accepts now, s: [`MAX_STEP`]
    /// or less, so that the call stays within [`WORK_LIMIT`].
    pub fn max_step(&self) -> f64 {
        self.max_span().0
    }

    /// [`Simulation::max_step`] and the fastest rate behind it.
    fn max_span(&self) -> (f64, f64) {
        if self.params.floor_contact == FloorContact::Unilateral {
            // Substeps may use a quarter of the budget; switches the rest.
            let work = floor::substep_work_rate(&self.params, &self.spin, self.time);
            let span = WORK_LIMIT * floor::SUBSTEP_SHARE / work;
            return (span.min(MAX_STEP), floor::rate(&self.params, &self.spin, self.time));
        }
        let (span, rate) = self.integrator.max_span(&self.spin, self.time, WORK_LIMIT);
        (span.min(MAX_STEP), rate)
    }

    /// Advances exactly `dt` seconds of simulated time.
    ///
    /// # Errors
    /// [`StepError::OutOfRange`] unless `0 < dt ≤ MAX_STEP`,
    /// [`StepError::TooLong`] if `dt > max_step()`, and
    /// [`StepError::WouldOverflow`] if the motion would leave
    /// [`MAX_MAGNITUDE`]; nothing changes then.
    pub fn step(&mut self, dt: f64) -> Result<(), StepError> {
        self.step_within(dt, WORK_LIMIT)
    }

    /// [`Simulation::step`] with a work budget of `budget` units.
    fn step_within(&mut self, dt: f64, budget: f64) -> Result<(), StepError> {
        let dt = StepError::check_dt(dt)?;
        let (span, rate) = self.max_span();
        if dt > span {
            let unilateral = self.params.floor_contact == FloorContact::Unilateral;
            return Err(StepError::TooLong { name: "dt", value: dt, limit: span, span, rate, unilateral });
        }
        let saved = self.saved();
        self.budget = budget;
        self.advance_to(self.time + dt).map_err(|refusal| {
            let switches = self.floor.switches - saved.2.switches;
            self.restore(saved);
            refusal.into_error("dt", dt, switches)
        })
    }

    /// What a refused call restores.
    fn saved(&self) -> (f64, State, FloorLog, usize, Ledger) {
        (self.time, self.state, self.floor, self.switches.as_ref().map_or(0, |list| list.len()), self.ledger)
    }

    fn restore(&mut self, (time, state, floor, recorded, ledger): (f64, State, FloorLog, usize, Ledger)) {
        (self.time, self.state, self.floor, self.ledger) = (time, state, floor, ledger);
        if let Some(list) = self.switches.as_mut() {
            list.truncate(recorded);
        }
    }

    /// Advances the state over exactly the interval the clock moves, which
    /// differs from a requested dt by the rounding of `time + dt` (the
    /// subtraction is exact). Otherwise that rounding accumulates into a phase
    /// slip between the motion and the drum angle, which shows at high r and
    /// in long runs. Refuses (with the quantity beyond the limit) a state
    /// beyond [`MAX_MAGNITUDE`], leaving the caller to restore the old one.
    fn advance_to(&mut self, end: f64) -> Result<(), Refusal> {
        if end > self.time {
            if self.params.floor_contact == FloorContact::Unilateral {
                self.advance_unilateral(end)?;
            } else {
                let flow = self.integrator.advance(&mut self.state, &self.spin, self.time, end - self.time);
                self.ledger.add(&flow);
                self.time = end;
            }
            // The integration state differs from (Δy, Δẏ) by at most u ≤ 10 m
            // and u θ̇ ≤ 1e5 m/s (centre-of-mass frame), nothing against the
            // limit, so it is checked as it stands: one conversion less per step.
            if let Some((amplitude, speed)) = beyond_limits(self.state, self.integrator.natural_frequency()) {
                return Err(Refusal::Beyond(amplitude, speed));
            }
        }
        Ok(())
    }

    /// [`Simulation::advance_to`] with feet that only push ([`crate::floor`]):
    /// the work is charged against the call's budget.
    fn advance_unilateral(&mut self, end: f64) -> Result<(), Refusal> {
        let mut x = self.housing();
        let mut stepper = floor::Stepper::new(
            &self.params,
            &self.spin,
            &mut self.integrator,
            self.budget,
            &mut self.floor,
            self.switches.as_mut(),
        );
        let result = stepper.advance(&self.params, &mut x, self.time, end);
        self.budget = stepper.budget;
        result.map_err(|_| Refusal::OutOfWork)?;
        self.time = end;
        self.set_housing(x);
        Ok(())
    }

    /// Advances to time `until`, stopping exactly at every sample time
    /// `(first_index + k) · interval` on the way (k = 0, 1, …) to write one
    /// record of [`SAMPLE_FIELDS`] values into `out`. Returns the number of
    /// records; if `out` fills up first, the run stops at the last record's
    /// time, so a caller can continue with the next index. This is how a chart
    /// gets samples evenly spaced in simulated time with one call per frame.
    /// Its work is that of one step to `until` plus a constant per record.
    ///
    /// # Errors
    /// [`StepError`] unless `0 ≤ until − t ≤ max_step()`, `interval > 0` and
    /// `first_index ≥ 0` are finite, or if the motion would leave
    /// [`MAX_MAGNITUDE`]; nothing changes then (records may have been written).
    pub fn advance_sampled(
        &mut self,
        until: f64,
        interval: f64,
        first_index: f64,
        out: &mut [f64],
    ) -> Result<usize, StepError> {
        let span = until - self.time;
        if !(0.0..=MAX_STEP).contains(&span) {
            return Err(StepError::OutOfRange {
                name: "until",
                value: until,
                range: "from the current time to 10 s later",
            });
        }
        let (max_span, rate) = self.max_span();
        if span > max_span {
            return Err(StepError::TooLong {
                name: "until",
                value: until,
                limit: self.time + max_span,
                span: max_span,
                rate,
                unilateral: self.params.floor_contact == FloorContact::Unilateral,
            });
        }
        if !(interval > 0.0 && interval.is_finite()) {
            return Err(StepError::OutOfRange { name: "interval", value: interval, range: "> 0 s" });
        }
        if !(first_index >= 0.0 && first_index.is_finite()) {
            return Err(StepError::OutOfRange { name: "firstIndex", value: first_index, range: "≥ 0" });
        }
        let saved = self.saved();
        self.budget = WORK_LIMIT;
        let refuse = |sim: &mut Simulation, refusal: Refusal| {
            let switches = sim.floor.switches - saved.2.switches;
            sim.restore(saved);
            refusal.into_error("until", until, switches)
        };
        let mut count = 0;
        for record in out.chunks_exact_mut(SAMPLE_FIELDS) {
            let at = (first_index + count as f64) * interval;
            if at > until {
                break;
            }
            if let Err(e) = self.advance_to(at) {
                return Err(refuse(self, e));
            }
            let speed = self.drum_speed_now();
            let values = [
                self.time,
                self.displacement(),
                self.floor_force(),
                self.forcing(),
                speed,
                self.params.steady_response(speed).0,
            ];
            // (Not `copy_from_slice`, whose length check is a panic the wasm
            // would carry, with Rust's formatting.)
            for (slot, v) in record.iter_mut().zip(values) {
                *slot = v;
            }
            count += 1;
        }
        // Full with another sample due: leave the rest for the next call.
        let next = (first_index + count as f64) * interval;
        if count == out.len() / SAMPLE_FIELDS && next <= until {
            return Ok(count);
        }
        self.advance_to(until).map_err(|e| refuse(self, e))?;
        Ok(count)
    }

    /// Back to `t = 0` and the initial conditions; parameters kept.
    ///
    /// `spinUpTime = 0` means the drum already turns at `drumSpeed` at
    /// `t = 0`; any positive `spinUpTime` is a spin-up from rest, and one too
    /// short to resolve ([`crate::spin::MIN_RAMP`]) gets the impulse
    /// `−(m_c e / m_T) ω` of the vanishing ramp.
    pub fn reset(&mut self) {
        let p = self.params;
        self.spin = Spin::start(p.drum_speed, p.spin_up_time);
        self.time = 0.0;
        self.ledger = Ledger::default();
        let mut v0 = p.initial_velocity;
        if p.spin_up_time > 0.0 && self.spin.ramp == 0.0 {
            v0 -= self.integrator.offset() * p.drum_speed;
        }
        self.set_housing([p.initial_displacement, v0]);
        self.floor = FloorLog::default();
        if let Some(list) = self.switches.as_mut() {
            list.clear();
        }
    }

    /// Applies several changes at once, all or nothing. The absolute position
    /// `y`, the velocity and the drum angle stay continuous; `Δy` is
    /// re-expressed about the new equilibrium. A new `drumSpeed` or
    /// `spinUpTime` starts a new motor segment: the drum goes from its present
    /// speed to the target over `spinUpTime` seconds, or at once if 0, with
    /// the velocity impulse any ramp gives (see the module docs).
    ///
    /// # Errors
    /// The first [`ParamError`] met, or [`ParamError::WouldOverflow`] if the
    /// change would carry `Δy` or `Δẏ` beyond [`MAX_MAGNITUDE`]; the
    /// simulation is then unchanged.
    pub fn set_params(&mut self, changes: &[(Param, f64)]) -> Result<(), ParamError> {
        self.set_params_and_floor(changes, None)
    }

    /// [`Simulation::set_params`] with a new [`FloorContact`] too (`None`
    /// keeps it), all or nothing. The floor model changes nothing at once:
    /// the state stays as it is, and the next step applies the new model to
    /// it (a machine that the fixed floor was holding down with a negative
    /// force starts flying).
    pub fn set_params_and_floor(
        &mut self,
        changes: &[(Param, f64)],
        floor_contact: Option<FloorContact>,
    ) -> Result<(), ParamError> {
        let mut next = self.params;
        for &(param, value) in changes {
            next.set(param, value)?;
        }
        if let Some(f) = floor_contact {
            next.floor_contact = f;
        }
        self.change_to(next, changes)
    }

    /// Stops the drum: the target speed becomes 0 (`drumSpeed = 0`), reached
    /// from the present speed over `runDownTime` seconds, a linear ramp like a
    /// spin-up (`θ̇ = ω₀ (1 − τ/T_r)`, `θ = θ₀ + ω₀ τ − ½ (ω₀/T_r) τ²`), or at
    /// once with the impulse of a vanishing ramp if `runDownTime = 0`.
    /// `spinUpTime` is kept for the next start (`setParams({ drumSpeed })`).
    /// With the target already 0 (a run-down under way, or a stopped drum) it
    /// changes nothing.
    ///
    /// # Errors
    /// [`ParamError::WouldOverflow`] as for [`Simulation::set_params`]
    /// (slowing the drum cannot pump energy in, so only a machine already at
    /// the limit); nothing changes then.
    pub fn stop_drum(&mut self) -> Result<(), ParamError> {
        if self.params.drum_speed == 0.0 {
            return Ok(());
        }
        let keep = self.params.spin_up_time;
        let mut stop = self.params;
        stop.drum_speed = 0.0;
        stop.spin_up_time = stop.run_down_time;
        self.change_to(stop, &[(Param::DrumSpeed, 0.0)])?;
        self.params.spin_up_time = keep;
        Ok(())
    }

    /// Installs validated parameters `next` (asked for as `changes`), all or
    /// nothing, with the energy bookkeeping of [`crate::energy`].
    fn change_to(&mut self, next: Params, changes: &[(Param, f64)]) -> Result<(), ParamError> {
        next.check_rates()?;
        let mut candidate = self.clone();
        candidate.apply(next);
        if let Some((amplitude, speed)) = beyond_limits(candidate.housing(), candidate.integrator.natural_frequency()) {
            let mut asked = Asked::default();
            for &(param, value) in changes {
                asked.set(param, value);
            }
            return Err(ParamError::WouldOverflow { changes: Box::new(asked), amplitude, speed });
        }
        // E_v jumps with the parameters (its own sum) and with an instant
        // speed change's velocity impulse (the vanishing ramp's motor work).
        let (before, after) = (self.housing(), candidate.housing());
        let (m, k) = (next.total_mass(), next.stiffness);
        let e_before = crate::energy::vibration(self.params.total_mass(), self.params.stiffness, before);
        let ledger = &mut candidate.ledger;
        if candidate.spin.state(self.time).1 != self.spin.state(self.time).1 {
            let (v0, v1) = (before[VELOCITY], after[VELOCITY]);
            ledger.jumps.add(crate::energy::vibration(m, k, [after[DISPLACEMENT], v0]) - e_before);
            ledger.work.add(0.5 * m * (v1 - v0) * (v1 + v0));
        } else {
            ledger.jumps.add(crate::energy::vibration(m, k, after) - e_before);
        }
        // Across a stretch with feet that may leave the floor the books stood
        // still: what E_v did meanwhile becomes one jump (see crate::energy).
        match (self.params.floor_contact, next.floor_contact) {
            (FloorContact::Fixed, FloorContact::Unilateral) => {
                let old = &self.ledger;
                ledger.held = Some(e_before - (old.work.value() - old.loss.value() + old.jumps.value()));
            }
            (FloorContact::Unilateral, FloorContact::Fixed) => {
                if let Some(e0) = ledger.held.take() {
                    let books = ledger.work.value() - ledger.loss.value() + ledger.jumps.value();
                    ledger.jumps.add(crate::energy::vibration(m, k, after) - e0 - books);
                }
            }
            _ => {}
        }
        *self = candidate;
        Ok(())
    }

    /// Installs already validated parameters.
    fn apply(&mut self, next: Params) {
        let before = self.params;
        let moves = next.free_length != before.free_length
            || next.gravity != before.gravity
            || next.stiffness != before.stiffness
            || next.total_mass() != before.total_mass();
        let new_speed = next.drum_speed != before.drum_speed || next.spin_up_time != before.spin_up_time;
        if !moves && !new_speed && coefficients(&next) == *self.integrator.coefficients() {
            // Nothing the motion depends on: keep the state bit for bit.
            self.params = next;
            return;
        }
        let [mut dy, mut dv] = self.housing();
        if moves {
            dy += equilibrium_shift(&before, &next);
        }
        if coefficients(&next) != *self.integrator.coefficients() {
            self.integrator = Integrator::new(coefficients(&next));
        }
        if new_speed {
            let (theta, omega, _) = self.spin.state(self.time);
            self.spin = Spin::new(self.time, theta, omega, next.drum_speed, next.spin_up_time);
            if self.spin.ramp == 0.0 && self.spin.omega1 != omega {
                // The limit of a short ramp: ∫ f dt / m_T = −u [θ̇ cos θ].
                dv -= self.integrator.offset() * (self.spin.omega1 - omega) * theta.sin_cos().1;
            }
        }
        self.params = next;
        self.set_housing([dy, dv]);
    }

    pub fn params(&self) -> &Params {
        &self.params
    }

    /// See [`Params::derived`]; `ω` is the target `drumSpeed`.
    pub fn derived(&self) -> Derived {
        self.params.derived()
    }

    /// `t`, s.
    pub fn time(&self) -> f64 {
        self.time
    }

    /// `Δy = y − y_eq`, m.
    pub fn displacement(&self) -> f64 {
        self.housing()[DISPLACEMENT]
    }

    /// `Δẏ`, m/s.
    pub fn velocity(&self) -> f64 {
        self.housing()[VELOCITY]
    }

    /// `y`, m: height of the housing, the spring's free length `y0` being the
    /// unloaded height.
    pub fn position(&self) -> f64 {
        self.params.equilibrium() + self.displacement()
    }

    /// `θ`, rad, cumulative.
    pub fn drum_angle(&self) -> f64 {
        self.spin.at(self.time).0
    }

    /// `θ̇`, rad/s: the drum speed now (below the target during a spin-up).
    pub fn drum_speed_now(&self) -> f64 {
        self.spin.at(self.time).1
    }

    /// The forcing now, `f = m_c e (θ̇² sin θ − θ̈ cos θ)`, N.
    pub fn forcing(&self) -> f64 {
        crate::spin::forcing(self.params.clothes_mass * self.params.eccentricity, self.spin.state(self.time))
    }

    /// The energy of the machine now and the running integrals (see
    /// [`crate::energy`]), J and W. With `floorContact: "unilateral"` every
    /// value is NaN: the bookkeeping is the fixed floor's (a spring that also
    /// pulls, work integrated along the fixed model's substeps), and it is
    /// not kept across flights.
    pub fn energy(&self) -> Energy {
        let p = &self.params;
        if p.floor_contact == FloorContact::Unilateral {
            let n = f64::NAN;
            return Energy {
                kinetic: n,
                potential: n,
                vibration: n,
                motor_work: n,
                damping_loss: n,
                parameter_work: n,
                motor_power: n,
                damping_power: n,
                rotor_kinetic: n,
            };
        }
        let [dy, dv] = self.housing();
        let (theta, omega, _) = self.spin.state(self.time);
        let (sn, cs) = theta.sin_cos();
        let (m, unbalance) = (p.total_mass(), p.clothes_mass * p.eccentricity);
        let rotor = 0.5 * (p.drum_inertia + unbalance * p.eccentricity) * omega * omega;
        let ledger = &self.ledger;
        Energy {
            kinetic: 0.5 * m * dv * dv + unbalance * omega * dv * cs + rotor,
            potential: 0.5 * p.stiffness * dy * dy + unbalance * p.gravity * sn,
            vibration: crate::energy::vibration(m, p.stiffness, [dy, dv]),
            motor_work: ledger.work.value(),
            damping_loss: ledger.loss.value(),
            parameter_work: ledger.jumps.value(),
            motor_power: self.forcing() * dv,
            damping_power: p.damping * dv * dv,
            rotor_kinetic: rotor,
        }
    }

    /// `F_floor = m_T g − k Δy − c Δẏ`, N: the feet's push on the floor;
    /// negative means the real machine would lift off. With
    /// `floorContact: "unilateral"` it is the floor force `R ≥ 0` instead
    /// (0 in flight).
    pub fn floor_force(&self) -> f64 {
        let p = &self.params;
        let [dy, dv] = self.housing();
        if p.floor_contact == FloorContact::Unilateral {
            let feet = floor::Feet::new(p);
            return feet.reaction(feet.regime([dy, dv], self.forcing()), [dy, dv]);
        }
        p.total_mass() * p.gravity - p.stiffness * dy - p.damping * dv
    }

    /// Whether the feet press on the floor now (`R > 0`, or the state on the
    /// boundary about to press). Always true for `floorContact: "fixed"`.
    pub fn in_contact(&self) -> bool {
        match self.params.floor_contact {
            FloorContact::Fixed => true,
            FloorContact::Unilateral => {
                floor::Feet::new(&self.params).regime(self.housing(), self.forcing()) == Regime::Contact
            }
        }
    }

    /// Height of the feet above the floor, m: `max(0, y − y0)`; 0 while they
    /// touch it, and always 0 for `floorContact: "fixed"` (the feet are held).
    pub fn clearance(&self) -> f64 {
        match self.params.floor_contact {
            FloorContact::Fixed => 0.0,
            FloorContact::Unilateral => floor::Feet::new(&self.params).clearance(self.housing()),
        }
    }

    /// Flights since the last reset in which the feet left the floor
    /// (counted within a substep of the moment they do, at the latest at
    /// the landing).
    pub fn hop_count(&self) -> u64 {
        self.floor.hops
    }

    /// Downward speed `−ẏ` at the last touchdown, m/s; 0 before any since
    /// the last reset.
    pub fn last_impact_speed(&self) -> f64 {
        self.floor.last_impact_speed
    }

    /// Switches of regime (lift-offs, touchdowns, re-engagements) since the
    /// last reset, and the time of the last one (NaN before any).
    pub fn switch_count(&self) -> (u64, f64) {
        (self.floor.switches, self.floor.last_switch)
    }

    /// Keeps a list of every switch from now on (`true`), or stops (`false`).
    /// For tests and tools: the list grows, so the stepping path allocates
    /// while it is on. (Not in the wasm build, which records nothing: see
    /// [`crate::floor::SwitchLog`].)
    pub fn record_switches(&mut self, on: bool) {
        #[cfg(not(target_arch = "wasm32"))]
        {
            self.switches = on.then(Vec::new);
        }
        #[cfg(target_arch = "wasm32")]
        {
            let _ = on;
        }
    }

    /// The switches recorded since [`Simulation::record_switches`] (or the
    /// last reset).
    pub fn switches(&self) -> &[Switch] {
        self.switches.as_deref().unwrap_or(&[])
    }
}

impl Refusal {
    fn into_error(self, name: &'static str, value: f64, switches: u64) -> StepError {
        match self {
            Refusal::Beyond(amplitude, speed) => StepError::WouldOverflow { name, value, amplitude, speed },
            Refusal::OutOfWork => StepError::TooManySwitches { name, value, switches },
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn step_refuses_bad_dt_and_changes_nothing() {
        let mut sim = Simulation::new(Params::default()).unwrap();
        sim.step(0.1).unwrap();
        let before = sim.clone();
        for dt in [0.0, -1.0, f64::NAN, f64::INFINITY, MAX_STEP * 1.5] {
            let err = sim.step(dt).unwrap_err();
            assert!(err.to_string().starts_with(&format!("dt = {} is out of range", js_number(dt))), "{err}");
            assert_eq!(sim.time(), before.time());
            assert_eq!(sim.state, before.state);
        }
    }

    #[test]
    fn a_call_out_of_work_is_refused_and_changes_nothing() {
        // A light, stiff, undamped machine dropped onto the floor bounces
        // every 0.6 ms; with a budget of 1000 units a 0.1 s step runs out.
        let mut p = Params::default();
        for (k, v) in [
            (Param::Stiffness, 1e9),
            (Param::WasherMass, 5.0),
            (Param::DrumMass, 4.5),
            (Param::Damping, 0.0),
            (Param::Eccentricity, 0.0),
        ] {
            p.set(k, v).unwrap();
        }
        p.set(Param::InitialDisplacement, 1.1 * p.total_mass() * p.gravity / p.stiffness).unwrap();
        p.floor_contact = FloorContact::Unilateral;
        let mut sim = Simulation::new(p).unwrap();
        sim.record_switches(true);
        sim.step(1e-3).unwrap();
        let before = sim.clone();
        let err = sim.step_within(0.1, 1000.0).unwrap_err();
        let StepError::TooManySwitches { name: "dt", value, switches } = err else { panic!("{err:?}") };
        assert!(value == 0.1 && switches > 10, "{err:?}");
        assert!(err.to_string().starts_with("dt = 0.1 was refused: the machine switched between standing"), "{err}");
        assert_eq!((sim.time, sim.state, sim.floor), (before.time, before.state, before.floor));
        assert_eq!(sim.switches(), before.switches());
        // With the full budget the same step goes through.
        sim.step(0.1).unwrap();
        assert!(sim.switch_count().0 > before.switch_count().0 + 100);
    }

    #[test]
    fn step_range_text_matches_max_step() {
        assert_eq!(STEP_RANGE, format!("> 0 and ≤ {MAX_STEP} s"));
    }

    #[test]
    fn the_js_side_words_messages_with_these_keys_ranges_and_limits() {
        // In wasm, src/read-params.js words the messages (issue 18): its
        // tables must be SPECS, in order, and the texts of this file.
        let js = include_str!("read-params.js");
        let mut at = 0;
        for s in &crate::model::SPECS {
            let row = format!("[\"{}\", \"{}\"],", s.name, s.range);
            at +=
                js[at..].find(&row).unwrap_or_else(|| panic!("read-params.js lacks {row} after byte {at}")) + row.len();
        }
        for line in [
            format!("[\"dt\", \"{STEP_RANGE}\", \"{STEP_RANGE} (simulated seconds to advance)\"],"),
            format!("const WORK_LIMIT = \"{WORK_LIMIT_TEXT}\";"),
            format!("const MAX_MAGNITUDE = \"{MAX_MAGNITUDE_TEXT}\";"),
            format!("const MAX_RATE = \"{}\";", crate::model::MAX_RATE_TEXT),
            format!("const FLOORS = [\"{}\", \"{}\"];", FloorContact::Fixed.name(), FloorContact::Unilateral.name()),
        ] {
            assert!(js.contains(&line), "read-params.js lacks {line}");
        }
        assert_eq!(WORK_LIMIT_TEXT.parse::<f64>(), Ok(WORK_LIMIT));
    }

    #[test]
    fn sampled_advance_matches_stepping_to_each_sample_time() {
        let mut p = Params::default();
        p.set(Param::SpinUpTime, 2.0).unwrap();
        let (mut a, mut b) = (Simulation::new(p).unwrap(), Simulation::new(p).unwrap());
        let interval = 0.004;
        let mut out = [0.0; SAMPLE_FIELDS * 4];
        let (mut index, mut seen) = (0.0, Vec::new());
        for frame in 0..200 {
            let until = a.time() + 1.0 / 60.0 + 1e-4 * f64::from(frame % 3);
            loop {
                let n = a.advance_sampled(until, interval, index, &mut out).unwrap();
                seen.extend(out.chunks(SAMPLE_FIELDS).take(n).map(|r| (r[0], r[1])));
                index += n as f64;
                if a.time() >= until {
                    break;
                }
            }
        }
        for (k, &(t, dy)) in seen.iter().enumerate() {
            let at = k as f64 * interval;
            assert_eq!(t, at.max(b.time()), "sample {k} time");
            if at > b.time() {
                b.step(at - b.time()).unwrap();
            }
            // Frame ends split some steps in `a`, so agreement is to rounding.
            assert!((dy - b.displacement()).abs() <= 1e-15, "sample {k}: {dy} vs {}", b.displacement());
        }
        assert!(seen.len() > 800, "{} samples", seen.len());
        let before = a.clone();
        let err = a.advance_sampled(a.time() - 1.0, interval, index, &mut out).unwrap_err();
        assert!(err.to_string().starts_with("until = "), "{err}");
        let err = a.advance_sampled(a.time() + 0.1, 0.0, index, &mut out).unwrap_err();
        assert_eq!(err.to_string(), "interval = 0 is out of range: it must be a number > 0 s");
        assert_eq!(a.state, before.state);
    }

    #[test]
    fn time_grows_by_exactly_dt() {
        let mut sim = Simulation::new(Params::default()).unwrap();
        let mut t = 0.0;
        for dt in [1.0 / 60.0, 0.013, 1.0, 1e-7] {
            sim.step(dt).unwrap();
            t += dt;
            assert_eq!(sim.time(), t);
        }
    }

    #[test]
    fn reset_replays_bit_for_bit() {
        let mut p = Params::default();
        p.set(Param::SpinUpTime, 3.0).unwrap();
        p.set(Param::InitialDisplacement, 0.002).unwrap();
        let mut sim = Simulation::new(p).unwrap();
        let run = |sim: &mut Simulation| -> Vec<(u64, u64, u64)> {
            (0..400)
                .map(|i| {
                    sim.step(0.004 + 0.001 * f64::from(i % 7)).unwrap();
                    (sim.displacement().to_bits(), sim.velocity().to_bits(), sim.drum_angle().to_bits())
                })
                .collect()
        };
        let first = run(&mut sim);
        sim.reset();
        assert_eq!(sim.time(), 0.0);
        assert_eq!(run(&mut sim), first);
    }

    #[test]
    fn failed_set_params_changes_nothing() {
        let mut sim = Simulation::new(Params::default()).unwrap();
        sim.step(0.5).unwrap();
        let before = sim.clone();
        let err = sim.set_params(&[(Param::Damping, 10.0), (Param::Stiffness, -1.0)]).unwrap_err();
        assert_eq!(err, ParamError::OutOfRange { param: Param::Stiffness, value: -1.0 });
        assert_eq!(*sim.params(), *before.params());
        assert_eq!(sim.state, before.state);
        assert_eq!(sim.spin, before.spin);
    }

    #[test]
    fn set_params_keeps_position_velocity_and_angle_continuous() {
        let mut sim = Simulation::new(Params::default()).unwrap();
        sim.step(0.37).unwrap();
        let (y, v, theta, omega) = (sim.position(), sim.velocity(), sim.drum_angle(), sim.drum_speed_now());
        sim.set_params(&[(Param::Stiffness, 2e5), (Param::WasherMass, 60.0)]).unwrap();
        assert!((sim.position() - y).abs() < 1e-15);
        assert!((sim.velocity() - v).abs() < 1e-15);
        assert_eq!(sim.drum_angle(), theta);
        assert!((sim.displacement() - (y - sim.params().equilibrium())).abs() < 1e-15);
        // An instant speed change keeps y and θ, and gives the impulse of a
        // vanishing ramp, −(m_c e / m_T) Δω cos θ.
        sim.set_params(&[(Param::DrumSpeed, 20.0)]).unwrap();
        let u = sim.params().clothes_mass * sim.params().eccentricity / sim.params().total_mass();
        let want = v - u * (20.0 - omega) * theta.cos();
        assert!((sim.position() - y).abs() < 1e-15);
        assert!((sim.velocity() - want).abs() < 1e-14, "{} vs {want}", sim.velocity());
        assert_eq!(sim.drum_angle(), theta);
        assert_eq!(sim.drum_speed_now(), 20.0);
    }

    #[test]
    fn a_change_that_moves_nothing_changes_nothing() {
        let mut p = Params::default();
        p.set(Param::FreeLength, 1000.0).unwrap();
        let (mut a, mut b) = (Simulation::new(p).unwrap(), Simulation::new(p).unwrap());
        a.step(0.3).unwrap();
        b.step(0.3).unwrap();
        b.set_params(&[(Param::DrumInertia, 1.0)]).unwrap();
        for _ in 0..100 {
            a.step(0.01).unwrap();
            b.step(0.01).unwrap();
        }
        assert_eq!(a.state, b.state);
    }

    #[test]
    fn new_speed_during_a_spin_up_ramps_from_the_present_speed() {
        let mut p = Params::default();
        p.set(Param::DrumSpeed, 100.0).unwrap();
        p.set(Param::SpinUpTime, 10.0).unwrap();
        let mut sim = Simulation::new(p).unwrap();
        sim.step(5.0).unwrap();
        assert!((sim.drum_speed_now() - 50.0).abs() < 1e-12);
        sim.set_params(&[(Param::DrumSpeed, 20.0)]).unwrap();
        assert!((sim.drum_speed_now() - 50.0).abs() < 1e-12);
        sim.step(5.0).unwrap();
        assert!((sim.drum_speed_now() - 35.0).abs() < 1e-12);
        sim.step(6.0).unwrap();
        assert_eq!(sim.drum_speed_now(), 20.0);
    }

    #[test]
    fn floor_force_at_rest_is_the_weight() {
        let sim = Simulation::new(Params::default()).unwrap();
        assert!((sim.floor_force() - 65.5 * 9.81).abs() < 1e-12);
    }

    /// The machine of the slow step: k = 1e9 N/m on 0.124 kg
    /// (ω_n ≈ 9e4 rad/s) with the drum spinning up towards 1e4 rad/s.
    fn stiff_light_spin_up() -> Params {
        let mut p = Params::default();
        for (k, v) in [
            (Param::Stiffness, 1e9),
            (Param::WasherMass, 0.1),
            (Param::DrumMass, 0.02),
            (Param::ClothesMass, 0.004),
            (Param::Damping, 0.0),
            (Param::DrumSpeed, 1e4),
            (Param::SpinUpTime, 100.0),
        ] {
            p.set(k, v).unwrap();
        }
        p
    }

    #[test]
    fn no_call_exceeds_the_work_limit() {
        // step(10) here used to run 1e6 ramp substeps (190–260 ms). Now the
        // longest accepted step does at most WORK_LIMIT units, and a longer
        // one is refused with the bound and the reason.
        let mut sim = Simulation::new(stiff_light_spin_up()).unwrap();
        let max = sim.max_step();
        assert!(max < 1.0, "max step {max}");
        let work = sim.integrator.work(&sim.spin, sim.time, max);
        assert!(work <= WORK_LIMIT * (1.0 + 1e-12), "work {work:e}");
        let before = sim.clone();
        let err = sim.step(10.0).unwrap_err();
        let msg = err.to_string();
        assert!(
            msg.starts_with(&format!("dt = 10 is out of range: with these parameters it must be > 0 and ≤ {max} s")),
            "{msg}"
        );
        assert!(msg.contains("fastest rate") && msg.contains("shorter steps"), "{msg}");
        assert_eq!((sim.time, sim.state), (before.time, before.state));
        let mut out = [0.0; SAMPLE_FIELDS * 4];
        let err = sim.advance_sampled(5.0, 1.0, 0.0, &mut out).unwrap_err();
        assert!(err.to_string().starts_with("until = 5 is out of range: with these parameters it must be ≤"), "{err}");
        sim.step(max).unwrap();
        // After the ramp (constant speed) a longer step fits, still bounded.
        sim.set_params(&[(Param::SpinUpTime, 0.0)]).unwrap();
        let max = sim.max_step();
        assert!(max > 1.0 && sim.integrator.work(&sim.spin, sim.time, max) <= WORK_LIMIT * (1.0 + 1e-12));
        sim.step(max).unwrap();
        // An ordinary machine keeps the full 10 s.
        assert_eq!(Simulation::new(Params::default()).unwrap().max_step(), MAX_STEP);
    }

    #[test]
    fn work_estimate_counts_the_substeps() {
        // The bound is only as good as the estimate: the work an advance
        // actually does is the estimate rounded up per piece (a ramp is
        // split where the frame changes, then at its end).
        // Housing frame (ω < ω_n), then centre of mass (ω > ω_n, so the
        // frame changes inside the ramp); each with a spin-up whose end falls
        // inside the second step.
        let mut stiff = stiff_light_spin_up();
        stiff.set(Param::SpinUpTime, 0.25).unwrap();
        let mut ordinary = Params::default();
        ordinary.set(Param::SpinUpTime, 2.0).unwrap();
        for (params, dts) in [(stiff, [1e-3, 0.3, 0.2]), (ordinary, [0.016, 3.0, 10.0])] {
            let mut sim = Simulation::new(params).unwrap();
            for dt in dts {
                let estimate = sim.integrator.work(&sim.spin, sim.time, dt);
                let before = sim.integrator.work_done();
                sim.step(dt).unwrap();
                let done = sim.integrator.work_done() - before;
                assert!(
                    done >= estimate && done <= estimate + 3.0 * crate::integrator::RAMP_COST + 1.0,
                    "{estimate} vs {done}"
                );
            }
        }
    }

    #[test]
    fn pumping_the_stiffness_is_refused_before_anything_overflows() {
        // Undamped, stiffness switched between 1e9 and 1e-3 N/m at quarter
        // periods: each switch re-expresses Δy about a sag that moves by
        // 6.4e5 m and pumps energy in. This used to reach floorForce = −∞ and
        // a NaN state within 400 calls. Now the change that would leave
        // MAX_MAGNITUDE is refused, the state stays as it was, and every
        // getter stays finite throughout.
        let mut p = Params::default();
        p.set(Param::Damping, 0.0).unwrap();
        let mut sim = Simulation::new(p).unwrap();
        let (mut refused, mut stiff) = (0, true);
        let finite = |sim: &Simulation| {
            [sim.displacement(), sim.velocity(), sim.position(), sim.floor_force(), sim.forcing(), sim.drum_angle()]
                .iter()
                .all(|v| v.is_finite())
        };
        for _ in 0..400 {
            let k = if stiff { 1e9 } else { 1e-3 };
            let before = sim.clone();
            match sim.set_params(&[(Param::Stiffness, k)]) {
                Ok(()) => stiff = !stiff,
                Err(e) => {
                    refused += 1;
                    let msg = e.to_string();
                    assert!(msg.starts_with(&format!("changing stiffness to {} was refused", js_number(k))), "{msg}");
                    assert!(msg.contains("≤ 1e150"), "{msg}");
                    assert_eq!((sim.state, sim.params), (before.state, before.params));
                    break;
                }
            }
            let quarter = std::f64::consts::FRAC_PI_2 / sim.params.natural_frequency();
            let mut left = quarter;
            while left > 0.0 {
                let dt = left.min(sim.max_step());
                sim.step(dt).unwrap();
                left -= dt;
            }
            assert!(finite(&sim), "t = {}: {:?}", sim.time, sim.state);
        }
        assert_eq!(refused, 1, "the pumping never reached the limit");
        assert!(finite(&sim));
    }

    #[test]
    fn a_step_beyond_the_magnitude_limit_is_refused() {
        // Steps cannot pump energy in (the energy norm only decays, and the
        // forced motion is bounded), so a step can leave MAX_MAGNITUDE only
        // from a state at its edge; put one there to check the guard.
        let mut p = Params::default();
        p.set(Param::Damping, 0.0).unwrap();
        let mut sim = Simulation::new(p).unwrap();
        sim.state = [0.0, MAX_MAGNITUDE * 1.000001];
        let before = sim.clone();
        let err = sim.step(1.0).unwrap_err();
        assert!(matches!(err, StepError::WouldOverflow { name: "dt", .. }), "{err:?}");
        let msg = err.to_string();
        assert!(msg.starts_with("dt = 1 was refused: the motion would grow beyond"), "{msg}");
        assert!(msg.contains("must stay ≤ 1e150"), "{msg}");
        assert_eq!((sim.time, sim.state), (before.time, before.state));
        let mut out = [0.0; SAMPLE_FIELDS * 8];
        let err = sim.advance_sampled(1.0, 0.1, 0.0, &mut out).unwrap_err();
        assert!(err.to_string().starts_with("until = 1 was refused"), "{err}");
        assert_eq!((sim.time, sim.state), (before.time, before.state));
        assert_eq!(MAX_MAGNITUDE_TEXT.parse::<f64>(), Ok(MAX_MAGNITUDE));
    }

    #[test]
    fn a_small_mass_change_moves_delta_y_by_the_change_of_sag() {
        // With y0 = 1000 m the old difference of equilibria lost 3e-7 of a
        // 1 g change; the sag change Δm g / k is formed to a few roundings.
        let mut p = Params::default();
        p.set(Param::FreeLength, 1000.0).unwrap();
        let mut sim = Simulation::new(p).unwrap();
        sim.step(0.3).unwrap();
        let before = sim.displacement();
        sim.set_params(&[(Param::WasherMass, 50.001)]).unwrap();
        let want = (50.001 - 50.0) * p.gravity / p.stiffness;
        let got = sim.displacement() - before;
        assert!((got - want).abs() <= 1e-12 * want, "shift {got:e}, want {want:e}");
        // Gravity and stiffness, each a part in a million.
        let cases = [(Param::Gravity, 9.81 * (1.0 + 1e-6)), (Param::Stiffness, 1e5 * (1.0 + 1e-6))];
        for (param, value) in cases {
            let before_p = *sim.params();
            let before = sim.displacement();
            sim.set_params(&[(param, value)]).unwrap();
            let after_p = *sim.params();
            let sag = |q: &Params| q.total_mass() * q.gravity / q.stiffness;
            // The closed form of the change, in terms of the relative change
            // of g/k: sag · ((g'/g)(k/k') − 1).
            let ratio = (after_p.gravity / before_p.gravity) * (before_p.stiffness / after_p.stiffness);
            let want = sag(&before_p) * (ratio - 1.0);
            let got = sim.displacement() - before;
            assert!((got - want).abs() <= 1e-9 * want.abs(), "{param:?}: shift {got:e}, want {want:e}");
        }
    }

    /// Δy over 12 s after switching from 0.5 ω_n to 3 ω_n at t = 1.3 s with
    /// the given ramp, and the new steady amplitude.
    fn speed_change(base: Params, ramp: f64) -> (Vec<f64>, f64) {
        let mut p = base;
        p.set(Param::DrumSpeed, 0.5 * p.natural_frequency()).unwrap();
        let mut sim = Simulation::new(p).unwrap();
        sim.step(1.3).unwrap();
        let target = 3.0 * p.natural_frequency();
        sim.set_params(&[(Param::DrumSpeed, target), (Param::SpinUpTime, ramp)]).unwrap();
        let dy = (0..720)
            .map(|_| {
                sim.step(1.0 / 60.0).unwrap();
                sim.displacement()
            })
            .collect();
        (dy, sim.derived().steady_amplitude)
    }

    #[test]
    fn an_instant_speed_change_is_the_limit_of_a_short_ramp() {
        // A ramp of T seconds from ω to ω' lags the drum by (ω' − ω) T / 2
        // radians behind the instant change, which shifts the steady motion
        // by that fraction of X: the two agree to first order in T. On a
        // machine with ω_n = 4 rad/s and T = 1e-6 s that is 5e-6 X; without
        // the impulse the instant change left a transient of about 1.4 X.
        let mut slow = Params::default();
        slow.set(Param::WasherMass, 47.0).unwrap();
        slow.set(Param::Stiffness, 1000.0).unwrap();
        slow.set(Param::Damping, 0.05 * 2.0 * (1000.0f64 * 62.5).sqrt()).unwrap();
        for base in [slow, Params::default()] {
            let (instant, x) = speed_change(base, 0.0);
            let lag = 0.5 * 2.5 * base.natural_frequency() * 1e-6;
            for ramp in [1e-6, 1e-7, 1e-12] {
                let (ramped, _) = speed_change(base, ramp);
                let worst = instant.iter().zip(&ramped).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
                // Twice the phase lag's share, plus round-off.
                let bound = 2.0 * lag * (ramp / 1e-6) * x + 1e-12 * x;
                assert!(
                    worst <= bound,
                    "ω_n = {}, T = {ramp:e}: {:e} X > {:e} X",
                    base.natural_frequency(),
                    worst / x,
                    bound / x
                );
                if base == slow && ramp == 1e-6 {
                    assert!(worst <= 1e-5 * x, "{:e} X", worst / x);
                }
            }
        }
    }

    #[test]
    fn a_spin_up_too_short_to_resolve_is_the_limit_of_short_ones() {
        // spinUpTime = 1e-300 s collapses to an instant start, which must
        // still be a start from rest: the impulse −u ω, then agreement with a
        // 1e-9 s spin-up to its phase lag ω T / 2 (5e-8 here). Without the
        // impulse they differ by about the steady amplitude.
        let mut p = Params::default();
        let run = |p: Params| -> Vec<f64> {
            let mut sim = Simulation::new(p).unwrap();
            (0..720)
                .map(|_| {
                    sim.step(1.0 / 60.0).unwrap();
                    sim.displacement()
                })
                .collect()
        };
        p.set(Param::SpinUpTime, 1e-300).unwrap();
        let collapsed = run(p);
        p.set(Param::SpinUpTime, 1e-9).unwrap();
        let ramped = run(p);
        let x = p.derived().steady_amplitude;
        let worst = collapsed.iter().zip(&ramped).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
        let bound = 2.0 * (0.5 * p.drum_speed * 1e-9) * x + 1e-12 * x;
        assert!(worst <= bound, "{:e} X > {:e} X", worst / x, bound / x);
    }
}
