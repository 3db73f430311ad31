//! The simulation as the widget drives it: parameters, state, clock and motor,
//! with `step`, `reset` and validated all-or-nothing parameter changes.
//!
//! State layout: `[Δy, Δẏ]` (m, m/s) about the current static equilibrium, see
//! [`crate::integrator::State`]; time `t` (s) and the motor segment
//! ([`crate::spin::Spin`]) complete it. Everything the JS API offers is here in
//! plain Rust; `wasm.rs` only translates.

use crate::integrator::{Coefficients, Integrator, State, DISPLACEMENT, VELOCITY};
use crate::model::{js_number, Derived, Param, ParamError, Params};
use crate::spin::Spin;
use std::fmt;

/// Largest `dt` one [`Simulation::step`] accepts, s. Frames are far shorter;
/// the bound only keeps the work of one call finite.
pub const MAX_STEP: f64 = 10.0;

/// An argument that [`Simulation::step`] or [`Simulation::advance_sampled`]
/// refused: its name, the value given and the valid range.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepError {
    pub name: &'static str,
    pub value: f64,
    pub range: &'static str,
}

impl StepError {
    /// `Ok(dt)` if `0 < dt ≤ MAX_STEP`, else the error naming it.
    pub fn check_dt(dt: f64) -> Result<f64, StepError> {
        if dt > 0.0 && dt <= MAX_STEP {
            Ok(dt)
        } else {
            Err(StepError { name: "dt", value: dt, range: STEP_RANGE })
        }
    }

    /// The message, with the value written by `num` (see [`ParamError::message`]).
    pub fn message(&self, num: &dyn Fn(f64) -> String) -> String {
        format!("{} = {} is out of range: it must be a number {}", self.name, num(self.value), self.range)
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
    state: State,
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

impl Simulation {
    /// Starts at `t = 0` from the initial conditions in `params`.
    ///
    /// # Errors
    /// [`ParamError::TooFast`] if the parameters together exceed
    /// [`crate::model::MAX_RATE`]. (Individual ranges are enforced by
    /// [`Params::set`], the only way to change a field through the API.)
    pub fn new(params: Params) -> Result<Simulation, ParamError> {
        params.check_rates()?;
        Ok(Simulation {
            params,
            integrator: Integrator::new(coefficients(&params)),
            spin: Spin::start(params.drum_speed, params.spin_up_time),
            time: 0.0,
            state: [params.initial_displacement, params.initial_velocity],
        })
    }

    /// Advances exactly `dt` seconds of simulated time.
    ///
    /// # Errors
    /// [`StepError`] unless `0 < dt ≤ MAX_STEP`; nothing changes then.
    pub fn step(&mut self, dt: f64) -> Result<(), StepError> {
        let dt = StepError::check_dt(dt)?;
        self.advance_to(self.time + dt);
        Ok(())
    }

    /// Advances the state over exactly the interval the clock moves, which
    /// differs from a requested dt by the rounding of `time + dt` (the
    /// subtraction is exact). Otherwise that rounding accumulates into a phase
    /// slip between the motion and the drum angle, which shows at high r and
    /// in long runs.
    fn advance_to(&mut self, end: f64) {
        if end > self.time {
            self.integrator.advance(&mut self.state, &self.spin, self.time, end - self.time);
            self.time = end;
        }
    }

    /// Advances to time `until`, stopping exactly at every sample time
    /// `(first_index + k) · interval` on the way (k = 0, 1, …) to write one
    /// record of [`SAMPLE_FIELDS`] values into `out`. Returns the number of
    /// records; if `out` fills up first, the run stops at the last record's
    /// time, so a caller can continue with the next index. This is how a chart
    /// gets samples evenly spaced in simulated time with one call per frame.
    ///
    /// # Errors
    /// [`StepError`] unless `0 ≤ until − t ≤ MAX_STEP`, `interval > 0` and
    /// `first_index ≥ 0` are finite; nothing changes then.
    pub fn advance_sampled(
        &mut self,
        until: f64,
        interval: f64,
        first_index: f64,
        out: &mut [f64],
    ) -> Result<usize, StepError> {
        let span = until - self.time;
        if !(0.0..=MAX_STEP).contains(&span) {
            return Err(StepError { name: "until", value: until, range: "from the current time to 10 s later" });
        }
        if !(interval > 0.0 && interval.is_finite()) {
            return Err(StepError { name: "interval", value: interval, range: "> 0 s" });
        }
        if !(first_index >= 0.0 && first_index.is_finite()) {
            return Err(StepError { name: "firstIndex", value: first_index, range: "≥ 0" });
        }
        let mut count = 0;
        for record in out.chunks_exact_mut(SAMPLE_FIELDS) {
            let at = (first_index + count as f64) * interval;
            if at > until {
                break;
            }
            self.advance_to(at);
            let speed = self.drum_speed_now();
            record.copy_from_slice(&[
                self.time,
                self.displacement(),
                self.floor_force(),
                self.forcing(),
                speed,
                self.params.steady_response(speed).0,
            ]);
            count += 1;
        }
        // Full with another sample due: leave the rest for the next call.
        let next = (first_index + count as f64) * interval;
        if count == out.len() / SAMPLE_FIELDS && next <= until {
            return Ok(count);
        }
        self.advance_to(until);
        Ok(count)
    }

    /// Back to `t = 0` and the initial conditions; parameters kept.
    pub fn reset(&mut self) {
        let p = self.params;
        self.spin = Spin::start(p.drum_speed, p.spin_up_time);
        self.time = 0.0;
        self.state = [p.initial_displacement, p.initial_velocity];
    }

    /// Applies several changes at once, all or nothing. The absolute position
    /// `y`, the velocity and the drum angle stay continuous; `Δy` is
    /// re-expressed about the new equilibrium. A new `drumSpeed` or
    /// `spinUpTime` starts a new motor segment: the drum goes from its present
    /// speed to the target over `spinUpTime` seconds (at once if 0).
    ///
    /// # Errors
    /// The first [`ParamError`] met; the simulation is then unchanged.
    pub fn set_params(&mut self, changes: &[(Param, f64)]) -> Result<(), ParamError> {
        let mut next = self.params;
        for &(param, value) in changes {
            next.set(param, value)?;
        }
        next.check_rates()?;
        self.apply(next);
        Ok(())
    }

    /// Installs already validated parameters.
    fn apply(&mut self, next: Params) {
        let before = self.params;
        // y stays put: Δy moves by the shift of the equilibrium (computed as a
        // difference, so no precision is lost to the size of y itself).
        let (old_eq, new_eq) = (before.equilibrium(), next.equilibrium());
        if old_eq != new_eq {
            self.state[DISPLACEMENT] += old_eq - new_eq;
        }
        if coefficients(&next) != *self.integrator.coefficients() {
            self.integrator = Integrator::new(coefficients(&next));
        }
        if next.drum_speed != before.drum_speed || next.spin_up_time != before.spin_up_time {
            let (theta, omega, _) = self.spin.at(self.time);
            self.spin = Spin::new(self.time, theta, omega, next.drum_speed, next.spin_up_time);
        }
        self.params = next;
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
        self.state[DISPLACEMENT]
    }

    /// `Δẏ`, m/s.
    pub fn velocity(&self) -> f64 {
        self.state[VELOCITY]
    }

    /// `y`, m: height of the housing, the spring's free length `y0` being the
    /// unloaded height.
    pub fn position(&self) -> f64 {
        self.params.equilibrium() + self.state[DISPLACEMENT]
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
        crate::spin::forcing(self.params.clothes_mass * self.params.eccentricity, self.spin.at(self.time))
    }

    /// `F_floor = m_T g − k Δy − c Δẏ`, N: the feet's push on the floor;
    /// negative means the real machine would lift off.
    pub fn floor_force(&self) -> f64 {
        let p = &self.params;
        p.total_mass() * p.gravity - p.stiffness * self.state[DISPLACEMENT] - p.damping * self.state[VELOCITY]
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
    fn step_range_text_matches_max_step() {
        assert_eq!(STEP_RANGE, format!("> 0 and ≤ {MAX_STEP} s"));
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
        let (y, v, theta) = (sim.position(), sim.velocity(), sim.drum_angle());
        sim.set_params(&[(Param::Stiffness, 2e5), (Param::WasherMass, 60.0), (Param::DrumSpeed, 20.0)]).unwrap();
        assert!((sim.position() - y).abs() < 1e-15);
        assert_eq!(sim.velocity(), v);
        assert_eq!(sim.drum_angle(), theta);
        assert!((sim.displacement() - (y - sim.params().equilibrium())).abs() < 1e-15);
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
}
